// The trigonometric normal form: groups of parallel axes, cumulative angles, reduction,
// derivatives by the chain rule, and the exact change to the joint basis.
#include "furuta/modeler/trig_basis.hpp"

#include <gtest/gtest.h>

#include "furuta/tools/dh_table_from_spec.hpp"
#include "furuta/modeler/symbolic_eval.hpp"
#include "furuta/runtime/dynamics/rigid_body_model.hpp"

#include <cmath>

namespace furuta {
namespace {

using GiNaC::ex;

ModelSpec example(const std::string& name) {
  return load_spec(std::string(FURUTA_SOURCE_DIR) + "/examples/" + name + ".yaml");
}

TEST(TrigBasis, CumulativeAnglesOfTheTriplePendulum) {
  const TrigBasis b(example("furuta_triple"));
  ASSERT_EQ(b.num_joints(), 4);
  const auto& c = b.cumulative();
  EXPECT_EQ(c[0].joints, std::vector<int>({0}));        // the arm, alone (α = −90°)
  EXPECT_EQ(c[1].joints, std::vector<int>({1}));        // θ2 starts the pendulum group
  EXPECT_EQ(c[2].joints, std::vector<int>({1, 2}));     // θ2 + θ3
  EXPECT_EQ(c[3].joints, std::vector<int>({1, 2, 3}));  // θ2 + θ3 + θ4
  EXPECT_EQ(c[3].label, "theta2+theta3+theta4");
  EXPECT_EQ(c[2].prev, 1);
  EXPECT_EQ(c[1].prev, -1);
}

TEST(TrigBasis, NonZeroAlphaBreaksTheGroup) {
  // A tilted second pendulum axis (α = 10° on the first pendulum row).
  const std::string text = R"(name: tilted
gravity: 9.81
dh:
  - {name: t1, actuated: true, a: 0.3, alpha: -90deg, link: {mass: 0.5, inertia: {yy: 0.01, zz: 0.01}}}
  - {name: t2, a: 0.5, alpha: 10deg, link: {mass: 0.1, com: [-0.25, 0, 0], inertia: {yy: 0.002, zz: 0.002}}}
  - {name: t3, a: 0.5, link: {mass: 0.1, com: [-0.25, 0, 0], inertia: {yy: 0.002, zz: 0.002}}}
)";
  const TrigBasis b(parse_spec(text, "tilted.yaml"));
  EXPECT_EQ(b.cumulative()[2].joints, std::vector<int>({2}));
}

TEST(TrigBasis, IrrationalConstantAnglesGetSymbolsOfTheirOwn) {
  // α = 15° and α = tilt (a parameter) have irrational sines: without symbols of their own,
  // products of such numbers would never cancel and the expressions would swell.
  const std::string text = R"(name: twisted
gravity: 9.81
parameters:
  tilt: 3deg
dh:
  - {name: t1, actuated: true, a: 0.3, alpha: -90deg, link: {mass: 0.5, inertia: {yy: 0.01, zz: 0.01}}}
  - {name: t2, a: 0.5, alpha: 15deg, link: {mass: 0.1, com: [-0.25, 0, 0], inertia: {xx: 1e-4, yy: 0.002, zz: 0.002}}}
  - {name: t3, a: 0.5, alpha: tilt, link: {mass: 0.1, com: [-0.25, 0.01, 0], inertia: {xx: 2e-4, yy: 0.002, zz: 0.0021}}}
)";
  const ModelSpec spec = parse_spec(text, "twisted.yaml");
  const SymbolicModel M = derive(spec);
  const auto& k = M.basis.constants();
  ASSERT_EQ(k.size(), 2u);  // −90° has rational sine and cosine: no symbols
  EXPECT_EQ(k[0].label, "15deg");
  EXPECT_EQ(k[1].label, "tilt");
  EXPECT_TRUE(M.basis.reduce(pow(k[0].s, 2) + pow(k[0].c, 2) - 1).is_zero());
  // Normal form: no squared cosine of any angle in any entry of H or h.
  auto check = [&](const ex& e) {
    for (const auto* set : {&k, &M.basis.cumulative()})
      for (const TrigAngle& a : *set) EXPECT_LE(e.degree(a.c), 1) << e;
  };
  for (int i = 0; i < M.n; ++i) {
    check(M.h[i]);
    for (int j = 0; j < M.n; ++j) check(M.H(i, j));
  }
  // And the numbers are right: against the independent Newton–Euler chain.
  const SymbolicEvaluator ev(M);
  RigidBodyModel rb(to_dh_table(spec));
  for (double t : {0.1, 0.7, -1.9}) {
    Eigen::VectorXd q(3), qd(3), u(1);
    q << t, 2 * t, -t;
    qd << 1, -t, 0.5;
    u << 0.2;
    const NumericDynamics d = ev.evaluate(q, qd, u);
    EXPECT_LT((d.H - rb.mass_matrix(q)).cwiseAbs().maxCoeff(), 1e-14);
    EXPECT_LT((d.h - rb.bias(q, qd)).cwiseAbs().maxCoeff(), 1e-13);
    EXPECT_LT((d.g - rb.gravity(q)).cwiseAbs().maxCoeff(), 1e-13);
  }
}

TEST(TrigBasis, ReductionIsANormalForm) {
  const TrigBasis b(example("furuta_double"));
  const TrigAngle& p = b.cumulative()[2];  // θ2 + θ3
  EXPECT_TRUE(b.reduce(pow(p.s, 2) + pow(p.c, 2) - 1).is_zero());
  EXPECT_TRUE(b.reduce(pow(p.c, 4) - pow(1 - pow(p.s, 2), 2)).is_zero());
  // No c² survives.
  const ex r = b.reduce(pow(p.c, 3) * p.s + pow(p.c, 2));
  EXPECT_EQ(r.degree(p.c), 1);
}

TEST(TrigBasis, RowAnglesComposeIntoTheCumulativeAngle) {
  const TrigBasis b(example("furuta_double"));
  const std::vector<int> rows = example("furuta_double").joint_rows();
  const TrigAngle &psi2 = b.cumulative()[1], &psi3 = b.cumulative()[2];
  // cos θ3 = cos(ψ3 − ψ2) written in the basis; cos ψ2 cos θ3 − sin ψ2 sin θ3 = cos ψ3.
  const ex c3 = b.row_cos(rows[2]), s3 = b.row_sin(rows[2]);
  EXPECT_TRUE(b.reduce(psi2.c * c3 - psi2.s * s3 - psi3.c).is_zero());
  EXPECT_TRUE(b.reduce(psi2.s * c3 + psi2.c * s3 - psi3.s).is_zero());
}

TEST(TrigBasis, DerivativesFollowTheChainRule) {
  const TrigBasis b(example("furuta_double"));
  const TrigAngle& psi3 = b.cumulative()[2];
  // ψ3 = q1 + q2: d sin ψ3 / dq1 = d sin ψ3 / dq2 = cos ψ3; nothing in q0.
  EXPECT_TRUE((b.diff_q(psi3.s, 1) - psi3.c).is_zero());
  EXPECT_TRUE((b.diff_q(psi3.s, 2) - psi3.c).is_zero());
  EXPECT_TRUE(b.diff_q(psi3.s, 0).is_zero());
  EXPECT_TRUE((b.diff_q(psi3.c, 2) + psi3.s).is_zero());
}

TEST(TrigBasis, JointBasisConversionIsExactAndNumericallyEqual) {
  const ModelSpec spec = example("furuta_triple");
  const TrigBasis b(spec);
  const auto& c = b.cumulative();
  const auto& j = b.joint_angles();
  // sin(θ2+θ3) = sin θ2 cos θ3 + cos θ2 sin θ3 exactly.
  EXPECT_TRUE((b.to_joint_basis(c[2].s) - (j[1].s * j[2].c + j[1].c * j[2].s)).expand().is_zero());
  const ex e = 3 * c[3].s * c[2].c - pow(c[1].s, 2) * c[3].c + c[2].s;
  const ex f = b.to_joint_basis(e);
  const std::vector<double> q = {0.3, -1.1, 0.7, 2.1};
  const GiNaC::exmap at = b.values_at(q, spec.parameter_values());
  const double ve = GiNaC::ex_to<GiNaC::numeric>(e.subs(at).evalf()).to_double();
  const double vf = GiNaC::ex_to<GiNaC::numeric>(f.subs(at).evalf()).to_double();
  const double direct = 3 * std::sin(-1.1 + 0.7 + 2.1) * std::cos(-1.1 + 0.7) -
                        std::pow(std::sin(-1.1), 2) * std::cos(-1.1 + 0.7 + 2.1) + std::sin(-0.4);
  EXPECT_NEAR(ve, direct, 1e-14);
  EXPECT_NEAR(vf, direct, 1e-14);
}

TEST(TrigBasis, ValuesAtChecksItsArgument) {
  const ModelSpec spec = example("furuta_single");
  const TrigBasis b(spec);
  EXPECT_THROW(b.values_at({0.1}, spec.parameter_values()), std::invalid_argument);
}

}  // namespace
}  // namespace furuta
