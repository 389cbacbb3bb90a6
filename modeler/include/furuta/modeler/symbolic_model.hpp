// Symbolic rigid-body dynamics of a serial revolute chain (GiNaC), derived from a spec.
//
//   H(q) q̈ + h(q, q̇) + g(q) = Q(q̇, u)
//
// with n = number of revolute rows (joints), m = number of actuated joints (inputs):
//  - H = Σ_b m_b J_Lᵀ J_L + J_ωᵀ I_b J_ω  (n×n), J_L = ∂p_b/∂q the linear Jacobian of body
//    b's centre of mass p_b (world frame), J_ω the angular-velocity Jacobian written in the
//    body's frame, I_b its inertia tensor about the centre of mass in that frame;
//  - Christoffel terms h_ijk = ∂H_ij/∂q_k − ½ ∂H_jk/∂q_i and h_i = Σ_jk h_ijk q̇_j q̇_k;
//  - g = ∂U/∂q with U = Σ_b m_b g z_b (z0 up, gravity along −z0);
//  - Q_i = (B u)_i − b_i q̇_i − f_i tanh(q̇_i / v_i) + τ0_i: the input torques on the actuated
//    joints, viscous friction b, Coulomb friction f with the smooth sign tanh(q̇ / v) (v the
//    smoothing velocity; smooth, so that the integrators and the Jacobian ∂Q/∂q̇ see no jump),
//    and a constant torque offset τ0. The Coulomb and offset terms are absent (not 0·…) when
//    the spec leaves them out, so such a spec derives the expressions it always did;
//  - T = ½ q̇ᵀ H q̇, U as above, E = T + U.
// Every expression is in the normal form of TrigBasis (cumulative angles ψ), polynomial in
// the parameter symbols, the basis symbols, the velocities q̇ and inputs u. q̈ is never
// formed symbolically (H⁻¹ swells); generated code solves H q̈ = Q − h − g numerically.
#pragma once

#include <ginac/ginac.h>

#include <array>
#include <vector>

#include "furuta/modeler/spec.hpp"
#include "furuta/modeler/trig_basis.hpp"

namespace furuta {

using Vec3 = std::array<GiNaC::ex, 3>;

struct SymbolicModel {
  explicit SymbolicModel(const ModelSpec& s) : spec(s), basis(spec) {}

  ModelSpec spec;
  TrigBasis basis;
  int n = 0;                         ///< joints (revolute rows)
  int m = 0;                         ///< inputs (actuated joints)
  std::vector<int> input_joint;      ///< joint index driven by each input, size m
  std::vector<GiNaC::symbol> qd;     ///< velocity symbols q̇_k, size n
  std::vector<GiNaC::symbol> u;      ///< input symbols u_j, size m
  std::vector<GiNaC::ex> friction;   ///< viscous b_k, size n
  std::vector<GiNaC::ex> coulomb;    ///< Coulomb f_k (0 when not given), size n
  std::vector<GiNaC::ex> smoothing;  ///< v_k of tanh(q̇_k / v_k) (default 1/100), size n
  std::vector<GiNaC::ex> offset;     ///< torque offset τ0_k (0 when not given), size n

  GiNaC::matrix H;                   ///< n×n mass matrix
  std::vector<GiNaC::matrix> dH;     ///< ∂H/∂q_k, n matrices n×n (if derived)
  std::vector<GiNaC::ex> h;          ///< Coriolis/centrifugal vector, size n
  std::vector<GiNaC::ex> g;          ///< gravity vector ∂U/∂q, size n
  std::vector<GiNaC::ex> Q;          ///< generalised forces B u − b∘q̇ − f∘tanh(q̇/v) + τ0, size n
  GiNaC::ex T, U;                    ///< kinetic and potential energy

  /// Jacobians, [i][k]: ∂h_i/∂q_k, ∂h_i/∂q̇_k, ∂g_i/∂q_k (empty unless derived).
  std::vector<std::vector<GiNaC::ex>> dh_dq, dh_dqd, dg_dq;

  std::vector<Vec3> frame_origins;   ///< origin of frame 0 … frame R (R = rows), world
  std::vector<int> body_rows;        ///< DH row of each body
  std::vector<Vec3> com_positions;   ///< centre of mass of each body, world

  /// Christoffel symbol of the first kind c_ijk = ½(∂H_ij/∂q_k + ∂H_ik/∂q_j − ∂H_jk/∂q_i).
  GiNaC::ex christoffel(int i, int j, int k) const;
  /// C_ij = Σ_k c_ijk q̇_k, so that h = C q̇ and Ḣ − 2C is skew-symmetric.
  GiNaC::ex coriolis(int i, int j) const;
};

struct DeriveOptions {
  bool jacobians = true;  ///< also ∂H/∂q, ∂h/∂q, ∂h/∂q̇, ∂g/∂q
};

/// Derives the dynamics of the spec's chain. Throws std::invalid_argument if the chain has
/// no joints.
SymbolicModel derive(const ModelSpec& spec, const DeriveOptions& options = {});

}  // namespace furuta
