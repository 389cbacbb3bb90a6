// A planned state/input trajectory and its files (JSON, CSV): what `furuta plan` writes and
// what a tracking controller reads back.
#pragma once

#include <Eigen/Dense>

#include <string>
#include <vector>

namespace furuta {

/// A state/input trajectory on a uniform time grid: knot k at t_k = k·dt, k = 0..N.
///
/// x[k] (nx) and u[k] (nu) at the knots, N+1 each. Between knots the input is what
/// Hermite–Simpson collocation assumes (planning/collocation.hpp):
///  - u_mid[k] (nu), k = 0..N−1, is the input at the interval midpoint t_k + dt/2, and u on
///    [t_k, t_{k+1}] is the quadratic through u[k], u_mid[k], u[k+1] (piecewise quadratic,
///    continuous at the knots);
///  - if u_mid is empty, u is piecewise linear between the knots (first-order hold).
/// xdot[k] = f(x[k], u[k]) (nx), N+1 entries, or empty. With xdot, the state on an interval is
/// the cubic Hermite interpolant of (x[k], xdot[k]) and (x[k+1], xdot[k+1]) — exactly the
/// cubic of the collocation; without it, x is linear between the knots.
struct Trajectory {
  double dt = 0;
  std::vector<Eigen::VectorXd> x, u;   ///< N+1 knots each
  std::vector<Eigen::VectorXd> u_mid;  ///< N (Hermite–Simpson midpoints), may be empty
  std::vector<Eigen::VectorXd> xdot;   ///< N+1 (f at the knots), may be empty

  int num_intervals() const { return x.empty() ? 0 : static_cast<int>(x.size()) - 1; }
  double duration() const { return x.empty() ? 0.0 : dt * static_cast<double>(x.size() - 1); }
  /// u(t) as described above; t is clamped to [0, duration()].
  /// @throws std::logic_error if the trajectory has no knots or its sizes disagree.
  Eigen::VectorXd input_at(double t) const;
  /// x(t): cubic Hermite on each interval when xdot is present, else linear; t clamped to
  /// [0, duration()].
  /// @throws std::logic_error if the trajectory has no knots or its sizes disagree.
  Eigen::VectorXd state_at(double t) const;
  /// Throws std::logic_error naming the first inconsistency (sizes, dt ≤ 0 with N > 0,
  /// a non-finite entry); `what` prefixes the message.
  void check(const std::string& what = "trajectory") const;
};

/// Names of the columns of a trajectory file.
struct TrajectoryNames {
  std::vector<std::string> states;  ///< nx, e.g. {"theta1", "theta1_dot", …}
  std::vector<std::string> inputs;  ///< nu, e.g. {"u0"}
};

/// JSON: {"format": "furuta-trajectory", "version": 1, "dt", "knots", "state_names",
/// "input_names", "t": [N+1], "x": [[nx]…N+1], "u": [[nu]…N+1], "u_mid": [[nu]…N] (or []),
/// "xdot": [[nx]…N+1] (or [])}; numbers written with 17 significant digits (round trip).
std::string trajectory_to_json(const Trajectory& trajectory, const TrajectoryNames& names);
/// CSV: header "t,<state names>,<input names>[,<input>_mid…][,<state>_dot…]", one row per
/// knot; the _mid columns hold u_mid[k] for the interval starting at knot k (empty in the
/// last row); the xdot columns are named "d_<state name>". 17 significant digits.
std::string trajectory_to_csv(const Trajectory& trajectory, const TrajectoryNames& names);
/// Reads either format back (JSON if the text starts with '{', else CSV); `names`, if given,
/// receives the column names. dt is taken from the "dt" field (JSON) or t[1] − t[0] (CSV);
/// the t column must then be uniform to 1e-9·dt.
/// @throws std::invalid_argument with the reason (missing column, ragged row, non-uniform t…).
Trajectory trajectory_from_text(const std::string& text, TrajectoryNames* names = nullptr);

/// File conveniences: the format from the extension (.json, else CSV).
/// @throws std::runtime_error if the file cannot be read or written.
void write_trajectory(const std::string& path, const Trajectory& trajectory,
                      const TrajectoryNames& names);
Trajectory read_trajectory(const std::string& path, TrajectoryNames* names = nullptr);

}  // namespace furuta
