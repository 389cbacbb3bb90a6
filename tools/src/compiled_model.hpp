// Generated code compiled by the host C++ compiler into a shared library and loaded, so
// that `furuta verify` checks the very code a user builds (private to the tools library).
// Every kernel of kernel_table() gets an extern "C" entry point of one signature
// (CompiledKernel), so the shim and the symbol table follow the table.
#pragma once

#include <array>
#include <initializer_list>
#include <memory>
#include <string>

#include "furuta/modeler/kernel_table.hpp"
#include "furuta/modeler/spec.hpp"
#include "furuta/tools/host_compiler.hpp"
#include "shared_library.hpp"

namespace furuta {

/// A kernel of the compiled code, called with the default Parameters of the generated code:
/// `in` holds the kernel's state arrays in the order of kernel_inputs(args) (e.g. q, qd),
/// `out` its output arrays in the order of the table; returns the scalar result (0 for
/// kernels without one).
using CompiledKernel = double (*)(const double* const* in, double* const* out);

/// Entry points of one compiled model: one per kernel of kernel_table(), by KernelId.
struct CompiledFunctions {
  std::array<CompiledKernel, kNumKernels> kernels{};

  double call(KernelId k, std::initializer_list<const double*> in,
              std::initializer_list<double*> out = {}) const {
    return kernels[static_cast<int>(k)](in.begin(), out.begin());
  }
  // The kernels verify compares, with the generated code's signatures (sizes there).
  void mass_matrix(const double* q, double* H) const { call(KernelId::kMassMatrix, {q}, {H}); }
  void bias_forces(const double* q, const double* qd, double* h) const {
    call(KernelId::kBiasForces, {q, qd}, {h});
  }
  void gravity_forces(const double* q, double* g) const { call(KernelId::kGravityForces, {q}, {g}); }
  void generalized_forces(const double* qd, const double* u, double* Q) const {
    call(KernelId::kGeneralizedForces, {qd, u}, {Q});
  }
  void forward_dynamics(const double* q, const double* qd, const double* u, double* qdd) const {
    call(KernelId::kForwardDynamics, {q, qd, u}, {qdd});
  }
  void dynamics(const double* x, const double* u, double* xdot) const {
    call(KernelId::kDynamics, {x, u}, {xdot});
  }
  void dynamics_jacobians(const double* x, const double* u, double* xdot, double* A,
                          double* B) const {
    call(KernelId::kDynamicsJacobians, {x, u}, {xdot, A, B});
  }
  double kinetic_energy(const double* q, const double* qd) const {
    return call(KernelId::kKineticEnergy, {q, qd});
  }
  double potential_energy(const double* q) const { return call(KernelId::kPotentialEnergy, {q}); }
};

class CompiledModel {
 public:
  /// Generates `spec` and a copy of it without friction, compiles both with `compiler`
  /// in `dir`, loads the library. Throws std::runtime_error with the compiler's output
  /// when compilation fails.
  CompiledModel(const ModelSpec& spec, const ModelSpec& frictionless, const std::string& compiler,
                const std::string& dir);
  CompiledModel(const CompiledModel&) = delete;
  CompiledModel& operator=(const CompiledModel&) = delete;

  const CompiledFunctions& model() const { return model_; }
  const CompiledFunctions& frictionless() const { return frictionless_; }
  /// Compiler diagnostics (empty when it compiled cleanly).
  const std::string& diagnostics() const { return diagnostics_; }
  const std::string& command() const { return command_; }

 private:
  std::unique_ptr<SharedLibrary> library_;
  CompiledFunctions model_, frictionless_;
  std::string diagnostics_, command_;
};

}  // namespace furuta
