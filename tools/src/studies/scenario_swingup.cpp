// The swing-up scenario (thesis §2.4, figs. 33–35): from hanging at rest, energy swing-up,
// the catch into LQR + EKF balance, held. Runs: the Åström–Furuta law with ideal sensors;
// the same with 512-count encoders and noise (σ_v = 0.001 rad, σ_w = 0.01 N·m); the
// thesis's torque law with ideal sensors. A sensor option (σ_v, σ_w, counts) replaces the
// setting of every run.
#include <algorithm>
#include <cmath>

#include "furuta/firmware/conventions.hpp"
#include "furuta/runtime/control/supervisor.hpp"
#include "scenario_setup.hpp"

namespace furuta::scenario {
namespace {

// Catch time, swings before it (reversals of the first pendulum link), held after it.
void swing_up_figures(ScenarioRun& run) {
  const std::vector<LogRow>& rows = run.log.rows();
  double catch_time = NAN;
  int reversals = 0, released = 0;
  double closest = M_PI;  // min |wrap θ2| before the catch

  bool caught = false;
  for (size_t k = 0; k < rows.size(); ++k) {
    const LogRow& r = rows[k];
    const bool balancing = r.mode == kModeCatch || r.mode == kModeBalance;
    if (!caught) {
      closest = std::min(closest, std::fabs(wrap_angle(r.x[firmware::kLinkAngle])));
      if (balancing) {
        caught = true;
        catch_time = r.t;
      } else if (k > 0 && rows[k - 1].x[firmware::kLinkRate] * r.x[firmware::kLinkRate] < 0) {
        ++reversals;
      }
    } else if (!balancing && rows[k - 1].mode != r.mode) {
      ++released;
    }
  }
  // Settled: from this sample on, the pendulum within 0.02 rad of upright (wrapped) and
  // slower than 0.2 rad/s (the arm balances wherever it was caught).
  auto inside = [](const Eigen::VectorXd& x) { return std::fabs(wrap_angle(x[firmware::kLinkAngle])) <= 0.02 &&
                                                       std::fabs(x[firmware::kLinkRate]) <= 0.2; };
  double settled = NAN;
  if (inside(run.log.final_state()))
    for (size_t k = rows.size(); k-- > 0 && inside(rows[k].x);) settled = rows[k].t;
  run.summary.settling_time = settled;
  const double final_angle = std::fabs(wrap_angle(run.log.final_state()[firmware::kLinkAngle]));
  const bool held = caught && released == 0 && final_angle < 0.05 && run.summary.completed;
  run.figures["catch_time"] = catch_time;
  run.figures["swings"] = reversals;
  run.figures["releases"] = released;
  run.figures["held"] = held ? 1 : 0;
  run.figures["closest_to_upright"] = closest;
  run.summary.stayed_up = held;
}

}  // namespace

std::function<std::unique_ptr<Controller>(const Plant&)> swing_up_controller(const Setup& s, const SwingUpConfig& law,
                                                                             const Eigen::MatrixXd& K, double sensor_noise,
                                                                             double actuator_noise,
                                                                             const Eigen::VectorXd& x_est0) {
  return [&s, law, K, sensor_noise, actuator_noise, x_est0](const Plant& plant) -> std::unique_ptr<Controller> {
    return std::make_unique<SwingUpSupervisor>(SwingUpLaw(s.model, law), K,
                                               make_ekf(s, plant, sensor_noise, actuator_noise, x_est0));
  };
}

ScenarioResult swing_up_scenario(const Setup& s) {
  if (s.nu != 1) throw std::invalid_argument("swingup: the swing-up drives one actuated joint");
  // Two or more links: no energy law generalises; the swing-up is planned.
  if (s.nq > 2) return planned_scenario(s, "hanging", "upright");
  if (!(s.torque_limit > 0)) throw std::invalid_argument("swingup: the spec needs a torque limit");
  ScenarioResult r;
  const LqrResult lqr = design_lqr(s, thesis_state_weights(s.nq, false), input_weight(s.nu, 1));
  record_gain(r, lqr);
  Eigen::VectorXd hanging = Eigen::VectorXd::Zero(s.nx);
  hanging[firmware::kLinkAngle] = M_PI;
  const Eigen::VectorXd x0 = s.x0(hanging);

  // The runs differ in the law and the sensors. A sensor setting the user gave
  // (options: σ_v, σ_w, counts) applies to every run; runs it makes identical are one.
  struct Case {
    std::string law_name;
    SwingUpConfig law;
    SensorSetting sensors;
  };
  const SensorSetting ideal = with_options(s.options, {}),
                      real = with_options(s.options, {0.001, 0.01, 512});
  std::vector<Case> cases{{"Astrom-Furuta", SwingUpConfig::astrom(s.torque_limit), ideal},
                          {"Astrom-Furuta", SwingUpConfig::astrom(s.torque_limit), real},
                          {"thesis law", SwingUpConfig::thesis(s.torque_limit), ideal}};
  if (ideal == real) cases.erase(cases.begin() + 1);
  const SummaryOptions summary = upright_summary(s);  // settling and "up" replaced below
  for (const Case& c : cases) {
    const SensorSetting& n = c.sensors;
    RunSpec run{c.law_name + ", " + sensor_label(n), &s.model, n.sensor_noise, n.actuator_noise, n.counts_per_rev,
                x0, s.duration(10), summary, {},
                swing_up_controller(s, c.law, lqr.K, n.sensor_noise, n.actuator_noise, x0)};
    ScenarioRun result = simulate(s, run);
    swing_up_figures(result);
    r.runs.push_back(std::move(result));
  }
  const SwingUpLaw law(s.model, SwingUpConfig::astrom(s.torque_limit));
  r.figures["target_energy"] = law.target_energy();
  r.figures["coupling_kappa"] = law.coupling();

  // Figures 33–35: angles, energy (total and potential), torque, mode.
  const std::vector<std::string> j = s.model.joint_names();
  PlotSpec& p = r.plot;
  p.title = "Swing-up of " + s.model.name() + " and the switch to LQR";
  p.columns = 2;
  auto per_run = [&](const std::string& column, const std::string& suffix = "") {
    std::vector<PlotSeries> v;
    for (size_t i = 0; i < r.runs.size(); ++i) v.push_back({column, r.runs[i].label + suffix, "lines", static_cast<int>(i)});
    return v;
  };
  p.panels.push_back({"Arm angle", "t [s]", "rad", "t", per_run(j[0])});
  p.panels.push_back({"Pendulum angle (upright at multiples of 2 pi)", "t [s]", "rad", "t", per_run(j[1])});
  PlotPanel energy{"Energy, ideal sensors (Astrom-Furuta)", "t [s]", "J", "t",
                   {{"energy", "total E", "lines", 0}, {"potential", "potential U", "lines", 0}}};
  p.panels.push_back(energy);
  p.panels.push_back({"Motor torque", "t [s]", "N m", "t", per_run("u_applied")});
  p.panels.push_back({"Mode (2 swing-up, 3 catch, 4 balance)", "t [s]", "", "t", per_run("mode")});
  p.panels.push_back({"Phase plane, " + j[1] + " (upright at a multiple of 2 pi)", j[1] + " [rad]",
                      j[1] + "_dot [rad/s]", j[1], {{j[1] + "_dot", r.runs[0].label, "lines", 0}}});
  for (const ScenarioRun& run : r.runs)
    if (std::isnan(run.figures.at("catch_time")))
      r.notes.push_back(run.label + ": never caught; closest to upright " +
                        std::to_string(run.figures.at("closest_to_upright")) +
                        " rad. The thesis's torque law regulates the total energy, so the arm's kinetic "
                        "energy counts towards E_d and the pendulum stops short; the Astrom-Furuta law "
                        "pumps the pendulum's own energy through the arm's acceleration");
  return r;
}

}  // namespace furuta::scenario
