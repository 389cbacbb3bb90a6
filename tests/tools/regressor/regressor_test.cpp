// Y(q, q̇, q̈) π against the dynamics of the generated kernels' program: the regressor is
// derived from the body energies in π (Lagrange, column by column), the program from the
// mass matrix and its Christoffel symbols (symbolic_model.cpp), so the two share only the
// kinematics. For every example spec:
//   Y π = H q̈ + h + g − Q(q̇, u = 0)
// at 1,000 random states, to 1e-12 relative to the size of the terms.
#include "furuta/modeler/regressor.hpp"

#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <random>

#include "furuta/tools/program_model.hpp"

namespace furuta {
namespace {

ModelSpec example(const std::string& name) {
  const std::string dir = name == "single_coulomb" ? "/tests/tools/physics/" : "/examples/";
  return load_spec(std::string(FURUTA_SOURCE_DIR) + dir + name + ".yaml");
}

void check_example(const std::string& name) {
  const auto t0 = std::chrono::steady_clock::now();
  const ModelSpec spec = example(name);
  const Regressor r = derive_regressor(spec);
  const RegressorEvaluator E(r);
  const Eigen::VectorXd pi = regressor_parameter_values(r);
  const ProgramModel model = make_program_model(spec);
  const auto t1 = std::chrono::steady_clock::now();
  const int n = r.n;
  ASSERT_EQ(n, model.num_joints());
  // The smooth sign's velocity per joint (docs/spec-format.md, "Friction").
  std::vector<double> smoothing;
  for (int j : spec.joint_rows()) smoothing.push_back(spec.evaluate(spec.rows[static_cast<std::size_t>(j)].smoothing));
  ASSERT_EQ(r.p, static_cast<int>(pi.size()));
  std::mt19937 rng(2024);
  std::uniform_real_distribution<double> angle(-M_PI, M_PI), rate(-4, 4);
  double worst = 0;
  for (int s = 0; s < 1000; ++s) {
    Eigen::VectorXd q(n), qd(n), qdd(n), sigma(n), u = Eigen::VectorXd::Zero(model.num_inputs());
    for (int i = 0; i < n; ++i) {
      q[i] = angle(rng);
      qd[i] = rate(rng);
      qdd[i] = rate(rng);
      // Half the states near rest, where the smooth sign turns.
      if (s % 2) qd[i] *= 1e-2;
      sigma[i] = std::tanh(qd[i] / smoothing[static_cast<std::size_t>(i)]);
    }
    Eigen::MatrixXd H(n, n);
    Eigen::VectorXd h(n), g(n), Q(n);
    double* outH[] = {H.data()};  // symmetric: row-major = column-major
    double* outh[] = {h.data()};
    double* outg[] = {g.data()};
    double* outQ[] = {Q.data()};
    model.run(KernelId::kMassMatrix, q.data(), nullptr, nullptr, outH);
    model.run(KernelId::kBiasForces, q.data(), qd.data(), nullptr, outh);
    model.run(KernelId::kGravityForces, q.data(), nullptr, nullptr, outg);
    model.run(KernelId::kGeneralizedForces, nullptr, qd.data(), u.data(), outQ);
    const Eigen::VectorXd tau = H * qdd + h + g - Q;
    const Eigen::VectorXd Ypi = E.evaluate(q, qd, qdd, sigma) * pi;
    const double scale = (H * qdd).cwiseAbs().maxCoeff() + h.cwiseAbs().maxCoeff() +
                         g.cwiseAbs().maxCoeff() + Q.cwiseAbs().maxCoeff();
    worst = std::max(worst, (Ypi - tau).cwiseAbs().maxCoeff() / scale);
  }
  const auto t2 = std::chrono::steady_clock::now();
  EXPECT_LT(worst, 1e-12) << name;
  std::printf("%s: %d joints, %d parameters, derivation %.2f s, 1000 states %.2f s, worst %.2e\n",
              name.c_str(), n, r.p, std::chrono::duration<double>(t1 - t0).count(),
              std::chrono::duration<double>(t2 - t1).count(), worst);
}

TEST(Regressor, MatchesTheDynamicsSingle) { check_example("furuta_single"); }
TEST(Regressor, MatchesTheDynamicsDouble) { check_example("furuta_double"); }
TEST(Regressor, MatchesTheDynamicsDoubleRig) { check_example("furuta_double_rig"); }
TEST(Regressor, MatchesTheDynamicsTriple) { check_example("furuta_triple"); }
TEST(Regressor, MatchesTheDynamicsTripleRig) { check_example("furuta_triple_rig"); }
// Coulomb friction and torque offsets on both joints (tests/tools/physics/single_coulomb.yaml).
TEST(Regressor, MatchesTheDynamicsWithCoulombFrictionAndOffsets) { check_example("single_coulomb"); }

// The parameter order and names of the header, and π from the spec's numbers by hand for
// the single pendulum (thesis ch. 2 parameters).
TEST(Regressor, ParametersOfTheSinglePendulum) {
  const Regressor r = derive_regressor(example("furuta_single"));
  ASSERT_EQ(r.p, 2 * 10 + 2 * 3);
  EXPECT_EQ(r.parameters[0].name, "m_theta1");
  EXPECT_EQ(r.parameters[4].name, "Ixx_theta1");
  EXPECT_EQ(r.parameters[11].name, "mcx_theta2");
  EXPECT_EQ(r.parameters[19].name, "Izz_theta2");
  EXPECT_EQ(r.parameters[20].name, "b_theta1");
  EXPECT_EQ(r.parameters[21].name, "fc_theta1");
  EXPECT_EQ(r.parameters[22].name, "tau0_theta1");
  EXPECT_EQ(r.parameters[25].name, "tau0_theta2");
  const Eigen::VectorXd pi = regressor_parameter_values(r);
  const double m1 = 0.5, m2 = 0.1, a0 = 0.3, a1 = 0.6, l1 = 0.3;
  const double I1 = m1 * 4 * a0 * a0 / 12, I2 = m2 * a1 * a1 / 12;
  const double c1 = -a0, c2 = l1 - a1;  // x of the centres of mass
  EXPECT_DOUBLE_EQ(pi[0], m1);
  EXPECT_DOUBLE_EQ(pi[1], m1 * c1);
  EXPECT_DOUBLE_EQ(pi[4], 0.0);                 // Ixx about the origin: no y, z offset
  EXPECT_DOUBLE_EQ(pi[7], I1 + m1 * c1 * c1);   // Iyy
  EXPECT_DOUBLE_EQ(pi[9], I1 + m1 * c1 * c1);   // Izz
  EXPECT_DOUBLE_EQ(pi[10], m2);
  EXPECT_DOUBLE_EQ(pi[11], m2 * c2);
  EXPECT_DOUBLE_EQ(pi[19], I2 + m2 * c2 * c2);
  EXPECT_DOUBLE_EQ(pi[20], 0.1);
  EXPECT_DOUBLE_EQ(pi[23], 1e-6);
  EXPECT_EQ(pi[21], 0.0);
  EXPECT_EQ(pi[22], 0.0);
}

// The friction columns: +q̇_i, +σ_i and −1 in row i only.
TEST(Regressor, FrictionColumns) {
  const Regressor r = derive_regressor(example("furuta_double"));
  const RegressorEvaluator E(r);
  Eigen::VectorXd q(3), qd(3), qdd(3), sigma(3);
  q << 0.1, 0.2, 0.3;
  qd << 0.4, -0.5, 0.6;
  qdd << 0.7, 0.8, -0.9;
  sigma << 0.25, -0.5, 0.75;
  const Eigen::MatrixXd Y = E.evaluate(q, qd, qdd, sigma);
  const int first = r.p - 3 * r.n;
  for (int j = 0; j < r.n; ++j)
    for (int i = 0; i < r.n; ++i) {
      EXPECT_EQ(Y(i, first + 3 * j), i == j ? qd[j] : 0.0);
      EXPECT_EQ(Y(i, first + 3 * j + 1), i == j ? sigma[j] : 0.0);
      EXPECT_EQ(Y(i, first + 3 * j + 2), i == j ? -1.0 : 0.0);
    }
  EXPECT_THROW(E.evaluate(q.head(2), qd, qdd, sigma), std::invalid_argument);
}

}  // namespace
}  // namespace furuta
