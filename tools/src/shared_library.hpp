// Generated code built by the host C++ compiler into a shared library and loaded (private
// to the tools library): what `furuta verify` (compiled_model.cpp), CompiledModelLibrary
// (compiled_dynamics_model.cpp) and ExportedControllerLibrary (exported_controller.cpp) have
// in common.
//
// Libraries loaded at run time are kept apart two ways. Each gets generated names of its own
// (unique_name): even under RTLD_LOCAL, vague-linkage objects (C++17 inline variables and
// static data members of templates, static locals of inline functions) are STB_GNU_UNIQUE
// symbols, which the dynamic linker binds process-wide, so a second library of the same
// names would read the first one's constants. And each is compiled with -fvisibility=hidden,
// only its extern "C" entry points marked kVisibleEntry: its code then binds to itself at
// link time and exports nothing else.
#pragma once

#include <string>
#include <vector>

namespace furuta {

/// `prefix` followed by '_' and a number new for each call in this process (from 0), for the
/// generated names (namespaces, file names) of one library loaded at run time. Thread-safe.
std::string unique_name(const std::string& prefix);

/// The attribute that exports an entry point of code compiled with -fvisibility=hidden, to be
/// written before its declaration in a generated shim.
inline constexpr const char* kVisibleEntry = "__attribute__((visibility(\"default\"))) ";

/// Writes `text` to `path` (created or truncated); throws std::runtime_error naming the path
/// when it cannot.
void write_text_file(const std::string& path, const std::string& text);

/// The bytes of `path` ("" when it cannot be read).
std::string read_text_file(const std::string& path);

/// A fresh private directory (mkdtemp: mode 0700) under the system's temporary directory,
/// named `prefix` followed by six random characters; removed with everything in it by the
/// destructor. Throws std::runtime_error when it cannot be created.
class TemporaryDirectory {
 public:
  explicit TemporaryDirectory(const std::string& prefix);
  ~TemporaryDirectory();
  TemporaryDirectory(const TemporaryDirectory&) = delete;
  TemporaryDirectory& operator=(const TemporaryDirectory&) = delete;
  const std::string& path() const { return path_; }

 private:
  std::string path_;
};

/// What one compiler run printed, and its command line (quoted for a POSIX shell).
struct CompilerRun {
  std::string command, diagnostics;
};

/// Runs the compiler command `argv` (argv[0] the compiler, run without a shell:
/// run_process.hpp) with its output into the file `log`. Returns the command and the output.
/// @throws std::runtime_error "compiling the <what> failed (exit status N):" with the command
///         line and the compiler's output when it exits non-zero, or naming the compiler when
///         it cannot be started.
CompilerRun run_compiler(const std::vector<std::string>& argv, const std::string& log,
                         const std::string& what = "generated code");

/// A loaded shared library (dlopen, RTLD_NOW | RTLD_LOCAL: its symbols, but for the
/// STB_GNU_UNIQUE ones above, do not clash with those of another library loaded the same
/// way); dlclose in the destructor. The file may be removed once loaded: the mapping stays
/// valid.
class SharedLibrary {
 public:
  /// `what` names the library in messages. Throws std::runtime_error "cannot load the
  /// <what>: " with dlerror()'s text when it cannot be loaded.
  explicit SharedLibrary(const std::string& path, const std::string& what = "compiled model");
  ~SharedLibrary();
  SharedLibrary(const SharedLibrary&) = delete;
  SharedLibrary& operator=(const SharedLibrary&) = delete;

  /// The address of the symbol `name`; throws std::runtime_error "<what>: missing symbol
  /// <name>" when there is none.
  void* symbol(const std::string& name) const;

 private:
  void* handle_ = nullptr;
  std::string what_;
};

}  // namespace furuta
