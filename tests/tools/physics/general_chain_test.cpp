// Beyond the shipped examples' structure, against the independent RigidBodyModel:
//  1. symbolic model = RigidBodyModel for chains with full inertia tensors (products of
//     inertia), centres of mass off every axis, a body on a fixed row (it moves with the joint
//     before it), a body fixed to the base, joint offsets, and both DH conventions; with
//     parallel pendulum axes (as a Furuta pendulum) and with twisted ones. Twisted axes make
//     the expressions larger (h: ~900 terms in standard DH, ~1,200 in modified, against ~180
//     with parallel axes; sin/cos of 15° and −20° are symbols of the normal form), hence
//     fewer states there;
//  2. generated code with non-default Parameters = RigidBodyModel built from the example spec
//     with the same values as overrides — the generated code recomputes the derived
//     parameters (I1 = m1 (2 a0)²/12, …) at run time, so this checks that too.
// Error measure and bound as in equivalence_test.cpp: ‖a − b‖∞ / max(‖b‖∞, 1e-3) ≤ 1e-10.
// U: RigidBodyModel's potential includes bodies fixed to the base (a constant). The symbolic U
// does too (both U(0) are printed, and equal), but potential energies are compared as
// U(q) − U(q_ref), q_ref = 0, so that the check does not depend on that choice of datum.
//
// How these fail: a 1% change of any value on one side gives errors ≥ 1e-4 (the negative
// control at the end changes one inertia product).
#include <gtest/gtest.h>

#include <Eigen/Geometry>

#include <cstdio>
#include <cstring>
#include <ostream>
#include <string>
#include <type_traits>
#include <vector>

#include "furuta/tools/dh_table_from_spec.hpp"
#include "furuta/runtime/dynamics/rigid_body_model.hpp"
#include "physics_test_util.hpp"

namespace furuta {
namespace {

using namespace physics_test;
using Eigen::MatrixXd;
using Eigen::VectorXd;

constexpr double kTol = 1e-10, kFloor = 1e-3;

std::string num(double v) {
  char b[40];
  std::snprintf(b, sizeof b, "%.17g", v);
  return b;
}

// A physical inertia R diag(p) Rᵀ (p obeys the triangle inequality), as a YAML 3×3 list.
std::string inertia(const Eigen::Vector3d& p, const Eigen::Vector3d& axis, double angle) {
  const Eigen::Matrix3d R = Eigen::AngleAxisd(angle, axis.normalized()).toRotationMatrix();
  Eigen::Matrix3d I = R * p.asDiagonal() * R.transpose();
  I = (0.5 * (I + I.transpose())).eval();
  std::string s = "[";
  for (int i = 0; i < 3; ++i) {
    s += i ? ", [" : "[";
    for (int j = 0; j < 3; ++j) s += (j ? ", " : "") + num(I(i, j));
    s += "]";
  }
  return s + "]";
}

// A five-row chain: a body fixed to the base, the arm, a fixed row carrying a body, and two
// links with joint offsets, their axes parallel or twisted by 15° and −20°; standard or
// modified DH.
std::string general_spec(bool modified, bool twisted) {
  const std::string t1 = twisted ? " alpha: 15deg," : "", t2 = twisted ? " alpha: -20deg," : "";
  const std::string I1 = inertia({0.004, 0.005, 0.007}, {1, 2, 3}, 0.7);
  const std::string I2 = inertia({0.0006, 0.0041, 0.0043}, {-2, 1, 0.5}, 1.1);
  const std::string I3 = inertia({0.001, 0.002, 0.0025}, {0.3, -1, 2}, 2.3);
  const std::string I4 = inertia({0.0003, 0.0011, 0.0012}, {1, 1, -1}, 0.4);
  return std::string("name: general\nconvention: ") + (modified ? "modified" : "standard") +
         "\ngravity: 9.81\ndh:\n"
         "  - {name: base, type: fixed, d: 0.05, theta: 10deg,"
         " link: {mass: 1.5, com: [0.01, -0.02, 0.03], inertia: " + I1 + "}}\n"
         "  - {name: arm, actuated: true, a: 0.25, d: 0.02, alpha: -90deg, theta: 5deg,"
         " friction: 0.02, link: {mass: 0.35, com: [-0.19, 0.012, -0.008], inertia: " + I1 + "}}\n"
         "  - {name: bracket, type: fixed, a: 0.07, alpha: -90deg, theta: -90deg,"
         " link: {mass: 0.05, com: [0.01, 0.02, -0.01], inertia: " + I3 + "}}\n"
         "  - {name: link1, a: 0.4, d: 0.03," + t1 + " theta: 0.2, friction: 0.003,"
         " link: {mass: 0.12, com: [-0.23, 0.011, 0.007], inertia: " + I2 + "}}\n"
         "  - {name: link2, a: 0.3," + t2 + " friction: 0.001, actuated: true,"
         " link: {mass: 0.07, com: [-0.14, -0.006, 0.009], inertia: " + I4 + "}}\n";
}

struct Case {
  bool modified, twisted;
  int states;
  const char* name;
};

void PrintTo(const Case& c, std::ostream* os) { *os << c.name; }

class GeneralChain : public ::testing::TestWithParam<Case> {};

TEST_P(GeneralChain, SymbolicModelMatchesRigidBodyChain) {
  const Case c = GetParam();
  const ModelSpec spec = parse_spec(general_spec(c.modified, c.twisted), "general.yaml");
  const SymbolicModel model = derive(spec, DeriveOptions{false});
  const SymbolicEvaluator sym(model);
  RigidBodyModel rb(to_dh_table(spec));
  const int n = model.n, m = model.m;
  ASSERT_EQ(n, 3);
  ASSERT_EQ(m, 2);
  const VectorXd q0 = VectorXd::Zero(n);
  const double U0s = sym.evaluate(q0, q0, VectorXd::Zero(m)).potential;
  const double U0r = rb.potential_energy(q0);
  StateSampler s(707u + static_cast<unsigned>(c.states));
  double eH = 0, eh = 0, eg = 0, eQ = 0, eqdd = 0, eT = 0, eU = 0, eP = 0;
  for (int trial = 0; trial < c.states; ++trial) {
    const VectorXd q = s.angles(n), qd = s.velocities(n), u = s.torques(m);
    const NumericDynamics d = sym.evaluate(q, qd, u);
    VectorXd Q(n);
    rb.generalized_forces(qd, u, Q);
    eH = std::max(eH, rel_err(d.H, rb.mass_matrix(q), kFloor));
    eh = std::max(eh, rel_err(d.h, rb.bias(q, qd), kFloor));
    eg = std::max(eg, rel_err(d.g, rb.gravity(q), kFloor));
    eQ = std::max(eQ, rel_err(d.Q, Q, kFloor));
    eqdd = std::max(eqdd, rel_err(d.qdd, rb.forward_dynamics(q, qd, u), kFloor));
    eT = std::max(eT, rel_err(d.kinetic, rb.kinetic_energy(q, qd), kFloor));
    eU = std::max(eU, rel_err(d.potential - U0s, rb.potential_energy(q) - U0r, kFloor));
    const ChainKinematics kin = rb.forward_kinematics(q);
    const MatrixXd P = sym.frame_origins(q), C = sym.com_positions(q);
    for (int f = 0; f < P.rows(); ++f)
      eP = std::max(eP, rel_err(P.row(f).transpose(),
                                kin.frames[static_cast<std::size_t>(f)].block<3, 1>(0, 3), kFloor));
    for (int b = 0; b < C.rows(); ++b)
      eP = std::max(eP, rel_err(C.row(b).transpose(),
                                kin.coms.col(model.body_rows[static_cast<std::size_t>(b)]), kFloor));
  }
  std::printf("  %s: H %.1e h %.1e g %.1e Q %.1e qdd %.1e T %.1e U-U0 %.1e positions %.1e\n",
              c.name, eH, eh, eg, eQ, eqdd, eT, eU, eP);
  for (double e : {eH, eh, eg, eQ, eqdd, eT, eU, eP}) EXPECT_LE(e, kTol);
  std::printf("  U(0): symbolic %.6f J, RigidBodyModel %.6f J (base body: m g z = %.6f J)\n", U0s,
              U0r, 1.5 * 9.81 * 0.08);

  // Negative control: one product of inertia of link1 changed by 1% on the reference side.
  DhTable changed = to_dh_table(spec);
  changed.rows[3].body.inertia[1] *= 1.01;
  changed.rows[3].body.inertia[3] *= 1.01;
  RigidBodyModel rb2(changed);
  double e_bad = 0;
  for (int trial = 0; trial < 3; ++trial) {
    const VectorXd q = s.angles(n);
    e_bad = std::max(e_bad, rel_err(sym.evaluate(q, q0, VectorXd::Zero(m)).H, rb2.mass_matrix(q), kFloor));
  }
  EXPECT_GT(e_bad, 1e3 * kTol);
}

INSTANTIATE_TEST_SUITE_P(Chains, GeneralChain,
                         ::testing::Values(Case{false, false, 200, "StandardParallel"},
                                           Case{true, false, 100, "ModifiedParallel"},
                                           Case{false, true, 40, "StandardTwisted"},
                                           Case{true, true, 20, "ModifiedTwisted"}),
                         [](const auto& info) { return std::string(info.param.name); });

template <class T>
class GeneratedParameters : public ::testing::Test {};
TYPED_TEST_SUITE(GeneratedParameters, ShippedModels, ModelNames);

TYPED_TEST(GeneratedParameters, NonDefaultParametersMatchRigidBodyChain) {
  using M = typename TypeParam::Model;
  using G = Gen<M>;
  using P = typename M::Parameters;
  constexpr int n = G::n;
  constexpr int np = static_cast<int>(sizeof(P) / sizeof(double));
  static_assert(sizeof(P) == np * sizeof(double), "Parameters holds doubles only");
  const char* const* names = nullptr;
  if constexpr (std::is_same_v<TypeParam, Single>) names = furuta_single::kParameterNames;
  if constexpr (std::is_same_v<TypeParam, Double>) names = furuta_double::kParameterNames;
  if constexpr (std::is_same_v<TypeParam, Triple>) names = furuta_triple::kParameterNames;
  StateSampler s(909u + n);
  double worst = 0;
  for (int set = 0; set < 5; ++set) {
    // Every independent parameter scaled by a random factor in [0.5, 1.5].
    P p{};
    double v[np];
    std::memcpy(v, &p, sizeof p);
    std::vector<Override> overrides;
    const VectorXd r = s.uniform(np, 0.5, 1.5);
    for (int i = 0; i < np; ++i) {
      v[i] *= r[i];
      overrides.push_back({names[i], num(v[i])});
    }
    std::memcpy(&p, v, sizeof p);
    RigidBodyModel rb(to_dh_table(load_spec(example_path(TypeParam::kName), overrides)));
    for (int trial = 0; trial < 100; ++trial) {
      const VectorXd q = s.angles(n), qd = s.velocities(n), u = s.torques(G::nu);
      VectorXd Q(n);
      rb.generalized_forces(qd, u, Q);
      const double T = M::kinetic_energy(q.data(), qd.data(), p);
      const double U = M::potential_energy(q.data(), p);
      for (double e : {rel_err(G::H(q, p), rb.mass_matrix(q), kFloor),
                       rel_err(G::h(q, qd, p), rb.bias(q, qd), kFloor),
                       rel_err(G::g(q, p), rb.gravity(q), kFloor),
                       rel_err(G::Q(qd, u, p), Q, kFloor),
                       rel_err(G::qdd(q, qd, u, p), rb.forward_dynamics(q, qd, u), kFloor),
                       rel_err(T, rb.kinetic_energy(q, qd), kFloor),
                       rel_err(U, rb.potential_energy(q), kFloor)})
        worst = std::max(worst, e);
    }
  }
  std::printf("  %s with non-default parameters: worst %.1e\n", TypeParam::kName, worst);
  EXPECT_LE(worst, kTol);
}

}  // namespace
}  // namespace furuta
