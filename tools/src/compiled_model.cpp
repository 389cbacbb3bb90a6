#include "compiled_model.hpp"

#include <dlfcn.h>

#include <cstdlib>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "furuta/modeler/emit_cpp.hpp"
#include "run_process.hpp"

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

// One extern "C" entry point per kernel, ns_<kernel>(in, out), with the default Parameters
// of namespace ns.
std::string shim(const std::string& ns) {
  std::string s = "#include \"" + ns + ".hpp\"\n"
                  "extern \"C\" {\n";
  for (const KernelInfo& k : kernel_table()) {
    std::string args;
    const size_t nin = kernel_inputs(k.args).size();
    for (size_t i = 0; i < nin; ++i) args += "in[" + std::to_string(i) + "], ";
    args += ns + "::Parameters{}";
    for (size_t i = 0; i < k.outputs.size(); ++i) args += ", out[" + std::to_string(i) + "]";
    const std::string call = ns + "::" + k.name + "(" + args + ");";
    s += "double " + ns + "_" + k.name + "(const double* const* in, double* const*" +
         (k.outputs.empty() ? "" : " out") + ") { " + (k.scalar ? "return " + call : call + " return 0;") +
         " }\n";
  }
  return s + "}\n";
}

CompiledFunctions load(void* h, const std::string& ns) {
  CompiledFunctions f;
  for (const KernelInfo& k : kernel_table()) {
    const std::string name = ns + "_" + k.name;
    void* sym = dlsym(h, name.c_str());
    if (!sym) throw std::runtime_error("compiled model: missing symbol " + name);
    f.kernels[static_cast<int>(k.id)] = reinterpret_cast<CompiledKernel>(sym);
  }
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
  const std::string lib = dir + "/libverify.so", log = dir + "/compiler.log";
  std::vector<std::string> argv = {compiler, "-std=c++17", "-O1", "-fPIC", "-shared", "-Wall",
                                   "-Wextra", "-Wpedantic", "-o", lib};
  for (const auto& [ns, s] : {std::make_pair(a, &spec), std::make_pair(b, &frictionless)}) {
    EmitOptions o;
    o.basename = ns;
    const GeneratedFiles files = generate_cpp(*s, o);
    write_file(dir + "/" + files.header_name, files.header);
    write_file(dir + "/" + files.source_name, files.source);
    write_file(dir + "/" + ns + "_shim.cpp", shim(ns));
    argv.push_back(dir + "/" + files.source_name);
    argv.push_back(dir + "/" + ns + "_shim.cpp");
  }
  // Run without a shell: no character of the compiler's name or of `dir` is interpreted.
  command_ = shell_command(argv);
  const int status = run_process(argv, log);
  diagnostics_ = read_file(log);
  if (status != 0)
    throw std::runtime_error("compiling the generated code failed (exit status " +
                             std::to_string(status) + "):\n" + command_ + "\n" + diagnostics_);
  handle_ = dlopen(lib.c_str(), RTLD_NOW | RTLD_LOCAL);
  if (!handle_) throw std::runtime_error(std::string("cannot load the compiled model: ") + dlerror());
  model_ = load(handle_, a);
  frictionless_ = load(handle_, b);
}

CompiledModel::~CompiledModel() {
  if (handle_) dlclose(handle_);
}

}  // namespace furuta
