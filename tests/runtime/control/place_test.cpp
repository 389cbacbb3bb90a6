// acker, place and observer_gain: textbook gains, the single Furuta pendulum, repeated poles.
#include "furuta/runtime/control/place.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <limits>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

#include "control_test_util.hpp"
#include "furuta/runtime/model/generated_model.hpp"
#include "furuta/runtime/control/lqr.hpp"
#include "furuta_single.hpp"

namespace furuta {
namespace {

using Eigen::MatrixXd;
using Eigen::VectorXd;
using cd = std::complex<double>;
using Poles = std::vector<cd>;

template <class F>
std::string invalid_argument_message(F f) {
  try {
    f();
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "";
}

// A = [0 1; 20.6 0], B = [0; 1] (an inverted pendulum, Ogata's example).
struct Textbook {
  MatrixXd A = (MatrixXd(2, 2) << 0, 1, 20.6, 0).finished();
  MatrixXd B = (MatrixXd(2, 1) << 0, 1).finished();
  Poles poles = {{-1.8, 2.4}, {-1.8, -2.4}};
};

TEST(Acker, TextbookContinuousGain) {
  // p(s) = s² + 3.6s + 9; A − BK = [0 1; 20.6 − k₁ −k₂]: k₂ = 3.6, k₁ = 29.6.
  const Textbook t;
  const MatrixXd K = acker(t.A, t.B, t.poles);
  ASSERT_EQ(K.rows(), 1);
  ASSERT_EQ(K.cols(), 2);
  EXPECT_NEAR(K(0, 0), 29.6, 1e-13);
  EXPECT_NEAR(K(0, 1), 3.6, 1e-13);
  EXPECT_LT(test::spectrum_distance(eigenvalues(t.A - t.B * K), t.poles), 1e-13);
}

TEST(Acker, DiscreteFurutaSingleAllPolesAt095) {
  GeneratedModel<furuta_single::Model> model;
  const test::SampledModel m = test::linearize_and_sample(model, "upright", 0.01);
  const MatrixXd K = acker(m.d.Phi, m.d.Gamma, Poles(4, 0.95));
  const MatrixXd Acl = m.d.Phi - m.d.Gamma * K;
  // Cayley–Hamilton: (Φ − ΓK − 0.95 I)⁴ = 0 iff the characteristic polynomial is (z − 0.95)⁴.
  const MatrixXd N = Acl - 0.95 * MatrixXd::Identity(4, 4);
  EXPECT_LT((N * N * N * N).cwiseAbs().maxCoeff(), 1e-12);
  // The eigenvalues of a 4-fold root move by (perturbation)^(1/4): ~1e-4 here.
  for (Eigen::Index i = 0; i < 4; ++i)
    EXPECT_LT(std::abs(eigenvalues(Acl)(i) - 0.95), 2e-3);
  // The trace (Σλ = 4 · 0.95) is linear in K, so it is as accurate as K: cond(𝒞) ≈ 7e5 here.
  EXPECT_NEAR(Acl.trace(), 3.8, 1e-10);
}

TEST(Acker, ThrowsForBadArguments) {
  const Textbook t;
  EXPECT_THROW(acker(MatrixXd::Zero(2, 3), t.B, t.poles), std::invalid_argument);
  EXPECT_THROW(acker(t.A, MatrixXd::Ones(2, 2), t.poles), std::invalid_argument);  // 2 inputs
  EXPECT_THROW(acker(MatrixXd(0, 0), MatrixXd(0, 1), {}), std::invalid_argument);
  MatrixXd An = t.A;
  An(0, 0) = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THROW(acker(An, t.B, t.poles), std::invalid_argument);
}

TEST(Acker, ThrowsForTheWrongNumberOfPoles) {
  const Textbook t;
  EXPECT_THROW(acker(t.A, t.B, {-1.0}), std::invalid_argument);
  EXPECT_THROW(acker(t.A, t.B, {-1.0, -2.0, -3.0}), std::invalid_argument);
}

TEST(Acker, ThrowsForPolesNotClosedUnderConjugation) {
  const Textbook t;
  const std::string msg = invalid_argument_message([&] { acker(t.A, t.B, {{-1, 2}, -3.0}); });
  EXPECT_NE(msg.find("closed under complex conjugation: -1+2j has no partner -1-2j"),
            std::string::npos)
      << msg;
  EXPECT_THROW(acker(t.A, t.B, {{-1, 2}, {-1, 2}}), std::invalid_argument);
  // A negligible imaginary part is taken as zero.
  EXPECT_NO_THROW(acker(t.A, t.B, {{-1, 1e-12}, -2.0}));
}

TEST(Acker, ThrowsForAnUncontrollablePair) {
  MatrixXd A(2, 2), B(2, 1);
  A << 1, 0, 0, 2;
  B << 1, 0;
  const std::string msg = invalid_argument_message([&] { acker(A, B, {0.5, 0.6}); });
  EXPECT_NE(msg.find("not controllable"), std::string::npos) << msg;
}

TEST(Place, SingleInputAgreesWithAckermann) {
  const Textbook t;
  const MatrixXd K = place(t.A, t.B, t.poles);
  EXPECT_NEAR(K(0, 0), 29.6, 1e-12);
  EXPECT_NEAR(K(0, 1), 3.6, 1e-12);
}

TEST(Place, RandomMultiInputSystemsWithRealAndComplexPoles) {
  std::mt19937 rng(8);
  for (int trial = 0; trial < 20; ++trial) {
    const int n = 3 + trial % 5, m = 2 + trial % 2;
    const MatrixXd A = test::random_matrix(rng, n, n), B = test::random_matrix(rng, n, m);
    Poles p;
    for (int i = 0; p.size() + 2 <= static_cast<std::size_t>(n) && i < n / 2; ++i) {
      p.push_back({-0.5 - 0.3 * i, 0.2 + 0.4 * i});
      p.push_back({-0.5 - 0.3 * i, -0.2 - 0.4 * i});
    }
    while (p.size() < static_cast<std::size_t>(n)) p.push_back(-1.0 - 0.25 * double(p.size()));
    const MatrixXd K = place(A, B, p);
    ASSERT_EQ(K.rows(), m);
    EXPECT_LT(test::spectrum_distance(eigenvalues(A - B * K), p), 1e-8) << "trial " << trial;
  }
}

TEST(Place, APoleRepeatedUpToTheNumberOfInputs) {
  // Two inputs: 0.9 twice and a complex pair twice is fine, and the closed loop stays
  // diagonalisable, so its eigenvalues are accurate (unlike a Jordan block).
  std::mt19937 rng(9);
  const MatrixXd A = test::random_matrix(rng, 6, 6), B = test::random_matrix(rng, 6, 2);
  const Poles p = {0.9, 0.9, {0.5, 0.2}, {0.5, -0.2}, {0.5, 0.2}, {0.5, -0.2}};
  const MatrixXd K = place(A, B, p);
  EXPECT_LT(test::spectrum_distance(eigenvalues(A - B * K), p), 1e-7);
  const MatrixXd N = A - B * K - 0.9 * MatrixXd::Identity(6, 6);
  EXPECT_EQ(Eigen::FullPivLU<MatrixXd>(N).setThreshold(1e-8).rank(), 4);  // 2 eigenvectors
}

TEST(Place, ThrowsForAPoleRepeatedMoreThanTheNumberOfInputs) {
  std::mt19937 rng(10);
  const MatrixXd A = test::random_matrix(rng, 4, 4), B = test::random_matrix(rng, 4, 2);
  const std::string msg = invalid_argument_message([&] { place(A, B, {0.9, 0.9, 0.9, 0.5}); });
  EXPECT_NE(msg.find("pole 0.9 repeated 3 times exceeds the number of inputs (2)"),
            std::string::npos)
      << msg;
}

TEST(Place, ThrowsForBadArguments) {
  const Textbook t;
  EXPECT_THROW(place(MatrixXd::Zero(2, 3), t.B, t.poles), std::invalid_argument);
  EXPECT_THROW(place(t.A, MatrixXd::Ones(3, 1), t.poles), std::invalid_argument);
  EXPECT_THROW(place(t.A, MatrixXd::Ones(2, 0), t.poles), std::invalid_argument);
  EXPECT_THROW(place(t.A, t.B, {-1.0}), std::invalid_argument);
  EXPECT_THROW(place(t.A, t.B, {{-1, 1}, -1.0}), std::invalid_argument);
  MatrixXd Bn = t.B;
  Bn(1, 0) = std::numeric_limits<double>::infinity();
  EXPECT_THROW(place(t.A, Bn, t.poles), std::invalid_argument);
}

TEST(Place, ThrowsForDependentInputs) {
  MatrixXd A = MatrixXd::Identity(3, 3), B(3, 2);
  B << 1, 2, 0, 0, 1, 2;  // second column = 2 × first
  A(0, 1) = 1, A(1, 2) = 1;
  EXPECT_THROW(place(A, B, {0.1, 0.2, 0.3}), std::invalid_argument);
}

TEST(Place, ThrowsForAnUncontrollablePair) {
  MatrixXd A = MatrixXd::Zero(3, 3), B = MatrixXd::Zero(3, 2);
  A.diagonal() << 1, 2, 3;
  B(0, 0) = 1, B(1, 1) = 1;  // λ = 3 is not reached
  const std::string msg = invalid_argument_message([&] { place(A, B, {0.1, 0.2, 0.3}); });
  EXPECT_NE(msg.find("(A, B) is not controllable: the mode λ = 3"), std::string::npos) << msg;
}

TEST(Place, ThrowsRuntimeErrorForANumericallySingularEigenvectorBasis) {
  // Barely controllable (PBH margin 3e-10 > 1e-10) and two poles 1e-7 apart: the two
  // closed-loop eigenvectors (λI − A)⁻¹B agree to ~1e-17, so X Λ X⁻¹ cannot be formed.
  MatrixXd A(2, 2), B(2, 1);
  A << 1, 0, 0, 2;
  B << 1, 1e-9;
  EXPECT_THROW(place(A, B, {0.1, 0.1 + 1e-7}), std::runtime_error);
}

TEST(ObserverGain, FurutaSingleTwoOutputsPolesRepeatedTwice) {
  // y = [θ1, θ2]; eig(Φ − L D) = {0.7, 0.7, 0.6, 0.6}, and with a repeated complex pair.
  GeneratedModel<furuta_single::Model> model;
  const test::SampledModel m = test::linearize_and_sample(model, "upright", 0.01);
  MatrixXd D(2, 4);
  D << 1, 0, 0, 0, 0, 0, 1, 0;
  for (const Poles& p : {Poles{0.7, 0.7, 0.6, 0.6},
                         Poles{{0.7, 0.1}, {0.7, -0.1}, {0.7, 0.1}, {0.7, -0.1}}}) {
    const MatrixXd L = observer_gain(m.d.Phi, D, p);
    ASSERT_EQ(L.rows(), 4);
    ASSERT_EQ(L.cols(), 2);
    EXPECT_LT(test::spectrum_distance(eigenvalues(m.d.Phi - L * D), p), 1e-10);
  }
}

TEST(ObserverGain, ThrowsForAPoleRepeatedThreeTimesWithTwoOutputs) {
  GeneratedModel<furuta_single::Model> model;
  const test::SampledModel m = test::linearize_and_sample(model, "upright", 0.01);
  MatrixXd D(2, 4);
  D << 1, 0, 0, 0, 0, 0, 1, 0;
  const std::string msg =
      invalid_argument_message([&] { observer_gain(m.d.Phi, D, {0.7, 0.7, 0.7, 0.6}); });
  EXPECT_NE(msg.find("pole 0.7 repeated 3 times exceeds the number of outputs (2)"),
            std::string::npos)
      << msg;
}

TEST(ObserverGain, ThrowsForBadSizesAndUnobservablePairs) {
  GeneratedModel<furuta_single::Model> model;
  const test::SampledModel m = test::linearize_and_sample(model, "upright", 0.01);
  EXPECT_THROW(observer_gain(m.d.Phi, MatrixXd::Ones(2, 3), Poles(4, 0.5)),
               std::invalid_argument);
  EXPECT_THROW(observer_gain(MatrixXd::Zero(4, 3), MatrixXd::Ones(2, 3), Poles(4, 0.5)),
               std::invalid_argument);
  // The arm speed alone does not see the arm angle.
  MatrixXd D(1, 4);
  D << 0, 1, 0, 0;
  const std::string msg =
      invalid_argument_message([&] { observer_gain(m.d.Phi, D, {0.5, 0.6, 0.7, 0.8}); });
  EXPECT_NE(msg.find("(A, C) is not observable"), std::string::npos) << msg;
}

}  // namespace
}  // namespace furuta
