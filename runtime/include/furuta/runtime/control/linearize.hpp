// Linearisation of ẋ = f(x, u) about an operating point (x̄, ū), and the standard equilibria
// of a rotary pendulum (thesis §1.3):
//   δẋ = F δx + G δu,   F = ∂f/∂x (x̄, ū) (nx×nx),   G = ∂f/∂u (x̄, ū) (nx×nu),
// with δx = x − x̄, δu = u − ū. F and G are the model's analytic Jacobians
// (DynamicsModel::jacobians), not finite differences.
//
// State order x = [q0, q̇0, q1, q̇1, …]; joint 0 is the arm θ1, joints 1, 2, … the pendulum
// links with θ = 0 upright, each measured relative to the previous link (so with every link
// hanging, the first link is at π and the others at 0).
#pragma once

#include <Eigen/Dense>

#include <string>

#include "furuta/runtime/model/model.hpp"
#include "furuta/runtime/numerics/eigen_ref.hpp"

namespace furuta {

struct Linearization {
  Eigen::VectorXd x;  ///< operating state x̄, nx
  Eigen::VectorXd u;  ///< operating input ū, nu
  Eigen::MatrixXd F;  ///< ∂f/∂x at (x̄, ū), nx×nx
  Eigen::MatrixXd G;  ///< ∂f/∂u at (x̄, ū), nx×nu
};

struct LinearizeOptions {
  /// Require (x̄, ū) to be an equilibrium: ‖f(x̄, ū)‖∞ ≤ equilibrium_tolerance.
  bool require_equilibrium = false;
  double equilibrium_tolerance = 1e-9;
};

/// F, G of `model` at (x, u) from its analytic Jacobians.
/// @throws std::invalid_argument if x does not have nx entries or u does not have nu.
/// @throws std::invalid_argument if options.require_equilibrium and ‖f(x, u)‖∞ >
///         options.equilibrium_tolerance ("… is not an equilibrium: ‖f‖∞ = …").
Linearization linearize(const DynamicsModel& model, const ConstVectorRef& x,
                        const ConstVectorRef& u, const LinearizeOptions& options = {});

/// ‖f(x, u)‖∞, the distance of (x, u) from being an equilibrium in units of ẋ.
/// @throws std::invalid_argument if x does not have nx entries or u does not have nu.
double equilibrium_residual(const DynamicsModel& model, const ConstVectorRef& x,
                            const ConstVectorRef& u);

/// A state with all velocities zero and joint angles given by `which`:
///  - "upright":  every joint angle 0;
///  - "downward": the first pendulum link (joint 1) at π, every other joint 0, i.e. every
///    link hanging (links are relative to the previous one);
///  - a comma-separated list of nq joint angles in rad, e.g. "0,0,3.14159" (the double
///    pendulum with its second link hanging from the upright first); spaces are allowed.
/// With ū = 0 these are equilibria of the shipped models (the arm is a cyclic coordinate).
/// @throws std::invalid_argument if `which` is none of the above, a list entry is not a
///         number, or the list does not have nq entries.
/// @throws std::invalid_argument for "downward" if the model has no pendulum link (nq < 2).
Eigen::VectorXd equilibrium(const DynamicsModel& model, const std::string& which);

}  // namespace furuta
