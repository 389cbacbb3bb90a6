#include "furuta/tools/compiled_dynamics_model.hpp"

#include <stdexcept>

#include "furuta/modeler/codegen.hpp"
#include "furuta/modeler/emit_cpp.hpp"
#include "furuta/modeler/symbolic_model.hpp"
#include "shared_library.hpp"

namespace furuta {
namespace {

// The prefix of the namespace and file base name of the generated code in a library: each
// library gets its own (unique_name), see shared_library.hpp.
constexpr const char* kNamespacePrefix = "furuta_compiled_model";

// The entry points: ns_<kernel>(p, state arrays..., output arrays...), each filling
// ns::Parameters field by field from p (in `names` order) and calling the generated kernel.
std::string shim(const std::string& ns, const std::vector<std::string>& names) {
  std::string s = "#include \"" + ns + ".hpp\"\n\n"
                  "namespace {\n"
                  "inline " + ns + "::Parameters parameters(const double* p) noexcept {\n"
                  "  " + ns + "::Parameters P;\n";
  for (size_t i = 0; i < names.size(); ++i)
    s += "  P." + names[i] + " = p[" + std::to_string(i) + "];\n";
  s += "  (void)p;\n"
       "  return P;\n"
       "}\n"
       "}  // namespace\n\n"
       "extern \"C\" {\n";
  const std::string pre = ns + "_", call = "  " + ns + "::", v = kVisibleEntry;
  s += v + "void " + pre + "dynamics(const double* p, const double* x, const double* u, double* xdot) noexcept {\n" +
       call + "dynamics(x, u, parameters(p), xdot);\n}\n";
  s += v + "void " + pre + "dynamics_jacobians(const double* p, const double* x, const double* u, "
       "double* xdot, double* A, double* B) noexcept {\n" +
       call + "dynamics_jacobians(x, u, parameters(p), xdot, A, B);\n}\n";
  s += v + "void " + pre + "mass_matrix(const double* p, const double* q, double* H) noexcept {\n" +
       call + "mass_matrix(q, parameters(p), H);\n}\n";
  s += v + "double " + pre + "kinetic_energy(const double* p, const double* q, const double* qd) noexcept {\n"
       "  return " + ns + "::kinetic_energy(q, qd, parameters(p));\n}\n";
  s += v + "double " + pre + "potential_energy(const double* p, const double* q) noexcept {\n"
       "  return " + ns + "::potential_energy(q, parameters(p));\n}\n";
  return s + "}\n";
}

template <class F>
F entry(const SharedLibrary& library, const std::string& ns, const std::string& kernel) {
  return reinterpret_cast<F>(library.symbol(ns + "_" + kernel));
}

}  // namespace

std::shared_ptr<const CompiledModelLibrary> CompiledModelLibrary::compile(
    const ModelSpec& spec, const std::string& compiler) {
  std::shared_ptr<CompiledModelLibrary> lib(new CompiledModelLibrary);
  lib->name_ = spec.name;
  for (int r : spec.joint_rows()) lib->joint_names_.push_back(spec.rows[r].name);
  // The fields of the generated Parameters: the independent parameters in spec order.
  for (const Parameter& p : spec.parameters)
    if (!p.derived) {
      lib->parameter_names_.push_back(p.name);
      lib->parameter_values_.push_back(spec.evaluate(p.value));
    }

  const SymbolicModel model = derive(spec);
  lib->nq_ = model.n;
  lib->nu_ = model.m;
  const std::string ns = unique_name(kNamespacePrefix);
  EmitOptions options;  // scalar double, parameters symbolic
  options.basename = ns;
  const Program program = build_program(model, options.codegen);
  const GeneratedFiles files = emit_cpp(model, program, options);

  const TemporaryDirectory dir("furuta-model-");
  const std::string d = dir.path() + "/", so = d + "lib" + ns + ".so";
  const std::string shim_name = ns + "_shim.cpp";
  write_text_file(d + files.header_name, files.header);
  write_text_file(d + files.source_name, files.source);
  write_text_file(d + shim_name, shim(ns, lib->parameter_names_));
  const std::vector<std::string> argv = {compiler, "-std=c++17", "-O2", "-fPIC", "-shared",
                                         "-fvisibility=hidden", "-o", so,
                                         d + files.source_name, d + shim_name};
  lib->command_ = run_compiler(argv, d + "compiler.log").command;
  lib->library_ = std::make_unique<SharedLibrary>(so);
  const SharedLibrary& l = *lib->library_;
  lib->dynamics_ = entry<Dynamics>(l, ns, "dynamics");
  lib->dynamics_jacobians_ = entry<DynamicsJacobians>(l, ns, "dynamics_jacobians");
  lib->mass_matrix_ = entry<MassMatrix>(l, ns, "mass_matrix");
  lib->kinetic_energy_ = entry<KineticEnergy>(l, ns, "kinetic_energy");
  lib->potential_energy_ = entry<PotentialEnergy>(l, ns, "potential_energy");
  return lib;  // `dir` goes with everything in it; the loaded mapping stays valid
}

CompiledModelLibrary::~CompiledModelLibrary() = default;

int CompiledModelLibrary::parameter_index(const std::string& name) const {
  for (size_t i = 0; i < parameter_names_.size(); ++i)
    if (parameter_names_[i] == name) return static_cast<int>(i);
  return -1;
}

CompiledDynamicsModel::CompiledDynamicsModel(std::shared_ptr<const CompiledModelLibrary> library)
    : library_(std::move(library)) {
  if (!library_) throw std::invalid_argument("CompiledDynamicsModel: no library");
  parameters_ = library_->parameter_values();
}

int CompiledDynamicsModel::index(const std::string& name) const {
  const int i = library_->parameter_index(name);
  if (i < 0) throw std::invalid_argument("model " + library_->name() + " has no parameter " + name);
  return i;
}

void CompiledDynamicsModel::set_parameter(const std::string& name, double value) {
  parameters_[index(name)] = value;
}

double CompiledDynamicsModel::parameter(const std::string& name) const {
  return parameters_[index(name)];
}

CompiledDynamicsModel make_compiled_model(const ModelSpec& spec, const std::string& compiler) {
  return CompiledDynamicsModel(CompiledModelLibrary::compile(spec, compiler));
}

}  // namespace furuta
