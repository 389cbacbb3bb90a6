// Generated code = symbolic evaluation = RigidBodyModel, for each shipped model at 1,000
// seeded random states (angles in [−π, π], velocities in [−5, 5] rad/s, torque in
// [−5, 5] N·m): H, h, g, Q, q̈, kinetic and potential energy, frame origins and centres of
// mass, all three pairwise.
//
// The three are independent: the generated code is the modeler's straight-line program
// (Horner form, common subexpressions, trigonometric basis, unrolled LDLᵀ); the symbolic
// evaluation substitutes numbers into the derived GiNaC expressions and evaluates them at 17
// digits (no code generation involved); RigidBodyModel computes from the numeric DH table by
// CRBA / recursive Newton–Euler and a direct kinetic-energy sum (no GiNaC at all).
//
// Error measure: rel_err = ‖a − b‖∞ / max(‖b‖∞, floor) over the whole vector or matrix,
// bound 1e-10. The floor is 1e-3 in the quantity's SI unit (N·m, J, m, rad/s²), well below the
// typical sizes (0.1–100) and only active where the reference nearly vanishes (h at small
// velocities, g near upright, U near the pivot's height), where the absolute error is at
// rounding level (~1e-16 · terms of size ~1). Measured worst cases are printed.
//
// How these fail: any mismatch of the three sides beyond rounding. Perturbing a parameter of
// one side by 1% (e.g. Parameters::m2 *= 1.01 for the generated code) gives errors ~1e-3,
// seven orders above the bound (checked by hand, and by the MismatchedParametersAreCaught
// test below).
#include <gtest/gtest.h>

#include <cstdio>
#include <map>
#include <string>

#include "furuta/tools/dh_table_from_spec.hpp"
#include "furuta/runtime/dynamics/rigid_body_model.hpp"
#include "physics_test_util.hpp"

namespace furuta {
namespace {

using namespace physics_test;
using Eigen::MatrixXd;
using Eigen::VectorXd;

constexpr int kStates = 1000;
constexpr double kTol = 1e-10;
constexpr double kFloor = 1e-3;

template <class T>
class Equivalence : public ::testing::Test {};
TYPED_TEST_SUITE(Equivalence, ShippedModels, ModelNames);

// Worst error per quantity and pair, printed at the end of each test.
struct Worst {
  std::map<std::string, double> e;
  void add(const std::string& what, double err) {
    double& w = e[what];
    w = std::max(w, err);
  }
  void print(const char* model) const {
    for (const auto& [what, err] : e) std::printf("  %s %-22s %.2e\n", model, what.c_str(), err);
  }
};

TYPED_TEST(Equivalence, GeneratedSymbolicAndRigidBodyAgree) {
  using M = typename TypeParam::Model;
  using G = Gen<M>;
  constexpr int n = G::n;
  const Derived& d = derived<TypeParam>();
  const SymbolicEvaluator& sym = *d.eval;
  ASSERT_EQ(d.model->n, n);
  RigidBodyModel rb(to_dh_table(d.model->spec));
  ASSERT_EQ(rb.num_joints(), n);
  ASSERT_EQ(static_cast<int>(d.model->frame_origins.size()), M::kNumFrames);
  ASSERT_EQ(static_cast<int>(d.model->body_rows.size()), M::kNumBodies);
  const typename M::Parameters p{};

  StateSampler s(20240611u + n);
  Worst w;
  auto check3 = [&](const std::string& what, const MatrixXd& gen, const MatrixXd& symb,
                    const MatrixXd& ref) {
    const double gs = rel_err(gen, symb, kFloor), gr = rel_err(gen, ref, kFloor),
                 sr = rel_err(symb, ref, kFloor);
    w.add(what + " gen-sym", gs);
    w.add(what + " gen-rbd", gr);
    w.add(what + " sym-rbd", sr);
    return gs <= kTol && gr <= kTol && sr <= kTol;
  };
  for (int trial = 0; trial < kStates; ++trial) {
    const VectorXd q = s.angles(n), qd = s.velocities(n), u = s.torques(G::nu);
    const NumericDynamics nd = sym.evaluate(q, qd, u);
    VectorXd Qr(n);
    rb.generalized_forces(qd, u, Qr);
    const ChainKinematics kin = rb.forward_kinematics(q);

    double pa[M::kNumFrames * 3], ca[M::kNumBodies * 3];
    M::frame_origins(q.data(), p, pa);
    M::com_positions(q.data(), p, ca);
    const MatrixXd Pg = from_row_major(pa, M::kNumFrames, 3), Cg = from_row_major(ca, M::kNumBodies, 3);
    MatrixXd Pr(M::kNumFrames, 3), Cr(M::kNumBodies, 3);
    for (int f = 0; f < M::kNumFrames; ++f)
      Pr.row(f) = kin.frames[static_cast<std::size_t>(f)].template block<3, 1>(0, 3).transpose();
    for (int b = 0; b < M::kNumBodies; ++b)
      Cr.row(b) = kin.coms.col(d.model->body_rows[static_cast<std::size_t>(b)]).transpose();

    // RigidBodyModel's U includes bodies fixed to the base; the shipped examples have none
    // (the first row is the arm's joint), so U is compared directly, not as a difference.
    const MatrixXd T1 = MatrixXd::Constant(1, 1, M::kinetic_energy(q.data(), qd.data(), p));
    const MatrixXd U1 = MatrixXd::Constant(1, 1, M::potential_energy(q.data(), p));
    const MatrixXd E1 = MatrixXd::Constant(1, 1, M::total_energy(q.data(), qd.data(), p));
    bool ok = true;
    ok &= check3("H", G::H(q), nd.H, rb.mass_matrix(q));
    ok &= check3("h", G::h(q, qd), nd.h, rb.bias(q, qd));
    ok &= check3("g", G::g(q), nd.g, rb.gravity(q));
    ok &= check3("Q", G::Q(qd, u), nd.Q, Qr);
    ok &= check3("qdd", G::qdd(q, qd, u), nd.qdd, rb.forward_dynamics(q, qd, u));
    ok &= check3("qdd (ABA)", G::qdd(q, qd, u), nd.qdd, rb.forward_dynamics_aba(q, qd, u));
    ok &= check3("T", T1, MatrixXd::Constant(1, 1, nd.kinetic),
                 MatrixXd::Constant(1, 1, rb.kinetic_energy(q, qd)));
    ok &= check3("U", U1, MatrixXd::Constant(1, 1, nd.potential),
                 MatrixXd::Constant(1, 1, rb.potential_energy(q)));
    ok &= check3("E = T + U", E1, MatrixXd::Constant(1, 1, nd.energy()),
                 MatrixXd::Constant(1, 1, rb.kinetic_energy(q, qd) + rb.potential_energy(q)));
    ok &= check3("frame origins", Pg, sym.frame_origins(q), Pr);
    ok &= check3("centres of mass", Cg, sym.com_positions(q), Cr);
    // dynamics() is [q̇0, q̈0, q̇1, q̈1, …] with the same q̈ as forward_dynamics.
    const VectorXd xd = G::f(interleave(q, qd), u);
    ok &= check3("f(x, u)", xd, interleave(qd, nd.qdd), interleave(qd, rb.forward_dynamics(q, qd, u)));
    if (!ok) {
      ADD_FAILURE() << TypeParam::kName << ": mismatch at trial " << trial << ", q = "
                    << q.transpose() << ", qd = " << qd.transpose() << ", u = " << u.transpose();
      break;
    }
  }
  w.print(TypeParam::kName);
  for (const auto& [what, err] : w.e) EXPECT_LE(err, kTol) << TypeParam::kName << " " << what;
}

// The negative control: the same comparison with one parameter of the generated side off by
// 1% must fail by orders of magnitude, in every quantity that depends on it.
TYPED_TEST(Equivalence, MismatchedParametersAreCaught) {
  using M = typename TypeParam::Model;
  using G = Gen<M>;
  constexpr int n = G::n;
  RigidBodyModel rb(to_dh_table(derived<TypeParam>().model->spec));
  typename M::Parameters p{};
  p.m2 *= 1.01;
  StateSampler s(7u);
  double eH = 0, eg = 0, eqdd = 0;
  for (int trial = 0; trial < 20; ++trial) {
    const VectorXd q = s.angles(n), qd = s.velocities(n), u = s.torques(G::nu);
    eH = std::max(eH, rel_err(G::H(q, p), rb.mass_matrix(q), kFloor));
    eg = std::max(eg, rel_err(G::g(q, p), rb.gravity(q), kFloor));
    eqdd = std::max(eqdd, rel_err(G::qdd(q, qd, u, p), rb.forward_dynamics(q, qd, u), kFloor));
  }
  EXPECT_GT(eH, 1e3 * kTol);
  EXPECT_GT(eg, 1e3 * kTol);
  EXPECT_GT(eqdd, 1e3 * kTol);
}

}  // namespace
}  // namespace furuta
