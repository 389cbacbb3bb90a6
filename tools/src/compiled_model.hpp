// Generated code compiled by the host C++ compiler into a shared library and loaded, so
// that `furuta verify` checks the very code a user builds (private to the modeler).
#pragma once

#include <string>
#include <vector>

#include "furuta/modeler/spec.hpp"

namespace furuta {

/// Entry points of one compiled model (default Parameters of the generated code).
struct CompiledFunctions {
  void (*mass_matrix)(const double* q, double* H) = nullptr;
  void (*bias_forces)(const double* q, const double* qd, double* h) = nullptr;
  void (*gravity_forces)(const double* q, double* g) = nullptr;
  void (*generalized_forces)(const double* qd, const double* u, double* Q) = nullptr;
  void (*coriolis_matrix)(const double* q, const double* qd, double* C) = nullptr;
  void (*forward_dynamics)(const double* q, const double* qd, const double* u, double* qdd) = nullptr;
  void (*dynamics)(const double* x, const double* u, double* xdot) = nullptr;
  void (*dynamics_jacobians)(const double* x, const double* u, double* xdot, double* A,
                             double* B) = nullptr;
  double (*kinetic_energy)(const double* q, const double* qd) = nullptr;
  double (*potential_energy)(const double* q) = nullptr;
};

class CompiledModel {
 public:
  /// Generates `spec` and a copy of it without friction, compiles both with `compiler`
  /// in `dir`, loads the library. Throws std::runtime_error with the compiler's output
  /// when compilation fails.
  CompiledModel(const ModelSpec& spec, const ModelSpec& frictionless, const std::string& compiler,
                const std::string& dir);
  ~CompiledModel();
  CompiledModel(const CompiledModel&) = delete;
  CompiledModel& operator=(const CompiledModel&) = delete;

  const CompiledFunctions& model() const { return model_; }
  const CompiledFunctions& frictionless() const { return frictionless_; }
  /// Compiler diagnostics (empty when it compiled cleanly).
  const std::string& diagnostics() const { return diagnostics_; }
  const std::string& command() const { return command_; }

 private:
  void* handle_ = nullptr;
  CompiledFunctions model_, frictionless_;
  std::string diagnostics_, command_;
};

/// The compiler verify uses by default: $CXX if set, else the one furuta was built with.
std::string default_compiler();

}  // namespace furuta
