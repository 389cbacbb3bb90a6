// A closed-loop simulation's record, one row per sample, its CSV form and summary metrics.
//
// Row k (t_k): the true state x(k) (nx), the controller's estimate x̂(k) (nx; NaN when the
// controller has none), the reading y(k) (ny), the commanded input u(k) and the applied
// τ(k) = sat(u + w) (nu each), the controller's mode and the model's energy E(x(k)). The
// state after the last sample is kept apart (final_time, final_state).
//
// CSV columns: t, the state names (e.g. theta1, theta1_dot, theta2, theta2_dot), the same
// with "_hat", "y_" + each measured joint's name, u and u_applied (u0, u1, …, u0_applied, …
// for several inputs), mode, energy, potential. Numbers with 12 significant digits, NaN as "nan".
#pragma once

#include <Eigen/Dense>

#include <limits>
#include <string>
#include <vector>

namespace furuta {

struct LogRow {
  double t = 0.0;
  Eigen::VectorXd x, x_hat, y, u, u_applied;
  int mode = 0;
  double energy = 0.0;     ///< E(x(k)) = T + U, J
  double potential = 0.0;  ///< U(x(k)), J
};

class SimulationLog {
 public:
  /// state_names: nx names (DynamicsModel::state_names()); output_names: ny names of the
  /// readings (e.g. "y_theta1"); nu inputs. @throws std::invalid_argument for nx odd or 0,
  /// or nu < 1.
  SimulationLog(std::vector<std::string> state_names, std::vector<std::string> output_names,
                int num_inputs);

  /// Appends a row; an empty x_hat is recorded as NaN. @throws std::invalid_argument when a
  /// size differs from the log's.
  void append(LogRow row);
  /// The state reached after the last row. @throws std::invalid_argument for a wrong size.
  void set_final(double t, const Eigen::VectorXd& x);
  /// Why the run ended before its duration (empty when it ran to the end).
  void set_stop_reason(std::string reason) { stop_reason_ = std::move(reason); }
  const std::string& stop_reason() const { return stop_reason_; }

  const std::vector<LogRow>& rows() const { return rows_; }
  std::size_t size() const { return rows_.size(); }
  int num_states() const { return static_cast<int>(state_names_.size()); }
  int num_outputs() const { return static_cast<int>(output_names_.size()); }
  int num_inputs() const { return nu_; }
  const std::vector<std::string>& state_names() const { return state_names_; }
  double final_time() const { return final_t_; }
  /// The final state (the last row's x when set_final was not called; empty for no rows).
  Eigen::VectorXd final_state() const;

  std::vector<std::string> csv_header() const;
  std::string csv() const;
  /// @throws std::runtime_error when the file cannot be written.
  void write_csv(const std::string& path) const;

 private:
  std::vector<std::string> state_names_, output_names_;
  int nu_;
  std::vector<LogRow> rows_;
  double final_t_ = std::numeric_limits<double>::quiet_NaN();
  Eigen::VectorXd final_x_;
  std::string stop_reason_;
};

/// The first t_k from which every later row (and the final state) has |x_i − target_i| ≤
/// band_i for all i; NaN when the final state is outside the band or the log is empty.
/// @throws std::invalid_argument for sizes other than nx.
double settling_time(const SimulationLog& log, const Eigen::VectorXd& target,
                     const Eigen::VectorXd& band);

/// max_k |u_i(k)| per input, of the commanded (applied = false) or applied input.
Eigen::VectorXd max_abs_input(const SimulationLog& log, bool applied = false);

/// √(mean_k (x_i − x̂_i)²) per state over the rows with t ≥ from_time that have an estimate;
/// NaN entries when there is none.
Eigen::VectorXd rms_estimation_error(const SimulationLog& log, double from_time = 0.0);

/// Wraps an angle to (−π, π].
double wrap_angle(double theta);

struct UprightCriteria {
  /// Joints that must stay upright; empty = every joint but the arm (1 … nq−1).
  std::vector<int> joints;
  double limit = 0.5;         ///< rad: |wrap(θ)| must never exceed this
  double final_window = 0.05; ///< rad: |wrap(θ)| at the end must be within this
};

/// True when every pendulum angle stayed within `limit` of upright (θ = 0) in every row and
/// ends within `final_window`. @throws std::invalid_argument for a joint outside the model.
bool stayed_up(const SimulationLog& log, const UprightCriteria& criteria = {});

struct SummaryOptions {
  Eigen::VectorXd target;  ///< settling target (empty = 0)
  Eigen::VectorXd band;    ///< settling band (empty = 0.02 on every state)
  double rms_from = 0.0;   ///< start of the RMS estimation-error window, s
  UprightCriteria upright;
};

struct SimulationSummary {
  double settling_time = 0.0;         ///< s, NaN when not settled
  Eigen::VectorXd max_abs_u;          ///< commanded, per input
  Eigen::VectorXd max_abs_u_applied;  ///< applied, per input
  Eigen::VectorXd rms_estimation_error;
  bool stayed_up = false;
  Eigen::VectorXd final_state;
  bool completed = true;    ///< ran for its whole duration
  std::string stop_reason;  ///< why not (SimulationLog::stop_reason)
};

SimulationSummary summarize(const SimulationLog& log, const SummaryOptions& options = {});

}  // namespace furuta
