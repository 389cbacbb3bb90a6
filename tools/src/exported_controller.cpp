#include "furuta/tools/exported_controller.hpp"

#include <dlfcn.h>
#include <stdlib.h>

#include <atomic>
#include <cstddef>
#include <filesystem>
#include <fstream>
#include <new>
#include <sstream>
#include <stdexcept>
#include <system_error>

#include "furuta/tools/controller_export.hpp"
#include "run_process.hpp"

namespace furuta {
namespace {

namespace fs = std::filesystem;

// The prefix of the shim's entry points.
constexpr const char* kPrefix = "furuta_exported_";

// The generated files' base name and the namespaces of the generated code, new for each
// library this process compiles: a library's code must never bind to another's. Besides,
// each library is compiled with -fvisibility=hidden (only the shim's entry points are
// exported): with default visibility the controller's inline constants (C++17 inline
// variables, e.g. Constants::kK) are STB_GNU_UNIQUE symbols, bound process-wide whatever
// RTLD_LOCAL says, so a second library of the same names would read the first one's.
std::string fresh_base() {
  static std::atomic<unsigned long> next{0};
  return "furuta_exported_" + std::to_string(next++);
}

void write_file(const fs::path& path, const std::string& text) {
  fs::create_directories(path.parent_path());
  std::ofstream out(path, std::ios::binary);
  out << text;
  if (!out) throw std::runtime_error("exported controller: cannot write " + path.string());
}

std::string read_file(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// extern "C" entry points over <base>_controller.hpp (both templates give the same interface:
// Controller, reset, step, estimate, kNumStates, kNumSensors, kSamplePeriod, kCountsPerRev,
// kTorqueLimit, Constants::kZeroAngle).
std::string shim(const std::string& base) {
  const std::string ns = base + "_controller", p = kPrefix, api = "__attribute__((visibility(\"default\"))) ";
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

// A fresh private directory (mode 0700), removed with all it holds when this goes.
class TemporaryDirectory {
 public:
  TemporaryDirectory() {
    std::string tmpl = (fs::temp_directory_path() / "furuta-controller-XXXXXX").string();
    if (!mkdtemp(tmpl.data()))
      throw std::runtime_error("exported controller: cannot create a temporary directory in " +
                               fs::temp_directory_path().string());
    path_ = tmpl;
  }
  ~TemporaryDirectory() {
    std::error_code ec;
    fs::remove_all(path_, ec);
  }
  TemporaryDirectory(const TemporaryDirectory&) = delete;
  TemporaryDirectory& operator=(const TemporaryDirectory&) = delete;
  const fs::path& path() const { return path_; }

 private:
  fs::path path_;
};

template <class F>
F symbol(void* handle, const std::string& name) {
  void* s = dlsym(handle, (kPrefix + name).c_str());
  if (!s) throw std::runtime_error("exported controller: missing symbol " + std::string(kPrefix) + name);
  return reinterpret_cast<F>(s);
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
  const std::string base = fresh_base();
  const ControllerFiles files = generate_controller(spec, config, base);
  std::shared_ptr<ExportedControllerLibrary> lib(new ExportedControllerLibrary);
  lib->summary_ = summary_of(files.controller.header);
  lib->planned_ = files.controller.header.find("kNumKnots") != std::string::npos;

  const TemporaryDirectory dir;
  const fs::path& d = dir.path();
  write_file(d / files.model.header_name, files.model.header);
  write_file(d / files.model.source_name, files.model.source);
  write_file(d / files.controller.header_name, files.controller.header);
  write_file(d / files.controller.source_name, files.controller.source);
  for (const auto& [name, text] : files.firmware_headers) write_file(d / "furuta" / "firmware" / name, text);
  const std::string shim_name = base + "_shim.cpp";
  write_file(d / shim_name, shim(base));

  const fs::path so = d / ("lib" + base + ".so"), log = d / "compiler.log";
  const std::vector<std::string> argv = {
      compiler, "-std=c++17", "-O2", "-fPIC", "-shared", "-fvisibility=hidden", "-I" + d.string(),
      "-o", so.string(),
      (d / files.model.source_name).string(), (d / files.controller.source_name).string(),
      (d / shim_name).string()};
  lib->command_ = shell_command(argv);
  const int status = run_process(argv, log.string());
  lib->diagnostics_ = read_file(log);
  if (status != 0)
    throw std::runtime_error("compiling the exported controller failed (exit status " +
                             std::to_string(status) + "):\n" + lib->command_ + "\n" + lib->diagnostics_);
  lib->handle_ = dlopen(so.c_str(), RTLD_NOW | RTLD_LOCAL);
  if (!lib->handle_)
    throw std::runtime_error(std::string("cannot load the exported controller: ") + dlerror());

  void* h = lib->handle_;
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
  return lib;
}

ExportedControllerLibrary::~ExportedControllerLibrary() {
  if (handle_) dlclose(handle_);
}

std::unique_ptr<CountsController> ExportedControllerLibrary::make_controller() const {
  return std::make_unique<LoadedController>(shared_from_this(), entry_, state_size_, state_align_);
}

}  // namespace furuta
