// Building blocks shared by the scenarios (private to the runtime): the linear design about
// upright, the thesis's weights and initial states, estimators, one simulated run, plots.
#pragma once

#include <functional>
#include <memory>

#include "furuta/runtime/control/c2d.hpp"
#include "furuta/runtime/simulation/closed_loop.hpp"
#include "furuta/runtime/control/controllers.hpp"
#include "furuta/runtime/control/linearize.hpp"
#include "furuta/runtime/control/lqr.hpp"
#include "furuta/runtime/control/swingup.hpp"
#include "furuta/runtime/control/trajectory_supervisor.hpp"
#include "furuta/runtime/planning/collocation.hpp"
#include "furuta/runtime/simulation/plant.hpp"
#include "furuta/tools/studies/scenarios.hpp"
#include "furuta/tools/studies/thesis_defaults.hpp"

namespace furuta::scenario {

struct Setup {
  Setup(const DynamicsModel& m, const PlantSpec& s, const ScenarioOptions& o);

  const DynamicsModel& model;
  PlantSpec spec;
  ScenarioOptions options;
  int nq, nx, nu;
  Eigen::VectorXd upright;  ///< x = 0
  Linearization lin;        ///< about upright, u = 0
  Discretization disc;      ///< ZOH with options.dt
  double torque_limit;      ///< from the spec (0 = none)
  long spec_counts;         ///< encoder counts of the spec's first sensor (0 = ideal)

  double duration(double fallback) const { return options.duration.value_or(fallback); }
  Eigen::VectorXd x0(const Eigen::VectorXd& fallback) const;
};

Eigen::MatrixXd input_weight(int nu, double r);

/// Pendulum angle displaced inside the linear region: 0.1 rad (single), 0.02 (double),
/// 0.01 (more links) on the first pendulum link.
Eigen::VectorXd linear_region_state(int nq);

LqrResult design_lqr(const Setup& s, const Eigen::MatrixXd& Q, const Eigen::MatrixXd& R);

/// The sensors of a run: σ_v (rad), σ_w (N·m), encoder counts (0 = ideal).
struct SensorSetting {
  double sensor_noise = 0, actuator_noise = 0;
  long counts_per_rev = 0;
  bool operator==(const SensorSetting& o) const {
    return sensor_noise == o.sensor_noise && actuator_noise == o.actuator_noise && counts_per_rev == o.counts_per_rev;
  }
};
/// `fallback` with each value the user gave (options: σ_v, σ_w, counts) in its place: an option
/// applies to every run of a scenario.
SensorSetting with_options(const ScenarioOptions& o, const SensorSetting& fallback);
/// "ideal sensors", or "512 counts, sigma_v = 0.001 rad, sigma_w = 0.01 N m" ("ideal
/// encoders, …" without quantisation).
std::string sensor_label(const SensorSetting& s);

/// What one run is made of.
struct RunSpec {
  std::string label;
  const DynamicsModel* plant_model = nullptr;  ///< nonlinear model, or a LinearModel
  double sensor_noise = 0, actuator_noise = 0;
  long counts_per_rev = 0;
  Eigen::VectorXd x0;
  double duration = 5;
  SummaryOptions summary;
  /// Torque limit of the plant, N·m: the spec's unless set (0 = none, as the thesis's linear
  /// studies, which ran MATLAB's dlsim without saturation).
  std::optional<double> torque_limit;
  /// Builds the controller for the plant (which it may read, e.g. the true state).
  std::function<std::unique_ptr<Controller>(const Plant&)> controller;
};

/// One run; the noise generators' seed is `seed`, the options' unless given.
ScenarioRun simulate(const Setup& s, const RunSpec& r, std::optional<std::uint64_t> seed = {});

/// EKF on the nonlinear model for a plant's sensors: W = max(σ_w², 10⁻⁶), V = σ_v² + Δ²/12,
/// the acceleration noise q (EkfOptions; 0 = none), started at x̂ = x_est0 with P0 = 10⁻² I.
std::unique_ptr<StateEstimator> make_ekf(const Setup& s, const Plant& plant, double sensor_noise,
                                         double actuator_noise, const Eigen::VectorXd& x_est0,
                                         double acceleration_noise = 0);

/// LQR on the EKF's estimate, torque limited by the spec.
std::function<std::unique_ptr<Controller>(const Plant&)> lqr_ekf(const Setup& s,
                                                                 const Eigen::MatrixXd& K,
                                                                 double sensor_noise,
                                                                 double actuator_noise);

/// The single pendulum's swing-up (thesis §2.4): the Åström–Furuta law within the spec's
/// torque limit, the switch to the LQR gain K, on the EKF started at x_est0.
std::function<std::unique_ptr<Controller>(const Plant&)> swing_up_controller(const Setup& s, const SwingUpConfig& law,
                                                                             const Eigen::MatrixXd& K, double sensor_noise,
                                                                             double actuator_noise,
                                                                             const Eigen::VectorXd& x_est0);

/// Summary criteria for regulation about upright: settled within 0.02 rad on the angles and
/// 0.2 rad/s on the velocities; stayed up = the pendulum links never beyond 0.5 rad.
SummaryOptions upright_summary(const Setup& s);

/// The usual figure: arm angle, pendulum angles, velocities, torque (one series per run
/// where runs are compared); with `estimates`, estimated velocities and the error.
PlotSpec response_plot(const Setup& s, const std::string& title, const std::vector<ScenarioRun>& runs,
                       bool estimates);

/// Swing-up from hanging at rest to balance (thesis §2.4): scenario_swingup.cpp.
ScenarioResult swing_up_scenario(const Setup& s);

/// A planned transition: the equilibria, the plan, the target's LQR and the tracking tables
/// at the sample period (scenario_planned.cpp).
struct PlannedSwingUp {
  Eigen::VectorXd from, to;
  PlanResult plan;
  LqrResult target_lqr;
  TrackingTables tables;
  /// The EKF's acceleration noise q (rad²/s³, EkfOptions) the tracking is designed with.
  double acceleration_noise = 0;
  /// Runs of the screen (plan_swing_up) that held the target; −1 when the duration was given.
  int screen_held = -1;
};
/// Plans from `from` to `to` (planning_equilibrium names) within 70 % of the torque limit and
/// designs the tracking. Unless the options give the plan's duration, plans of 3, 4 and 2 s
/// are tried in turn until one passes a screen: 3 closed-loop runs on the model through
/// 1024-count encoders with σ_v = 0.001 rad, σ_w = 0.01 N·m (seeds of the screen's own), each
/// caught and held; failing that, the plan that held most runs. @throws std::invalid_argument (no torque limit, bad names),
/// std::runtime_error (no plan found, with IPOPT's diagnosis).
PlannedSwingUp plan_swing_up(const Setup& s, const std::string& from, const std::string& to);
/// The planned controller of `p` (TrajectorySupervisor: track, catch, balance, released) on the
/// EKF from p.from with p's acceleration noise, torque limited by the spec. `p` must outlive it.
std::function<std::unique_ptr<Controller>(const Plant&)> planned_controller(const Setup& s, const PlannedSwingUp& p,
                                                                            double sensor_noise, double actuator_noise);
/// The planned swing-up (or transition) scenario: runs with ideal and real sensors.
ScenarioResult planned_scenario(const Setup& s, const std::string& from, const std::string& to);

/// Copies the gain's entries into figures as K_0, K_1, … and its closed-loop poles' largest
/// modulus.
void record_gain(ScenarioResult& r, const LqrResult& lqr);

}  // namespace furuta::scenario
