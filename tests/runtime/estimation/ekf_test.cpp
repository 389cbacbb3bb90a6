// ExtendedKalmanFilter: equal to the linear filter on a linear model; the thesis's
// prediction against its closed form; the integrating variant against CVODE and against the
// thesis variant near upright; on the nonlinear single pendulum under LQR with sensor noise
// (CVODE plant), convergence from a wrong initial state and a consistent NEES; @throws.
#include <gtest/gtest.h>

#include <cmath>
#include <iostream>
#include <stdexcept>
#include <vector>

#include "estimation_test_util.hpp"
#include "furuta/runtime/control/c2d.hpp"
#include "furuta/runtime/estimation/ekf.hpp"
#include "furuta/runtime/model/generated_model.hpp"
#include "furuta/runtime/numerics/integrator.hpp"
#include "furuta/runtime/estimation/kalman.hpp"
#include "furuta/runtime/simulation/plant.hpp"
#include "furuta_single.hpp"

namespace furuta {
namespace {

using Eigen::MatrixXd;
using Eigen::VectorXd;

constexpr double kT = 0.01;

MatrixXd diag(std::initializer_list<double> d) {
  VectorXd v(static_cast<Eigen::Index>(d.size()));
  Eigen::Index i = 0;
  for (double x : d) v[i++] = x;
  return v.asDiagonal();
}

struct Pendulum {
  GeneratedModel<furuta_single::Model> model;
  test::UprightDesign d = test::upright_design(model, kT, diag({1, 0, 1, 0}), diag({1}));
  MatrixXd W = diag({0.05 * 0.05});
  MatrixXd V = diag({1e-6, 1e-6});
  MatrixXd P0 = diag({0.05 * 0.05, 0.5 * 0.5, 0.1 * 0.1, 0.5 * 0.5});
};

EkfOptions options(EkfPrediction p, int substeps = 4) {
  EkfOptions o;
  o.sample_period = kT;
  o.prediction = p;
  o.rk4_substeps = substeps;
  return o;
}

TEST(ExtendedKalmanFilter, OnALinearModelEqualsTheKalmanFilter) {
  // For f = F x + G u: Φ̂ x̂ + Γ̂0 (F x̂ + G u − F x̂) = Φ x̂ + Γ u and Γ̂w = Γ, so the EKF is the
  // linear filter with Φ, Γ = c2d(F, G, T).
  Pendulum s;
  test::LinearModel linear(s.d.F, s.d.G);
  const VectorXd x0 = (VectorXd(4) << 0.01, 0, -0.02, 0.1).finished();
  ExtendedKalmanFilter ekf(linear, s.d.D, s.W, s.V, x0, s.P0);
  KalmanFilter kf(s.d.Phi, s.d.Gamma, s.d.D, s.W, s.V, x0, s.P0);
  NoiseStream noise(2, 0);
  for (int k = 0; k < 300; ++k) {
    VectorXd y(2);
    y << noise.normal(0.01), noise.normal(0.01);
    const VectorXd a = ekf.correct(y), b = kf.correct(y);
    ASSERT_LT((a - b).norm(), 1e-10 * (1 + b.norm())) << "k = " << k;
    ASSERT_LT((ekf.covariance() - kf.covariance()).norm(), 1e-10 * kf.covariance().norm());
    const VectorXd u = -s.d.K * a;
    ekf.predict(u);
    kf.predict(u);
  }
  EXPECT_LT((ekf.Phi() - s.d.Phi).norm(), 1e-14);
  EXPECT_LT((ekf.Gamma() - s.d.Gamma).norm(), 1e-14);
  EXPECT_LT((ekf.predicted_covariance() - kf.predicted_covariance()).norm(),
            1e-10 * kf.predicted_covariance().norm());
}

TEST(ExtendedKalmanFilter, PredictionIsTheThesisFormula) {
  // Against x̄ = Φ̂ x̂ + Γ̂0 [f(x̂, u) − F̂ x̂] and P̄ = Φ̂ P̂ Φ̂ᵀ + Γ̂ W Γ̂ᵀ formed here from
  // the model's Jacobians and c2d, away from equilibrium.
  Pendulum s;
  const VectorXd x = (VectorXd(4) << 0.4, -1.0, 0.6, 2.0).finished();
  const VectorXd u = VectorXd::Constant(1, 0.8);
  ExtendedKalmanFilter ekf(s.model, s.d.D, s.W, s.V, x, s.P0);
  // Place the filter at x̂ = x: a correction with y = D x and a prior of zero variance.
  ekf.reset(x, MatrixXd::Zero(4, 4));
  ekf.correct(s.d.D * x);
  ekf.predict(u);
  MatrixXd F, G;
  s.model.jacobians(x, u, F, G);
  const Discretization c = c2d(F, G, kT);
  EXPECT_LT((ekf.F() - F).norm(), 1e-14 * F.norm());
  EXPECT_LT((ekf.G() - G).norm(), 1e-14 * G.norm());
  EXPECT_LT((ekf.Phi() - c.Phi).norm(), 1e-13);
  EXPECT_LT((ekf.Gamma() - c.Gamma).norm(), 1e-15);
  const VectorXd expected = c.Phi * x + c.Gamma0 * (s.model.f(x, u) - F * x);
  EXPECT_LT((ekf.prediction() - expected).norm(), 1e-13);
  EXPECT_LT((ekf.propagate(x, u) - expected).norm(), 1e-13);
  EXPECT_LT((ekf.predicted_covariance() - c.Gamma * s.W * c.Gamma.transpose()).norm(), 1e-18);
  // From a non-zero P̂ (here P̂ = P̄(0) after a correction without information: V → large).
  ExtendedKalmanFilter vague(s.model, s.d.D, s.W, MatrixXd::Identity(2, 2) * 1e12, x, s.P0);
  vague.correct(s.d.D * x);
  const MatrixXd P_hat = vague.covariance();
  vague.predict(u);
  const MatrixXd P_bar = c.Phi * P_hat * c.Phi.transpose() + c.Gamma * s.W * c.Gamma.transpose();
  EXPECT_LT((vague.predicted_covariance() - P_bar).norm(), 1e-12 * P_bar.norm());
}

TEST(ExtendedKalmanFilter, IntegratingVariantMatchesCvode) {
  Pendulum s;
  const VectorXd x = (VectorXd(4) << 0.1, 0.5, 0.3, -1.0).finished();
  const VectorXd u = VectorXd::Constant(1, 0.7);
  CvodeOptions o;
  o.rtol = 1e-12;
  o.atol = 1e-14;
  CvodeIntegrator ode(
      4, [&](double, const double* xs, double* xd) { s.model.dynamics(xs, u.data(), xd); }, o);
  ode.reset(0.0, x.data());
  VectorXd reference(4);
  ode.advance_to(kT, reference.data());
  ExtendedKalmanFilter rk4(s.model, s.d.D, s.W, s.V, VectorXd::Zero(4), s.P0,
                           options(EkfPrediction::RungeKutta4));
  EXPECT_LT((rk4.propagate(x, u) - reference).norm(), 1e-8);
}

TEST(ExtendedKalmanFilter, IntegratingVariantAgreesWithTheThesisVariantToFirstOrder) {
  // At x = ε d, u = ε u_d near the upright equilibrium both predictions are x + O(ε) and
  // differ by o(ε): halving ε divides the difference by at least 2² (measured ≈ 2³: the
  // dynamics are odd about upright, f(−x, −u) = −f(x, u), so the quadratic terms vanish).
  Pendulum s;
  ExtendedKalmanFilter lin(s.model, s.d.D, s.W, s.V, VectorXd::Zero(4), s.P0,
                           options(EkfPrediction::Linearized));
  ExtendedKalmanFilter rk4(s.model, s.d.D, s.W, s.V, VectorXd::Zero(4), s.P0,
                           options(EkfPrediction::RungeKutta4, 16));
  const VectorXd d = (VectorXd(4) << 0.3, -1.0, 1.0, 2.0).finished();
  const VectorXd ud = VectorXd::Constant(1, 0.5);
  EXPECT_EQ(lin.propagate(VectorXd::Zero(4), VectorXd::Zero(1)).norm(), 0.0);
  EXPECT_EQ(rk4.propagate(VectorXd::Zero(4), VectorXd::Zero(1)).norm(), 0.0);
  std::vector<double> diff;
  for (double eps : {0.04, 0.02, 0.01, 0.005}) {
    const VectorXd x = eps * d, u = eps * ud;
    const VectorXd a = lin.propagate(x, u), b = rk4.propagate(x, u);
    diff.push_back((a - b).norm());
    EXPECT_LT(diff.back(), 1e-5 * (a - x).norm()) << "eps = " << eps;
  }
  for (size_t i = 1; i < diff.size(); ++i) {
    std::cout << "difference ratio for eps/2: " << diff[i - 1] / diff[i] << "\n";
    EXPECT_GT(diff[i - 1] / diff[i], 3.5);
  }
}

struct ClosedLoopRun {
  double initial_error = 0;     // |x(0) − x̄(0)|
  double late_rms_error = 0;    // RMS |x − x̂| over t ∈ [0.9, 1.0) s
  double mean_nees = 0;         // over t ≥ 1 s
  long nees_samples = 0;
  VectorXd final_state;
};

// The nonlinear single pendulum (CVODE plant, ideal resolution, σ_v = 0.001 rad,
// σ_w = 0.05 N·m) from θ2 = 0.05 under u = −K x̂, the EKF starting from a wrong estimate.
ClosedLoopRun run_closed_loop_ekf(EkfPrediction prediction, double duration) {
  Pendulum s;
  PlantSpec spec;
  spec.sensors = {{0, 0}, {1, 0}};
  spec.actuator = ActuatorSpec{0, 5.0, {}};
  PlantConfig cfg;
  cfg.sample_period = kT;
  cfg.sensor_sigma = 1e-3;
  cfg.actuator_sigma = 0.05;
  cfg.seed = 3;
  Plant plant(s.model, spec, cfg);
  const VectorXd x0 = (VectorXd(4) << 0, 0, 0.05, 0).finished();
  const VectorXd x_hat0 = (VectorXd(4) << 0.03, 0.3, -0.02, -0.4).finished();
  ExtendedKalmanFilter ekf(s.model, plant.output_matrix(), s.W, s.V, x_hat0, s.P0,
                           options(prediction));
  plant.reset(x0);
  ClosedLoopRun r;
  r.initial_error = (x0 - x_hat0).norm();
  double window = 0, nees = 0;
  int window_n = 0;
  const long n = std::lround(duration / kT);
  for (long k = 0; k < n; ++k) {
    const VectorXd x_hat = ekf.correct(plant.measure());
    const VectorXd err = plant.state() - x_hat;
    if (k >= 90 && k < 100) {
      window += err.squaredNorm();
      ++window_n;
    }
    if (k >= 100) {
      nees += test::nees(err, ekf.covariance());
      ++r.nees_samples;
    }
    const VectorXd u = -s.d.K * x_hat;
    ekf.predict(u);
    plant.step(u);
  }
  r.late_rms_error = std::sqrt(window / window_n);
  r.mean_nees = nees / static_cast<double>(r.nees_samples);
  r.final_state = plant.state();
  return r;
}

class EkfClosedLoop : public ::testing::TestWithParam<EkfPrediction> {};

TEST_P(EkfClosedLoop, ConvergesFromAWrongInitialStateAndIsConsistent) {
  const ClosedLoopRun r = run_closed_loop_ekf(GetParam(), 30.0);
  const double factor = r.initial_error / r.late_rms_error;
  // Loose bounds: 99% χ² bounds on the mean of N/s independent samples, s = 100 (one second,
  // beyond the ~70 samples the linearised filter's error dynamics need to decay to 5%).
  const test::MeanBounds b = test::chi_square_mean_bounds(r.nees_samples / 100, 4, test::kZ995);
  std::cout << "error shrinks by " << factor << " in 1 s; NEES " << r.mean_nees << " in ["
            << b.lo << ", " << b.hi << "]\n";
  EXPECT_GE(factor, 10.0);
  EXPECT_GT(r.mean_nees, b.lo);
  EXPECT_LT(r.mean_nees, b.hi);
  // And the pendulum is held: the estimate was good enough to control with.
  EXPECT_LT(std::abs(r.final_state[2]), 0.05);
}

INSTANTIATE_TEST_SUITE_P(Variants, EkfClosedLoop,
                         ::testing::Values(EkfPrediction::Linearized, EkfPrediction::RungeKutta4),
                         [](const ::testing::TestParamInfo<EkfPrediction>& info) {
                           return info.param == EkfPrediction::Linearized ? "Linearized"
                                                                          : "RungeKutta4";
                         });

TEST(ExtendedKalmanFilter, ThrowsForBadArguments) {
  Pendulum s;
  const VectorXd x0 = VectorXd::Zero(4);
  const MatrixXd& D = s.d.D;
  EkfOptions bad_T = options(EkfPrediction::Linearized);
  bad_T.sample_period = 0.0;
  EXPECT_THROW(ExtendedKalmanFilter(s.model, D, s.W, s.V, x0, s.P0, bad_T),
               std::invalid_argument);
  bad_T.sample_period = std::nan("");
  EXPECT_THROW(ExtendedKalmanFilter(s.model, D, s.W, s.V, x0, s.P0, bad_T),
               std::invalid_argument);
  EXPECT_THROW(ExtendedKalmanFilter(s.model, D, s.W, s.V, x0, s.P0,
                                    options(EkfPrediction::RungeKutta4, 0)),
               std::invalid_argument);
  EXPECT_THROW(ExtendedKalmanFilter(s.model, MatrixXd::Zero(2, 3), s.W, s.V, x0, s.P0),
               std::invalid_argument);  // D columns
  EXPECT_THROW(ExtendedKalmanFilter(s.model, MatrixXd(), s.W, s.V, x0, s.P0),
               std::invalid_argument);  // D empty
  EXPECT_THROW(ExtendedKalmanFilter(s.model, D, diag({1, 1}), s.V, x0, s.P0),
               std::invalid_argument);  // W size
  EXPECT_THROW(ExtendedKalmanFilter(s.model, D, diag({-1}), s.V, x0, s.P0),
               std::invalid_argument);  // W not PSD
  EXPECT_THROW(ExtendedKalmanFilter(s.model, D, s.W, diag({1}), x0, s.P0),
               std::invalid_argument);  // V size
  EXPECT_THROW(ExtendedKalmanFilter(s.model, D, s.W, diag({1, -1}), x0, s.P0),
               std::invalid_argument);  // V not PD
  EXPECT_THROW(ExtendedKalmanFilter(s.model, D, s.W, s.V, VectorXd::Zero(2), s.P0),
               std::invalid_argument);  // x0 size
  EXPECT_THROW(ExtendedKalmanFilter(s.model, D, s.W, s.V, x0, -s.P0),
               std::invalid_argument);  // P0 not PSD
  ExtendedKalmanFilter ekf(s.model, D, s.W, s.V, x0, s.P0);
  EXPECT_THROW(ekf.predict(VectorXd::Zero(1)), std::logic_error);
  EXPECT_THROW(ekf.propagate(VectorXd::Zero(3), VectorXd::Zero(1)), std::invalid_argument);
  EXPECT_THROW(ekf.propagate(x0, VectorXd::Zero(2)), std::invalid_argument);
}

}  // namespace
}  // namespace furuta
