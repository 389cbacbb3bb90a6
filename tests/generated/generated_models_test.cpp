// Models built by furuta_add_model() in this build tree (tests/generated/CMakeLists.txt):
//  - furuta_single_float (FLOAT) and furuta_single_baked (BAKE_PARAMETERS, SET m2=0.2) from
//    examples/furuta_single.yaml, checked against the shipped double model furuta_single;
//  - furuta_chain5, from a spec written at build time by `furuta chain --links 5`, checked
//    for H = Hᵀ > 0 and against the numeric Newton–Euler/CRBA chain of the same spec.
#include "furuta_chain5.hpp"
#include "furuta_single.hpp"
#include "furuta_single_baked.hpp"
#include "furuta_single_float.hpp"

#include <gtest/gtest.h>

#include <Eigen/Cholesky>
#include <Eigen/Core>

#include <algorithm>
#include <array>
#include <cmath>
#include <type_traits>
#include <vector>

#include "furuta/modeler/spec.hpp"
#include "furuta/tools/dh_table_from_spec.hpp"
#include "furuta/runtime/dynamics/rigid_body_model.hpp"

namespace {

// States x = [q0, qd0, q1, qd1] and inputs of the single pendulum, away from special angles.
struct SingleSample {
  std::array<double, 4> x;
  double u;
};
const SingleSample kSingleSamples[] = {
    {{0.3, -0.7, 0.2, 1.1}, 0.5},
    {{1.2, 0.4, 2.9, -2.0}, -1.2},
    {{-2.0, 1.5, -0.6, 0.3}, 2.0},
    {{0.0, 0.0, 3.1, 0.0}, 0.0},
};

static_assert(std::is_same_v<furuta_single_float::Scalar, float>);
static_assert(std::is_same_v<furuta_single_baked::Scalar, double>);
static_assert(furuta_single_baked::Model::kBakedParameters);
static_assert(furuta_single_baked::kNumParameters == 0);
static_assert(furuta_single_float::kNumStates == furuta_single::kNumStates);
static_assert(furuta_chain5::kNumJoints == 6, "5 pendulum links and the arm");
static_assert(furuta_chain5::kNumStates == 12);

TEST(GeneratedModels, FloatVariantAgreesWithDoubleModel) {
  const furuta_single::Parameters p;
  const furuta_single_float::Parameters pf;
  for (const SingleSample& s : kSingleSamples) {
    double xdot[4];
    furuta_single::dynamics(s.x.data(), &s.u, p, xdot);
    float xf[4], uf = static_cast<float>(s.u), xdotf[4];
    for (int i = 0; i < 4; ++i) xf[i] = static_cast<float>(s.x[static_cast<std::size_t>(i)]);
    furuta_single_float::dynamics(xf, &uf, pf, xdotf);
    for (int i = 0; i < 4; ++i) {
      // Float rounds the inputs and every operation (eps = 1.2e-7); a few hundred ulps.
      EXPECT_NEAR(xdotf[i], xdot[i], 1e-4 * (1.0 + std::abs(xdot[i])))
          << "xdot[" << i << "] at x = (" << s.x[0] << ", " << s.x[1] << ", " << s.x[2] << ", "
          << s.x[3] << ")";
    }
  }
}

TEST(GeneratedModels, BakedVariantWithOverrideAgreesWithDoubleModel) {
  furuta_single::Parameters p;
  p.m2 = 0.2;  // the SET m2=0.2 of furuta_add_model; I2 = m2 a1²/12 follows from it
  const furuta_single::Parameters defaults;
  const furuta_single_baked::Parameters none;
  for (const SingleSample& s : kSingleSamples) {
    double expected[4], baked[4], with_defaults[4];
    furuta_single::dynamics(s.x.data(), &s.u, p, expected);
    furuta_single::dynamics(s.x.data(), &s.u, defaults, with_defaults);
    furuta_single_baked::dynamics(s.x.data(), &s.u, none, baked);
    double override_effect = 0;
    for (int i = 0; i < 4; ++i) {
      EXPECT_NEAR(baked[i], expected[i], 1e-12 * (1.0 + std::abs(expected[i]))) << "xdot[" << i << "]";
      override_effect = std::max(override_effect, std::abs(with_defaults[i] - expected[i]));
    }
    if (s.u != 0.0) {
      EXPECT_GT(override_effect, 1e-3) << "SET m2=0.2 changes the dynamics";
    }
  }
  double H_expected[4], H_baked[4];
  const double q[2] = {0.4, 1.3};
  furuta_single::mass_matrix(q, p, H_expected);
  furuta_single_baked::mass_matrix(q, none, H_baked);
  for (int i = 0; i < 4; ++i) EXPECT_NEAR(H_baked[i], H_expected[i], 1e-14) << "H[" << i << "]";
}

// Deterministic, well-spread joint states for the 6-joint chain.
std::vector<std::array<double, 12>> chain5_states() {
  std::vector<std::array<double, 12>> states;
  for (int s = 0; s < 5; ++s) {
    std::array<double, 12> x{};
    for (int k = 0; k < 6; ++k) {
      x[static_cast<std::size_t>(2 * k)] = 3.0 * std::sin(1.7 * k + 0.9 * s + 0.2);
      x[static_cast<std::size_t>(2 * k + 1)] = 2.0 * std::cos(2.3 * k - 0.5 * s);
    }
    states.push_back(x);
  }
  return states;
}

TEST(GeneratedModels, Chain5MassMatrixIsSymmetricPositiveDefinite) {
  EXPECT_EQ(furuta_chain5::kNumJoints, 6);
  const furuta_chain5::Parameters p;
  for (const auto& x : chain5_states()) {
    double q[6];
    for (int k = 0; k < 6; ++k) q[k] = x[static_cast<std::size_t>(2 * k)];
    Eigen::Matrix<double, 6, 6, Eigen::RowMajor> H;
    furuta_chain5::mass_matrix(q, p, H.data());
    EXPECT_LE((H - H.transpose()).cwiseAbs().maxCoeff(), 1e-14 * H.cwiseAbs().maxCoeff());
    const Eigen::LLT<Eigen::Matrix<double, 6, 6>> llt(H);
    EXPECT_EQ(llt.info(), Eigen::Success) << "H not positive definite at\n" << H;
    EXPECT_GT(H.diagonal().minCoeff(), 0.0);
  }
}

TEST(GeneratedModels, Chain5AgreesWithNewtonEulerOfItsSpec) {
  const furuta::RigidBodyModel reference(furuta::to_dh_table(furuta::load_spec(FURUTA_CHAIN5_SPEC)));
  furuta::RigidBodyData data(reference);
  ASSERT_EQ(reference.num_joints(), furuta_chain5::kNumJoints);
  ASSERT_EQ(reference.num_inputs(), furuta_chain5::kNumInputs);
  const furuta_chain5::Parameters p;
  const double u = 0.7;
  for (const auto& x : chain5_states()) {
    Eigen::VectorXd q(6);
    for (int k = 0; k < 6; ++k) q[k] = x[static_cast<std::size_t>(2 * k)];
    Eigen::Matrix<double, 6, 6, Eigen::RowMajor> H;
    furuta_chain5::mass_matrix(q.data(), p, H.data());
    const Eigen::MatrixXd H_ref = reference.mass_matrix(q);
    EXPECT_LE((H - H_ref).cwiseAbs().maxCoeff(), 1e-12 * (1.0 + H_ref.cwiseAbs().maxCoeff()));

    double xdot[12], xdot_ref[12];
    furuta_chain5::dynamics(x.data(), &u, p, xdot);
    reference.state_derivative(data, x.data(), &u, xdot_ref);
    for (int i = 0; i < 12; ++i)
      EXPECT_NEAR(xdot[i], xdot_ref[i], 1e-8 * (1.0 + std::abs(xdot_ref[i]))) << "xdot[" << i << "]";
  }
}

}  // namespace
