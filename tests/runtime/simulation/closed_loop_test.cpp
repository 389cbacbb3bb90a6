// Closed-loop outcomes on the nonlinear single pendulum (CVODE plant, T = 0.01 s):
// LQR with the thesis's weights holds it from θ2 = 0.1 rad and settles, on the true state and
// through the estimators; noisier sensors give a larger estimation error; tracking moves the
// arm to x_d; open loop lets it fall. Outcomes only, never run time.
#include <gtest/gtest.h>

#include <cmath>
#include <iostream>
#include <memory>
#include <stdexcept>

#include "furuta/runtime/control/c2d.hpp"
#include "furuta/runtime/simulation/closed_loop.hpp"
#include "furuta/runtime/control/controllers.hpp"
#include "furuta/runtime/estimation/ekf.hpp"
#include "furuta/runtime/estimation/estimators.hpp"
#include "furuta/runtime/model/generated_model.hpp"
#include "furuta/runtime/estimation/kalman.hpp"
#include "furuta/runtime/control/linearize.hpp"
#include "furuta/runtime/control/lqr.hpp"
#include "furuta/runtime/estimation/luenberger.hpp"
#include "furuta_single.hpp"

namespace furuta {
namespace {

using Eigen::MatrixXd;
using Eigen::VectorXd;
using Model = GeneratedModel<furuta_single::Model>;

constexpr double kT = 0.01;
constexpr double kPi = 3.14159265358979323846;

// The example spec's rig: encoders on both joints, 5 N·m torque limit.
PlantSpec rig(long counts = 0) {
  PlantSpec s;
  s.sensors = {{0, counts}, {1, counts}};
  s.actuator = ActuatorSpec{0, 5.0, {}};
  return s;
}

// Upright linearisation, ZOH with T, LQR with the thesis's Q1 = diag(1, 0, 1, 0), Q2 = R.
struct Design {
  MatrixXd Phi, Gamma, K;
  explicit Design(const Model& model, double r = 1.0) {
    const Linearization lin = linearize(model, VectorXd::Zero(4), VectorXd::Zero(1));
    const Discretization d = c2d(lin.F, lin.G, kT);
    Phi = d.Phi;
    Gamma = d.Gamma;
    K = dlqr(Phi, Gamma, Eigen::Vector4d(1, 0, 1, 0).asDiagonal().toDenseMatrix(),
             MatrixXd::Identity(1, 1) * r)
            .K;
  }
};

const VectorXd kX0 = (VectorXd(4) << 0, 0, 0.1, 0).finished();

SummaryOptions settle_band() {
  SummaryOptions o;
  o.band = (VectorXd(4) << 0.02, 0.05, 0.02, 0.05).finished();
  return o;
}

TEST(ClosedLoop, LqrOnTheTrueStateHoldsThePendulumAndSettles) {
  const Model model;
  const Design d(model);
  Plant plant(model, rig());
  FullStateFeedbackController lqr(plant, StateFeedbackLaw(d.K, 5.0));
  const SimulationLog log = run_closed_loop(plant, lqr, kX0, 10.0);
  const SimulationSummary s = summarize(log, settle_band());
  std::cout << "K = " << d.K << "; settling " << s.settling_time << " s, max |u| "
            << s.max_abs_u[0] << ", final " << s.final_state.transpose() << "\n";
  EXPECT_EQ(log.size(), 1000u);
  EXPECT_NEAR(log.final_time(), 10.0, 1e-9);
  EXPECT_TRUE(s.stayed_up);
  EXPECT_FALSE(std::isnan(s.settling_time));
  EXPECT_LT(s.settling_time, 6.0);
  EXPECT_LE(s.max_abs_u_applied[0], 5.0);
  EXPECT_LT(s.final_state.norm(), 1e-3);
  // The ideal controller's estimate is the state itself.
  EXPECT_EQ(s.rms_estimation_error, VectorXd::Zero(4));
}

// LQR through an EKF, sensors σ_v (the filter's V = σ_v² I), actuator σ_w = 0.01 N·m.
SimulationSummary ekf_run(double sigma_v, std::uint64_t seed = 1) {
  const Model model;
  const Design d(model);
  PlantConfig cfg;
  cfg.sensor_sigma = sigma_v;
  cfg.actuator_sigma = 0.01;
  cfg.seed = seed;
  Plant plant(model, rig(), cfg);
  const MatrixXd W = actuator_covariance(0.01);
  const MatrixXd V = sensor_covariance(sigma_v, plant.counts_per_rev());
  const MatrixXd P0 = Eigen::Vector4d(1e-4, 1e-2, 1e-4, 1e-2).asDiagonal();
  auto ekf = std::make_unique<ExtendedKalmanFilter>(model, plant.output_matrix(), W, V,
                                                    VectorXd::Zero(4), P0);
  EstimatorFeedbackController controller(StateFeedbackLaw(d.K, 5.0), std::move(ekf));
  const SimulationLog log = run_closed_loop(plant, controller, kX0, 10.0);
  SummaryOptions o;
  o.band = (VectorXd(4) << 0.02, 0.2, 0.02, 0.2).finished();
  o.rms_from = 1.0;
  return summarize(log, o);
}

TEST(ClosedLoop, LqrThroughTheEkfHoldsThePendulum) {
  // With σ_w = 0.01 N·m the velocities keep fluctuating by a few 0.01 rad/s (up to ≈ 0.08
  // measured), so the settling band on the velocities is 0.2 rad/s here.
  const SimulationSummary s = ekf_run(0.001);
  EXPECT_TRUE(s.stayed_up);
  EXPECT_FALSE(std::isnan(s.settling_time));
  EXPECT_LT(s.settling_time, 5.0);
}

TEST(ClosedLoop, NoisierSensorsGiveALargerEstimationError) {
  const SimulationSummary quiet = ekf_run(0.001), noisy = ekf_run(0.01);
  std::cout << "RMS estimation error, sigma 0.001: " << quiet.rms_estimation_error.transpose()
            << "\n                      sigma 0.01:  " << noisy.rms_estimation_error.transpose()
            << "\n";
  EXPECT_TRUE(quiet.stayed_up);
  EXPECT_TRUE(noisy.stayed_up);
  // Larger on every state; the angles by more than twice (measured ≈ 4× and 8×). The
  // velocity errors also carry the actuator disturbance's part, common to both runs.
  for (int i = 0; i < 4; ++i)
    EXPECT_GT(noisy.rms_estimation_error[i], quiet.rms_estimation_error[i]) << i;
  EXPECT_GT(noisy.rms_estimation_error[0], 2.0 * quiet.rms_estimation_error[0]);
  EXPECT_GT(noisy.rms_estimation_error[2], 2.0 * quiet.rms_estimation_error[2]);
}

TEST(ClosedLoop, LqrThroughLinearEstimatorsHoldsThePendulum) {
  const Model model;
  const Design d(model);
  PlantConfig cfg;
  cfg.sensor_sigma = 0.001;
  cfg.actuator_sigma = 0.01;
  cfg.counts_per_rev = 4096;
  Plant plant(model, rig(), cfg);
  const MatrixXd W = actuator_covariance(0.01);
  const MatrixXd V = sensor_covariance(0.001, plant.counts_per_rev(), true);
  const MatrixXd& D = plant.output_matrix();
  const MatrixXd P0 = MatrixXd::Identity(4, 4) * 1e-3;
  const SteadyStateKalman ss = steady_state_kalman(d.Phi, d.Gamma, D, W, V);
  std::unique_ptr<StateEstimator> estimators[] = {
      std::make_unique<KalmanFilter>(d.Phi, d.Gamma, D, W, V, VectorXd::Zero(4), P0),
      std::make_unique<SteadyStateKalmanFilter>(d.Phi, d.Gamma, D, W, V, VectorXd::Zero(4)),
      std::make_unique<LuenbergerEstimator>(d.Phi, d.Gamma, D, ss.Lp, VectorXd::Zero(4))};
  for (std::unique_ptr<StateEstimator>& e : estimators) {
    const std::string name = e->name();
    EstimatorFeedbackController controller(StateFeedbackLaw(d.K, 5.0), std::move(e));
    const SimulationLog log = run_closed_loop(plant, controller, kX0, 8.0);
    const SimulationSummary s = summarize(log, settle_band());
    EXPECT_TRUE(s.stayed_up) << name;
    EXPECT_FALSE(std::isnan(s.settling_time)) << name;
    EXPECT_LT(s.rms_estimation_error[2], 0.01) << name;
  }
}

TEST(ClosedLoop, TrackingMovesTheArmToTheTarget) {
  // x_d = [π/4, 0, 0, 0], thesis §1.3.1: u = −K (x − x_d) + pinv(Γ)(I − Φ) x_d.
  const Model model;
  const Design d(model);
  Plant plant(model, rig());
  const VectorXd x_d = (VectorXd(4) << kPi / 4, 0, 0, 0).finished();
  FullStateFeedbackController controller(plant, tracking_law(d.K, d.Phi, d.Gamma, x_d, 5.0));
  const SimulationLog log = run_closed_loop(plant, controller, kX0, 12.0);
  SummaryOptions o = settle_band();
  o.target = x_d;
  const SimulationSummary s = summarize(log, o);
  EXPECT_TRUE(s.stayed_up);
  EXPECT_NEAR(s.final_state[0], kPi / 4, 0.02);
  EXPECT_FALSE(std::isnan(s.settling_time));
}

TEST(ClosedLoop, OpenLoopFromNearUprightFalls) {
  const Model model;
  Plant plant(model, rig());
  OpenLoopController zero(1);
  const SimulationLog log = run_closed_loop(plant, zero, kX0, 3.0);
  EXPECT_FALSE(stayed_up(log));
  EXPECT_EQ(max_abs_input(log)[0], 0.0);
  EXPECT_TRUE(std::isnan(rms_estimation_error(log)[0]));  // no estimate
  // The mode column and a given signal.
  OpenLoopController step(1, [](double t) { return VectorXd::Constant(1, t < 0.5 ? 1.0 : 0.0); });
  const SimulationLog log2 = run_closed_loop(plant, step, VectorXd::Zero(4), 1.0);
  EXPECT_EQ(log2.rows()[10].u[0], 1.0);
  EXPECT_EQ(log2.rows()[60].u[0], 0.0);
  EXPECT_EQ(log2.rows()[0].mode, kModeOpenLoop);
  EXPECT_GT(log2.final_state()[1], 0.0);  // the arm turned the way it was pushed
}

TEST(ClosedLoop, LogCsvUsesTheModelsNames) {
  const Model model;
  const Design d(model);
  Plant plant(model, rig(512));
  FullStateFeedbackController lqr(plant, StateFeedbackLaw(d.K, 5.0));
  const SimulationLog log = run_closed_loop(plant, lqr, kX0, 0.05);
  const std::string csv = log.csv();
  EXPECT_EQ(csv.substr(0, csv.find('\n')),
            "t,theta1,theta1_dot,theta2,theta2_dot,theta1_hat,theta1_dot_hat,theta2_hat,"
            "theta2_dot_hat,y_theta1,y_theta2,u,u_applied,mode,energy,potential");
  EXPECT_EQ(log.size(), 5u);
  EXPECT_NEAR(log.rows()[0].energy, model.energy(kX0), 1e-15);
}

TEST(Controllers, ThrowForBadArguments) {
  const Model model;
  Plant plant(model, rig());
  EXPECT_THROW(FullStateFeedbackController(plant, StateFeedbackLaw(MatrixXd::Zero(1, 3))),
               std::invalid_argument);
  EXPECT_THROW(FullStateFeedbackController(plant, StateFeedbackLaw(MatrixXd::Zero(2, 4))),
               std::invalid_argument);
  EXPECT_THROW(
      FullStateFeedbackController(
          plant, StateFeedbackLaw(MatrixXd::Zero(1, 4), VectorXd(3), VectorXd())),
      std::invalid_argument);
  EXPECT_THROW(FullStateFeedbackController(
                   plant, StateFeedbackLaw(MatrixXd::Zero(1, 4), VectorXd(), VectorXd::Zero(2))),
               std::invalid_argument);
  EXPECT_THROW(FullStateFeedbackController(
                   plant, StateFeedbackLaw(MatrixXd::Zero(1, 4), -1.0)),
               std::invalid_argument);
  EXPECT_THROW(EstimatorFeedbackController(StateFeedbackLaw(MatrixXd::Zero(1, 4)), nullptr),
               std::invalid_argument);
  EXPECT_THROW(OpenLoopController(0), std::invalid_argument);
  EXPECT_THROW(OpenLoopController(1, OpenLoopController::Signal()), std::invalid_argument);
  OpenLoopController wrong(1, [](double) { return VectorXd::Zero(2); });
  EXPECT_THROW(run_closed_loop(plant, wrong, VectorXd::Zero(4), 0.1), std::invalid_argument);
  OpenLoopController fine(1);
  EXPECT_THROW(run_closed_loop(plant, fine, VectorXd::Zero(4), -1.0), std::invalid_argument);
  EXPECT_THROW(run_closed_loop(plant, fine, VectorXd::Zero(3), 1.0), std::invalid_argument);
  const Design d(model);
  EXPECT_THROW(tracking_law(d.K, d.Phi, d.Gamma, VectorXd::Zero(3)), std::invalid_argument);
}

}  // namespace
}  // namespace furuta
