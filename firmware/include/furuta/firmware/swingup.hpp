// Energy-based swing-up of a Furuta pendulum from hanging down (thesis §2.4; Åström and
// Furuta, "Swinging up a pendulum by energy control", Automatica 36, 2000): the one
// implementation, used by the exported controller (float) and the runtime's SwingUpLaw
// (double). Dependency-free C++17 (<cmath>).
//
// Conventions (conventions.hpp): x = [θ1, θ̇1, θ2, θ̇2, …], θ2 = 0 upright, one input τ (N·m).
// Energy from the first pendulum link horizontal: E(x) = T + U − U_h, U_h = U at θ2 = π/2
// (other angles 0), E_d = U(upright) − U_h; E = −E_d hanging at rest, E_d upright at rest.
// The pendulum energy E_p is E with θ̇1 = 0. With H21(q) = κ cos θ2 (κ = H21 at upright)
// the pendulum gains energy at the rate dE_p/dt = −H21 θ̇2 θ̈1 + (terms in θ̇1²), so
//   p = (E − E_d)/E_d · sgn(κ cos θ2 θ̇2)        (normalised, signed energy error)
// Laws:
//   thesis (§2.4)    u = k p on the total energy, minus 2 U_max θ1/π for |θ1| > π/2
//                    (end of travel), k in N·m (0.8);
//   Åström–Furuta    arm acceleration a = sat_{a_max}(k p) − ω_c² θ1 − 2 ζ_c ω_c θ̇1 on E_p
//                    (k in rad/s², 100), and the torque that gives it: θ̈1 is affine in τ,
//                    θ̈1 = f1(x, 0) + (f1(x, 1) − f1(x, 0)) τ, so τ = (a − f1(x,0))/(f1(x,1) − f1(x,0)).
// swing_up_command() returns that u unsaturated (callers saturate at U_max).
//
// The plant is reached through an adapter P with (S the scalar):
//   S energy(const S* x, bool arm_at_rest) const     T + U at x (θ̇1 taken 0 if arm_at_rest)
//   S arm_acceleration(const S* x, S u) const        θ̈1 = f(x, u)[1]
//   S potential_with_link_at(S angle) const          U at θ2 = angle, the other angles 0
//   S upright_coupling() const                       κ = H21 at q = 0
// GeneratedPlant<M> is that adapter for a generated model struct M.
#ifndef FURUTA_FIRMWARE_SWINGUP_HPP_
#define FURUTA_FIRMWARE_SWINGUP_HPP_

#include <cmath>

#include "conventions.hpp"

namespace furuta {
namespace firmware {

/// What a user chooses about the swing-up (the controller config's swing_up: section).
struct SwingUpConfig {
  enum class Law { kThesis, kAstrom } law = Law::kAstrom;
  double gain = 100.0;               ///< k: rad/s² (Åström–Furuta) or N·m (thesis, 0.8)
  double acceleration_limit = 15.0;  ///< a_max, rad/s² (Åström–Furuta)
  double centering_frequency = 2.0;  ///< ω_c, rad/s (Åström–Furuta)
  double centering_damping = 0.7;    ///< ζ_c (Åström–Furuta)
};

/// The gain of a law when none is given: 100 rad/s² (Åström–Furuta), 0.8 N·m (thesis).
constexpr double default_swing_up_gain(SwingUpConfig::Law law) {
  return law == SwingUpConfig::Law::kThesis ? 0.8 : 100.0;
}

/// U_h, E_d and κ of a model (J, J, kg·m²).
template <class S>
struct SwingUpEnergies {
  S horizontal;  ///< U_h
  S target;      ///< E_d = U(upright) − U_h
  S coupling;    ///< κ = H21 at upright
};

template <class S, class P>
SwingUpEnergies<S> swing_up_energies(const P& plant) {
  const S U_up = plant.potential_with_link_at(S(0));
  const S U_h = plant.potential_with_link_at(kPi<S> / 2);
  return {U_h, U_up - U_h, plant.upright_coupling()};
}

/// Everything the law computes with, in its scalar type (baked into the exported controller).
template <class S>
struct SwingUpTerms {
  bool astrom;                 ///< Åström–Furuta, else the thesis law
  S gain;                      ///< k
  S acceleration_limit;        ///< a_max, rad/s²
  S centering_stiffness;       ///< ω_c², 1/s²
  S centering_damping;         ///< 2 ζ_c ω_c, 1/s
  S torque_limit;              ///< U_max, N·m
  S horizontal_energy;         ///< U_h, J
  S target_energy;             ///< E_d, J
  S pump_sign;                 ///< sgn κ (+1 for κ = 0)
};

/// The terms of a config on a model with those energies and torque limit (in double).
constexpr SwingUpTerms<double> swing_up_terms(const SwingUpConfig& c, double torque_limit,
                                              const SwingUpEnergies<double>& e) {
  return {c.law == SwingUpConfig::Law::kAstrom,
          c.gain,
          c.acceleration_limit,
          c.centering_frequency * c.centering_frequency,
          2 * c.centering_damping * c.centering_frequency,
          torque_limit,
          e.horizontal,
          e.target,
          e.coupling >= 0 ? 1.0 : -1.0};
}

/// v limited to [−limit, limit] (NaN passes through).
template <class S>
S saturate(S v, S limit) noexcept {
  return v > limit ? limit : v < -limit ? -limit : v;
}

/// E(x) (arm_at_rest false) or E_p(x) (true), J.
template <class S, class P>
S swing_up_energy(const SwingUpTerms<S>& t, const P& plant, const S* x, bool arm_at_rest) {
  return plant.energy(x, arm_at_rest) - t.horizontal_energy;
}

/// The swing-up's torque at x (N·m), not saturated.
template <class S, class P>
S swing_up_command(const SwingUpTerms<S>& t, const P& plant, const S* x) {
  const S s = t.pump_sign * std::cos(x[kLinkAngle]) * x[kLinkRate];
  const S pump =
      (swing_up_energy(t, plant, x, t.astrom) - t.target_energy) / t.target_energy * (s >= 0 ? S(1) : S(-1));
  if (t.astrom) {
    const S a = saturate(t.gain * pump, t.acceleration_limit) - t.centering_stiffness * x[kArmAngle] -
                t.centering_damping * x[kArmRate];
    const S f0 = plant.arm_acceleration(x, S(0));
    const S f1 = plant.arm_acceleration(x, S(1));
    return (a - f0) / (f1 - f0);
  }
  S u = t.gain * pump;
  if (std::fabs(x[kArmAngle]) > kPi<S> / 2) u -= 2 * t.torque_limit * x[kArmAngle] / kPi<S>;  // end of travel
  return u;
}

/// The adapter for a generated model struct M (M::kNumJoints, M::kNumStates, M::Parameters,
/// M::dynamics, M::total_energy, M::potential_energy, M::mass_matrix), at M::Parameters{}.
template <class M>
struct GeneratedPlant {
  using S = typename M::Scalar;
  static constexpr int NQ = M::kNumJoints;
  static constexpr int NX = M::kNumStates;

  S energy(const S* x, bool arm_at_rest) const noexcept {
    S q[NQ], qd[NQ];
    for (int k = 0; k < NQ; ++k) q[k] = x[angle_index(k)], qd[k] = x[rate_index(k)];
    if (arm_at_rest) qd[kArmJoint] = 0;
    return M::total_energy(q, qd, typename M::Parameters{});
  }
  S arm_acceleration(const S* x, S u) const noexcept {
    S f[NX];
    M::dynamics(x, &u, typename M::Parameters{}, f);
    return f[kArmRate];
  }
  S potential_with_link_at(S angle) const noexcept {
    S q[NQ] = {};
    q[kLinkJoint] = angle;
    return M::potential_energy(q, typename M::Parameters{});
  }
  S upright_coupling() const noexcept {
    S q[NQ] = {}, H[NQ * NQ];
    M::mass_matrix(q, typename M::Parameters{}, H);
    return H[kLinkJoint * NQ + kArmJoint];
  }
};

}  // namespace firmware
}  // namespace furuta

#endif  // FURUTA_FIRMWARE_SWINGUP_HPP_
