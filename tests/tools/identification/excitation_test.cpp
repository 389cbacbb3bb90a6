// The excitation of the single pendulum (examples/furuta_single.yaml) against independent
// computations: the Fourier series by hand, the condition number of a matrix built from its
// singular values, the log against the dynamics (Y_base π_base = B u at every sample, π_base
// the spec's base parameter values: the regressor and the plant's kernels share only the
// kinematics), the torque scaling, and the optimiser's gain over its initial guess.
#include "furuta/tools/identification/excitation.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "furuta/tools/plant_from_spec.hpp"
#include "furuta/tools/program_model.hpp"

namespace furuta {
namespace {

struct Single {
  ModelSpec spec = load_spec(std::string(FURUTA_SOURCE_DIR) + "/examples/furuta_single.yaml");
  ProgramModel model = make_program_model(spec);
  ExcitationDesign design{spec, model, to_plant_spec(spec)};
};

Single& single() {
  static Single s;
  return s;
}

ExcitationOptions short_run() {
  ExcitationOptions o;
  o.duration = 2.0;
  o.harmonics = 3;
  o.limits.torque = 5.0;
  o.evaluations = 40;
  return o;
}

TEST(Excitation, FourierSeries) {
  Eigen::VectorXd c(4);
  c << 0.5, -0.25, 1.0, 2.0;  // a1, a2, b1, b2
  const FourierTorque u = FourierTorque::from_coefficients(2.0, c);
  const double t = 0.3, w = M_PI;  // ω = 2π / 2
  EXPECT_NEAR(u(t), 0.5 * std::sin(w * t) - 0.25 * std::sin(2 * w * t) + std::cos(w * t) + 2 * std::cos(2 * w * t),
              1e-15);
  EXPECT_EQ(u.coefficients(), c);
  // Zero mean over a period (the rectangle rule is exact for these harmonics).
  double mean = 0;
  for (int k = 0; k < 1000; ++k) mean += u(2.0 * k / 1000) / 1000;
  EXPECT_NEAR(mean, 0, 1e-12);
  EXPECT_THROW(FourierTorque::from_coefficients(1.0, Eigen::VectorXd(3)), std::invalid_argument);
}

TEST(Excitation, ConditionNumber) {
  // W = U diag(100, 10, 1) Vᵀ with orthonormal U (50 × 3) and V (3 × 3): cond 100.
  std::mt19937 rng(3);
  std::normal_distribution<double> n01;
  Eigen::MatrixXd A(50, 3), B(3, 3);
  for (Eigen::Index i = 0; i < A.size(); ++i) A.data()[i] = n01(rng);
  for (Eigen::Index i = 0; i < B.size(); ++i) B.data()[i] = n01(rng);
  const Eigen::MatrixXd U = Eigen::HouseholderQR<Eigen::MatrixXd>(A).householderQ() * Eigen::MatrixXd::Identity(50, 3);
  const Eigen::MatrixXd V = Eigen::HouseholderQR<Eigen::MatrixXd>(B).householderQ();
  const Eigen::Vector3d s(100, 10, 1);
  int rank = 0;
  EXPECT_NEAR(condition_number(U * s.asDiagonal() * V.transpose(), &rank), 100, 1e-9);
  EXPECT_EQ(rank, 3);
  const Eigen::Vector3d deficient(100, 10, 0);
  EXPECT_TRUE(std::isinf(condition_number(U * deficient.asDiagonal() * V.transpose(), &rank)));
  EXPECT_EQ(rank, 2);
  EXPECT_TRUE(std::isinf(condition_number(Eigen::MatrixXd())));
}

TEST(Excitation, LogAgainstTheDynamics) {
  Single& s = single();
  EXPECT_EQ(s.design.initial_state(), Eigen::Vector4d(0, 0, M_PI, 0));
  ASSERT_EQ(s.design.base().base.size(), 14u);  // furuta inspect --base-parameters (cli test)
  Eigen::VectorXd c(6);
  c << 0.3, -0.2, 0.1, 0.2, 0.05, -0.1;
  ExcitationOptions o = short_run();
  o.duration = 1.0;
  const ExcitationRun run = s.design.simulate(FourierTorque::from_coefficients(0.5, c), o, 1);
  ASSERT_TRUE(run.completed);
  ASSERT_EQ(run.log.size(), 1000u);
  EXPECT_DOUBLE_EQ(run.log.rows()[999].t, 0.999);
  const Eigen::MatrixXd W = s.design.stacked_base_regressor(run.log);
  ASSERT_EQ(W.rows(), 2000);
  Eigen::VectorXd pib(14);
  for (int j = 0; j < 14; ++j) pib[j] = s.design.base().base[static_cast<std::size_t>(j)].value;
  const Eigen::VectorXd tau = W * pib;
  double worst = 0;
  for (std::size_t k = 0; k < run.log.size(); ++k) {
    const LogRow& row = run.log.rows()[k];
    EXPECT_DOUBLE_EQ(row.u[0], FourierTorque::from_coefficients(0.5, c)(row.t));
    EXPECT_EQ(row.u_applied[0], row.u[0]);  // within the limit: no saturation
    worst = std::max(worst, std::abs(tau[2 * static_cast<Eigen::Index>(k)] - row.u_applied[0]));
    worst = std::max(worst, std::abs(tau[2 * static_cast<Eigen::Index>(k) + 1]));  // passive pendulum
  }
  EXPECT_LT(worst, 1e-9);
  // Every 7th sample: the same rows.
  const Eigen::MatrixXd W7 = s.design.stacked_base_regressor(run.log, 7);
  ASSERT_EQ(W7.rows(), 2 * 143);
  EXPECT_EQ(W7.middleRows(2 * 10, 2), W.middleRows(2 * 70, 2));
}

TEST(Excitation, TorqueScaledIntoTheLimit) {
  Single& s = single();
  Eigen::VectorXd c(6);
  c << 30, 0, 0, 0, 0, 0;  // 30 sin(ω t): peak 30 N·m at t = P/4 (a sample for P = 1)
  ExcitationOptions o = short_run();
  o.duration = 0.5;
  o.limits.torque = 0.5;
  const ExcitationRun run = s.design.simulate(FourierTorque::from_coefficients(1.0, c), o, 1);
  EXPECT_NEAR(run.torque.a[0], 0.5, 1e-12);
  EXPECT_NEAR(run.peak_torque, 0.5, 1e-12);
  for (const LogRow& row : run.log.rows()) EXPECT_LE(std::abs(row.u[0]), 0.5 + 1e-12);
}

TEST(Excitation, SpeedLimitMakesARunInfeasible) {
  Single& s = single();
  Eigen::VectorXd c(2);
  c << 0, 2.0;  // 2 cos(ω t): the arm at ≈ 10 rad/s soon
  ExcitationOptions o = short_run();
  o.harmonics = 1;
  o.duration = 1.0;
  o.limits.max_speed = 1.0;
  const ExcitationRun run = s.design.simulate(FourierTorque::from_coefficients(4.0, c), o, 1);
  EXPECT_FALSE(run.feasible);
  EXPECT_GT(run.peak_speed[0], 1.0);
  EXPECT_GE(run.score, 100.0);
}

TEST(Excitation, OptimiserImprovesTheInitialGuess) {
  Single& s = single();
  const ExcitationResult r = s.design.optimise(short_run());
  EXPECT_TRUE(r.initial.feasible);
  ASSERT_TRUE(r.optimised.feasible);
  EXPECT_EQ(r.optimised.rank, 14);
  EXPECT_LT(r.optimised.condition, r.initial.condition);
  // Measured (this configuration, seeds 1–8): initial guesses 202 … 1999, optimised 88 … 133
  // after 40 simulations (seed 1: 417 → 87.9). 150 is below every initial guess measured, so
  // only the optimiser passes it, with room above the worst optimised seed.
  EXPECT_LT(r.optimised.condition, 150.0);
  EXPECT_LE(r.evaluations, 40);
  EXPECT_LE(r.optimised.peak_torque, 5.0);
  EXPECT_LE(r.optimised.peak_speed.maxCoeff(), 20.0);
  EXPECT_LE(r.optimised.peak_travel, M_PI);
  std::printf("cond: initial %.6g, optimised %.6g, %d simulations\n", r.initial.condition, r.optimised.condition,
              r.evaluations);
}

TEST(Excitation, BadOptions) {
  ExcitationOptions o = short_run();
  EXPECT_EQ(validated(o).period, 1.0);  // T / 2
  auto bad = [](ExcitationOptions x) { EXPECT_THROW(validated(x), std::invalid_argument); };
  ExcitationOptions x = o; x.duration = 0; bad(x);
  x = o; x.duration = -1; bad(x);
  x = o; x.harmonics = 0; bad(x);
  x = o; x.period = -1; bad(x);
  x = o; x.harmonics = 5; x.period = 0.01; bad(x);  // 500 Hz: at the Nyquist frequency of 1 kHz
  x = o; x.limits.torque = 0; bad(x);
  x = o; x.limits.max_speed = -1; bad(x);
  x = o; x.limits.arm_travel = 0; bad(x);
  x = o; x.evaluations = 0; bad(x);
  x = o; x.stride = 0; bad(x);
}

}  // namespace
}  // namespace furuta
