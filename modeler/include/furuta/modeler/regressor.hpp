// The inertial-parameter regressor of a spec's chain: the dynamics written linearly in the
// standard inertial parameters of the bodies and the joint friction parameters,
//
//   τ = H(q) q̈ + h(q, q̇) + g(q) − Q_friction(q̇) = Y(q, q̇, q̈) π,
//
// with τ the joint torques (B u on the actuated joints, 0 elsewhere) and
// Q_friction_i = −b_i q̇_i − fc_i tanh(q̇_i / v_i) + τ0_i (viscous, smoothed Coulomb, offset).
//
// Parameter vector π (p = 10 · bodies + 3 · joints entries), in this order:
//  - for each body (the spec's rows with a `link`, in table order), named after its row R:
//      m_R, mcx_R, mcy_R, mcz_R, Ixx_R, Ixy_R, Ixz_R, Iyy_R, Iyz_R, Izz_R
//    = [m, m c_x, m c_y, m c_z, I_xx, I_xy, I_xz, I_yy, I_yz, I_zz], c the centre of mass in
//    the row's frame and I the inertia tensor about the ORIGIN of the row's frame, in that
//    frame: I_O = I_C + m(|c|² E − c cᵀ), the spec's convention I_xy = −∫xy dm (spec.hpp);
//  - for each joint J (revolute rows, in table order): b_J, fc_J, tau0_J, whose columns are
//    +q̇_J, +tanh(q̇_J / v_J) and −1 in row J (zero in the other rows). The smoothing
//    velocity v_J is a known constant, not identified.
//
// Derivation (Lagrange, e.g. the thesis's ch. 2 for the chain's energy): with v_o and ω the
// velocity of body b's frame origin and its angular velocity, both in the body frame,
//   T_b = ½ m v_oᵀv_o + m v_oᵀ(ω × c) + ½ ωᵀ I_O ω = Σ_k φ_k π_k,
//   U_b = m g z(o + R c) = Σ_k ψ_k π_k        (z0 up, gravity along −z0),
// so that φ = [½|v_o|², (v_o × ω)_x, (v_o × ω)_y, (v_o × ω)_z, ½ω_x², ω_xω_y, ω_xω_z, ½ω_y²,
// ω_yω_z, ½ω_z²], ψ = [g o_z, g R_zx, g R_zy, g R_zz, 0, …], and column k of Y, row i, is
//   Y_ik = d/dt ∂φ_k/∂q̇_i − ∂φ_k/∂q_i + ∂ψ_k/∂q_i
// (d/dt = Σ_j ∂/∂q_j q̇_j + ∂/∂q̇_j q̈_j). Kinematics and normal form are those of derive()
// (kinematics.hpp, TrigBasis): every entry of Y is in the cumulative-angle normal form,
// polynomial in the spec's parameter symbols (geometry and g only: lengths, angles), the
// basis sines and cosines, q̇, q̈ and the symbols σ_J standing for tanh(q̇_J / v_J).
#pragma once

#include <ginac/ginac.h>

#include <Eigen/Dense>

#include <string>
#include <vector>

#include "furuta/modeler/spec.hpp"
#include "furuta/modeler/trig_basis.hpp"

namespace furuta {

/// What an entry of π stands for.
enum class RegressorParameterKind {
  kMass, kFirstMomentX, kFirstMomentY, kFirstMomentZ,
  kInertiaXX, kInertiaXY, kInertiaXZ, kInertiaYY, kInertiaYZ, kInertiaZZ,
  kViscous, kCoulomb, kOffset
};

struct RegressorParameter {
  std::string name;  ///< e.g. "m_theta2", "Ixx_theta2", "b_theta1", "fc_theta1", "tau0_theta1"
  RegressorParameterKind kind = RegressorParameterKind::kMass;
  int row = -1;      ///< DH row of the body (inertial) or of the joint (friction)
  int joint = -1;    ///< joint index of a friction parameter, −1 for an inertial one
};

struct Regressor {
  explicit Regressor(const ModelSpec& s) : spec(s), basis(spec) {}

  ModelSpec spec;
  TrigBasis basis;
  int n = 0;                                  ///< joints
  int p = 0;                                  ///< parameters (columns)
  std::vector<GiNaC::symbol> qd, qdd;         ///< q̇_k, q̈_k, size n
  std::vector<GiNaC::symbol> sigma;           ///< σ_k = tanh(q̇_k / v_k), size n
  std::vector<RegressorParameter> parameters; ///< size p, the order above
  std::vector<std::vector<GiNaC::ex>> Y;      ///< [i][k], n × p
};

/// Derives Y for the spec's chain. Throws std::invalid_argument if it has no joint.
Regressor derive_regressor(const ModelSpec& spec);

/// π of the spec as expressions of its parameter symbols (masses, centres of mass and
/// inertias moved to the frame origin, viscous friction b; fc = τ0 = 0: the spec holds no
/// Coulomb friction or torque offset), size p.
std::vector<GiNaC::ex> regressor_parameter_expressions(const Regressor& r);
/// The same, evaluated with the spec's parameter values.
Eigen::VectorXd regressor_parameter_values(const Regressor& r);

/// Y evaluated in doubles: parameter values substituted once, every entry compiled to a sum
/// of monomials in the basis sines and cosines, q̇, q̈ and σ. A reference independent of
/// the code generator; some µs per entry.
class RegressorEvaluator {
 public:
  /// `parameters` maps every parameter symbol the geometry uses to a number
  /// (spec.parameter_values() or a variation of it).
  RegressorEvaluator(const Regressor& r, const GiNaC::exmap& parameters);
  explicit RegressorEvaluator(const Regressor& r);

  /// Y (n × p) at q, q̇, q̈ (size n each) and σ_k = tanh(q̇_k / v_k) (size n).
  Eigen::MatrixXd evaluate(const Eigen::VectorXd& q, const Eigen::VectorXd& qd,
                           const Eigen::VectorXd& qdd, const Eigen::VectorXd& sigma) const;

 private:
  struct Term {
    double coef;
    std::vector<std::pair<int, int>> factors;  // (variable, exponent)
  };
  struct Angle {
    std::vector<int> joints;
    double offset;
  };
  int n_ = 0, p_ = 0;
  std::vector<Angle> angles_;               // variables 2a (sin), 2a+1 (cos)
  int qd0_ = 0, qdd0_ = 0, sigma0_ = 0, num_vars_ = 0;
  std::vector<std::vector<Term>> entries_;  // row-major n × p
};

}  // namespace furuta
