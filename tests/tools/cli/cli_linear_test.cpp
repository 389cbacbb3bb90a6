// furuta linearize / lqr / place against computations done here, independently:
// the single pendulum's linearisation about upright by hand,
//   H0 = [[I1 + m2 a0², −m2 a0 l1], [−m2 a0 l1, I2 + m2 l1²]],  ∂g/∂q = diag(0, −m2 g l1),
//   q̈ = H0⁻¹(B u − b∘q̇ − ∂g/∂q q),
// Φ, Γ from the series of e^{FT}, the DARE residual and K formula from the JSON's S, and the
// closed-loop eigenvalues of the placed poles.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <complex>
#include <nlohmann/json.hpp>

#include "cli_test_util.hpp"

namespace furuta::test {
namespace {

Eigen::MatrixXd matrix(const nlohmann::json& j) {
  Eigen::MatrixXd M(j.size(), j[0].size());
  for (size_t i = 0; i < j.size(); ++i)
    for (size_t k = 0; k < j[i].size(); ++k) M(i, k) = j[i][k];
  return M;
}

nlohmann::json json_of(const std::string& args) {
  const CliRun r = furuta(args);
  EXPECT_EQ(r.exit_code, 0) << r.err;
  return nlohmann::json::parse(r.out);
}

TEST(Linearize, SinglePendulumMatchesTheHandLinearisation) {
  const auto j = json_of("linearize '" + example("furuta_single") + "' --dt 0.01 --json");
  EXPECT_EQ(j["state"], nlohmann::json({"theta1", "theta1_dot", "theta2", "theta2_dot"}));
  const double m1 = 0.5, m2 = 0.1, a0 = 0.3, a1 = 0.6, l1 = 0.3, b1 = 0.1, b2 = 1e-6, g = 9.81;
  const double I1 = m1 * 4 * a0 * a0 / 12, I2 = m2 * a1 * a1 / 12;
  Eigen::Matrix2d H0;
  H0 << I1 + m2 * a0 * a0, -m2 * a0 * l1, -m2 * a0 * l1, I2 + m2 * l1 * l1;
  const Eigen::Matrix2d Hi = H0.inverse();
  const Eigen::Matrix2d Kq = Eigen::Vector2d(0, -m2 * g * l1).asDiagonal();
  const Eigen::Matrix2d Bq = Eigen::Vector2d(b1, b2).asDiagonal();
  Eigen::Matrix4d F = Eigen::Matrix4d::Zero();
  Eigen::Vector4d G = Eigen::Vector4d::Zero();
  const Eigen::Matrix2d Fq = -Hi * Kq, Fqd = -Hi * Bq;
  for (int i = 0; i < 2; ++i) {
    F(2 * i, 2 * i + 1) = 1;
    for (int k = 0; k < 2; ++k) F(2 * i + 1, 2 * k) = Fq(i, k), F(2 * i + 1, 2 * k + 1) = Fqd(i, k);
    G(2 * i + 1) = Hi(i, 0);
  }
  EXPECT_LT((matrix(j["F"]) - F).cwiseAbs().maxCoeff(), 1e-12);
  EXPECT_LT((matrix(j["G"]) - G).cwiseAbs().maxCoeff(), 1e-12);
  // Φ = Σ (FT)^k / k!, Γ = Σ F^k T^{k+1}/(k+1)! G.
  const double T = 0.01;
  Eigen::Matrix4d Phi = Eigen::Matrix4d::Identity(), term = Eigen::Matrix4d::Identity();
  Eigen::Matrix4d Gamma0 = Eigen::Matrix4d::Identity() * T, gterm = Eigen::Matrix4d::Identity() * T;
  for (int k = 1; k < 25; ++k) {
    term = term * F * T / k;
    Phi += term;
    gterm = gterm * F * T / (k + 1);
    Gamma0 += gterm;
  }
  EXPECT_LT((matrix(j["Phi"]) - Phi).cwiseAbs().maxCoeff(), 1e-12);
  EXPECT_LT((matrix(j["Gamma"]) - Gamma0 * G).cwiseAbs().maxCoeff(), 1e-12);
  EXPECT_EQ(j["rank_controllability"], 4);
  EXPECT_EQ(j["rank_observability"], 4);
  // One eigenvalue of Φ is 1 (the arm angle), one outside the unit circle (upright).
  double largest = 0;
  for (const auto& e : j["eig_Phi"]) largest = std::max(largest, std::hypot(e[0].get<double>(), e[1].get<double>()));
  EXPECT_GT(largest, 1.0);
}

TEST(Lqr, GainSolvesTheRiccatiEquation) {
  const std::string spec = example("furuta_single");
  const auto lin = json_of("linearize '" + spec + "' --dt 0.01 --json");
  const auto j = json_of("lqr '" + spec + "' --dt 0.01 --q-diag 1,0,1,0 --r 1 --json");
  const Eigen::MatrixXd A = matrix(lin["Phi"]), B = matrix(lin["Gamma"]), S = matrix(j["S"]), K = matrix(j["K"]);
  Eigen::MatrixXd Q = Eigen::MatrixXd::Zero(4, 4);
  Q(0, 0) = Q(2, 2) = 1;
  const Eigen::MatrixXd R = Eigen::MatrixXd::Identity(1, 1);
  const Eigen::MatrixXd M = R + B.transpose() * S * B;
  const Eigen::MatrixXd residual = A.transpose() * S * A - S -
                                   A.transpose() * S * B * M.inverse() * B.transpose() * S * A + Q;
  EXPECT_LT(residual.norm() / S.norm(), 1e-12);
  EXPECT_LT((K - M.inverse() * B.transpose() * S * A).norm() / K.norm(), 1e-12);
  const Eigen::VectorXcd eig = (A - B * K).eigenvalues();
  for (int i = 0; i < eig.size(); ++i) EXPECT_LT(std::abs(eig[i]), 1.0);
  EXPECT_EQ(j["eig_closed_loop"].size(), 4u);
  EXPECT_FALSE(j.contains("warning"));
}

TEST(Lqr, ThesisDoublePendulumWarnsOfANearlyUncontrollableMode) {
  const auto j = json_of("lqr '" + example("furuta_double") + "' --q-diag 200,0,500,0,500,0 --json");
  ASSERT_TRUE(j.contains("warning"));
  EXPECT_NE(j["warning"].get<std::string>().find("nearly uncontrollable"), std::string::npos);
  EXPECT_LT(j["min_pbh_margin"].get<double>(), 1e-3);
  EXPECT_LT(j["min_pbh_margin_best_units"].get<double>(), 1e-2);
  EXPECT_GE(j["min_pbh_margin_best_units"].get<double>(), j["min_pbh_margin"].get<double>());
  double kmax = 0;
  for (const auto& k : j["K"][0]) kmax = std::max(kmax, std::abs(k.get<double>()));
  EXPECT_GT(kmax, 1e3);
}

// The "nearly uncontrollable" warning judges the PBH margin in the units that suit each mode
// best: a small rig (QUBE-Servo 2: inertias ~1e-4 kg m^2, Gamma ~ 40 in N m) has plain margins
// ~2e-4 from its units alone, yet a moderate LQR gain; the thesis's double keeps its warning.
TEST(Linearize, SmallRigIsNotWarnedTheThesisDoubleIs) {
  const auto qube = json_of("linearize '" + std::string(FURUTA_CLI_TEST_DIR) + "/qube_servo2.yaml' --json");
  EXPECT_TRUE(qube["warnings"].empty()) << qube["warnings"].dump();
  double plain = 1;
  for (const auto& m : qube["pbh"]) {
    plain = std::min(plain, m["margin"].get<double>());
    EXPECT_GT(m["scaled_margin"].get<double>(), 1e-2);
  }
  EXPECT_LT(plain, 1e-3);  // what the unit-dependent margin said
  const auto lqr = json_of("lqr '" + std::string(FURUTA_CLI_TEST_DIR) + "/qube_servo2.yaml' --q-diag 1,1,1,1 --json");
  EXPECT_FALSE(lqr.contains("warning"));
  double kmax = 0;
  for (const auto& k : lqr["K"][0]) kmax = std::max(kmax, std::abs(k.get<double>()));
  EXPECT_LT(kmax, 5.0);
  const auto dbl = json_of("linearize '" + example("furuta_double") + "' --json");
  ASSERT_EQ(dbl["warnings"].size(), 1u) << dbl["warnings"].dump();
  EXPECT_NE(dbl["warnings"][0].get<std::string>().find("nearly uncontrollable"), std::string::npos);
}

TEST(Place, WarnsOfUnstableAndRepeatedPoles) {
  const std::string spec = example("furuta_single");
  const auto ok = json_of("place '" + spec + "' --poles 0.9+0.1j,0.9-0.1j,0.8,0.85 --json");
  EXPECT_TRUE(ok["warnings"].empty()) << ok["warnings"].dump();
  const auto unstable = json_of("place '" + spec + "' --poles 1.2,0.9,0.8,0.85 --json");
  ASSERT_EQ(unstable["warnings"].size(), 1u) << unstable["warnings"].dump();
  EXPECT_NE(unstable["warnings"][0].get<std::string>().find("not inside the unit circle"), std::string::npos);
  const auto repeated = json_of("place '" + spec + "' --poles 0.9,0.9,0.8,0.85 --json");
  bool said = false;
  for (const auto& w : repeated["warnings"]) said |= w.get<std::string>().find("repeated") != std::string::npos;
  EXPECT_TRUE(said) << repeated["warnings"].dump();
  const CliRun text = furuta("place '" + spec + "' --poles 1,0.9,0.8,0.85");
  EXPECT_EQ(text.exit_code, 0) << text.err;
  EXPECT_NE(text.out.find("warning: pole 1 is not inside the unit circle"), std::string::npos) << text.out;
}

TEST(Place, ClosedLoopHasTheRequestedPoles) {
  const std::string spec = example("furuta_single");
  const auto lin = json_of("linearize '" + spec + "' --json");
  const auto j = json_of("place '" + spec + "' --poles 0.9+0.1j,0.9-0.1j,0.8,0.85 --json");
  const Eigen::MatrixXd A = matrix(lin["Phi"]), B = matrix(lin["Gamma"]), K = matrix(j["K"]);
  Eigen::VectorXcd eig = (A - B * K).eigenvalues();
  std::vector<std::complex<double>> want = {{0.9, 0.1}, {0.9, -0.1}, {0.8, 0}, {0.85, 0}};
  for (const auto& w : want) {
    double best = 1;
    for (int i = 0; i < eig.size(); ++i) best = std::min(best, std::abs(eig[i] - w));
    EXPECT_LT(best, 1e-9) << w;
  }
}

TEST(LinearCommands, BadInputExitsWithTwo) {
  const std::string spec = example("furuta_single");
  EXPECT_EQ(furuta("lqr '" + spec + "' --q-diag 1,0,1").exit_code, 2);
  const CliRun neg = furuta("lqr '" + spec + "' --q-diag 1,0,1,0 --r -1");
  EXPECT_EQ(neg.exit_code, 2);
  EXPECT_NE(neg.err.find("R"), std::string::npos) << neg.err;
  EXPECT_EQ(furuta("place '" + spec + "' --poles 0.9,0.9").exit_code, 2);
  EXPECT_EQ(furuta("place '" + spec + "' --poles 0.9,0.8,0.7,abc").exit_code, 2);
  const CliRun at = furuta("linearize '" + spec + "' --at 0,1");
  EXPECT_EQ(at.exit_code, 2);
  EXPECT_NE(at.err.find("equilibrium"), std::string::npos) << at.err;
  const CliRun unknown = furuta("linearize '" + spec + "' --at sideways");
  EXPECT_EQ(unknown.exit_code, 2) << unknown.err;
}

}  // namespace
}  // namespace furuta::test
