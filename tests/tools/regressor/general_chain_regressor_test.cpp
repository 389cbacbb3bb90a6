// The regressor and its base parameters beyond the examples' structure: a body fixed to the
// base (never moves: its columns vanish), a body on a fixed row (it moves with the joint
// before it), full inertia tensors with products of inertia, centres of mass off every axis,
// joint offsets, parallel and twisted axes (sin/cos of 15° and −20° are symbols of the normal
// form, so some coefficients β are not rational: they stay numbers), both DH conventions.
// Checks, as for the examples: Y π = H q̈ + h + g − Q(u = 0) from the generated kernels'
// program; the count of base parameters = the rank (singular values) of the stacked
// regressor; Y π = Y_base π_base for the spec's π and for a random π.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "furuta/modeler/base_parameters.hpp"
#include "furuta/tools/program_model.hpp"

#include "regressor_test_util.hpp"

namespace furuta {
namespace {

std::string general_spec(bool modified, bool twisted) {
  const std::string t1 = twisted ? " alpha: 15deg," : "", t2 = twisted ? " alpha: -20deg," : "";
  const std::string I1 = "[[0.005, 0.0004, -0.0003], [0.0004, 0.006, 0.0002], [-0.0003, 0.0002, 0.007]]";
  const std::string I2 = "[[0.0006, 0.00005, 0.0001], [0.00005, 0.0041, -0.00002], [0.0001, -0.00002, 0.0043]]";
  const std::string I3 = "[[0.001, 0.0001, 0.0], [0.0001, 0.002, 0.0002], [0.0, 0.0002, 0.0025]]";
  return std::string("name: general\nconvention: ") + (modified ? "modified" : "standard") +
         "\ngravity: g\nparameters:\n  g: {value: 9.81}\n  L: {value: 0.4}\n"
         "dh:\n"
         "  - {name: base, type: fixed, d: 0.05, theta: 10deg,"
         " link: {mass: 1.5, com: [0.01, -0.02, 0.03], inertia: " + I1 + "}}\n"
         "  - {name: arm, actuated: true, a: 0.25, d: 0.02, alpha: -90deg, theta: 5deg,"
         " friction: 0.02, link: {mass: 0.35, com: [-0.19, 0.012, -0.008], inertia: " + I1 + "}}\n"
         "  - {name: bracket, type: fixed, a: 0.07, alpha: -90deg, theta: -90deg,"
         " link: {mass: 0.05, com: [0.01, 0.02, -0.01], inertia: " + I3 + "}}\n"
         "  - {name: link1, a: L, d: 0.03," + t1 + " theta: 0.2, friction: 0.003,"
         " link: {mass: 0.12, com: [-0.23, 0.011, 0.007], inertia: " + I2 + "}}\n"
         "  - {name: link2, a: 0.3," + t2 + " friction: 0.001,"
         " link: {mass: 0.07, com: [-0.14, -0.006, 0.009], inertia: " + I2 + "}}\n";
}

void check(bool modified, bool twisted, int states) {
  const ModelSpec spec = parse_spec(general_spec(modified, twisted), "general.yaml");
  const Regressor r = derive_regressor(spec);
  const RegressorEvaluator E(r);
  const Eigen::VectorXd pi = regressor_parameter_values(r);
  const ProgramModel model = make_program_model(spec);
  const int n = r.n;
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> U(-3, 3);
  double worst = 0;
  for (int s = 0; s < states; ++s) {
    Eigen::VectorXd q(n), qd(n), qdd(n), sigma = Eigen::VectorXd::Zero(n),
        u = Eigen::VectorXd::Zero(model.num_inputs());
    for (int i = 0; i < n; ++i) q[i] = U(rng), qd[i] = U(rng), qdd[i] = U(rng);
    Eigen::MatrixXd H(n, n);
    Eigen::VectorXd h(n), g(n), Q(n);
    double* oH[] = {H.data()};
    double* oh[] = {h.data()};
    double* og[] = {g.data()};
    double* oQ[] = {Q.data()};
    model.run(KernelId::kMassMatrix, q.data(), nullptr, nullptr, oH);
    model.run(KernelId::kBiasForces, q.data(), qd.data(), nullptr, oh);
    model.run(KernelId::kGravityForces, q.data(), nullptr, nullptr, og);
    model.run(KernelId::kGeneralizedForces, nullptr, qd.data(), u.data(), oQ);
    const Eigen::VectorXd tau = H * qdd + h + g - Q;
    const double scale = (H * qdd).cwiseAbs().maxCoeff() + h.cwiseAbs().maxCoeff() +
                         g.cwiseAbs().maxCoeff() + Q.cwiseAbs().maxCoeff();
    worst = std::max(worst, (E.evaluate(q, qd, qdd, sigma) * pi - tau).cwiseAbs().maxCoeff() / scale);
  }
  EXPECT_LT(worst, 1e-12);

  // The body fixed to the base never moves: its ten columns are zero.
  for (int k = 0; k < 10; ++k) {
    bool absent = false;
    const BaseParameters b = find_base_parameters(r);
    for (int a : b.absent) absent = absent || a == k;
    EXPECT_TRUE(absent) << r.parameters[k].name;
    if (!absent) break;
  }
  const BaseParameters b = find_base_parameters(r);
  const Eigen::MatrixXd A = stacked_regressor(E, n, 3 * r.p, 77);
  EXPECT_EQ(static_cast<int>(b.base.size()), test::svd_rank(A));
  Eigen::VectorXd rand_pi(r.p);
  for (int k = 0; k < r.p; ++k) rand_pi[k] = U(rng);
  for (const Eigen::VectorXd& p : {pi, rand_pi}) {
    Eigen::VectorXd pib = Eigen::VectorXd::Zero(b.base.size());
    for (size_t j = 0; j < b.base.size(); ++j)
      for (const BaseParameterTerm& t : b.base[j].terms)
        pib[static_cast<Eigen::Index>(j)] += t.value * p[t.column];
    const Eigen::VectorXd full = A * p;
    EXPECT_LT((full - base_regressor(A, b) * pib).cwiseAbs().maxCoeff() / full.cwiseAbs().maxCoeff(),
              1e-10);
  }
  int exact = 0;
  for (const BaseParameter& B : b.base) exact += B.exact;
  std::printf("modified %d twisted %d: %zu base parameters of %d (%d exact), rank %d\n",
              modified, twisted, b.base.size(), r.p, exact, b.rank);
}

TEST(GeneralChainRegressor, StandardParallel) { check(false, false, 300); }
TEST(GeneralChainRegressor, ModifiedParallel) { check(true, false, 300); }
TEST(GeneralChainRegressor, StandardTwisted) { check(false, true, 100); }
TEST(GeneralChainRegressor, ModifiedTwisted) { check(true, true, 100); }

}  // namespace
}  // namespace furuta
