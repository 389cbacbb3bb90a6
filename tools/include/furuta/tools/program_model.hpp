// A model's kernels interpreted: the straight-line program (furuta::Program, codegen.hpp)
// that `furuta generate` prints as C++, run node by node. Lets the runtime use a spec read
// at run time (the furuta command) with the very same analytic kernels — the same
// operations in the same order as the generated C++, so the numbers agree with it to the
// last bit or nearly (sin and cos come from <cmath> here, from sin_cos there) — without a
// compiler.
#pragma once

#include <string>
#include <vector>

#include "furuta/modeler/codegen.hpp"
#include "furuta/modeler/spec.hpp"
#include "furuta/runtime/model/model.hpp"

namespace furuta {

class ProgramModel final : public DynamicsModel {
 public:
  /// Interprets `program`, built from `model`. Parameters take the spec's values (after
  /// overrides); a program built with baked parameters has none.
  ProgramModel(const SymbolicModel& model, Program program);

  /// Changes a parameter's value; throws std::invalid_argument for a name that is not an
  /// independent parameter of the program.
  void set_parameter(const std::string& name, double value);
  const Program& program() const { return program_; }

  std::string name() const override { return name_; }
  int num_joints() const override { return nq_; }
  int num_inputs() const override { return nu_; }
  std::vector<std::string> joint_names() const override { return joint_names_; }
  void dynamics(const double* x, const double* u, double* xdot) const override;
  void dynamics_jacobians(const double* x, const double* u, double* xdot, double* A,
                          double* B) const override;
  void mass_matrix(const double* q, double* H) const override;
  double kinetic_energy(const double* q, const double* qd) const override;
  double potential_energy(const double* q) const override;

  /// Runs any kernel of kernel_table(). q (nq), qd (nq) and u (nu) may be null when the
  /// kernel does not read them — (x, u) kernels too take q and qd here; `out`
  /// holds one pointer per output array of the table's row (sizes there). Returns the
  /// scalar result (0 for kernels without one). Thread-safe: scratch is per thread.
  double run(KernelId kernel, const double* q, const double* qd, const double* u,
             double* const* out) const;

 private:
  // Evaluates the needed nodes of `kernel` in id (dependency) order. With kFromX the
  // joint angles and velocities are read from x = [q0, qd0, q1, qd1, …] (`q` holds x),
  // otherwise from q and qd.
  template <bool kFromX>
  double evaluate(KernelId kernel, const double* q, const double* qd, const double* u,
                  double* const* out) const;

  Program program_;
  std::string name_;
  int nq_ = 0, nu_ = 0;
  std::vector<std::string> joint_names_;
  std::vector<std::string> parameter_names_;  ///< by spec parameter index ("" if unused)
  std::vector<double> parameter_values_;      ///< by spec parameter index
  std::vector<std::vector<int>> schedules_;   ///< by KernelId: its needed nodes, in order
};

/// derive + build_program (double, symbolic parameters) + ProgramModel.
ProgramModel make_program_model(const ModelSpec& spec);

}  // namespace furuta
