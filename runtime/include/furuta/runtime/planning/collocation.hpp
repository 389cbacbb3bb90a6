// Trajectory optimisation by direct collocation (Hermite–Simpson, separated form) solved with
// IPOPT: a minimum-effort transfer of a DynamicsModel between two states, e.g. the n-link
// swing-up from hanging to upright.
//
// The NLP. N intervals of length h = T/N, knots t_k = k h (k = 0..N) and midpoints
// t_k + h/2 (k = 0..N−1). Decision variables: x_k ∈ ℝ^nx, u_k ∈ ℝ^nu at every knot and
// x̄_k, ū_k at every midpoint (the *separated* form keeps the midpoint state as a variable),
// and T if the final time is free. With f_k = f(x_k, u_k), f̄_k = f(x̄_k, ū_k):
//
//   midpoint (Hermite interpolation):  x̄_k − (x_k + x_{k+1})/2 − h/8 (f_k − f_{k+1}) = 0
//   Simpson quadrature of ẋ = f:      x_{k+1} − x_k − h/6 (f_k + 4 f̄_k + f_{k+1}) = 0
//
// for k = 0..N−1 (2 N nx equality constraints). Together they say that the cubic Hermite
// interpolant of (x_k, f_k), (x_{k+1}, f_{k+1}) satisfies ẋ = f at both ends and at the
// midpoint; the local error is O(h⁵) (order 4). The input is piecewise quadratic through
// u_k, ū_k, u_{k+1} (Trajectory::input_at).
//
// Objective: J = ∫₀ᵀ ‖u‖² dt + w T, the integral by the same Simpson rule,
// Σ_k h/6 (‖u_k‖² + 4‖ū_k‖² + ‖u_{k+1}‖²), w = PlanOptions::time_weight (0 by default).
// Bounds: |u_i| ≤ torque limit at every knot and midpoint (a bound on a piecewise quadratic
// at three points per interval, so between them |u| may exceed it by a little); optionally
// |θ1 − θ1(0)| ≤ arm limit at every knot and midpoint; x_0 = x_from and x_N = x_to (fixed
// variables); u_N = 0 (PlanOptions::zero_final_input, a fixed variable); T ∈
// [min_duration, max_duration] when free.
//
// Angles: the target is the representative of x_to given (e.g. "upright" = all joint angles
// 0), not any multiple of 2π; the initial guess (the links turning from x_from's angles to
// x_to's, i.e. from π to 0 for a hanging first link) decides which way the links swing.
//
// Derivatives: the constraint Jacobian is exact and sparse, from the model's analytic
// ∂f/∂x (nx×nx), ∂f/∂u (nx×nu) by the chain rule (e.g. ∂/∂x_k of the midpoint constraint
// is −I/2 − h/8 ∂f/∂x(x_k, u_k); ∂/∂T of either is −1/N times its f terms); its sparsity
// (dense nx×(nx+nu) blocks per point, a dense column for T) is declared once. The Hessian of
// the Lagrangian is, with a fixed T, the exact objective Hessian plus the constraints' part
// Σ_p ∇²(μ_pᵀ f)(x_p, u_p) at each knot and midpoint, the gradient ∇(μ_pᵀ f) = [Aᵀμ; Bᵀμ]
// being analytic and its derivative taken by central differences (step 1e-6·max(1, |z|));
// with a free T (or PlanHessian::kLimitedMemory) IPOPT's limited-memory quasi-Newton
// approximation (hessian_approximation limited-memory) is used instead.
#pragma once

#include <Eigen/Dense>

#include <limits>
#include <string>
#include <vector>

#include "furuta/runtime/model/model.hpp"
#include "furuta/runtime/planning/trajectory.hpp"

namespace furuta {

enum class PlanHessian {
  kFiniteDifference,  ///< exact objective part, constraint part by differences of the analytic Jacobians
  kLimitedMemory,     ///< IPOPT's L-BFGS approximation
};

struct PlanOptions {
  int intervals = 100;         ///< N (N+1 knots), ≥ 2
  double duration = 2.0;       ///< T, s (the initial value when free_time)
  bool free_time = false;      ///< T a decision variable in [min_duration, max_duration]
  double min_duration = 0.2;   ///< s
  double max_duration = 10.0;  ///< s
  double time_weight = 0.0;    ///< w in J = ∫‖u‖² dt + w T, N²·m²·s / s
  /// |u_i| ≤ torque_limit; infinity = none.
  double torque_limit = std::numeric_limits<double>::infinity();
  /// |θ1 − θ1(0)| ≤ arm_limit on the first joint; infinity = none.
  double arm_limit = std::numeric_limits<double>::infinity();
  /// u_N = 0: the input ends at the target equilibrium's (0 at every named equilibrium, the
  /// arm's axis being vertical), so the LQR taking over at x_N holds it with no jump in the
  /// command (the planned swing-up sets it; it costs the triple's plan more iterations).
  bool zero_final_input = false;
  PlanHessian hessian = PlanHessian::kFiniteDifference;
  double tol = 1e-10;             ///< IPOPT tol (and constr_viol_tol)
  int max_iterations = 500;       ///< per initial guess
  int print_level = 0;            ///< IPOPT print_level
  /// Initial guesses tried in order until one converges: the arm swings
  /// θ1(t) = θ1,lin(t) + a sin(2π t/T) for each amplitude a (rad) while the other joints
  /// move linearly from x_from to x_to; velocities are the derivatives of that path and
  /// u = 0. When more than one converges (keep_best), the lowest objective is kept.
  std::vector<double> guess_arm_amplitudes = {0.0, 1.0, -1.0, 2.0, -2.0};
  bool keep_best = false;  ///< try every guess and keep the best converged one
  /// If it has knots, the initial guess instead (resampled to N intervals by its
  /// state_at/input_at).
  Trajectory initial_guess;
};

struct PlanResult {
  Trajectory trajectory;          ///< the last iterate of the kept solve (u_mid, xdot filled)
  bool converged = false;         ///< IPOPT Solve_Succeeded (or Solved_To_Acceptable_Level)
  std::string status;             ///< IPOPT's status, e.g. "Solve_Succeeded", "Infeasible_Problem_Detected"
  int iterations = 0;             ///< IPOPT iterations of the kept solve
  int total_iterations = 0;       ///< over every guess tried
  int guesses_tried = 0;
  int guess_used = -1;            ///< index into guess_arm_amplitudes (−1: the given initial guess)
  double solve_seconds = 0;       ///< wall time of every solve together
  double objective = 0;           ///< J at the kept iterate
  double max_defect = 0;          ///< max over intervals and components of the Simpson defect
  double max_defect_relative = 0; ///< max_defect / max(1, max_k ‖x_k‖∞)
  double max_abs_u = 0;           ///< over knots and midpoints
  /// Empty when converged; otherwise what blocks: the bounds active at the last iterate
  /// (torque limit at how many points, arm limit, duration bound) and its defect.
  std::string diagnosis;
};

/// Plans a trajectory from x_from to x_to (nx each) as described above.
/// @throws std::invalid_argument for wrong sizes, non-finite states, N < 2, T ≤ 0, a limit
///         ≤ 0, bad bounds on T, or x_to's arm angle farther than arm_limit from x_from's.
/// @throws std::runtime_error if IPOPT cannot be set up.
PlanResult plan_trajectory(const DynamicsModel& model, const Eigen::VectorXd& x_from,
                           const Eigen::VectorXd& x_to, const PlanOptions& options = {});

/// The Hermite–Simpson defect of a trajectory, recomputed from x, u, u_mid alone (compressed
/// form: x̄_k from the Hermite formula, then the Simpson residual), max over intervals and
/// components. @throws std::invalid_argument if u_mid is missing or sizes disagree.
double hermite_simpson_defect(const DynamicsModel& model, const Trajectory& trajectory);

struct ReplayResult {
  std::vector<Eigen::VectorXd> x;  ///< the open-loop state at each knot (N+1), from x_0
  double max_error = 0;            ///< max_k ‖x_replay(t_k) − x_k‖∞, open loop from x_0
  double final_error = 0;          ///< ‖x_replay(T) − x_N‖∞, open loop from x_0
  /// max_k ‖φ_h(x_k) − x_{k+1}‖∞, each interval integrated from the trajectory's own knot:
  /// the collocation's discretisation error, without the amplification by an unstable
  /// trajectory (a swing-up ends at an unstable equilibrium, so the open-loop error grows
  /// like e^{λt} with the upright's fastest unstable eigenvalue λ).
  double max_local_error = 0;
  /// The longest t_k up to which the open-loop replay stays within
  /// horizon_tolerance · max(1, max_k ‖x_k‖∞) at every knot, s.
  double horizon = 0;
};

/// Replay of the planned input: ẋ = f(x, u(t)) with u(t) as Trajectory::input_at (quadratic
/// through u_k, ū_k, u_{k+1}), by ARKODE's explicit Runge–Kutta 5(4) (ErkIntegrator) at
/// rtol = atol = `tolerance`, restarted at each knot (where u̇ may jump); compared with the
/// knots of the trajectory, open loop from x_0 and interval by interval (ReplayResult).
/// @throws std::invalid_argument if the trajectory is inconsistent or does not fit the model.
ReplayResult replay_open_loop(const DynamicsModel& model, const Trajectory& trajectory,
                              double tolerance = 1e-11, double horizon_tolerance = 1e-3);

/// A named equilibrium for planning (all velocities 0, arm θ1 = 0):
///  - "hanging": every pendulum link down; "upright": every link up;
///  - "up"/"down" words joined by '-', one per pendulum link from the arm outwards, e.g.
///    "down-up" (first link down, second up) or "up-down-up"; the words say where each link
///    points (absolute), and the joint angles are relative to the previous link (the DH
///    chain of the examples): link i's joint angle is its absolute angle minus link i−1's,
///    0 or ±π ("down-up" is θ2 = π, θ3 = −π; "up-down" is θ2 = 0, θ3 = π);
///  - comma-separated angles "a1,a2,…" (rad), one per pendulum link: the joint angles θ2…
///    themselves (relative, as in the spec), the arm at 0.
/// @throws std::invalid_argument if the name is none of these or has the wrong count.
Eigen::VectorXd planning_equilibrium(const DynamicsModel& model, const std::string& name);

}  // namespace furuta
