#include "furuta/tools/exported_controller.hpp"

#include <cstddef>
#include <filesystem>
#include <new>
#include <sstream>
#include <stdexcept>

#include "furuta/tools/controller_export.hpp"
#include "shared_library.hpp"

namespace furuta {
namespace {

// The prefix of the shim's entry points.
constexpr const char* kPrefix = "furuta_exported_";

// The prefix of the generated files' base name and of the namespaces of the generated code:
// each library gets its own (unique_name, furuta_exported_<n>), see shared_library.hpp.
constexpr const char* kBasePrefix = "furuta_exported";

// extern "C" entry points over <base>_controller.hpp (both templates give the same interface:
// Controller, reset, step, estimate, kNumStates, kNumSensors, kSamplePeriod, kCountsPerRev,
// kTorqueLimit, Constants::kZeroAngle).
std::string shim(const std::string& base) {
  const std::string ns = base + "_controller", p = kPrefix, api = kVisibleEntry;
  return "// Entry points of the exported controller for loading at run time.\n"
         "#include <cstddef>\n#include <cstdint>\n#include <new>\n\n"
         "#include \"" + ns + ".hpp\"\n\n"
         "namespace ec = " + ns + ";\n\n"
         "extern \"C\" {\n"
         + api + "int " + p + "num_states(void) { return ec::kNumStates; }\n"
         + api + "int " + p + "num_sensors(void) { return ec::kNumSensors; }\n"
         + api + "int " + p + "scalar_bytes(void) { return static_cast<int>(sizeof(ec::Scalar)); }\n"
         + api + "std::size_t " + p + "state_size(void) { return sizeof(ec::Controller); }\n"
         + api + "std::size_t " + p + "state_align(void) { return alignof(ec::Controller); }\n"
         + api + "double " + p + "sample_period(void) { return static_cast<double>(ec::kSamplePeriod); }\n"
         + api + "double " + p + "torque_limit(void) { return static_cast<double>(ec::kTorqueLimit); }\n"
         + api + "void " + p + "counts_per_rev(std::int32_t* n) {\n"
         "  for (int j = 0; j < ec::kNumSensors; ++j) n[j] = ec::kCountsPerRev[j];\n}\n"
         + api + "void " + p + "zero_angles(double* z) {\n"
         "  for (int j = 0; j < ec::kNumSensors; ++j) z[j] = static_cast<double>(ec::Constants::kZeroAngle[j]);\n}\n"
         + api + "void " + p + "construct(void* state) { ec::reset(*new (state) ec::Controller{}); }\n"
         + api + "double " + p + "step(void* state, const std::int32_t* counts, double dt, double* x_hat, int* mode) {\n"
         "  ec::Controller& c = *static_cast<ec::Controller*>(state);\n"
         "  const ec::Command cmd = ec::step(c, counts, static_cast<ec::Scalar>(dt), false);\n"
         "  const ec::Scalar* e = ec::estimate(c);\n"
         "  for (int i = 0; i < ec::kNumStates; ++i) x_hat[i] = static_cast<double>(e[i]);\n"
         "  *mode = static_cast<int>(cmd.mode);\n"
         "  return static_cast<double>(cmd.torque);\n}\n"
         "}\n";
}

// The summary the export records: the comment lines "//   …" of the controller header
// before its include guard.
std::string summary_of(const std::string& header) {
  std::istringstream in(header);
  std::string line, out;
  while (std::getline(in, line) && line.rfind("#ifndef", 0) != 0)
    if (line.rfind("//   ", 0) == 0) out += line.substr(5) + "\n";
  return out;
}

template <class F>
F symbol(const SharedLibrary& library, const std::string& name) {
  return reinterpret_cast<F>(library.symbol(kPrefix + name));
}

// The controller on the loaded code; keeps the library loaded.
class LoadedController final : public CountsController {
 public:
  LoadedController(std::shared_ptr<const ExportedControllerLibrary> library,
                   ExportedControllerLibrary::Entry entry, std::size_t size, std::size_t align)
      : CountsController(library->counts_per_rev(), library->zero_angles(), library->num_states(),
                         library->sample_period()),
        library_(std::move(library)),
        entry_(entry),
        align_(align),
        state_(::operator new(size, std::align_val_t(align))) {
    entry_.construct(state_);
  }
  ~LoadedController() override { ::operator delete(state_, std::align_val_t(align_)); }
  LoadedController(const LoadedController&) = delete;
  LoadedController& operator=(const LoadedController&) = delete;

 protected:
  Step step_counts(const std::int32_t* counts, double dt, double* x_hat) override {
    int mode = 0;
    const double u = entry_.step(state_, counts, dt, x_hat, &mode);
    return {u, static_cast<firmware::Mode>(mode)};
  }

 private:
  std::shared_ptr<const ExportedControllerLibrary> library_;
  ExportedControllerLibrary::Entry entry_;
  std::size_t align_;
  void* state_;
};

}  // namespace

std::shared_ptr<const ExportedControllerLibrary> ExportedControllerLibrary::compile(
    const ModelSpec& spec, const ControllerConfig& config, const std::string& compiler) {
  const std::string base = unique_name(kBasePrefix);
  const ControllerFiles files = generate_controller(spec, config, base);
  std::shared_ptr<ExportedControllerLibrary> lib(new ExportedControllerLibrary);
  lib->summary_ = summary_of(files.controller.header);
  lib->planned_ = files.controller.header.find("kNumKnots") != std::string::npos;

  const TemporaryDirectory dir("furuta-controller-");
  const std::string d = dir.path() + "/";
  write_text_file(d + files.model.header_name, files.model.header);
  write_text_file(d + files.model.source_name, files.model.source);
  write_text_file(d + files.controller.header_name, files.controller.header);
  write_text_file(d + files.controller.source_name, files.controller.source);
  std::filesystem::create_directories(d + "furuta/firmware");
  for (const auto& [name, text] : files.firmware_headers) write_text_file(d + "furuta/firmware/" + name, text);
  const std::string shim_name = base + "_shim.cpp";
  write_text_file(d + shim_name, shim(base));

  const std::string so = d + "lib" + base + ".so";
  const std::vector<std::string> argv = {
      compiler, "-std=c++17", "-O2", "-fPIC", "-shared", "-fvisibility=hidden", "-I" + dir.path(),
      "-o", so, d + files.model.source_name, d + files.controller.source_name, d + shim_name};
  const CompilerRun run = run_compiler(argv, d + "compiler.log", "exported controller");
  lib->command_ = run.command;
  lib->diagnostics_ = run.diagnostics;
  lib->library_ = std::make_unique<SharedLibrary>(so, "exported controller");

  const SharedLibrary& h = *lib->library_;
  lib->num_states_ = symbol<int (*)()>(h, "num_states")();
  const int ny = symbol<int (*)()>(h, "num_sensors")();
  lib->scalar_bytes_ = symbol<int (*)()>(h, "scalar_bytes")();
  lib->state_size_ = symbol<std::size_t (*)()>(h, "state_size")();
  lib->state_align_ = symbol<std::size_t (*)()>(h, "state_align")();
  lib->sample_period_ = symbol<double (*)()>(h, "sample_period")();
  lib->torque_limit_ = symbol<double (*)()>(h, "torque_limit")();
  lib->counts_per_rev_.resize(ny);
  lib->zero_angles_.resize(ny);
  symbol<void (*)(std::int32_t*)>(h, "counts_per_rev")(lib->counts_per_rev_.data());
  symbol<void (*)(double*)>(h, "zero_angles")(lib->zero_angles_.data());
  lib->entry_.construct = symbol<void (*)(void*)>(h, "construct");
  lib->entry_.step = symbol<double (*)(void*, const std::int32_t*, double, double*, int*)>(h, "step");
  return lib;  // `dir` goes with everything in it; the loaded mapping stays valid
}

ExportedControllerLibrary::~ExportedControllerLibrary() = default;

std::unique_ptr<CountsController> ExportedControllerLibrary::make_controller() const {
  return std::make_unique<LoadedController>(shared_from_this(), entry_, state_size_, state_align_);
}

}  // namespace furuta
