// A serial kinematic chain with numbers: the DH table and inertial data of a spec with the
// parameter values substituted. Plain data; no symbolic library needed.
//
// Conventions (same as the spec, docs/conventions.md):
//  - standard DH: A_i = Rz(θ_i) Tz(d_i) Tx(a_i) Rx(α_i); modified DH: A_i = Rx(α_i) Tx(a_i)
//    Rz(θ_i) Tz(d_i). Frame 0 is the base, z0 up, gravity g along −z0.
//  - A revolute row has θ_i = q_k + theta (its offset); a fixed row has θ_i = theta.
//  - Each row may carry a rigid body: mass, centre of mass and inertia tensor about the
//    centre of mass, both in that row's frame (frame i = after applying A_i).
//  - q_k are the revolute rows in order; friction torque on joint k is
//    −b_k q̇_k − f_k tanh(q̇_k / v_k) + τ0_k (viscous, smoothed Coulomb, constant offset); the
//    input u_j is a torque on the j-th actuated joint.
#pragma once

#include <array>
#include <string>
#include <vector>

namespace furuta {

struct ChainBody {
  double mass = 0.0;
  std::array<double, 3> com{};          ///< in the row's frame, m
  std::array<double, 9> inertia{};      ///< row-major 3×3, about the COM, row's frame, kg·m²
};

struct ChainRow {
  std::string name;
  bool revolute = true;
  bool actuated = false;
  double a = 0.0, d = 0.0, alpha = 0.0;
  double theta = 0.0;     ///< offset (revolute) or angle (fixed), rad
  double friction = 0.0;  ///< viscous coefficient b, N·m·s/rad (revolute only)
  double coulomb = 0.0;   ///< Coulomb friction torque f ≥ 0, N·m (revolute only)
  double smoothing = 0.01;  ///< v > 0 of the smooth sign tanh(q̇ / v), rad/s (revolute only)
  double offset = 0.0;    ///< constant torque τ0 on the joint, N·m (revolute only)
  bool has_body = false;
  ChainBody body;
};

struct DhTable {
  std::string name;
  bool modified_dh = false;
  double gravity = 9.81;  ///< m/s², along −z0
  std::vector<ChainRow> rows;

  /// Number of revolute rows (generalised coordinates).
  int num_joints() const;
  /// Number of actuated revolute rows (inputs).
  int num_inputs() const;
};

}  // namespace furuta
