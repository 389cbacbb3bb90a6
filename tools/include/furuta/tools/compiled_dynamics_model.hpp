// A spec read at run time, its generated C++ (`furuta generate`: scalar double, parameters
// symbolic) compiled by the host C++ compiler into a shared library and loaded, as a
// DynamicsModel whose parameters can change at run time: the speed of the generated code
// for a spec that is not known when furuta is built (many simulations of perturbed models).
//
// The numbers are those of the generated code, so they agree with ProgramModel of the same
// spec (the same operations in the same order) to the last bit or nearly: the generated
// code takes sin and cos of an angle from its sin_cos, ProgramModel from <cmath>.
//
// Derived parameters (a spec parameter defined by an expression of others, e.g. an inertia
// m2*a1^2/12) are no fields of the generated Parameters: the kernels compute them from the
// independent ones, as ProgramModel does, so they follow any change of those.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "furuta/modeler/spec.hpp"
#include "furuta/runtime/model/model.hpp"
#include "furuta/tools/host_compiler.hpp"  // default_compiler

namespace furuta {

class SharedLibrary;  // tools/src/shared_library.hpp

/// One compile of one spec's generated code, loaded. Every entry point takes the independent
/// parameters as an array p, in the order of parameter_names(); the other arguments and
/// their sizes are those of DynamicsModel (x = [q0, qd0, q1, qd1, …], row-major matrices).
/// Immutable once built: the entry points may be called from any number of threads; they
/// neither allocate nor throw.
class CompiledModelLibrary {
 public:
  /// Generates `spec` (after its overrides) under names new for this library
  /// (furuta_compiled_model_<n>) and compiles it with
  ///   compiler -std=c++17 -O2 -fPIC -shared -fvisibility=hidden
  /// (only the extern "C" entry points exported) in a fresh private temporary directory,
  /// which is removed once the library is loaded (or the compile fails), so that any number
  /// of libraries, of any specs, even of the same spec name, and exported controllers
  /// (exported_controller.hpp) can be loaded at once, each running its own code.
  /// `compiler` is run without a shell: its name is one program, not a command line.
  /// @throws std::runtime_error with the command line and the compiler's output when it
  ///         fails, or naming the compiler when it cannot be run.
  static std::shared_ptr<const CompiledModelLibrary> compile(
      const ModelSpec& spec, const std::string& compiler = default_compiler());
  ~CompiledModelLibrary();
  CompiledModelLibrary(const CompiledModelLibrary&) = delete;
  CompiledModelLibrary& operator=(const CompiledModelLibrary&) = delete;

  const std::string& name() const { return name_; }  ///< the spec's name
  int num_joints() const { return nq_; }
  int num_inputs() const { return nu_; }
  const std::vector<std::string>& joint_names() const { return joint_names_; }
  /// The independent parameters (the fields of the generated Parameters) in spec order,
  /// which is the order of the array p.
  const std::vector<std::string>& parameter_names() const { return parameter_names_; }
  /// Their values in the spec (after overrides), in the same order.
  const std::vector<double>& parameter_values() const { return parameter_values_; }
  /// Index of `name` in parameter_names(), or −1 (derived parameters have none).
  int parameter_index(const std::string& name) const;
  /// The compiler's command line, quoted for a POSIX shell.
  const std::string& command() const { return command_; }

  // The kernels, with parameters p (parameter_names().size() values).
  void dynamics(const double* p, const double* x, const double* u, double* xdot) const {
    dynamics_(p, x, u, xdot);
  }
  void dynamics_jacobians(const double* p, const double* x, const double* u, double* xdot,
                          double* A, double* B) const {
    dynamics_jacobians_(p, x, u, xdot, A, B);
  }
  void mass_matrix(const double* p, const double* q, double* H) const { mass_matrix_(p, q, H); }
  double kinetic_energy(const double* p, const double* q, const double* qd) const {
    return kinetic_energy_(p, q, qd);
  }
  double potential_energy(const double* p, const double* q) const {
    return potential_energy_(p, q);
  }

 private:
  CompiledModelLibrary() = default;

  using Dynamics = void (*)(const double*, const double*, const double*, double*);
  using DynamicsJacobians = void (*)(const double*, const double*, const double*, double*,
                                     double*, double*);
  using MassMatrix = void (*)(const double*, const double*, double*);
  using KineticEnergy = double (*)(const double*, const double*, const double*);
  using PotentialEnergy = double (*)(const double*, const double*);

  std::unique_ptr<SharedLibrary> library_;
  std::string name_, command_;
  int nq_ = 0, nu_ = 0;
  std::vector<std::string> joint_names_, parameter_names_;
  std::vector<double> parameter_values_;
  Dynamics dynamics_ = nullptr;
  DynamicsJacobians dynamics_jacobians_ = nullptr;
  MassMatrix mass_matrix_ = nullptr;
  KineticEnergy kinetic_energy_ = nullptr;
  PotentialEnergy potential_energy_ = nullptr;
};

/// A compiled library with a parameter vector of its own. Name, joint names and sizes are
/// those of ProgramModel of the same spec. Copies share the library and may then change
/// their parameters independently. The const methods are thread-safe and do not allocate
/// (except name() and joint_names(), which return copies).
class CompiledDynamicsModel final : public DynamicsModel {
 public:
  /// Parameters take the spec's values (library->parameter_values()).
  explicit CompiledDynamicsModel(std::shared_ptr<const CompiledModelLibrary> library);

  /// Changes an independent parameter's value; derived parameters follow. Throws
  /// std::invalid_argument for a name that is not an independent parameter of the spec.
  void set_parameter(const std::string& name, double value);
  /// An independent parameter's current value; throws std::invalid_argument as
  /// set_parameter does.
  double parameter(const std::string& name) const;
  const CompiledModelLibrary& library() const { return *library_; }

  std::string name() const override { return library_->name(); }
  int num_joints() const override { return library_->num_joints(); }
  int num_inputs() const override { return library_->num_inputs(); }
  std::vector<std::string> joint_names() const override { return library_->joint_names(); }
  void dynamics(const double* x, const double* u, double* xdot) const override {
    library_->dynamics(parameters_.data(), x, u, xdot);
  }
  void dynamics_jacobians(const double* x, const double* u, double* xdot, double* A,
                          double* B) const override {
    library_->dynamics_jacobians(parameters_.data(), x, u, xdot, A, B);
  }
  void mass_matrix(const double* q, double* H) const override {
    library_->mass_matrix(parameters_.data(), q, H);
  }
  double kinetic_energy(const double* q, const double* qd) const override {
    return library_->kinetic_energy(parameters_.data(), q, qd);
  }
  double potential_energy(const double* q) const override {
    return library_->potential_energy(parameters_.data(), q);
  }

 private:
  int index(const std::string& name) const;  // throws std::invalid_argument

  std::shared_ptr<const CompiledModelLibrary> library_;
  std::vector<double> parameters_;
};

/// CompiledModelLibrary::compile + CompiledDynamicsModel.
CompiledDynamicsModel make_compiled_model(const ModelSpec& spec,
                                          const std::string& compiler = default_compiler());

}  // namespace furuta
