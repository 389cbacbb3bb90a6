// The noise covariances of estimators.hpp: quantisation variance Δ²/12 (checked against a
// uniform error on a count), the sensor and actuator covariances, and their @throws.
#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

#include "furuta/runtime/estimation/estimators.hpp"
#include "furuta/runtime/numerics/random.hpp"

namespace furuta {
namespace {

constexpr double kPi = 3.14159265358979323846;

TEST(QuantisationVariance, IsDeltaSquaredOverTwelve) {
  const double delta = 2 * kPi / 512;
  EXPECT_DOUBLE_EQ(quantisation_variance(512), delta * delta / 12);
  EXPECT_EQ(quantisation_variance(0), 0.0);
  // Against the rounding error of many angles: uniform on [−Δ/2, Δ/2].
  NoiseStream s(1, 0);
  double sum = 0;
  const int n = 200000;
  for (int i = 0; i < n; ++i) {
    const double theta = 10 * s.uniform();
    const double e = theta - delta * std::round(theta / delta);
    sum += e * e;
  }
  EXPECT_NEAR(sum / n, quantisation_variance(512), 0.01 * quantisation_variance(512));
}

TEST(SensorCovariance, AddsTheQuantisationTermOnRequest) {
  const Eigen::MatrixXd V0 = sensor_covariance(0.01, {512, 0});
  EXPECT_EQ(V0.rows(), 2);
  EXPECT_DOUBLE_EQ(V0(0, 0), 1e-4);
  EXPECT_DOUBLE_EQ(V0(1, 1), 1e-4);
  EXPECT_EQ(V0(0, 1), 0.0);
  const Eigen::MatrixXd V1 = sensor_covariance(0.01, {512, 0}, true);
  EXPECT_DOUBLE_EQ(V1(0, 0), 1e-4 + quantisation_variance(512));
  EXPECT_DOUBLE_EQ(V1(1, 1), 1e-4);
}

TEST(ActuatorCovariance, IsSigmaSquaredIdentity) {
  const Eigen::MatrixXd W = actuator_covariance(0.5, 2);
  EXPECT_TRUE(W.isApprox(Eigen::MatrixXd::Identity(2, 2) * 0.25));
}

TEST(NoiseCovariances, ThrowForBadArguments) {
  EXPECT_THROW(quantisation_variance(-1), std::invalid_argument);
  EXPECT_THROW(sensor_covariance(-0.1, {512}), std::invalid_argument);
  EXPECT_THROW(sensor_covariance(std::nan(""), {512}), std::invalid_argument);
  EXPECT_THROW(sensor_covariance(0.1, {-4}), std::invalid_argument);
  EXPECT_THROW(actuator_covariance(-1.0), std::invalid_argument);
  EXPECT_THROW(actuator_covariance(1.0, 0), std::invalid_argument);
}

}  // namespace
}  // namespace furuta
