// The runtime's view of a dynamics model: ẋ = f(x, u), its analytic Jacobians, energies.
//
// State x = [q0, q̇0, q1, q̇1, …] (nx = 2 nq), input u ∈ ℝ^nu (torques on the actuated
// joints). Matrices are row-major arrays in the virtual interface (as generated code writes
// them) and Eigen matrices in the conveniences. Implementations: GeneratedModel<M> (code
// from `furuta generate`, compiled in) and, in the tools layer, ProgramModel (the same kernels
// interpreted, for a spec read at run time). All methods are const and thread-safe.
#pragma once

#include <Eigen/Dense>

#include <string>
#include <vector>

namespace furuta {

class DynamicsModel {
 public:
  virtual ~DynamicsModel() = default;

  virtual std::string name() const = 0;
  virtual int num_joints() const = 0;
  virtual int num_inputs() const = 0;
  int num_states() const { return 2 * num_joints(); }
  /// Joint names in q order, e.g. {"theta1", "theta2"}.
  virtual std::vector<std::string> joint_names() const = 0;
  /// State names in x order, e.g. {"theta1", "theta1_dot", "theta2", "theta2_dot"}.
  std::vector<std::string> state_names() const;

  /// xdot = f(x, u); x, xdot of size nx, u of size nu.
  virtual void dynamics(const double* x, const double* u, double* xdot) const = 0;
  /// f and A = ∂f/∂x (nx×nx), B = ∂f/∂u (nx×nu), row-major, analytic.
  virtual void dynamics_jacobians(const double* x, const double* u, double* xdot, double* A,
                                  double* B) const = 0;
  /// H(q), nq×nq row-major.
  virtual void mass_matrix(const double* q, double* H) const = 0;
  virtual double kinetic_energy(const double* q, const double* qd) const = 0;
  virtual double potential_energy(const double* q) const = 0;

  // Eigen conveniences (allocate; not for hot loops).
  Eigen::VectorXd f(const Eigen::VectorXd& x, const Eigen::VectorXd& u) const;
  /// A = ∂f/∂x (nx×nx), B = ∂f/∂u (nx×nu) at (x, u).
  void jacobians(const Eigen::VectorXd& x, const Eigen::VectorXd& u, Eigen::MatrixXd& A,
                 Eigen::MatrixXd& B) const;
  /// T + U at state x.
  double energy(const Eigen::VectorXd& x) const;
  double potential(const Eigen::VectorXd& x) const;
};

}  // namespace furuta
