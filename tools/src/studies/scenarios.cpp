// The thesis's studies (ch. 2) as scenarios; see scenarios.hpp.
#include "furuta/firmware/conventions.hpp"
#include "furuta/tools/studies/scenarios.hpp"

#include <cmath>
#include <sstream>
#include <stdexcept>

#include "furuta/runtime/control/controllability.hpp"
#include "furuta/runtime/control/linear_model.hpp"
#include "furuta/runtime/estimation/luenberger.hpp"
#include "furuta/runtime/control/place.hpp"
#include "scenario_setup.hpp"

namespace furuta {
namespace {

using namespace scenario;
using Eigen::MatrixXd;
using Eigen::VectorXd;

std::string fmt(double v) {
  std::ostringstream os;
  os << v;
  return os.str();
}

// Full-state feedback without saturation (the linear studies).
std::function<std::unique_ptr<Controller>(const Plant&)> full_state(const MatrixXd& K) {
  return [K](const Plant& plant) -> std::unique_ptr<Controller> {
    return std::make_unique<FullStateFeedbackController>(plant, StateFeedbackLaw(K, 0.0));
  };
}

// The linear studies: no torque limit, as the thesis's dlsim.
RunSpec linear_run(const std::string& label, const DynamicsModel& lm, const Setup& s,
                   const VectorXd& x0, double duration,
                   std::function<std::unique_ptr<Controller>(const Plant&)> controller) {
  RunSpec r{label, &lm, 0, 0, 0, s.x0(x0), s.duration(duration), upright_summary(s), 0.0,
            std::move(controller)};
  return r;
}

// Free response: no input, ideal sensors (thesis figs. 8–12). From the pendulum horizontal
// (single) or the last link displaced by 0.1 rad (double and more); phase planes.
ScenarioResult free_response(const Setup& s) {
  ScenarioResult r;
  VectorXd x0 = VectorXd::Zero(s.nx);
  if (s.nq == 2)
    x0[firmware::kLinkAngle] = M_PI / 2;
  else
    x0[2 * (s.nq - 1)] = 0.1;
  RunSpec run{"free", &s.model, 0, 0, 0, s.x0(x0), s.duration(20), upright_summary(s), {},
              [&s](const Plant&) { return std::make_unique<OpenLoopController>(s.nu); }};
  r.runs.push_back(simulate(s, run));
  r.plot = response_plot(s, "Free response of " + s.model.name(), r.runs, false);
  r.plot.panels.pop_back();  // no torque
  const std::vector<std::string> j = s.model.joint_names();
  for (int k = 0; k < s.nq; ++k)
    r.plot.panels.push_back({"Phase plane, " + j[k], j[k] + " [rad]", j[k] + "_dot [rad/s]", j[k],
                             {{j[k] + "_dot", j[k], "lines"}}});
  r.notes.push_back("The pendulum settles hanging down (theta = pi) and the arm at a small angle.");
  return r;
}

// The linear model about upright, open loop (thesis fig. 13): unstable.
ScenarioResult linear_open_loop(const Setup& s) {
  ScenarioResult r;
  const LinearModel lm(s.model, s.upright, VectorXd::Zero(s.nu));
  VectorXd x0 = VectorXd::Zero(s.nx);
  x0[s.nx - 1] = 0.1;
  RunSpec run = linear_run("open loop", lm, s, x0, 3, [&s](const Plant&) {
    return std::make_unique<OpenLoopController>(s.nu);
  });
  r.runs.push_back(simulate(s, run));
  r.plot = response_plot(s, "Linear model, open loop", r.runs, false);
  r.plot.panels.pop_back();
  double largest = 0;
  const Eigen::VectorXcd eig = eigenvalues(s.disc.Phi);
  for (int i = 0; i < eig.size(); ++i) largest = std::max(largest, std::abs(eig[i]));
  r.figures["open_loop_max_abs_eigenvalue"] = largest;
  return r;
}

// The linear model with discrete LQR on the true state (thesis fig. 14).
ScenarioResult lqr_linear(const Setup& s) {
  ScenarioResult r;
  const LinearModel lm(s.model, s.upright, VectorXd::Zero(s.nu));
  const LqrResult lqr = design_lqr(s, thesis_state_weights(s.nq, true), input_weight(s.nu, 1));
  record_gain(r, lqr);
  VectorXd x0 = VectorXd::Zero(s.nx);
  x0[s.nx - 1] = 0.1;
  RunSpec run = linear_run("LQR", lm, s, x0, 10, full_state(lqr.K));
  r.runs.push_back(simulate(s, run));
  r.plot = response_plot(s, "Linear model with LQR", r.runs, false);
  return r;
}

// LQR to a non-zero x_d (thesis §1.3.1, fig. 15): u = −K(x − x_d) + pinv(Γ)(I − Φ) x_d,
// from x0 = [π, 0, 0, 0.1, 0, −0.1] (double; the single drops the last link) to θ1 = π/4.
ScenarioResult lqr_tracking(const Setup& s) {
  ScenarioResult r;
  const LinearModel lm(s.model, s.upright, VectorXd::Zero(s.nu));
  const LqrResult lqr = design_lqr(s, thesis_state_weights(s.nq, true), input_weight(s.nu, 1));
  record_gain(r, lqr);
  VectorXd x0 = VectorXd::Zero(s.nx), xd = VectorXd::Zero(s.nx);
  x0[0] = M_PI;
  x0[3] = 0.1;
  if (s.nq >= 3) x0[5] = -0.1;
  xd[0] = M_PI / 4;
  RunSpec run = linear_run("tracking", lm, s, x0, 15,
                           [&s, lqr, xd](const Plant& plant) -> std::unique_ptr<Controller> {
                             return std::make_unique<FullStateFeedbackController>(
                                 plant, tracking_law(lqr.K, s.disc.Phi, s.disc.Gamma, xd, 0.0));
                           });
  run.summary.target = xd;
  r.runs.push_back(simulate(s, run));
  r.plot = response_plot(s, "Linear model, LQR to theta1 = pi/4", r.runs, false);
  return r;
}

// LQR with the predictive estimator (thesis §1.3.2, fig. 16): estimator poles six times
// faster than the closed loop's, z_e = z⁶ (s_e = 6 s; the thesis's 1 − 6(1 − z) is its
// first-order form near z = 1, and leaves the unit circle for fast poles); the estimate
// starts at zero.
ScenarioResult lqr_estimator(const Setup& s) {
  ScenarioResult r;
  const LinearModel lm(s.model, s.upright, VectorXd::Zero(s.nu));
  const LqrResult lqr = design_lqr(s, thesis_state_weights(s.nq, true), input_weight(s.nu, 1));
  record_gain(r, lqr);
  std::vector<std::complex<double>> poles;
  for (int i = 0; i < lqr.closed_loop_eigenvalues.size(); ++i)
    poles.push_back(std::pow(lqr.closed_loop_eigenvalues[i], 6));
  VectorXd x0 = VectorXd::Zero(s.nx);
  x0[s.nx - 1] = 1.0;
  const MatrixXd K = lqr.K;
  RunSpec run = linear_run(
      "LQR + predictive estimator", lm, s, x0, 10,
      [&s, K, poles](const Plant& plant) -> std::unique_ptr<Controller> {
        const MatrixXd D = plant.output_matrix();
        const MatrixXd Lp = observer_gain(s.disc.Phi, D, poles);
        return std::make_unique<EstimatorFeedbackController>(
            StateFeedbackLaw(K, 0.0),
            std::make_unique<LuenbergerEstimator>(s.disc.Phi, s.disc.Gamma, D, Lp,
                                                  VectorXd::Zero(s.nx)));
      });
  r.runs.push_back(simulate(s, run));
  r.plot = response_plot(s, "Linear model, LQR with a predictive estimator", r.runs, true);
  for (size_t i = 0; i < poles.size(); ++i) r.figures["estimator_pole_" + std::to_string(i) + "_re"] = poles[i].real();
  return r;
}

// Nonlinear plant, LQR on the EKF, ideal sensors as the thesis's fig. 17 (the filter then
// estimates the velocities exactly); --counts-per-rev or noise options make them real.
ScenarioResult lqr_nonlinear(const Setup& s) {
  ScenarioResult r;
  const LqrResult lqr = design_lqr(s, thesis_state_weights(s.nq, false), input_weight(s.nu, 1));
  record_gain(r, lqr);
  const double sv = s.options.sensor_noise.value_or(0), sw = s.options.actuator_noise.value_or(0);
  const long counts = s.options.counts_per_rev.value_or(0);
  RunSpec run{"LQR + EKF", &s.model, sv, sw, counts, s.x0(linear_region_state(s.nq)),
              s.duration(s.nq == 2 ? 5 : 10), upright_summary(s), {}, lqr_ekf(s, lqr.K, sv, sw)};
  r.runs.push_back(simulate(s, run));
  r.plot = response_plot(s, "Nonlinear " + s.model.name() + ", LQR with an EKF", r.runs, true);
  return r;
}

// Runs with Q2 = 1 and Q2 = 200 (thesis figs. 17–18, 28–31): less torque, slower.
ScenarioResult input_weight_runs(const Setup& s, double sv, double sw, long counts,
                                 const std::string& title, bool estimates) {
  ScenarioResult r;
  for (double q2 : {1.0, 200.0}) {
    const LqrResult lqr = design_lqr(s, thesis_state_weights(s.nq, false), input_weight(s.nu, q2));
    r.figures["K_norm_Q2_" + fmt(q2)] = lqr.K.norm();
    RunSpec run{"Q2 = " + fmt(q2), &s.model, sv, sw, counts, s.x0(linear_region_state(s.nq)),
                s.duration(15), upright_summary(s), {}, lqr_ekf(s, lqr.K, sv, sw)};
    r.runs.push_back(simulate(s, run));
  }
  r.plot = response_plot(s, title, r.runs, estimates);
  return r;
}

// Q2 = 1 against Q2 = 200, ideal sensors unless the options say otherwise.
ScenarioResult input_weight_study(const Setup& s) {
  return input_weight_runs(s, s.options.sensor_noise.value_or(0), s.options.actuator_noise.value_or(0),
                           s.options.counts_per_rev.value_or(0), "Input weight Q2 = 1 against 200", false);
}

// A sweep of one noise setting with the others at the given or thesis values.
ScenarioResult sweep(const Setup& s, const std::string& title, const std::string& what,
                     std::vector<double> values, double sv0, double sw0, long counts0) {
  ScenarioResult r;
  const LqrResult lqr = design_lqr(s, thesis_state_weights(s.nq, false), input_weight(s.nu, 1));
  record_gain(r, lqr);
  // An option for the swept setting replaces the sweep (one run with the given value).
  if (what == "sensor" && s.options.sensor_noise) values = {*s.options.sensor_noise};
  if (what == "actuator" && s.options.actuator_noise) values = {*s.options.actuator_noise};
  if (what == "counts" && s.options.counts_per_rev) values = {static_cast<double>(*s.options.counts_per_rev)};
  for (double v : values) {
    double sv = s.options.sensor_noise.value_or(sv0), sw = s.options.actuator_noise.value_or(sw0);
    long counts = s.options.counts_per_rev.value_or(counts0);
    std::string label;
    if (what == "sensor") sv = v, label = "sigma_v = " + fmt(v) + " rad";
    if (what == "actuator") sw = v, label = "sigma_w = " + fmt(v) + " N m";
    if (what == "counts") counts = static_cast<long>(v), label = fmt(v) + " counts/rev";
    RunSpec run{label, &s.model, sv, sw, counts, s.x0(linear_region_state(s.nq)), s.duration(10),
                upright_summary(s), {}, lqr_ekf(s, lqr.K, sv, sw)};
    r.runs.push_back(simulate(s, run));
  }
  r.plot = response_plot(s, title, r.runs, what == "sensor");
  return r;
}

// True against estimated velocity under noise (thesis fig. 27/31).
ScenarioResult velocity_estimate(const Setup& s) {
  ScenarioResult r;
  const LqrResult lqr = design_lqr(s, thesis_state_weights(s.nq, false), input_weight(s.nu, 1));
  record_gain(r, lqr);
  const double sv = s.options.sensor_noise.value_or(s.nq == 2 ? 0.01 : 0.001);
  const double sw = s.options.actuator_noise.value_or(s.nq == 2 ? 0.01 : 0.0001);
  const long counts = s.options.counts_per_rev.value_or(s.nq == 2 ? 512 : 1024);
  RunSpec run{"LQR + EKF", &s.model, sv, sw, counts, s.x0(linear_region_state(s.nq)), s.duration(10),
              upright_summary(s), {}, lqr_ekf(s, lqr.K, sv, sw)};
  r.runs.push_back(simulate(s, run));
  r.plot = response_plot(s, "True and estimated velocities", r.runs, true);
  return r;
}

// The nonlinear double with LQR + EKF: σ_v = 0.001 rad, σ_w = 0.0001 N m, 1024 counts,
// Q2 = 1 and 200 (thesis §2.3, figs. 28–31).
ScenarioResult double_lqr_ekf(const Setup& s) {
  return input_weight_runs(s, s.options.sensor_noise.value_or(0.001), s.options.actuator_noise.value_or(0.0001),
                           s.options.counts_per_rev.value_or(1024),
                           "Nonlinear " + s.model.name() + ", LQR + EKF, real sensors", true);
}

struct Entry {
  ScenarioInfo info;
  std::function<ScenarioResult(const Setup&)> run;
};

const std::vector<Entry>& entries() {
  static const std::vector<Entry> e = {
      {{"free", "free response, no input (thesis figs. 8-12): states and phase planes"}, free_response},
      {{"linear-open-loop", "linear model about upright, open loop: unstable (fig. 13)"}, linear_open_loop},
      {{"lqr-linear", "linear model, discrete LQR on the true state (fig. 14)"}, lqr_linear},
      {{"lqr-tracking", "linear model, LQR to x_d = [pi/4, 0, ...] from [pi, 0, 0, 0.1, ...] (fig. 15)"}, lqr_tracking},
      {{"lqr-estimator", "linear model, LQR with the predictive estimator, poles 6x faster (fig. 16)"}, lqr_estimator},
      {{"lqr", "nonlinear plant, LQR on an EKF, ideal sensors (fig. 17)"}, lqr_nonlinear},
      {{"input-weight", "nonlinear, LQR with Q2 = 1 against Q2 = 200, ideal sensors (figs. 17-18)"}, input_weight_study},
      {{"sensor-noise", "nonlinear, LQR + EKF, sensor noise sigma_v = 0.001 / 0.01 / 0.1 rad (figs. 19-21)"},
       [](const Setup& s) { return sweep(s, "Sensor noise", "sensor", {0.001, 0.01, 0.1}, 0, 0, s.spec_counts); }},
      {{"actuator-noise", "nonlinear, LQR + EKF, actuator disturbance sigma_w = 0.005 / 1.5 / 5 N m (figs. 22-23)"},
       [](const Setup& s) { return sweep(s, "Actuator disturbance", "actuator", {0.005, 1.5, 5.0}, 0, 0, s.spec_counts); }},
      {{"noise-combined", "nonlinear, real sensors and actuator: sigma_w = 0.01 with sigma_v = 0.001 / 0.1, 512 counts (fig. 24)"},
       [](const Setup& s) { return sweep(s, "Actuator 0.01 N m, sensor noise", "sensor", {0.001, 0.1}, 0, 0.01, 512); }},
      {{"quantization", "nonlinear, encoders of 256 / 512 / 1024 counts, sigma_v = sigma_w = 0.01 (figs. 25-26)"},
       [](const Setup& s) { return sweep(s, "Encoder quantisation", "counts", {256, 512, 1024}, 0.01, 0.01, 512); }},
      {{"velocity-estimate", "nonlinear, true against estimated velocity and the estimation error (fig. 27)"}, velocity_estimate},
      {{"swingup", "single: energy swing-up from hanging, the switch to LQR + EKF, ideal and 512-count "
                   "sensors with noise, and the thesis's law (figs. 33-35); two or more links: the planned "
                   "swing-up (as transition)"}, swing_up_scenario},
      {{"transition", "planned transition between equilibria (--from, --to: hanging, upright, down-up, ...): "
                      "collocation, time-varying LQR, the catch into LQR + EKF"},
       [](const Setup& s) {
         return planned_scenario(s, s.options.from.value_or("hanging"), s.options.to.value_or("upright"));
       }},
      {{"double-lqr-ekf", "nonlinear double: LQR + EKF, sigma_v = 0.001, sigma_w = 0.0001, 1024 counts, Q2 = 1 and 200 (figs. 28-31)"}, double_lqr_ekf},
  };
  return e;
}

}  // namespace

const std::vector<ScenarioInfo>& scenario_catalogue() {
  static const std::vector<ScenarioInfo> list = [] {
    std::vector<ScenarioInfo> l;
    for (const Entry& e : entries()) l.push_back(e.info);
    return l;
  }();
  return list;
}

double default_sample_period(const std::string& name, const DynamicsModel& model) {
  const bool planned = name == "transition" || (name == "swingup" && model.num_joints() > 2);
  return planned && model.num_joints() > 3 ? 0.005 : 0.01;
}

ScenarioResult run_scenario(const std::string& name, const DynamicsModel& model,
                            const PlantSpec& spec, const ScenarioOptions& options) {
  for (const Entry& e : entries()) {
    if (e.info.name != name) continue;
    const Setup s(model, spec, options);
    ScenarioResult r = e.run(s);
    r.name = name;
    r.description = e.info.description;
    // Say so when the design is near the edge of controllability (the thesis's double).
    double margin = 1;
    for (const PbhMode& m : pbh_controllability_in_best_units(s.disc.Phi, s.disc.Gamma)) margin = std::min(margin, m.scaled_margin);
    r.figures["min_pbh_margin_best_units"] = margin;
    if (margin < kNearlyUncontrollableMargin)
      r.notes.push_back("a mode about upright is nearly uncontrollable (PBH margin " + fmt(margin) + " in the best units" +
                        "): LQR gains are very large, the torque saturates and noise is amplified");
    return r;
  }
  std::string known;
  for (const Entry& e : entries()) known += (known.empty() ? "" : ", ") + e.info.name;
  throw std::invalid_argument("unknown scenario '" + name + "'; scenarios: " + known);
}

}  // namespace furuta
