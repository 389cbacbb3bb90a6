// The thesis's linear double-pendulum study (ch. 2): furuta_double linearised upright,
// ZOH with T = 0.01 s, discrete LQR with Q = diag(200, 1, 500, 1, 500, 1), R = 1, and the
// tracking run to x_d = [π/4, 0, …] from x0 = [π, 0, 0, 0.1, 0, −0.1].
//
// With the thesis's parameters one unstable mode (s ≈ 2.08 rad/s, z ≈ 1.021) is nearly
// uncontrollable from the arm torque: its PBH margin is ~3e-5, against 3e-3 … 7e-2 for the
// other modes. The DARE still has a stabilising solution, but a large one (‖X‖ ≈ 2e10) and the
// gain is large (‖K‖∞ ≈ 2e4): holding that mode costs a lot of input. The numbers are printed
// and recorded as test properties.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <complex>
#include <iostream>

#include "control_test_util.hpp"
#include "furuta/runtime/control/controllability.hpp"
#include "furuta/runtime/control/dare.hpp"
#include "furuta/runtime/model/generated_model.hpp"
#include "furuta/runtime/control/lqr.hpp"
#include "furuta_double.hpp"

namespace furuta {
namespace {

using Eigen::MatrixXd;
using Eigen::VectorXd;
using test::kPi;

class ThesisDouble : public ::testing::Test {
 protected:
  GeneratedModel<furuta_double::Model> model;
  test::SampledModel m = test::linearize_and_sample(model, "upright", 0.01);
  MatrixXd Q = (VectorXd(6) << 200, 1, 500, 1, 500, 1).finished().asDiagonal();
  MatrixXd R = MatrixXd::Identity(1, 1);
};

TEST_F(ThesisDouble, OpenLoopIsUnstable) {
  // Two real unstable poles upright (both links fall), the arm's integrator at z = 1.
  int outside = 0;
  for (const std::complex<double>& z : eigenvalues(m.d.Phi)) outside += std::abs(z) > 1.0 + 1e-9;
  EXPECT_EQ(outside, 2);
}

TEST_F(ThesisDouble, PbhMarginsShowANearlyUncontrollableUnstableMode) {
  const std::vector<PbhMode> discrete = pbh_controllability(m.d.Phi, m.d.Gamma);
  const std::vector<PbhMode> continuous = pbh_controllability(m.lin.F, m.lin.G);
  double min_margin = 1.0;
  std::complex<double> weakest;
  for (const PbhMode& mode : discrete) {
    std::cout << "PBH (T = 0.01): z = " << mode.eigenvalue << "  margin " << mode.margin
              << "\n";
    EXPECT_TRUE(mode.full_rank);  // controllable, nominally
    if (mode.margin < min_margin) min_margin = mode.margin, weakest = mode.eigenvalue;
  }
  for (const PbhMode& mode : continuous)
    std::cout << "PBH (continuous): s = " << mode.eigenvalue << "  margin " << mode.margin
              << "\n";
  RecordProperty("min_pbh_margin_discrete", std::to_string(min_margin));
  // The weakest mode is the slower unstable one, s = ln(z)/T ≈ 2.08 rad/s, with a margin two
  // orders of magnitude below the others (measured 3.13e-5; the next is 3.0e-3).
  EXPECT_GT(min_margin, 1e-6);
  EXPECT_LT(min_margin, 1e-4);
  EXPECT_NEAR(std::log(weakest.real()) / 0.01, 2.083, 0.01);
  for (const PbhMode& mode : discrete)
    if (mode.eigenvalue != weakest) {
      EXPECT_GT(mode.margin, 30 * min_margin);
    }
}

TEST_F(ThesisDouble, DiscreteLqrSolvesAndNeedsALargeGain) {
  const RiccatiSolution s = solve_dare(m.d.Phi, m.d.Gamma, Q, R);
  const LqrResult r = dlqr(m.d.Phi, m.d.Gamma, Q, R);
  std::cout << "DARE: residual " << s.residual << " (double evaluation "
            << test::dare_residual_double(m.d.Phi, m.d.Gamma, Q, R, s.X) << "), "
            << s.iterations << " doubling steps, " << s.refinement_steps
            << " Newton steps, ‖X‖_F = " << s.X.norm() << "\n";
  std::cout << "K = " << r.K << "\n|eig(Φ − ΓK)| = "
            << r.closed_loop_eigenvalues.cwiseAbs().transpose() << "\n";
  RecordProperty("dare_residual", std::to_string(s.residual));
  RecordProperty("K_inf_norm", std::to_string(r.K.cwiseAbs().maxCoeff()));
  EXPECT_LE(s.residual, 1e-10);
  EXPECT_LE(test::dare_residual_double(m.d.Phi, m.d.Gamma, Q, R, s.X), 1e-10);
  EXPECT_LT(r.closed_loop_eigenvalues.cwiseAbs().maxCoeff(), 1.0);
  // The nearly uncontrollable mode makes the gain large (measured ‖K‖∞ = 1.96e4, on θ3).
  EXPECT_GT(r.K.cwiseAbs().maxCoeff(), 1e3);
}

TEST_F(ThesisDouble, LinearTrackingReachesTheTargetArmAngle) {
  // u = −K(x − x_d) + pinv(Γ)(I − Φ)x_d on the linear sampled model.
  const LqrResult r = dlqr(m.d.Phi, m.d.Gamma, Q, R);
  VectorXd xd = VectorXd::Zero(6), x(6);
  xd[0] = kPi / 4;
  x << kPi, 0, 0, 0.1, 0, -0.1;
  const VectorXd uff = tracking_feedforward(m.d.Phi, m.d.Gamma, xd);
  EXPECT_LT(uff.cwiseAbs().maxCoeff(), 1e-9);  // the arm angle is cyclic: nothing to hold
  double peak = 0.0;
  for (int k = 0; k < 2000; ++k) {  // 20 s
    const VectorXd u = -r.K * (x - xd) + uff;
    peak = std::max(peak, std::abs(u[0]));
    x = m.d.Phi * x + m.d.Gamma * u;
  }
  std::cout << "tracking: peak |u| = " << peak << " N·m, ‖x(20 s) − x_d‖∞ = "
            << (x - xd).cwiseAbs().maxCoeff() << "\n";
  RecordProperty("tracking_peak_torque", std::to_string(peak));
  EXPECT_LT((x - xd).cwiseAbs().maxCoeff(), 1e-6);
}

}  // namespace
}  // namespace furuta
