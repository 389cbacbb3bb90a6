// Numeric rigid-body dynamics of a serial Denavit–Hartenberg chain, written directly from the
// DH data with textbook spatial-vector algorithms and no symbolic code. It is the independent
// reference for the symbolic modeler and the baseline in benchmarks.
//
// Reference: R. Featherstone, "Rigid Body Dynamics Algorithms", Springer 2008 —
//   ch. 2 (spatial vectors: motion m = [ω; v_O], force f = [n_O; f], angular part first),
//   ch. 5 (recursive Newton–Euler, table 5.1), ch. 6 (composite rigid body, table 6.2),
//   ch. 7 (articulated body, table 7.1).
//
// Conventions (exactly those of furuta::DhTable, chain.hpp):
//  - Standard DH: A_i = Rz(θ_i) Tz(d_i) Tx(a_i) Rx(α_i); modified DH: A_i = Rx(α_i) Tx(a_i)
//    Rz(θ_i) Tz(d_i). Frame 0 is the base; frame i = frame i−1 · A_i; z0 up; gravity g along
//    −z0 (so g(q) = ∂U/∂q with U = Σ m g z_c).
//  - θ_i = q_k + theta_i for the k-th revolute row (k = 0 … n−1 in row order), θ_i = theta_i
//    for a fixed row.
//  - Standard DH: revolute row i turns about z of frame i−1; modified DH: about z of frame i.
//    The body of row i (mass, centre of mass, inertia about the centre of mass with
//    I_xy = −∫xy dm, all in frame i) moves with frame i. A fixed row's body is rigidly
//    attached to the closest preceding revolute row's body, or to the base when none precedes
//    (then it only adds a constant to U).
//  - Equations of motion  H(q) q̈ + h(q, q̇) + g(q) = Q,
//    Q_k = (B u)_k − b_k q̇_k − f_k tanh(q̇_k / v_k) + τ0_k,
//    n = num_joints() revolute rows, m = num_inputs(); B is n×m with B(k, j) = 1 when the j-th
//    actuated revolute row is the k-th revolute row; b_k, f_k, v_k, τ0_k = friction, coulomb,
//    smoothing, offset of the k-th revolute row.
//    h contains the Coriolis/centrifugal terms, g the gravity terms; friction is not in h.
//  - State vector (state_derivative): x = [q_0, q̇_0, q_1, q̇_1, …] (2n), as in the thesis.
//
// Internals: every revolute row k gets a body frame J_k whose z axis is the joint axis and
// which turns with the joint. Each row is split as A_i = Pre_i · Rz(θ_i) · Post_i
// (standard: Pre = 1, Post = Tz(d) Tx(a) Rx(α); modified: Pre = Rx(α) Tx(a) Tz(d), Post = 1,
// using that Rz and Tz commute), so J_k = J_{k−1} · C_k · Rz(θ_k) with a constant C_k, the
// joint's motion subspace is S = [0 0 1 0 0 0]ᵀ in J_k, and the spatial inertia of body k
// (all rows rigidly attached to it) is a constant 6×6 matrix in J_k. The parent-to-child
// Plücker transform is ᵏX_{k−1} = X_J(q_k) X_T(C_k) (Featherstone §4.2). All algorithms are
// O(n) except the mass matrix (O(n²) for a chain) and kinetic_energy (O(n²), see below).
//
// Model and data (as in Pinocchio): a RigidBodyModel is immutable after construction and all
// its methods are const, so one model may be shared by many threads; the workspace of the
// recursions is a separate RigidBodyData, one per thread. The methods that take a
// RigidBodyData and Eigen::Ref outputs, forward_kinematics(q, out) with a pre-sized `out`, the
// energies and state_derivative do not touch the heap when given arguments of the right sizes
// that are plain vectors/matrices (a Ref<const VectorXd> bound to an expression would make a
// temporary). The value-returning overloads make their own RigidBodyData and allocate their
// result.
#pragma once

#include <Eigen/Cholesky>
#include <Eigen/Core>

#include <vector>

#include "furuta/runtime/model/dh_table.hpp"

namespace furuta {

/// World-frame kinematics of a chain at one configuration q.
struct ChainKinematics {
  /// frames[i] = ⁰T_i, the homogeneous transform of frame i in the base frame; frames[0] = 1,
  /// frames[i] = frames[i−1] · A_i. Size num_rows() + 1.
  std::vector<Eigen::Matrix4d> frames;
  /// 3×n: column k is a point of joint k's axis, the origin of the frame whose z is the axis
  /// (frame i−1 for standard DH, frame i for modified DH, i = the k-th revolute row).
  Eigen::Matrix3Xd joint_origins;
  /// 3×n: column k is the unit direction of joint k's axis in the base frame.
  Eigen::Matrix3Xd joint_axes;
  /// 3×num_rows(): column i is row i's centre of mass in the base frame (for a row without a
  /// body: the point `com` of its ChainBody, by default the origin of frame i).
  Eigen::Matrix3Xd coms;
};

class RigidBodyModel;

/// The workspace of a RigidBodyModel's recursions (spatial transforms, velocities,
/// accelerations, forces, articulated inertias, the mass matrix and its factorisation), sized
/// for one model. Plain data: one per thread; copyable.
struct RigidBodyData {
  using Vector6d = Eigen::Matrix<double, 6, 1>;
  using Matrix6d = Eigen::Matrix<double, 6, 6>;
  explicit RigidBodyData(const RigidBodyModel& model);

  std::vector<Eigen::Matrix3d> E;  ///< rotation of ᵏX_{k−1}
  std::vector<Eigen::Vector3d> r;  ///< J_k's origin in J_{k−1}
  std::vector<Vector6d> v, a, f, c, pA, U;
  std::vector<Matrix6d> IA;
  std::vector<double> D, uA;
  Eigen::MatrixXd H;
  Eigen::VectorXd rhs, Q, qws, qdws, qddws, uws;
  Eigen::LLT<Eigen::MatrixXd> llt;
  ChainKinematics kin;
};

class RigidBodyModel {
 public:
  using Vector6d = Eigen::Matrix<double, 6, 1>;
  using Matrix6d = Eigen::Matrix<double, 6, 6>;
  using ConstVecRef = Eigen::Ref<const Eigen::VectorXd>;
  using VecRef = Eigen::Ref<Eigen::VectorXd>;
  using MatRef = Eigen::Ref<Eigen::MatrixXd>;

  /// Precomputes the constant transforms C_k, the per-body spatial inertias and B, b.
  /// Throws std::invalid_argument for a negative mass or a non-finite number.
  explicit RigidBodyModel(const DhTable& chain);

  const DhTable& chain() const { return chain_; }
  int num_rows() const { return static_cast<int>(chain_.rows.size()); }
  int num_joints() const { return n_; }  ///< n, the number of revolute rows
  int num_inputs() const { return static_cast<int>(B_.cols()); }  ///< m
  /// B, n×m input selection matrix (see conventions above).
  const Eigen::MatrixXd& input_matrix() const { return B_; }
  /// b, length n, viscous friction coefficients of the revolute rows.
  const Eigen::VectorXd& friction() const { return b_; }
  /// f, v, τ0, length n: Coulomb torques, smoothing velocities and torque offsets.
  const Eigen::VectorXd& coulomb() const { return fc_; }
  const Eigen::VectorXd& smoothing() const { return vs_; }
  const Eigen::VectorXd& offset() const { return tau0_; }

  // --- Kinematics -----------------------------------------------------------------------
  /// World transforms of all frames, joint axes and centres of mass at q (length n), by
  /// multiplying the DH matrices A_i directly. Allocation-free if `out` already has the sizes.
  void forward_kinematics(const ConstVecRef& q, ChainKinematics& out) const;
  ChainKinematics forward_kinematics(const Eigen::VectorXd& q) const;

  // --- Dynamics (q, q̇, q̈, τ of length n; H n×n) --------------------------------------
  /// H(q), n×n symmetric positive definite, by the Composite Rigid Body Algorithm
  /// (Featherstone table 6.2): Iᶜ_k = I_k + Σ ᵏ⁺¹X_kᵀ Iᶜ_{k+1} ᵏ⁺¹X_k, H_kk = Sᵀ Iᶜ_k S,
  /// H_jk = H_kj = Sᵀ (ᵏX_jᵀ Iᶜ_k S) for j < k.
  void mass_matrix(RigidBodyData& d, const ConstVecRef& q, MatRef H) const;
  Eigen::MatrixXd mass_matrix(const Eigen::VectorXd& q) const;

  /// τ = H(q) q̈ + h(q, q̇) + [with_gravity] g(q), by recursive Newton–Euler (Featherstone
  /// table 5.1): outward v_k = X v_{k−1} + S q̇_k, a_k = X a_{k−1} + S q̈_k + v_k × S q̇_k with
  /// a_base = [0; 0, 0, g] (gravity as a fictitious base acceleration, or 0), f_k = I a_k +
  /// v_k ×* I v_k; inward τ_k = Sᵀ f_k, f_{k−1} += Xᵀ f_k. No friction.
  void inverse_dynamics(RigidBodyData& d, const ConstVecRef& q, const ConstVecRef& qd,
                        const ConstVecRef& qdd, bool with_gravity, VecRef tau) const;
  Eigen::VectorXd inverse_dynamics(const Eigen::VectorXd& q, const Eigen::VectorXd& qd,
                                   const Eigen::VectorXd& qdd, bool with_gravity = true) const;

  /// h(q, q̇) = RNEA with q̈ = 0 and no gravity (Coriolis and centrifugal torques).
  void bias(RigidBodyData& d, const ConstVecRef& q, const ConstVecRef& qd, VecRef h) const;
  Eigen::VectorXd bias(const Eigen::VectorXd& q, const Eigen::VectorXd& qd) const;

  /// g(q) = ∂U/∂q = RNEA with q̇ = q̈ = 0 and gravity.
  void gravity(RigidBodyData& d, const ConstVecRef& q, VecRef g) const;
  Eigen::VectorXd gravity(const Eigen::VectorXd& q) const;

  /// Q = B u − b∘q̇ − f∘tanh(q̇ / v) + τ0 (length n) for inputs u (length m).
  void generalized_forces(const ConstVecRef& qd, const ConstVecRef& u, VecRef Q) const;

  /// q̈ solving H q̈ = Q − h − g: H by CRBA, h + g by one RNEA pass, Cholesky (Eigen::LLT).
  /// Throws std::runtime_error if H is not positive definite (e.g. a massless chain).
  void forward_dynamics(RigidBodyData& d, const ConstVecRef& q, const ConstVecRef& qd,
                        const ConstVecRef& u, VecRef qdd) const;
  Eigen::VectorXd forward_dynamics(const Eigen::VectorXd& q, const Eigen::VectorXd& qd,
                                   const Eigen::VectorXd& u) const;

  /// The same q̈ by the O(n) Articulated Body Algorithm (Featherstone table 7.1), with joint
  /// forces Q and gravity as the base acceleration. Throws std::runtime_error if an
  /// articulated joint inertia D_k = Sᵀ Iᴬ_k S is not positive.
  void forward_dynamics_aba(RigidBodyData& d, const ConstVecRef& q, const ConstVecRef& qd,
                            const ConstVecRef& u, VecRef qdd) const;
  Eigen::VectorXd forward_dynamics_aba(const Eigen::VectorXd& q, const Eigen::VectorXd& qd,
                                       const Eigen::VectorXd& u) const;

  // --- Energies ---------------------------------------------------------------------
  /// T = ½ Σ_bodies (m v_c·v_c + ω·I_world ω), from the world velocities of each row body
  /// (ω = Σ_{j≤k} z_j q̇_j, v_c = Σ_{j≤k} z_j × (c − o_j) q̇_j from forward_kinematics, with
  /// I_world = R I Rᵀ), independently of H and of the spatial recursion. O(n·rows).
  double kinetic_energy(RigidBodyData& d, const ConstVecRef& q, const ConstVecRef& qd) const;
  double kinetic_energy(const Eigen::VectorXd& q, const Eigen::VectorXd& qd) const;
  /// U = Σ_bodies m g z_c (includes bodies fixed to the base, a constant).
  double potential_energy(RigidBodyData& d, const ConstVecRef& q) const;
  double potential_energy(const Eigen::VectorXd& q) const;

  // --- State space ------------------------------------------------------------------
  /// ẋ = f(x, u) for x = [q_0, q̇_0, q_1, q̇_1, …] (2n), u (m): ẋ_{2k} = q̇_k,
  /// ẋ_{2k+1} = q̈_k from forward_dynamics (CRBA + Cholesky). Raw column vectors.
  void state_derivative(RigidBodyData& d, const double* x, const double* u, double* xdot) const;

 private:
  void update_transforms(RigidBodyData& d, const ConstVecRef& q) const;  // fills d.E, d.r
  // Kernels on the current transforms in d; null qd / qdd mean zero.
  void rnea(RigidBodyData& d, const double* qd, const double* qdd, bool with_gravity,
            double* tau) const;
  void crba(RigidBodyData& d, MatRef H) const;
  void aba(RigidBodyData& d, const double* qd, const double* tau, double* qdd) const;

  DhTable chain_;
  int n_ = 0;
  Eigen::MatrixXd B_;
  Eigen::VectorXd b_, fc_, vs_, tau0_;
  std::vector<int> joint_row_;   // row index of revolute row k
  std::vector<int> row_joint_;   // per row: index of the moving body it belongs to, −1 = base
  // Constant part C_k of J_{k−1} → J_k: rotation (stored transposed) and translation.
  std::vector<Eigen::Matrix3d> Ct_;
  std::vector<Eigen::Vector3d> cp_;
  std::vector<Matrix6d> inertia_;  // per moving body, in J_k
};

}  // namespace furuta
