#include "compiled_model.hpp"

#include <cstdlib>
#include <vector>

#include "furuta/modeler/emit_cpp.hpp"

#ifndef FURUTA_CXX_COMPILER
#define FURUTA_CXX_COMPILER "c++"
#endif

namespace furuta {
namespace {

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

CompiledFunctions load(const SharedLibrary& library, const std::string& ns) {
  CompiledFunctions f;
  for (const KernelInfo& k : kernel_table())
    f.kernels[static_cast<int>(k.id)] =
        reinterpret_cast<CompiledKernel>(library.symbol(ns + "_" + k.name));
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
    write_text_file(dir + "/" + files.header_name, files.header);
    write_text_file(dir + "/" + files.source_name, files.source);
    write_text_file(dir + "/" + ns + "_shim.cpp", shim(ns));
    argv.push_back(dir + "/" + files.source_name);
    argv.push_back(dir + "/" + ns + "_shim.cpp");
  }
  // Run without a shell: no character of the compiler's name or of `dir` is interpreted.
  const CompilerRun run = run_compiler(argv, log);
  command_ = run.command;
  diagnostics_ = run.diagnostics;
  library_ = std::make_unique<SharedLibrary>(lib);
  model_ = load(*library_, a);
  frictionless_ = load(*library_, b);
}

}  // namespace furuta
