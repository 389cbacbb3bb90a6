// The zero-phase filter and the differences against closed forms: filtfilt of a sine is the
// sine scaled by the squared magnitude of the bilinear-transformed Butterworth filter,
// 1 / (1 + (tan(π f T) / tan(π f_c T))^8), with no phase shift; the central differences
// are exact on quartics (first) and quintics (second); the cut-off rule separates a
// signal from white noise.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "furuta/tools/identification/zero_phase_filter.hpp"

namespace furuta {
namespace {

TEST(ZeroPhaseFilter, SineScaledWithoutPhase) {
  const double T = 1e-3, fc = 20;
  for (double f : {2.0, 10.0, 20.0, 30.0}) {
    const long N = 20000;
    Eigen::MatrixXd x(N, 1);
    for (long k = 0; k < N; ++k) x(k, 0) = std::sin(2 * M_PI * f * k * T + 0.3);
    const Eigen::MatrixXd y = zero_phase_lowpass(x, fc, T);
    const double ratio = std::tan(M_PI * f * T) / std::tan(M_PI * fc * T);
    const double gain = 1 / (1 + std::pow(ratio, 8));
    const long drop = end_drop_samples(fc, T);
    double worst = 0;
    for (long k = drop; k < N - drop; ++k) worst = std::max(worst, std::abs(y(k, 0) - gain * x(k, 0)));
    EXPECT_LT(worst, 1e-6) << "f = " << f;
  }
}

TEST(ZeroPhaseFilter, ConstantsAndRampsPassUnchanged) {
  // A constant everywhere (each section starts in its steady state); a ramp away from the
  // ends (forward and backward group delays cancel).
  const long N = 5000;
  const double T = 1e-3, fc = 20;
  Eigen::MatrixXd x(N, 2);
  for (long k = 0; k < N; ++k) x(k, 0) = 0.7 - 0.001 * k, x(k, 1) = 3;
  const Eigen::MatrixXd y = zero_phase_lowpass(x, fc, T);
  EXPECT_LT((y.col(1) - x.col(1)).cwiseAbs().maxCoeff(), 1e-12);
  const long drop = end_drop_samples(fc, T);
  EXPECT_LT((y.col(0) - x.col(0)).segment(drop, N - 2 * drop).cwiseAbs().maxCoeff(), 1e-8);
}

TEST(CentralDifferences, ExactOnPolynomials) {
  const double T = 0.01;
  const long N = 50;
  Eigen::MatrixXd q(N, 1), c(N, 1);
  for (long k = 0; k < N; ++k) {
    const double t = k * T;
    q(k, 0) = 1 + 2 * t - 3 * t * t + std::pow(t, 4);
    c(k, 0) = t * t * t - 2 * std::pow(t, 5);
  }
  const Eigen::MatrixXd d1 = central_first_difference(q, T), d2 = central_second_difference(c, T);
  for (long k = 2; k + 2 < N; ++k) {
    const double t = k * T;
    EXPECT_NEAR(d1(k, 0), 2 - 6 * t + 4 * t * t * t, 1e-10);
    EXPECT_NEAR(d2(k, 0), 6 * t - 40 * t * t * t, 1e-8);
  }
}

TEST(ChooseCutoff, AboveTheSignalBelowTheNoise) {
  const double T = 1e-3;
  const long N = 20000;
  std::mt19937 rng(3);
  std::normal_distribution<double> noise(0, 0.003);
  Eigen::MatrixXd clean(N, 1), noisy(N, 1);
  for (long k = 0; k < N; ++k) {
    clean(k, 0) = std::sin(2 * M_PI * 1.0 * k * T) + 0.3 * std::sin(2 * M_PI * 2.0 * k * T);
    noisy(k, 0) = clean(k, 0) + noise(rng);
  }
  const double fn = choose_cutoff(noisy, T);
  EXPECT_GT(fn, 2.0);
  EXPECT_LT(fn, 10.0);
  EXPECT_GT(choose_cutoff(clean, T), 10.0);
  EXPECT_LE(choose_cutoff(clean, T), 0.2 / T);
}

}  // namespace
}  // namespace furuta
