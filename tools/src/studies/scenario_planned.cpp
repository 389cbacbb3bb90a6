// The swing-up of two or more links, and the transitions between equilibria, by a planned
// trajectory: direct collocation (furuta/runtime/planning/collocation.hpp) from one
// equilibrium to another within 70 % of the torque limit (the rest is the feedback's), the
// plan resampled at the controller's period T (x_k = x(kT), u_k = u(kT + T/2), the average of
// the planned input over the sample to second order), time-varying LQR along it with the
// target's DARE as terminal cost (tvlqr.hpp), and the TrajectorySupervisor: track, catch,
// balance, on an EKF from the known start. Runs: ideal sensors; 1024-count encoders with
// σ_v = 0.001 rad, σ_w = 0.01 N·m (or the options').
#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "furuta/firmware/conventions.hpp"
#include "furuta/runtime/control/tvlqr.hpp"
#include "furuta/runtime/control/trajectory_supervisor.hpp"
#include "furuta/runtime/planning/collocation.hpp"
#include "scenario_setup.hpp"

namespace furuta::scenario {
namespace {

// The share of the torque limit the plan may use; the rest is the feedback's.
constexpr double kPlanTorqueShare = 0.7;

using Eigen::MatrixXd;
using Eigen::VectorXd;

// The tracking design, measured on the thesis's double and triple (b = 0.001 on the passive
// joints) with 1024-count encoders, σ_v = 0.001 rad, σ_w = 0.01 N·m, 8 seeds each, nominal and
// with every mass and length of the plant 5 % above and below the model's
// (tests/tools/swingup/planned_robustness_test.cpp):
//   double (two pendulum links): Q = 10 on the angles, 1 on the rates, R = 1; a 3 s plan; the
//     EKF with acceleration noise q = 1 rad²/s³ (it follows the plant's velocities when the
//     model is wrong): 8/8 in each case at T = 0.01 s. The same with Q = 100 and q = 0 (or a
//     2 s plan) holds every nominal seed and none of the ±5 % ones; with the true state in
//     place of the estimate the 3 s plan holds ±5 % for every seed, the 2 s plan for none.
//   three or more links: Q = 100 on the angles, q = 0 (q = 0.1 loses every nominal seed).
struct TrackingDesign {
  double angle_weight, acceleration_noise;
};
TrackingDesign tracking_design(int nq) { return nq <= 3 ? TrackingDesign{10.0, 1.0} : TrackingDesign{100.0, 0.0}; }

MatrixXd tracking_weights(int nx, double angle_weight) {
  VectorXd q(nx);
  for (int i = 0; i < nx; ++i) q[i] = i % 2 == 0 ? angle_weight : 1.0;
  return q.asDiagonal();
}

// Catch time, whether held to the end (caught, never released, within 0.05 rad of the
// target), and the time held after the catch.
void planned_figures(ScenarioRun& run, const VectorXd& target) {
  const std::vector<LogRow>& rows = run.log.rows();
  double catch_time = NAN;
  bool released = false;
  for (const LogRow& r : rows) {
    if (std::isnan(catch_time) && (r.mode == kModeCatch || r.mode == kModeBalance)) catch_time = r.t;
    released = released || r.mode == kModeReleased;
  }
  const VectorXd& xf = run.log.final_state();
  const double error = firmware::pendulum_error(xf.data(), target.data(), static_cast<int>(xf.size()));
  const bool held = !std::isnan(catch_time) && !released && error < 0.05 && run.summary.completed;
  run.figures["catch_time"] = catch_time;
  run.figures["held"] = held ? 1 : 0;
  run.figures["held_for"] = held ? run.log.final_time() - catch_time : 0.0;
  run.figures["final_error"] = error;
  run.summary.stayed_up = held;
}

}  // namespace

namespace {

// The plan from `from` to `to` of `duration` (a first guess when `retry`: a plan that does not
// converge within the torque available is tried again longer, a swing-up within less torque
// taking more swings) and its tracking design at the sample period.
PlannedSwingUp design(const Setup& s, const VectorXd& from, const VectorXd& to, const std::string& names,
                      double duration, bool retry) {
  PlannedSwingUp p;
  p.from = from;
  p.to = to;
  PlanOptions po;
  po.torque_limit = kPlanTorqueShare * s.torque_limit;
  po.zero_final_input = true;  // the target's LQR takes over with no jump in the command
  po.intervals = s.nq <= 3 ? 100 : 140;
  for (const double stretch : {1.0, 1.25, 1.5, 2.0}) {
    po.duration = duration * stretch;
    p.plan = plan_trajectory(s.model, p.from, p.to, po);
    if (p.plan.converged || !retry) break;
  }
  if (!p.plan.converged)
    throw std::runtime_error("no trajectory " + names + " (" + p.plan.status + "): " + p.plan.diagnosis);
  // The plan at the controller's period.
  const double T = s.options.dt;
  const Trajectory& traj = p.plan.trajectory;
  const long N = std::max(1L, std::lround(traj.duration() / T));
  std::vector<VectorXd> x, u;
  for (long k = 0; k <= N; ++k) x.push_back(traj.state_at(double(k) * T));
  for (long k = 0; k < N; ++k) u.push_back(traj.input_at((double(k) + 0.5) * T));
  // The LQR at the target (u = 0 there), then the time-varying gains along the plan.
  const Linearization lin = linearize(s.model, p.to, VectorXd::Zero(s.nu));
  const Discretization d = c2d(lin.F, lin.G, T);
  const TrackingDesign td = tracking_design(s.nq);
  p.acceleration_noise = td.acceleration_noise;
  const MatrixXd Q = tracking_weights(s.nx, td.angle_weight), R = input_weight(s.nu, 1.0);
  p.target_lqr = dlqr(d.Phi, d.Gamma, Q, R);
  const TvlqrResult tv = tvlqr(s.model, x, u, T, Q, R, p.target_lqr.S);
  p.tables.sample_period = T;
  for (long k = 0; k < N; ++k) {
    p.tables.x_ref.push_back(x[static_cast<std::size_t>(k)]);
    p.tables.u_ref.push_back(u[static_cast<std::size_t>(k)][0]);
    p.tables.K.push_back(tv.K[static_cast<std::size_t>(k)]);
  }
  return p;
}

// One closed-loop run of the plan p: from p.from, for `duration` s, on `plant_model`.
ScenarioRun planned_run(const Setup& s, const PlannedSwingUp& p, const SensorSetting& c, std::uint64_t seed,
                        const DynamicsModel& plant_model, double duration, const std::string& label) {
  RunSpec run{label, &plant_model, c.sensor_noise, c.actuator_noise, c.counts_per_rev, s.x0(p.from), duration,
              upright_summary(s), {}, planned_controller(s, p, c.sensor_noise, c.actuator_noise)};
  ScenarioRun result = simulate(s, run, seed);
  planned_figures(result, p.to);
  return result;
}

// The screen of a plan: runs on the controller's own model through the reference sensors
// (1024 counts, σ_v = 0.001 rad, σ_w = 0.01 N·m), seeds of its own (not the user's), each
// held to the end of plan + 3 s.
constexpr int kScreenRuns = 3;
constexpr std::uint64_t kScreenSeed = 1000003;
int screen(const Setup& s, const PlannedSwingUp& p) {
  const SensorSetting reference{0.001, 0.01, 1024};
  int held = 0;
  for (int i = 0; i < kScreenRuns; ++i)
    held += planned_run(s, p, reference, kScreenSeed + static_cast<std::uint64_t>(i), s.model,
                        p.plan.trajectory.duration() + 3.0, "screen")
                .figures.at("held") == 1;
  return held;
}

}  // namespace

std::function<std::unique_ptr<Controller>(const Plant&)> planned_controller(const Setup& s, const PlannedSwingUp& p,
                                                                            double sensor_noise, double actuator_noise) {
  return [&s, &p, sensor_noise, actuator_noise](const Plant& plant) -> std::unique_ptr<Controller> {
    return std::make_unique<TrajectorySupervisor>(
        p.tables, p.to, p.target_lqr.K, make_ekf(s, plant, sensor_noise, actuator_noise, p.from, p.acceleration_noise),
        s.torque_limit);
  };
}

PlannedSwingUp plan_swing_up(const Setup& s, const std::string& from, const std::string& to) {
  if (!(s.torque_limit > 0)) throw std::invalid_argument("the planned swing-up needs a torque limit in the spec");
  const VectorXd x_from = planning_equilibrium(s.model, from), x_to = planning_equilibrium(s.model, to);
  const std::string names = "from " + from + " to " + to;
  if (s.options.plan_duration) return design(s, x_from, x_to, names, *s.options.plan_duration, false);
  // Durations tried in order until a plan's tracking passes the screen; else the one that held
  // most screen runs (the first of them). Measured through the reference sensors: on the
  // double's 12 transitions (4 seeds each) 3 s holds 46 of 48 runs, 4 s 44, 2 s 45, the misses
  // in different transitions; the triple's swing-up holds 6 of 8 seeds with 3 s, 8 with 4 s
  // (its 2 s plan takes IPOPT over a minute).
  PlannedSwingUp best;
  int best_held = -1;
  std::string failures;
  for (const double duration : {3.0, 4.0, 2.0}) {
    PlannedSwingUp p;
    try {
      p = design(s, x_from, x_to, names, duration, true);
    } catch (const std::runtime_error& e) {
      failures += std::string(failures.empty() ? "" : "; ") + e.what();
      continue;
    }
    const int held = screen(s, p);
    p.screen_held = held;
    if (held > best_held) best = std::move(p), best_held = held;
    if (held == kScreenRuns) break;
  }
  if (best_held < 0) throw std::runtime_error(failures);
  return best;
}

ScenarioResult planned_scenario(const Setup& s, const std::string& from, const std::string& to) {
  if (s.nu != 1) throw std::invalid_argument("the planned swing-up drives one actuated joint");
  const PlannedSwingUp p = plan_swing_up(s, from, to);
  ScenarioResult r;
  r.figures["plan_iterations"] = p.plan.iterations;
  r.figures["plan_seconds"] = p.plan.solve_seconds;
  r.figures["plan_max_defect_relative"] = p.plan.max_defect_relative;
  r.figures["plan_max_abs_u"] = p.plan.max_abs_u;
  r.figures["plan_duration"] = p.plan.trajectory.duration();
  record_gain(r, p.target_lqr);
  r.figures["plan_screen_held"] = p.screen_held;
  std::vector<SensorSetting> cases{with_options(s.options, {}), with_options(s.options, {0.001, 0.01, 1024})};
  if (cases[0] == cases[1]) cases.pop_back();
  const double duration = s.duration(p.plan.trajectory.duration() + 6.0);
  const ScenarioOptions& o = s.options;
  if (o.seeds < 1) throw std::invalid_argument("seeds must be at least 1");
  for (const SensorSetting& c : cases)
    for (int i = 0; i < o.seeds; ++i) {
      const std::uint64_t seed = o.seed + static_cast<std::uint64_t>(i);
      r.runs.push_back(planned_run(s, p, c, seed, o.plant_model ? *o.plant_model : s.model, duration,
                                   sensor_label(c) + (o.seeds > 1 ? ", seed " + std::to_string(seed) : "")));
    }
  const std::vector<std::string> j = s.model.joint_names();
  PlotSpec& plot = r.plot;
  plot.title = "Planned " + from + " to " + to + " of " + s.model.name() + ": tracking and the catch";
  plot.columns = 2;
  auto per_run = [&](const std::string& column) {
    std::vector<PlotSeries> v;
    for (size_t i = 0; i < r.runs.size(); ++i) v.push_back({column, r.runs[i].label, "lines", static_cast<int>(i)});
    return v;
  };
  plot.panels.push_back({"Arm angle", "t [s]", "rad", "t", per_run(j[0])});
  PlotPanel links{"Pendulum joint angles, " + r.runs.back().label, "t [s]", "rad", "t", {}};
  for (int k = 1; k < s.nq; ++k) links.series.push_back({j[static_cast<std::size_t>(k)], j[static_cast<std::size_t>(k)], "lines",
                                                         static_cast<int>(r.runs.size() - 1)});
  plot.panels.push_back(links);
  plot.panels.push_back({"Motor torque", "t [s]", "N m", "t", per_run("u_applied")});
  plot.panels.push_back({"Mode (2 track, 3 catch, 4 balance, 5 off)", "t [s]", "", "t", per_run("mode")});
  for (const ScenarioRun& run : r.runs)
    if (run.figures.at("held") == 0)
      r.notes.push_back(run.label + ": not held (catch time " + std::to_string(run.figures.at("catch_time")) +
                        " s, final error " + std::to_string(run.figures.at("final_error")) + " rad)");
  return r;
}

}  // namespace furuta::scenario
