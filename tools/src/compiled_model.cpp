#include "compiled_model.hpp"

#include <dlfcn.h>

#include <cstdlib>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "furuta/modeler/emit_cpp.hpp"

#ifndef FURUTA_CXX_COMPILER
#define FURUTA_CXX_COMPILER "c++"
#endif

namespace furuta {
namespace {

void write_file(const std::string& path, const std::string& text) {
  std::ofstream out(path, std::ios::binary);
  out << text;
  if (!out) throw std::runtime_error("cannot write " + path);
}

std::string read_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// extern "C" wrappers with the default Parameters of namespace ns.
std::string shim(const std::string& ns) {
  std::string s = "#include \"" + ns + ".hpp\"\n"
                  "extern \"C\" {\n";
  auto fn = [&](const std::string& ret, const std::string& name, const std::string& params,
                const std::string& args) {
    s += ret + " " + ns + "_" + name + "(" + params + ") { " + (ret == "void" ? "" : "return ") +
         ns + "::" + name + "(" + args + "); }\n";
  };
  const std::string P = ns + "::Parameters{}";
  fn("void", "mass_matrix", "const double* q, double* H", "q, " + P + ", H");
  fn("void", "bias_forces", "const double* q, const double* qd, double* h", "q, qd, " + P + ", h");
  fn("void", "gravity_forces", "const double* q, double* g", "q, " + P + ", g");
  fn("void", "generalized_forces", "const double* qd, const double* u, double* Q",
     "qd, u, " + P + ", Q");
  fn("void", "coriolis_matrix", "const double* q, const double* qd, double* C",
     "q, qd, " + P + ", C");
  fn("void", "forward_dynamics", "const double* q, const double* qd, const double* u, double* qdd",
     "q, qd, u, " + P + ", qdd");
  fn("void", "dynamics", "const double* x, const double* u, double* xdot", "x, u, " + P + ", xdot");
  fn("void", "dynamics_jacobians",
     "const double* x, const double* u, double* xdot, double* A, double* B",
     "x, u, " + P + ", xdot, A, B");
  fn("double", "kinetic_energy", "const double* q, const double* qd", "q, qd, " + P);
  fn("double", "potential_energy", "const double* q", "q, " + P);
  return s + "}\n";
}

template <class F>
void bind_symbol(void* handle, const std::string& name, F& target) {
  void* sym = dlsym(handle, name.c_str());
  if (!sym) throw std::runtime_error("compiled model: missing symbol " + name);
  target = reinterpret_cast<F>(sym);
}

CompiledFunctions load(void* h, const std::string& ns) {
  CompiledFunctions f;
  bind_symbol(h, ns + "_mass_matrix", f.mass_matrix);
  bind_symbol(h, ns + "_bias_forces", f.bias_forces);
  bind_symbol(h, ns + "_gravity_forces", f.gravity_forces);
  bind_symbol(h, ns + "_generalized_forces", f.generalized_forces);
  bind_symbol(h, ns + "_coriolis_matrix", f.coriolis_matrix);
  bind_symbol(h, ns + "_forward_dynamics", f.forward_dynamics);
  bind_symbol(h, ns + "_dynamics", f.dynamics);
  bind_symbol(h, ns + "_dynamics_jacobians", f.dynamics_jacobians);
  bind_symbol(h, ns + "_kinetic_energy", f.kinetic_energy);
  bind_symbol(h, ns + "_potential_energy", f.potential_energy);
  return f;
}

}  // namespace

std::string default_compiler() {
  const char* cxx = std::getenv("CXX");
  return cxx && *cxx ? cxx : FURUTA_CXX_COMPILER;
}

CompiledModel::CompiledModel(const ModelSpec& spec, const ModelSpec& frictionless,
                             const std::string& compiler, const std::string& dir) {
  const std::string a = "verify_model", b = "verify_frictionless";
  std::string sources;
  for (const auto& [ns, s] : {std::make_pair(a, &spec), std::make_pair(b, &frictionless)}) {
    EmitOptions o;
    o.basename = ns;
    const GeneratedFiles files = generate_cpp(*s, o);
    write_file(dir + "/" + files.header_name, files.header);
    write_file(dir + "/" + files.source_name, files.source);
    write_file(dir + "/" + ns + "_shim.cpp", shim(ns));
    sources += " '" + dir + "/" + files.source_name + "' '" + dir + "/" + ns + "_shim.cpp'";
  }
  const std::string lib = dir + "/libverify.so", log = dir + "/compiler.log";
  command_ = "'" + compiler + "' -std=c++17 -O1 -fPIC -shared -Wall -Wextra -Wpedantic -o '" +
             lib + "'" + sources;
  const int status = std::system((command_ + " > '" + log + "' 2>&1").c_str());
  diagnostics_ = read_file(log);
  if (status != 0)
    throw std::runtime_error("compiling the generated code failed:\n" + command_ + "\n" +
                             diagnostics_);
  handle_ = dlopen(lib.c_str(), RTLD_NOW | RTLD_LOCAL);
  if (!handle_) throw std::runtime_error(std::string("cannot load the compiled model: ") + dlerror());
  model_ = load(handle_, a);
  frictionless_ = load(handle_, b);
}

CompiledModel::~CompiledModel() {
  if (handle_) dlclose(handle_);
}

}  // namespace furuta
