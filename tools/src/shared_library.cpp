#include "shared_library.hpp"

#include <dlfcn.h>
#include <stdlib.h>  // mkdtemp

#include <atomic>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "run_process.hpp"

namespace furuta {

std::string unique_name(const std::string& prefix) {
  static std::atomic<unsigned long> next{0};
  return prefix + "_" + std::to_string(next++);
}

void write_text_file(const std::string& path, const std::string& text) {
  std::ofstream out(path, std::ios::binary);
  out << text;
  if (!out) throw std::runtime_error("cannot write " + path);
}

std::string read_text_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

TemporaryDirectory::TemporaryDirectory(const std::string& prefix) {
  namespace fs = std::filesystem;
  std::string tmpl = (fs::temp_directory_path() / (prefix + "XXXXXX")).string();
  if (!mkdtemp(tmpl.data()))
    throw std::runtime_error("cannot create a temporary directory " + tmpl);
  path_ = tmpl;
}

TemporaryDirectory::~TemporaryDirectory() {
  std::error_code ec;
  std::filesystem::remove_all(path_, ec);
}

CompilerRun run_compiler(const std::vector<std::string>& argv, const std::string& log,
                         const std::string& what) {
  CompilerRun run;
  run.command = shell_command(argv);
  const int status = run_process(argv, log);
  run.diagnostics = read_text_file(log);
  if (status != 0)
    throw std::runtime_error("compiling the " + what + " failed (exit status " +
                             std::to_string(status) + "):\n" + run.command + "\n" +
                             run.diagnostics);
  return run;
}

SharedLibrary::SharedLibrary(const std::string& path, const std::string& what) : what_(what) {
  handle_ = dlopen(path.c_str(), RTLD_NOW | RTLD_LOCAL);
  if (!handle_) throw std::runtime_error("cannot load the " + what_ + ": " + dlerror());
}

SharedLibrary::~SharedLibrary() { dlclose(handle_); }

void* SharedLibrary::symbol(const std::string& name) const {
  void* sym = dlsym(handle_, name.c_str());
  if (!sym) throw std::runtime_error(what_ + ": missing symbol " + name);
  return sym;
}

}  // namespace furuta
