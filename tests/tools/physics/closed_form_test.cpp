// The single Furuta pendulum against the closed form of Cazzolato & Prime, "On the Dynamics
// of the Furuta Pendulum", J. Control Sci. Eng. 2011, doi:10.1155/2011/528341, general case
// with full (diagonal principal) inertia tensors, written out and re-derived below.
//
// Their model (superscript ᶜ for their symbols): arm of length L1 turning about the vertical,
// its centre of mass l1ᶜ from the motor axis, mass m1, principal inertia J1zz about the
// vertical through its centre of mass; pendulum pivoted at the arm's end, joint axis along
// the arm, centre of mass l2 from the pivot, mass m2, inertia diag(J2xx, J2yy, J2zz) about
// its centre of mass in axes with x along the pendulum, z the joint axis (along the arm) and
// y completing them; θ2ᶜ = 0 hanging down; viscous friction b1, b2. Equations of motion:
//
//   H11 = J1zz + m1 l1ᶜ² + m2 L1² + (J2yy + m2 l2²) sin²θ2ᶜ + J2xx cos²θ2ᶜ
//   H12 = m2 L1 l2 cos θ2ᶜ,                    H22 = J2zz + m2 l2²
//   h1  = (m2 l2² + J2yy − J2xx) sin 2θ2ᶜ θ̇1 θ̇2 − m2 L1 l2 sin θ2ᶜ θ̇2²
//   h2  = −½ (m2 l2² + J2yy − J2xx) sin 2θ2ᶜ θ̇1²
//   g1  = 0,                                  g2  = m2 g l2 sin θ2ᶜ
//   Q   = [τ1 − b1 θ̇1, τ2 − b2 θ̇2]            (here τ2 = 0: the pendulum is not driven)
//
// Derivation by hand in our DH frames (docs/spec-format.md), as a check of the mapping.
// Frame 0: z0 up. Row theta1, A = Rz(q1) Tx(a0) Rx(−90°): frame 1 at a0·r with x1 = r (radial),
// y1 = −z0, z1 = t (tangential, r × t = z0). Row pivot, Rz(−90°) Tx(d0) Rx(−90°): frame 2 at
// a0 r + d0 z0 with x2 = z0, y2 = −t, z2 = r — the pendulum joint axis is the arm. Row theta2,
// Rz(q2) Tx(a1): x3 = cos q2 z0 − sin q2 t (the pendulum, q2 = 0 up), y3 = −sin q2 z0 − cos q2 t,
// z3 = r. Bodies:
//  - arm: centre of mass (c, 0, 0) in frame 1, i.e. (a0 + c) r; ω = q̇1 z0 = −q̇1 y1, so
//    T1 = ½ (I1_yy + m1 (a0 + c)²) q̇1² — the arm's moment about the vertical is its frame-1 yy;
//  - pendulum: centre of mass p = a0 r + (d0 + l1 cos q2) z0 − l1 sin q2 t, so with ṙ = q̇1 t,
//    ṫ = −q̇1 r: ṗ = l1 sin q2 q̇1 r + (a0 q̇1 − l1 cos q2 q̇2) t − l1 sin q2 q̇2 z0 and
//    |ṗ|² = (a0² + l1² sin² q2) q̇1² − 2 a0 l1 cos q2 q̇1 q̇2 + l1² q̇2²; ω = q̇1 z0 + q̇2 r has
//    frame-3 components (q̇1 cos q2, −q̇1 sin q2, q̇2), so
//    T2 = ½ m2 |ṗ|² + ½ (I2_xx cos² q2 + I2_yy sin² q2) q̇1² + ½ I2_zz q̇2²;
//  - U = m2 g (d0 + l1 cos q2).
// Hence H11 = I1_yy + m1 (a0 + c)² + m2 a0² + (m2 l1² + I2_yy) sin² q2 + I2_xx cos² q2,
// H12 = −m2 a0 l1 cos q2 (as DESIGN.md states), H22 = I2_zz + m2 l1², g2 = −m2 g l1 sin q2, and
// h from the Christoffel symbols. With q2 = θ2ᶜ + π (cos q2 = −cos θ2ᶜ, sin q2 = −sin θ2ᶜ,
// q̇2 = θ̇2ᶜ; q1 = θ1ᶜ) this is exactly their form above, under the map
//   L1 = a0, l1ᶜ = a0 + c, l2 = l1, J1zz = I1_yy (frame 1), J2xx, J2yy, J2zz = I2_xx, I2_yy,
//   I2_zz (frame 3: x along the pendulum, z along the arm).
// The other map, q2 = π − θ2ᶜ (opposite sense of rotation), would give H12 = −m2 L1 l2 cos θ2ᶜ;
// the test tells the two apart.
//
// How these fail: a 1% change of any inertia, mass or length of the spec (as an override)
// gives errors ≥ 1e-4 (checked by PerturbedSpecIsCaught); the wrong angle map, or swapping two
// of the pendulum's principal moments, gives errors ~0.1–1.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <utility>

#include "physics_test_util.hpp"

namespace furuta {
namespace {

using namespace physics_test;
using Eigen::MatrixXd;
using Eigen::VectorXd;

// A single Furuta pendulum with three different principal moments for both bodies and the
// arm's centre of mass off the motor axis (l1ᶜ = a0 + c = 0.06 m).
constexpr const char* kSpec = R"(
name: cazzolato_prime
convention: standard
gravity: g
parameters:
  g: 9.81
  m1: 0.35
  m2: 0.12
  a0: 0.25
  c1: -0.19
  d0: 0.07
  a1: 0.4
  l1: 0.17
  b1: 0.013
  b2: 0.0021
  I1xx: 0.0009
  I1yy: 0.0061
  I1zz: 0.0057
  I2xx: 0.0004
  I2yy: 0.0052
  I2zz: 0.0050
dh:
  - name: theta1
    actuated: true
    a: a0
    alpha: -90deg
    friction: b1
    link: {mass: m1, com: [c1, 0, 0], inertia: {xx: I1xx, yy: I1yy, zz: I1zz}}
  - name: pivot
    type: fixed
    a: d0
    alpha: -90deg
    theta: -90deg
  - name: theta2
    a: a1
    friction: b2
    link: {mass: m2, com: ["l1 - a1", 0, 0], inertia: {xx: I2xx, yy: I2yy, zz: I2zz}}
)";

// Their parameters and equations, in their variables.
struct CP {
  double g, m1, m2, L1, l1, l2, J1zz, J2xx, J2yy, J2zz, b1, b2;
  MatrixXd H(double th2) const {
    const double s = std::sin(th2), c = std::cos(th2);
    MatrixXd M(2, 2);
    M(0, 0) = J1zz + m1 * l1 * l1 + m2 * L1 * L1 + (J2yy + m2 * l2 * l2) * s * s + J2xx * c * c;
    M(0, 1) = M(1, 0) = m2 * L1 * l2 * c;
    M(1, 1) = J2zz + m2 * l2 * l2;
    return M;
  }
  VectorXd h(double th2, double w1, double w2) const {
    const double k = m2 * l2 * l2 + J2yy - J2xx, s2 = std::sin(2 * th2);
    return VectorXd{{k * s2 * w1 * w2 - m2 * L1 * l2 * std::sin(th2) * w2 * w2,
                     -0.5 * k * s2 * w1 * w1}};
  }
  VectorXd gv(double th2) const { return VectorXd{{0.0, m2 * g * l2 * std::sin(th2)}}; }
  VectorXd Q(double w1, double w2, double tau1) const {
    return VectorXd{{tau1 - b1 * w1, -b2 * w2}};
  }
};

const CP kTheirs{9.81, 0.35, 0.12, 0.25, 0.25 - 0.19, 0.17, 0.0061, 0.0004, 0.0052, 0.0050,
                 0.013, 0.0021};

// Worst relative errors of H, h, g, Q, T of the derived spec against their closed form, at
// `states` random states; their θ2ᶜ = our q2 − π.
struct Errors {
  double H = 0, h = 0, g = 0, Q = 0, T = 0;
};
Errors compare(const SymbolicEvaluator& sym, const CP& cp, int states, unsigned seed) {
  StateSampler s(seed);
  Errors e;
  for (int trial = 0; trial < states; ++trial) {
    const VectorXd q = s.angles(2), qd = s.velocities(2), u = s.torques(1);
    const NumericDynamics d = sym.evaluate(q, qd, u);
    const double th2 = q[1] - kPi;
    const MatrixXd H = cp.H(th2);
    // h, g, T vanish at some states: floors at 1e-3 of their typical size (h ~ 0.1 N·m at
    // 5 rad/s, g ~ m2 g l2 = 0.2 N·m, T ~ 0.1 J), where only rounding remains.
    e.H = std::max(e.H, rel_err(d.H, H, 0.0));
    e.h = std::max(e.h, rel_err(d.h, cp.h(th2, qd[0], qd[1]), 1e-4));
    e.g = std::max(e.g, rel_err(d.g, cp.gv(th2), 2e-4));
    e.Q = std::max(e.Q, rel_err(d.Q, cp.Q(qd[0], qd[1], u[0]), 1e-4));
    e.T = std::max(e.T, rel_err(d.kinetic, 0.5 * qd.dot(H * qd), 1e-4));
  }
  return e;
}

TEST(CazzolatoPrime, FullInertiaSpecMatchesTheirClosedForm) {
  const SymbolicModel model = derive(parse_spec(kSpec, "cazzolato_prime.yaml"));
  const SymbolicEvaluator sym(model);
  const Errors e = compare(sym, kTheirs, 300, 11u);
  std::printf("  closed form vs derived: H %.2e  h %.2e  g %.2e  Q %.2e  T %.2e\n", e.H, e.h,
              e.g, e.Q, e.T);
  EXPECT_LE(e.H, 1e-10);
  EXPECT_LE(e.h, 1e-10);
  EXPECT_LE(e.g, 1e-10);
  EXPECT_LE(e.Q, 1e-10);
  EXPECT_LE(e.T, 1e-10);
  // Potential energy: theirs is −m2 g l2 cos θ2ᶜ up to a constant; ours has the pivot d0 up.
  for (double q2 : {0.0, 0.7, 2.0, -2.9}) {
    const NumericDynamics d = sym.evaluate(VectorXd{{0.3, q2}}, VectorXd::Zero(2), VectorXd::Zero(1));
    EXPECT_NEAR(d.potential, 0.12 * 9.81 * (0.07 - 0.17 * std::cos(q2 - kPi)), 1e-14);
  }
}

TEST(CazzolatoPrime, PerturbedSpecIsCaught) {
  // Negative controls: each of these 1% changes must show up far above the 1e-10 bound.
  const std::pair<const char*, double> changes[] = {
      {"I2xx", 0.0004}, {"I2yy", 0.0052}, {"I2zz", 0.0050}, {"I1yy", 0.0061},
      {"m2", 0.12},     {"l1", 0.17},     {"c1", -0.19},    {"a0", 0.25}};
  for (const auto& [name, value] : changes) {
    char text[32];
    std::snprintf(text, sizeof text, "%.17g", 1.01 * value);
    const ModelSpec spec = parse_spec(kSpec, "cazzolato_prime.yaml", {{name, text}});
    const SymbolicModel model = derive(spec, DeriveOptions{false});
    const Errors e = compare(SymbolicEvaluator(model), kTheirs, 20, 12u);
    EXPECT_GT(std::max({e.H, e.h, e.g}), 1e-5) << name;
  }
  // Their θ2ᶜ = π − q2 (the opposite sense of rotation) is not the map: in those coordinates
  // our H becomes J H J with J = diag(1, −1), whose H12 has the opposite sign to theirs.
  const SymbolicModel model = derive(parse_spec(kSpec, "cazzolato_prime.yaml"), DeriveOptions{false});
  const SymbolicEvaluator sym(model);
  const MatrixXd J = Eigen::Vector2d(1, -1).asDiagonal();
  const double q2 = 2.5;
  const NumericDynamics d = sym.evaluate(Eigen::Vector2d(0.1, q2), VectorXd::Zero(2), VectorXd::Zero(1));
  EXPECT_LE(rel_err(d.H, kTheirs.H(q2 - kPi), 0.0), 1e-12);
  EXPECT_GT(rel_err(J * d.H * J, kTheirs.H(kPi - q2), 0.0), 0.1);
}

// The shipped single pendulum (generated code) is the slender-bar case of their form: J1zz =
// m1 (2 a0)²/12 with the arm balanced (l1ᶜ = 0), J2xx = 0, J2yy = J2zz = m2 a1²/12, L1 = a0,
// l2 = l1. Checked with non-default Parameters, since the generated code takes them at run time.
TEST(CazzolatoPrime, GeneratedSinglePendulumIsTheirSlenderBarCase) {
  using G = Gen<furuta_single::Model>;
  StateSampler s(13u);
  double eH = 0, eh = 0, eg = 0, eQ = 0;
  for (int set = 0; set < 10; ++set) {
    furuta_single::Parameters p;
    const VectorXd r = s.uniform(9, 0.5, 1.5);  // every parameter scaled by 0.5–1.5
    p.g *= r[0], p.m1 *= r[1], p.m2 *= r[2], p.a0 *= r[3], p.d0 *= r[4], p.a1 *= r[5];
    p.l1 *= r[6], p.b1 *= r[7], p.b2 *= r[8];
    const double I1 = p.m1 * 4 * p.a0 * p.a0 / 12, I2 = p.m2 * p.a1 * p.a1 / 12;
    const CP cp{p.g, p.m1, p.m2, p.a0, 0.0, p.l1, I1, 0.0, I2, I2, p.b1, p.b2};
    for (int trial = 0; trial < 30; ++trial) {
      const VectorXd q = s.angles(2), qd = s.velocities(2), u = s.torques(1);
      const double th2 = q[1] - kPi;
      eH = std::max(eH, rel_err(G::H(q, p), cp.H(th2), 0.0));
      eh = std::max(eh, rel_err(G::h(q, qd, p), cp.h(th2, qd[0], qd[1]), 1e-4));
      eg = std::max(eg, rel_err(G::g(q, p), cp.gv(th2), 2e-4));
      eQ = std::max(eQ, rel_err(G::Q(qd, u, p), cp.Q(qd[0], qd[1], u[0]), 1e-4));
    }
  }
  std::printf("  closed form vs generated single: H %.2e  h %.2e  g %.2e  Q %.2e\n", eH, eh, eg, eQ);
  EXPECT_LE(eH, 1e-10);
  EXPECT_LE(eh, 1e-10);
  EXPECT_LE(eg, 1e-10);
  EXPECT_LE(eQ, 1e-10);
}

// The thesis's H11 (ch. 1.2) = I1 + m2 a0² lacks (I2 + m2 l1²) sin²θ2. With the thesis's
// parameters (the example spec), our H11 − (I1 + m2 a0²) is exactly that term — zero upright
// and hanging, 0.012 kg·m² (a third of H11) with the pendulum horizontal.
TEST(CazzolatoPrime, ThesisH11LacksTheSinSquaredTerm) {
  const SymbolicEvaluator& sym = *derived<Single>().eval;
  const furuta_single::Parameters p;
  const double I1 = p.m1 * 4 * p.a0 * p.a0 / 12, I2 = p.m2 * p.a1 * p.a1 / 12;
  const double thesis = I1 + p.m2 * p.a0 * p.a0;
  StateSampler s(14u);
  double worst = 0;
  for (int trial = 0; trial < 200; ++trial) {
    const VectorXd q = s.angles(2);
    const double missing = (I2 + p.m2 * p.l1 * p.l1) * std::pow(std::sin(q[1]), 2);
    const double Hs = sym.evaluate(q, VectorXd::Zero(2), VectorXd::Zero(1)).H(0, 0);
    const double Hg = Gen<furuta_single::Model>::H(q, p)(0, 0);
    worst = std::max({worst, std::abs(Hs - thesis - missing) / Hs, std::abs(Hg - thesis - missing) / Hg});
  }
  EXPECT_LE(worst, 1e-12);
  const double H11 = Gen<furuta_single::Model>::H(VectorXd{{0.0, kPi / 2}}, p)(0, 0);
  EXPECT_NEAR(H11 - thesis, 0.012, 1e-15);
  EXPECT_GT((H11 - thesis) / H11, 0.3);
}

}  // namespace
}  // namespace furuta
