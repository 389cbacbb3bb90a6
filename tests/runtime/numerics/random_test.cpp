// NoiseStream: reproducible, independent per (seed, stream), N(0, 1) moments, @throws.
#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>
#include <vector>

#include "furuta/runtime/numerics/random.hpp"

namespace furuta {
namespace {

std::vector<double> draws(std::uint64_t seed, std::uint64_t stream, int n) {
  NoiseStream s(seed, stream);
  std::vector<double> v;
  for (int i = 0; i < n; ++i) v.push_back(s.standard_normal());
  return v;
}

TEST(NoiseStream, SameSeedAndStreamGiveTheSameSequence) {
  EXPECT_EQ(draws(42, 7, 1000), draws(42, 7, 1000));
}

TEST(NoiseStream, DifferentSeedsOrStreamsGiveDifferentSequences) {
  const std::vector<double> a = draws(42, 7, 100);
  EXPECT_NE(a, draws(43, 7, 100));
  EXPECT_NE(a, draws(42, 8, 100));
  // The high halves of seed and stream matter too.
  EXPECT_NE(draws(1, 0, 10), draws(1ULL | (1ULL << 32), 0, 10));
  EXPECT_NE(draws(1, 0, 10), draws(1, 1ULL << 32, 10));
}

TEST(NoiseStream, StandardNormalHasUnitMomentsAndNoLagCorrelation) {
  const int n = 200000;
  const std::vector<double> v = draws(1, 0, n);
  double m = 0, m2 = 0, m4 = 0, lag = 0;
  for (int i = 0; i < n; ++i) {
    m += v[i];
    m2 += v[i] * v[i];
    m4 += std::pow(v[i], 4);
    if (i) lag += v[i] * v[i - 1];
  }
  m /= n, m2 /= n, m4 /= n, lag /= n;
  // Standard errors: mean 1/√n, variance √(2/n), fourth moment √(96/n), lag-1 1/√n.
  const double se = 1 / std::sqrt(static_cast<double>(n));
  EXPECT_LT(std::abs(m), 4 * se);
  EXPECT_LT(std::abs(m2 - 1), 4 * std::sqrt(2.0) * se);
  EXPECT_LT(std::abs(m4 - 3), 4 * std::sqrt(96.0) * se);
  EXPECT_LT(std::abs(lag), 4 * se);
}

TEST(NoiseStream, NormalScalesAndUniformStaysInRange) {
  NoiseStream a(9, 1), b(9, 1);
  for (int i = 0; i < 100; ++i) EXPECT_EQ(a.normal(0.25), 0.25 * b.standard_normal());
  NoiseStream c(9, 2);
  for (int i = 0; i < 1000; ++i) {
    const double u = c.uniform();
    EXPECT_GE(u, 0.0);
    EXPECT_LT(u, 1.0);
  }
  // σ = 0 still advances the stream.
  NoiseStream d(9, 1), e(9, 1);
  d.normal(0.0);
  e.standard_normal();
  EXPECT_EQ(d.standard_normal(), e.standard_normal());
}

TEST(NoiseStream, ThrowsForABadSigma) {
  NoiseStream s(1, 1);
  EXPECT_THROW(s.normal(-1.0), std::invalid_argument);
  EXPECT_THROW(s.normal(std::nan("")), std::invalid_argument);
  EXPECT_THROW(s.normal(INFINITY), std::invalid_argument);
}

}  // namespace
}  // namespace furuta
