// Energy-based swing-up of a Furuta pendulum from hanging down (thesis §2.4; Åström and
// Furuta, "Swinging up a pendulum by energy control", Automatica 36, 2000).
//
// Conventions: x = [θ1, θ̇1, θ2, θ̇2, …] (nx = 2 nq), joint 0 the actuated arm, θ2 = 0 the
// first pendulum link upright, θ2 = π hanging; one input, the arm torque τ (N·m).
//
// Energy, measured from the first pendulum link horizontal (U_h = U(x) with θ2 = π/2, the
// other angles 0):
//   E(x) = T(q, q̇) + U(q) − U_h,   E_d = U(upright) − U_h  (= m2 g l1 for the single)
// so that E = −E_d hanging at rest and E = E_d upright at rest. The pendulum energy E_p is
// E with the arm at rest (θ̇1 = 0): the arm's own kinetic energy does not lift the pendulum.
// With H21(q) = κ cos θ2 (κ = H21 at upright), the pendulum gains energy at the rate
//   dE_p/dt = −H21 θ̇2 θ̈1 + (terms in θ̇1²)
// so the arm's acceleration pumps it with the sign of −κ cos θ2 θ̇2.
//
// Laws (p = (E − E_d)/E_d · sgn(κ cos θ2 θ̇2), the normalised, signed energy error):
//   thesis (§2.4):       U1 = k p with E the total energy, k = 0.8 N·m, and for |θ1| > π/2
//                        the end-of-travel term U = U1 − 2 U_max θ1/π;
//   Åström–Furuta:       arm acceleration a = sat_{a_max}(k p) − ω_c² θ1 − 2 ζ_c ω_c θ̇1 with
//                        E = E_p (k in rad/s²; the spring-damper keeps the arm near 0), and
//                        the torque that gives it, from θ̈1(x, τ) = f1(x, 0) + b1(x) τ, b1 the
//                        first entry of H⁻¹ e1 > 0: τ = (a − f1(x, 0)) / b1(x).
// Both are saturated at the torque limit. The arithmetic is the exported controller's
// (furuta/firmware/swingup.hpp), reached here through an adapter for the DynamicsModel.
#pragma once

#include <Eigen/Dense>

#include "furuta/firmware/swingup.hpp"
#include "furuta/runtime/model/model.hpp"

namespace furuta {

/// The law's choices (furuta::firmware::SwingUpConfig: law, gain, acceleration limit,
/// centering) and the torque limit U_max of the model it runs on.
struct SwingUpConfig : firmware::SwingUpConfig {
  double torque_limit = 5.0;         ///< U_max, N·m (> 0)

  /// The thesis's law as printed: k = 0.8 N·m, U_max = 5 N·m.
  static SwingUpConfig thesis(double torque_limit = 5.0);
  /// Åström–Furuta with the defaults above.
  static SwingUpConfig astrom(double torque_limit = 5.0);
};

class SwingUpLaw {
 public:
  /// The model is held by reference. @throws std::invalid_argument for a model with fewer
  /// than two joints or other than one input, a non-positive torque limit or gain, or
  /// E_d ≤ 0 (no pendulum mass above the pivot).
  SwingUpLaw(const DynamicsModel& model, SwingUpConfig config);

  /// The torque command (saturated) at state x (nx).
  double operator()(const Eigen::VectorXd& x) const;

  /// E(x) = T + U − U_h (total) and E_p(x) (arm at rest), J.
  double energy(const Eigen::VectorXd& x) const;
  double pendulum_energy(const Eigen::VectorXd& x) const;
  /// The energy the law drives to, E_d, J.
  double target_energy() const { return terms_.target_energy; }
  /// U_h, the potential with the first pendulum link horizontal, J.
  double horizontal_energy() const { return terms_.horizontal_energy; }
  /// κ = H21 at upright (its sign sets the pumping direction).
  double coupling() const { return kappa_; }
  const SwingUpConfig& config() const { return config_; }
  /// The numbers the law computes with (what the exported controller bakes in).
  const firmware::SwingUpTerms<double>& terms() const { return terms_; }

 private:
  const DynamicsModel& model_;
  SwingUpConfig config_;
  firmware::SwingUpTerms<double> terms_{};
  double kappa_ = 0;
};

}  // namespace furuta
