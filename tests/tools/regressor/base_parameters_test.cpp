// The base parameters: their count against the numerical rank of the stacked regressor
// computed here independently (singular values, other random states), Y π = Y_base π_base
// with the reconstructed coefficients, and the single pendulum's groupings worked out by
// hand.
#include "furuta/modeler/base_parameters.hpp"

#include <gtest/gtest.h>

#include <chrono>
#include <random>

#include "regressor_test_util.hpp"

namespace furuta {
namespace {

ModelSpec example(const std::string& name) {
  return load_spec(std::string(FURUTA_SOURCE_DIR) + "/examples/" + name + ".yaml");
}

void check_example(const std::string& name) {
  const auto t0 = std::chrono::steady_clock::now();
  const Regressor r = derive_regressor(example(name));
  const auto t1 = std::chrono::steady_clock::now();
  const BaseParameters b = find_base_parameters(r);
  const auto t2 = std::chrono::steady_clock::now();
  const RegressorEvaluator E(r);
  const Eigen::MatrixXd A = stacked_regressor(E, r.n, 3 * r.p, 99);
  EXPECT_EQ(static_cast<int>(b.base.size()), test::svd_rank(A)) << name;
  EXPECT_EQ(static_cast<int>(b.base.size()), b.rank) << name;
  // Y π = Y_base π_base, with π_base from the β values.
  const Eigen::VectorXd pi = regressor_parameter_values(r);
  Eigen::VectorXd pib(b.base.size());
  for (size_t j = 0; j < b.base.size(); ++j) {
    double v = 0;
    for (const BaseParameterTerm& t : b.base[j].terms) v += t.value * pi[t.column];
    pib[static_cast<Eigen::Index>(j)] = v;
    EXPECT_NEAR(v, b.base[j].value, 1e-15 * (1 + std::abs(v)));
    EXPECT_TRUE(b.base[j].exact) << name << ": " << b.combination(r, static_cast<int>(j));
  }
  // The absent columns are zero and the base columns span every column: random π too.
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> U(-1, 1);
  Eigen::VectorXd rand_pi(r.p);
  for (int k = 0; k < r.p; ++k) rand_pi[k] = U(rng);
  Eigen::VectorXd rand_pib = Eigen::VectorXd::Zero(b.base.size());
  for (size_t j = 0; j < b.base.size(); ++j)
    for (const BaseParameterTerm& t : b.base[j].terms)
      rand_pib[static_cast<Eigen::Index>(j)] += t.value * rand_pi[t.column];
  const Eigen::MatrixXd Yb = base_regressor(A, b);
  const double e1 = (A * pi - Yb * pib).cwiseAbs().maxCoeff() / (A * pi).cwiseAbs().maxCoeff();
  const double e2 =
      (A * rand_pi - Yb * rand_pib).cwiseAbs().maxCoeff() / (A * rand_pi).cwiseAbs().maxCoeff();
  EXPECT_LT(e1, 1e-12) << name;
  EXPECT_LT(e2, 1e-12) << name;
  std::printf("%s: %zu base parameters of %d, derivation %.2f s, base parameters %.2f s\n",
              name.c_str(), b.base.size(), r.p, std::chrono::duration<double>(t1 - t0).count(),
              std::chrono::duration<double>(t2 - t1).count());
}

TEST(BaseParameters, CountIsTheRankSingle) { check_example("furuta_single"); }
TEST(BaseParameters, CountIsTheRankDouble) { check_example("furuta_double"); }
TEST(BaseParameters, CountIsTheRankDoubleRig) { check_example("furuta_double_rig"); }
TEST(BaseParameters, CountIsTheRankTriple) { check_example("furuta_triple"); }
TEST(BaseParameters, CountIsTheRankTripleRig) { check_example("furuta_triple_rig"); }

const BaseParameterTerm* find_term(const Regressor& r, const BaseParameter& B,
                                   const std::string& name) {
  for (const BaseParameterTerm& t : B.terms)
    if (r.parameters[t.column].name == name) return &t;
  return nullptr;
}

// Single pendulum (examples/furuta_single.yaml), by hand. The arm turns about z0, which is
// −y1 in its own frame (α0 = −90°), so the thesis's arm inertia about the vertical axis is
// Iyy_theta1 here. A point at c (frame 1) lies at horizontal distance² (a0 + c_x)² + c_z²
// from the motor axis, so the arm's moment of inertia about it is
// Iyy_theta1 + 2 a0 mcx_theta1 + a0² m_theta1. The pendulum's frame 3 sits at its tip, at
// a1 along x3 from the pivot, and z3 is radial; a point at (x, y, z) in frame 3 lies at
// horizontal distance² (a0 + z)² + t², t = (a1 + x) cos ψ − y sin ψ, whose part free of ψ
// (in the normal form cos² = 1 − sin²) is (a0 + z)² + (a1 + x)²: the pendulum adds
// Iyy_theta2 + (a0² + a1²) m_theta2 + 2 a0 mcz_theta2 + 2 a1 mcx_theta2, and with
// mcx_theta2 + a1 m_theta2 a base parameter of its own (the first moment about the pivot),
// m_theta2 is left with a0² − a1². In the spec's parameters the group is I1 + m2 a0² + …:
// the arm's inertia is seen only together with m2 a0², and the balanced arm's mass not at all.
TEST(BaseParameters, SinglePendulumGroupings) {
  const ModelSpec spec = example("furuta_single");
  const Regressor r = derive_regressor(spec);
  const BaseParameters b = find_base_parameters(r);
  const BaseParameter* arm = nullptr;
  for (const BaseParameter& B : b.base)
    if (r.parameters[B.column].name == "Iyy_theta1") arm = &B;
  ASSERT_NE(arm, nullptr);
  const GiNaC::ex a0 = spec.find_parameter("a0")->symbol, a1 = spec.find_parameter("a1")->symbol;
  auto beta = [&](const std::string& name) {
    const BaseParameterTerm* t = find_term(r, *arm, name);
    EXPECT_NE(t, nullptr) << name;
    return t ? t->beta : GiNaC::ex(0);
  };
  auto same = [](const GiNaC::ex& a, const GiNaC::ex& b) { return (a - b).expand().is_zero(); };
  EXPECT_TRUE(same(beta("m_theta1"), a0 * a0)) << beta("m_theta1");
  EXPECT_TRUE(same(beta("mcx_theta1"), 2 * a0)) << beta("mcx_theta1");
  EXPECT_TRUE(same(beta("m_theta2"), a0 * a0 - a1 * a1)) << beta("m_theta2");
  EXPECT_TRUE(same(beta("mcz_theta2"), 2 * a0)) << beta("mcz_theta2");
  EXPECT_TRUE(same(beta("Iyy_theta2"), 1)) << beta("Iyy_theta2");
  EXPECT_EQ(arm->terms.size(), 6u);
  for (const BaseParameter& B : b.base)
    if (r.parameters[B.column].name == "mcx_theta2") {
      ASSERT_EQ(B.terms.size(), 2u);
      EXPECT_EQ(r.parameters[B.terms[1].column].name, "m_theta2");
      EXPECT_TRUE(same(B.terms[1].beta, a1));
    }
  // In the spec's parameters: I1 once, with m2 a0² beside it; m1 nowhere.
  const GiNaC::ex I1 = spec.find_parameter("I1")->symbol, m1 = spec.find_parameter("m1")->symbol,
                  m2 = spec.find_parameter("m2")->symbol;
  EXPECT_TRUE(arm->expression.coeff(I1, 1).is_equal(1)) << arm->expression;
  EXPECT_TRUE(arm->expression.coeff(m2, 1).coeff(a0, 2).is_equal(1)) << arm->expression;
  for (const BaseParameter& B : b.base) {
    EXPECT_FALSE(B.expression.has(m1)) << B.expression;
    if (&B != arm) {
      EXPECT_FALSE(B.expression.has(I1)) << B.expression;
    }
    if (&B == arm) continue;
    EXPECT_EQ(find_term(r, B, "Iyy_theta1"), nullptr);
    EXPECT_EQ(find_term(r, B, "m_theta1"), nullptr);
    EXPECT_EQ(find_term(r, B, "mcx_theta1"), nullptr);
  }
  // The arm's Ixx, Ixy, Ixz, Iyz, Izz, mcy and mcz never appear (it turns about y1 only).
  for (const char* name : {"Ixx_theta1", "Ixy_theta1", "Iyz_theta1", "Izz_theta1",
                           "Ixz_theta1", "mcy_theta1", "mcz_theta1"}) {
    bool absent = false;
    for (int k : b.absent) absent = absent || r.parameters[k].name == name;
    EXPECT_TRUE(absent) << name;
  }
  // 8 inertial base parameters (the arm's group; the pendulum's two first moments and five
  // inertia combinations) and 3 friction parameters per joint.
  EXPECT_EQ(b.base.size(), 8u + 6u);
}

TEST(BaseParameters, RationalApproximation) {
  long a = 0, b = 0;
  ASSERT_TRUE(rational_approximation(0.09, 10000, 1e-12, a, b));
  EXPECT_EQ(a, 9);
  EXPECT_EQ(b, 100);
  ASSERT_TRUE(rational_approximation(-2.0 / 3, 10000, 1e-12, a, b));
  EXPECT_EQ(a, -2);
  EXPECT_EQ(b, 3);
  EXPECT_FALSE(rational_approximation(M_PI, 100, 1e-12, a, b));
}

}  // namespace
}  // namespace furuta
