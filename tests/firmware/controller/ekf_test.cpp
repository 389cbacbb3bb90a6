// furuta/firmware/ekf.hpp against the runtime's Eigen EKF (estimation/ekf.hpp, Linearized
// prediction) on the shipped generated models in double precision: the same model, initial
// state and covariance, readings and inputs; after every correction and every prediction the
// states and covariances agree to 1e-9 relative (to the largest entry of each). And the
// filter on a float model follows the double one.
#include "furuta/firmware/ekf.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

#include "furuta/runtime/estimation/ekf.hpp"
#include "furuta/runtime/model/generated_model.hpp"
#include "furuta_double.hpp"
#include "furuta_single.hpp"
#include "fw_float_model.hpp"

namespace {

namespace fw = furuta::firmware;

template <int NY>
struct Noise {
  static constexpr int kNumSensors = NY;
  static constexpr int kMeasuredJoint[3] = {0, 1, 2};
  static constexpr double kV[3] = {1e-6, 2e-6, 3e-6};
  static constexpr double kW = 1e-4;
  static constexpr double kP0 = 0.01;
};

struct NoiseF {
  static constexpr int kNumSensors = 2;
  static constexpr int kMeasuredJoint[2] = {0, 1};
  static constexpr float kV[2] = {1e-6f, 2e-6f};
  static constexpr float kW = 1e-4f;
  static constexpr float kP0 = 0.01f;
};

double max_abs(const Eigen::MatrixXd& m) { return std::max(1e-300, m.cwiseAbs().maxCoeff()); }

// x (n) against ref: max |x − ref| ≤ tol · max |ref|; returns that relative difference.
double expect_close(const double* x, const Eigen::MatrixXd& ref, double tol, const char* what, int k) {
  const Eigen::Map<const Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>> m(
      x, ref.rows(), ref.cols());
  const double err = (m - ref).cwiseAbs().maxCoeff() / max_abs(ref);
  EXPECT_LE(err, tol) << what << " at step " << k;
  return err;
}

// Readings along a driven swing of the model itself (RK4), with a deterministic ripple.
template <class M>
void trajectory_step(double* x, double u, double T) {
  constexpr int NX = M::kNumStates;
  double k1[NX], k2[NX], k3[NX], k4[NX], xt[NX];
  const typename M::Parameters p{};
  M::dynamics(x, &u, p, k1);
  for (int i = 0; i < NX; ++i) xt[i] = x[i] + T / 2 * k1[i];
  M::dynamics(xt, &u, p, k2);
  for (int i = 0; i < NX; ++i) xt[i] = x[i] + T / 2 * k2[i];
  M::dynamics(xt, &u, p, k3);
  for (int i = 0; i < NX; ++i) xt[i] = x[i] + T * k3[i];
  M::dynamics(xt, &u, p, k4);
  for (int i = 0; i < NX; ++i) x[i] += T / 6 * (k1[i] + 2 * k2[i] + 2 * k3[i] + k4[i]);
}

template <class M, int NY>
void compare_with_runtime(double tol) {
  using Filter = fw::Ekf<M, Noise<NY>>;
  constexpr int NX = M::kNumStates;
  const double T = 0.01;
  const furuta::GeneratedModel<M> model;
  Eigen::MatrixXd D = Eigen::MatrixXd::Zero(NY, NX), V = Eigen::MatrixXd::Zero(NY, NY);
  for (int j = 0; j < NY; ++j) D(j, 2 * j) = 1, V(j, j) = Noise<NY>::kV[j];
  const Eigen::MatrixXd W = Eigen::MatrixXd::Constant(1, 1, Noise<NY>::kW);
  double x_true[NX] = {}, x_bar[NX] = {}, x_hat[NX], P[NX * NX];
  x_true[2] = M_PI - 0.4;
  x_bar[2] = M_PI;
  const double y0[3] = {0, M_PI, 0};
  Filter::restart(x_bar, P, y0);
  const Eigen::VectorXd x0 = Eigen::Map<const Eigen::VectorXd>(x_bar, NX);
  furuta::ExtendedKalmanFilter ekf(model, D, W, V, x0, Eigen::MatrixXd::Identity(NX, NX) * Noise<NY>::kP0,
                                   furuta::EkfOptions{T});
  double worst = 0, swing = 0;
  for (int k = 0; k < 300; ++k) {
    const double u = 0.4 * std::sin(0.07 * k);
    Eigen::VectorXd y(NY);
    for (int j = 0; j < NY; ++j) y[j] = x_true[2 * j] + 1e-3 * std::sin(1.3 * k + j);
    ASSERT_TRUE(Filter::correct(x_bar, P, y.data(), x_hat));
    ekf.correct(y);
    worst = std::max(worst, expect_close(x_hat, ekf.estimate(), tol, "x_hat", k));
    swing = std::max(swing, std::fabs(ekf.estimate()[2] - M_PI));
    worst = std::max(worst, expect_close(P, ekf.covariance(), tol, "P_hat", k));
    Filter::predict(x_hat, P, u, T, x_bar);
    ekf.predict(Eigen::VectorXd::Constant(1, u));
    worst = std::max(worst, expect_close(x_bar, ekf.prediction(), tol, "x_bar", k));
    worst = std::max(worst, expect_close(P, ekf.predicted_covariance(), tol, "P_bar", k));
    trajectory_step<M>(x_true, u, T);
  }
  // The filters moved (the comparison is not of two idle filters).
  EXPECT_GT(swing, 0.1);
  std::printf("largest relative difference over 300 samples: %.3g\n", worst);
  ::testing::Test::RecordProperty("largest_relative_difference", std::to_string(worst));
}

TEST(FirmwareEkf, AgreesWithTheRuntimeEkfOnTheSinglePendulum) {
  compare_with_runtime<furuta_single::Model, 2>(1e-9);
}

TEST(FirmwareEkf, AgreesWithTheRuntimeEkfOnTheDoublePendulum) {
  compare_with_runtime<furuta_double::Model, 3>(1e-9);
}

TEST(FirmwareEkf, FloatModelFollowsTheDoubleFilter) {
  using Fd = fw::Ekf<furuta_single::Model, Noise<2>>;
  using Ff = fw::Ekf<fw_float_model::Model, NoiseF>;
  double xd_bar[4], xd_hat[4], Pd[16];
  float xf_bar[4], xf_hat[4], Pf[16];
  const double yd0[2] = {0, M_PI};
  const float yf0[2] = {0, static_cast<float>(M_PI)};
  Fd::restart(xd_bar, Pd, yd0);
  Ff::restart(xf_bar, Pf, yf0);
  double x_true[4] = {0, 0, M_PI - 0.4, 0};
  for (int k = 0; k < 200; ++k) {
    const double u = 0.4 * std::sin(0.07 * k);
    const double yd[2] = {x_true[0], x_true[2]};
    const float yf[2] = {static_cast<float>(yd[0]), static_cast<float>(yd[1])};
    ASSERT_TRUE(Fd::correct(xd_bar, Pd, yd, xd_hat));
    ASSERT_TRUE(Ff::correct(xf_bar, Pf, yf, xf_hat));
    Fd::predict(xd_hat, Pd, u, 0.01, xd_bar);
    Ff::predict(xf_hat, Pf, static_cast<float>(u), 0.01f, xf_bar);
    for (int i = 0; i < 4; ++i) EXPECT_NEAR(xf_hat[i], xd_hat[i], 1e-3) << "step " << k;
    trajectory_step<furuta_single::Model>(x_true, u, 0.01);
  }
  // The estimate tracks the truth.
  EXPECT_NEAR(xd_hat[2], x_true[2], 1e-2);
}

}  // namespace
