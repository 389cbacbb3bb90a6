// The numeric baseline for "f and both Jacobians": f(x, u) from furuta::RigidBodyModel and
// A = ∂f/∂x, B = ∂f/∂u by forward differences,
//   A(:, j) ≈ (f(x + h_j e_j, u) − f(x, u)) / h_j,   h_j = √ε · max(1, |x_j|),
// (and likewise for u), i.e. 1 + n_x + n_u evaluations of f, with f's q̈ from either the
// CRBA + RNEA + Cholesky forward dynamics or the ABA.
#pragma once

#include <Eigen/Core>

#include "furuta/runtime/dynamics/rigid_body_model.hpp"

namespace furuta::bench {

class FiniteDifferenceJacobians {
 public:
  enum class Method { kCrba, kAba };

  FiniteDifferenceJacobians(const RigidBodyModel& chain, Method method);

  /// x = [q0, qd0, q1, qd1, …] (2n), u (m); writes xdot (2n), A (2n×2n) and B (2n×m), both
  /// row-major like the generated dynamics_jacobians. Allocation-free.
  void evaluate(const double* x, const double* u, double* xdot, double* A, double* B);

 private:
  void f(const double* x, const double* u, double* xdot);

  const RigidBodyModel& chain_;
  RigidBodyData data_;
  Method method_;
  int n_, m_;
  Eigen::VectorXd q_, qd_, u_, qdd_, xp_, up_, fp_;
};

}  // namespace furuta::bench
