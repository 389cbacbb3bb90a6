// The planned swing-up's supervisor (trajectory_supervisor.hpp) in the closed loop of the
// nonlinear single pendulum (CVODE plant, T = 0.01 s, EKF): it tracks its tables, catches into
// the LQR at the target, holds the pendulum there; a plan that is lost turns the motor off.
#include "furuta/runtime/control/trajectory_supervisor.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <memory>

#include "furuta/runtime/control/c2d.hpp"
#include "furuta/runtime/control/linearize.hpp"
#include "furuta/runtime/control/lqr.hpp"
#include "furuta/runtime/control/tvlqr.hpp"
#include "furuta/runtime/estimation/ekf.hpp"
#include "furuta/runtime/model/generated_model.hpp"
#include "furuta/runtime/simulation/closed_loop.hpp"
#include "furuta_single.hpp"

namespace furuta {
namespace {

using Eigen::MatrixXd;
using Eigen::VectorXd;
using Model = GeneratedModel<furuta_single::Model>;
constexpr double kT = 0.01;

PlantSpec rig() {
  PlantSpec s;
  s.sensors = {{0, 1024}, {1, 1024}};
  s.actuator = ActuatorSpec{0, 5.0, {}};
  return s;
}

struct Outcome {
  SimulationLog log;
  double catch_time;
  firmware::TrackPhase phase;
};

// Tables: the reference x_k = x_start + (k/N)(0 − x_start) for the pendulum angle, u_k = 0,
// gains from tvlqr along it with the target's DARE as terminal cost.
Outcome run(const VectorXd& x_start, const VectorXd& x0, int N, double duration) {
  const Model model;
  const MatrixXd Q = VectorXd::Ones(4).asDiagonal(), R = MatrixXd::Identity(1, 1);
  const Linearization lin = linearize(model, VectorXd::Zero(4), VectorXd::Zero(1));
  const Discretization d = c2d(lin.F, lin.G, kT);
  const LqrResult lqr = dlqr(d.Phi, d.Gamma, Q, R);
  std::vector<VectorXd> x, u;
  for (int k = 0; k <= N; ++k) x.push_back(x_start * (1.0 - double(k) / N));
  for (int k = 0; k < N; ++k) u.push_back(VectorXd::Zero(1));
  const TvlqrResult tv = tvlqr(model, x, u, kT, Q, R, lqr.S);
  TrackingTables tables;
  tables.sample_period = kT;
  for (int k = 0; k < N; ++k) {
    tables.x_ref.push_back(x[static_cast<std::size_t>(k)]);
    tables.u_ref.push_back(0.0);
    tables.K.push_back(tv.K[static_cast<std::size_t>(k)]);
  }
  PlantConfig cfg;
  cfg.sensor_sigma = 0.001;
  cfg.actuator_sigma = 0.01;
  Plant plant(model, rig(), cfg);
  auto ekf = std::make_unique<ExtendedKalmanFilter>(
      model, plant.output_matrix(), actuator_covariance(0.01), sensor_covariance(0.001, plant.counts_per_rev()),
      x0, MatrixXd::Identity(4, 4) * 1e-4);
  TrajectorySupervisor sup(tables, VectorXd::Zero(4), lqr.K, std::move(ekf), 5.0);
  Outcome r{run_closed_loop(plant, sup, x0, duration), 0, firmware::TrackPhase::kTrack};
  r.catch_time = sup.catch_time();
  r.phase = sup.phase();
  return r;
}

TEST(TrajectorySupervisor, TracksTheTablesCatchesAndBalances) {
  // A reference that brings the pendulum from 0.25 rad to upright in 1 s (not a trajectory of
  // the plant: the feedback does the work), from 0.25 rad.
  const VectorXd start = (VectorXd(4) << 0, 0, 0.25, 0).finished();
  const Outcome r = run(start, start, 100, 4.0);
  EXPECT_EQ(r.phase, firmware::TrackPhase::kBalance);
  EXPECT_FALSE(std::isnan(r.catch_time));
  bool tracked = false, balanced_at_end = r.log.rows().back().mode == kModeBalance;
  for (const LogRow& row : r.log.rows()) tracked |= row.mode == kModeSwingUp && row.t > 0.5;
  EXPECT_TRUE(tracked);
  EXPECT_TRUE(balanced_at_end);
  EXPECT_LT(std::fabs(r.log.final_state()[2]), 0.02);
  for (const LogRow& row : r.log.rows()) EXPECT_LE(std::fabs(row.u_applied[0]), 5.0);
}

TEST(TrajectorySupervisor, ALostPlanTurnsTheMotorOffAndStaysOff) {
  // The reference starts upright; the pendulum starts 1.8 rad away (beyond π/2): released.
  const VectorXd start = VectorXd::Zero(4), x0 = (VectorXd(4) << 0, 0, 1.8, 0).finished();
  const Outcome r = run(start, x0, 100, 1.0);
  EXPECT_EQ(r.phase, firmware::TrackPhase::kReleased);
  for (const LogRow& row : r.log.rows()) {
    EXPECT_EQ(row.mode, kModeReleased);
    EXPECT_EQ(row.u[0], 0.0);
  }
}

TEST(TrajectorySupervisor, RejectsInconsistentTables) {
  const Model model;
  PlantSpec s = rig();
  Plant plant(model, s);
  auto ekf = [&] {
    return std::make_unique<ExtendedKalmanFilter>(model, plant.output_matrix(), actuator_covariance(0.01),
                                                  sensor_covariance(0.001, plant.counts_per_rev()),
                                                  VectorXd::Zero(4), MatrixXd::Identity(4, 4));
  };
  TrackingTables t;
  t.sample_period = kT;
  EXPECT_THROW(TrajectorySupervisor(t, VectorXd::Zero(4), MatrixXd::Zero(1, 4), ekf(), 5.0), std::invalid_argument);
  t.x_ref = {VectorXd::Zero(4)};
  t.u_ref = {0.0};
  t.K = {MatrixXd::Zero(1, 3)};
  EXPECT_THROW(TrajectorySupervisor(t, VectorXd::Zero(4), MatrixXd::Zero(1, 4), ekf(), 5.0), std::invalid_argument);
  t.K = {MatrixXd::Zero(1, 4)};
  EXPECT_NO_THROW(TrajectorySupervisor(t, VectorXd::Zero(4), MatrixXd::Zero(1, 4), ekf(), 5.0));
  EXPECT_THROW(TrajectorySupervisor(t, VectorXd::Zero(4), MatrixXd::Zero(1, 4), ekf(), 0.0), std::invalid_argument);
  EXPECT_THROW(TrajectorySupervisor(t, VectorXd::Zero(4), MatrixXd::Zero(1, 4), nullptr, 5.0), std::invalid_argument);
}

}  // namespace
}  // namespace furuta
