// Swing-up: the energies against the single pendulum's closed form, the pumping direction
// against the model's own energy rate, the supervisor's switching with hysteresis, and the
// swingup scenario's outcome across seeds.
#include "furuta/runtime/control/swingup.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "furuta/modeler/spec.hpp"
#include "furuta/tools/plant_from_spec.hpp"
#include "furuta/runtime/model/generated_model.hpp"
#include "furuta/tools/studies/scenarios.hpp"
#include "furuta/runtime/control/supervisor.hpp"
#include "furuta_double.hpp"
#include "furuta_single.hpp"

namespace furuta {
namespace {

using Eigen::VectorXd;

const GeneratedModel<furuta_single::Model>& model() {
  static const GeneratedModel<furuta_single::Model> m;
  return m;
}

PlantSpec plant_spec() {
  return to_plant_spec(load_spec(std::string(FURUTA_SOURCE_DIR) + "/examples/furuta_single.yaml"));
}

VectorXd state(double th1, double w1, double th2, double w2) {
  return (VectorXd(4) << th1, w1, th2, w2).finished();
}

TEST(SwingUpLaw, EnergiesMatchTheClosedForm) {
  // Thesis parameters: m2 = 0.1 kg, l1 = 0.3 m, g = 9.81, J2 = I2 + m2 l1² = 0.012 kg m²,
  // κ = −m2 a0 l1 (H12 = −m2 a0 l1 cos θ2, a0 = 0.3 m).
  const SwingUpLaw law(model(), SwingUpConfig::astrom());
  const double mgl = 0.1 * 9.81 * 0.3, J2 = 0.1 * 0.6 * 0.6 / 12 + 0.1 * 0.09;
  EXPECT_NEAR(law.target_energy(), mgl, 1e-12);
  EXPECT_NEAR(law.coupling(), -0.1 * 0.3 * 0.3, 1e-12);
  EXPECT_NEAR(law.energy(state(0, 0, M_PI, 0)), -mgl, 1e-12);
  EXPECT_NEAR(law.energy(state(0.7, 0, 0, 0)), mgl, 1e-12);
  // The pendulum energy leaves out the arm's motion; the total energy does not.
  const VectorXd x = state(0.2, 3.0, 2.0, 1.5);
  EXPECT_NEAR(law.pendulum_energy(x), 0.5 * J2 * 1.5 * 1.5 + mgl * std::cos(2.0), 1e-12);
  EXPECT_GT(law.energy(x), law.pendulum_energy(x));
}

// d/dt E_p along the model's own dynamics under the law's torque, by a central difference
// of E_p over a short integration.
double pendulum_energy_rate(const SwingUpLaw& law, const VectorXd& x) {
  const double h = 1e-5;
  const VectorXd u = VectorXd::Constant(1, law(x));
  auto rk4 = [&](double dt) {
    VectorXd k1 = model().f(x, u), k2 = model().f(x + dt / 2 * k1, u), k3 = model().f(x + dt / 2 * k2, u),
             k4 = model().f(x + dt * k3, u);
    return VectorXd(x + dt / 6 * (k1 + 2 * k2 + 2 * k3 + k4));
  };
  return (law.pendulum_energy(rk4(h)) - law.pendulum_energy(rk4(-h))) / (2 * h);
}

TEST(SwingUpLaw, PumpsEnergyInBelowTheTargetAndOutAbove) {
  const SwingUpLaw law(model(), SwingUpConfig::astrom());
  int checked = 0;
  for (double th2 : {2.0, 2.6, 3.5, 4.2})
    for (double w2 : {-4.0, -1.0, 1.0, 4.0}) {
      const VectorXd x = state(0, 0, th2, w2);
      const double e = law.pendulum_energy(x) - law.target_energy();
      const double rate = pendulum_energy_rate(law, x);
      EXPECT_LT(e * rate, 0) << "theta2 " << th2 << ", theta2_dot " << w2 << ": E - E_d " << e
                             << ", dE_p/dt " << rate;
      ++checked;
    }
  EXPECT_EQ(checked, 16);
}

TEST(SwingUpLaw, ThesisLawAsPrinted) {
  const SwingUpLaw law(model(), SwingUpConfig::thesis());
  // Hanging, just moving: U1 = −k sgn(cos θ2 θ̇2)(E_d − E)/E_d with E ≈ −E_d, |U1| ≈ 2k.
  const VectorXd x = state(0, 0, M_PI, 1e-3);
  EXPECT_NEAR(std::fabs(law(x)), 1.6, 1e-3);
  // The end-of-travel term dominates beyond |θ1| > π/2 and the command saturates at 5 N m.
  const double u1 = law(x);
  for (double th1 : {1.9, -1.9, 1.2})
    EXPECT_NEAR(law(state(th1, 0, M_PI, 1e-3)),
                std::clamp(u1 - (std::fabs(th1) > M_PI / 2 ? 2 * 5.0 * th1 / M_PI : 0.0), -5.0, 5.0), 1e-12)
        << th1;
}

TEST(SwingUpLaw, RejectsWhatItCannotUse) {
  SwingUpConfig c = SwingUpConfig::astrom();
  c.torque_limit = 0;
  try {
    SwingUpLaw(model(), c);
    ADD_FAILURE() << "no error for a zero torque limit";
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(), "swing-up: the torque limit must be positive and finite");
  }
  c = SwingUpConfig::astrom();
  c.gain = -1;
  EXPECT_THROW(SwingUpLaw(model(), c), std::invalid_argument);
}

// An estimator that reports the reading as the state (the test feeds full states).
class Passthrough final : public StateEstimator {
 public:
  Passthrough() : StateEstimator(4, 4, 1) {}
  std::string name() const override { return "passthrough"; }
  const VectorXd& estimate() const override { return x_; }
  const VectorXd& prediction() const override { return x_; }

 private:
  const VectorXd& do_correct(const Eigen::VectorXd& y) override { return x_ = y; }
  void do_predict(const VectorXd&) override {}
  VectorXd x_ = VectorXd::Zero(4);
};

TEST(SwingUpSupervisor, SwitchesWithHysteresis) {
  const Eigen::MatrixXd K = (Eigen::MatrixXd(1, 4) << -1, -1, 10, 1).finished();
  SwingUpSupervisor sup(SwingUpLaw(model(), SwingUpConfig::astrom()), K, std::make_unique<Passthrough>(),
                        SupervisorConfig{0.1, 0.5, 0.3, 0.05});
  double t = 0;
  auto step = [&](const VectorXd& x) { return sup.update(t += 0.01, x); };
  EXPECT_EQ(step(state(0, 0, 0.5, 0.2)).mode, kModeSwingUp);  // outside the catch region
  EXPECT_EQ(step(state(0, 0, 0.05, 0.8)).mode, kModeSwingUp);  // inside, too fast
  EXPECT_EQ(step(state(0.3, 0, 0.05, 0.2)).mode, kModeCatch);  // caught
  for (int k = 0; k < 5; ++k) step(state(0.3, 0, 0.05, 0.2));
  ControlOutput out = step(state(0.3, 0, 0.2, 0.2));  // between catch and release: held
  EXPECT_EQ(out.mode, kModeBalance);
  // Balance about the arm angle of the catch: u = −K (x − [0.3, 0, 0, 0]).
  EXPECT_NEAR(out.u[0], -(10 * 0.2 + 0.2), 1e-12);
  EXPECT_EQ(step(state(0.3, 0, 0.35, 0.2)).mode, kModeSwingUp);  // released
  EXPECT_EQ(step(state(0.3, 0, 0.2, 0.2)).mode, kModeSwingUp);   // not back before the catch region
}

TEST(SwingUpSupervisor, RejectsWhatItCannotUse) {
  const SwingUpLaw law(model(), SwingUpConfig::astrom());
  const Eigen::MatrixXd K = Eigen::MatrixXd::Zero(1, 4);
  auto message = [&](Eigen::MatrixXd gain, std::unique_ptr<StateEstimator> est, SupervisorConfig c) {
    try {
      SwingUpSupervisor(law, std::move(gain), std::move(est), c);
    } catch (const std::invalid_argument& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_EQ(message(K, nullptr, {}), "supervisor: no estimator");
  EXPECT_EQ(message(Eigen::MatrixXd::Zero(1, 3), std::make_unique<Passthrough>(), {}), "supervisor: K must be 1x4");
  EXPECT_NE(message(K, std::make_unique<Passthrough>(), SupervisorConfig{0.3, 0.5, 0.2, 0.1}).find("release angle > catch angle"),
            std::string::npos);
}

TEST(SwingUpScenario, TwoOrMoreLinksArePlannedNotEnergyPumped) {
  // The double's swingup is the planned one (planned_swingup_test.cpp has its outcomes): its
  // figures are the plan's, and no energy-law figure (swings) appears.
  furuta_double::Parameters p;
  p.b2 = p.b3 = 0.001;  // bearings of lower friction: planned in about a second
  const GeneratedModel<furuta_double::Model> double_model(p);
  const PlantSpec spec =
      to_plant_spec(load_spec(std::string(FURUTA_SOURCE_DIR) + "/examples/furuta_double.yaml"));
  ScenarioOptions o;
  o.duration = 2.5;
  o.integrator = PlantIntegrator::kExplicitRk;
  o.sensor_noise = 0;
  o.actuator_noise = 0;
  o.counts_per_rev = 0;
  const ScenarioResult r = run_scenario("swingup", double_model, spec, o);
  EXPECT_TRUE(r.figures.count("plan_iterations"));
  EXPECT_LE(r.figures.at("plan_max_defect_relative"), 1e-8);
  ASSERT_EQ(r.runs.size(), 1u);
  EXPECT_FALSE(r.runs[0].figures.count("swings"));
  EXPECT_TRUE(r.runs[0].figures.count("catch_time"));
}

TEST(SwingUpScenario, CaughtWithinTenSecondsAndHeldAcrossSeeds) {
  const PlantSpec spec = plant_spec();
  for (std::uint64_t seed : {1, 2, 3}) {
    ScenarioOptions o;
    o.seed = seed;
    const ScenarioResult r = run_scenario("swingup", model(), spec, o);
    ASSERT_EQ(r.runs.size(), 3u);
    for (int i = 0; i < 2; ++i) {  // the Åström–Furuta law, ideal and real sensors
      const ScenarioRun& run = r.runs[i];
      EXPECT_TRUE(run.summary.completed) << run.label;
      EXPECT_FALSE(std::isnan(run.figures.at("catch_time"))) << run.label << ", seed " << seed;
      EXPECT_LT(run.figures.at("catch_time"), 10.0) << run.label << ", seed " << seed;
      EXPECT_EQ(run.figures.at("held"), 1) << run.label << ", seed " << seed;
      EXPECT_GE(run.figures.at("swings"), 1) << run.label;
      EXPECT_LE(run.summary.max_abs_u[0], spec.actuator->torque_limit + 1e-12) << run.label;
      // Balanced at the end: pendulum up and slow.
      EXPECT_LT(std::fabs(wrap_angle(run.summary.final_state[2])), 0.05) << run.label;
      EXPECT_LT(std::fabs(run.summary.final_state[3]), 0.5) << run.label;
    }
    EXPECT_LE(r.runs[2].summary.max_abs_u[0], spec.actuator->torque_limit + 1e-12);
  }
}

}  // namespace
}  // namespace furuta
