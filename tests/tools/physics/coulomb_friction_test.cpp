// Coulomb friction and torque offsets through the whole chain, on single_coulomb.yaml (this
// directory): both joints of the single pendulum carry viscous friction b, Coulomb friction f
// with the smooth sign tanh(q̇ / v), and a constant torque offset τ0,
//   Q_k = (B u)_k − b_k q̇_k − f_k tanh(q̇_k / v_k) + τ0_k      (docs/spec-format.md, "Friction").
//
// Sides compared, each independent of the others where it matters:
//  - the formula above written out here with the spec's numbers (no spec parsing, no model);
//  - the generated C++ (furuta_add_model at build time, compiled with -Werror; double with
//    run-time parameters, and float with baked parameters);
//  - the interpreted program (ProgramModel: the same Slp, run node by node);
//  - the symbolic model evaluated by GiNaC (tanh by evalf; no code generation);
//  - RigidBodyModel from the numeric DH table (CRBA / Newton–Euler, std::tanh; no GiNaC).
//
// States: 1,000 seeded random states, half with velocities in [−5, 5] rad/s (tanh saturated)
// and half within ±3 v of 0 (the smooth sign's steep part, where a wrong v or a missing 1/v
// shows most). Error measure rel_err (physics_test_util.hpp), floor 1e-3, bound 1e-12; the
// measured worst cases are printed (~1e-15).
//
// Jacobians: ∂f/∂x and ∂f/∂u of the generated code against central differences of its
// dynamics (step 1e-7 in velocity: tanh(q̇ / 0.01) has third derivative ~2e6 / s³, truncation
// ~δ² f''' / 6 ≈ 1e-8 relative), against the interpreted program (to 1e-12) and against the
// symbolic model's Jacobians (GiNaC derivative of tanh, to 1e-10).
//
// Energy balance: along a CVODE run with torque u(t) = 0.3 sin 2t, E(t) − E(0) = W(t) with
// W = ∫ q̇ᵀQ dt and Q from the formula above (not from the code under test). The run passes
// through many velocity reversals of both joints. The parts of W from the Coulomb and
// offset terms are integrated separately: each is far above the balance's bound, so a model
// without either term fails (negative control).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "furuta/modeler/codegen.hpp"
#include "furuta/runtime/dynamics/rigid_body_model.hpp"
#include "furuta/runtime/numerics/integrator.hpp"
#include "furuta/tools/dh_table_from_spec.hpp"
#include "furuta/tools/program_model.hpp"
#include "physics_test_util.hpp"
#include "single_coulomb.hpp"
#include "single_coulomb_float.hpp"

namespace furuta {
namespace {

using namespace physics_test;
using Eigen::MatrixXd;
using Eigen::VectorXd;
using M = single_coulomb::Model;
using G = Gen<M>;

constexpr int kStates = 1000;
constexpr double kTol = 1e-12;
constexpr double kFloor = 1e-3;

std::string spec_path() {
  return std::string(FURUTA_SOURCE_DIR) + "/tests/tools/physics/single_coulomb.yaml";
}

// The spec's friction numbers, written out (single_coulomb.yaml).
struct Friction {
  double b, f, v, tau0;
};
constexpr Friction kArm{0.1, 0.2, 0.05, -0.03};
constexpr Friction kPendulum{1e-3, 0.01, 0.01, 0.01 / 4};

double joint_force(const Friction& c, double qd) {
  return -c.b * qd - c.f * std::tanh(qd / c.v) + c.tau0;
}
VectorXd vec2(double a, double b) {
  VectorXd v(2);
  v << a, b;
  return v;
}
VectorXd formula_Q(const VectorXd& qd, double u) {
  return vec2(u + joint_force(kArm, qd[0]), joint_force(kPendulum, qd[1]));
}

struct Sides {
  Sides()
      : spec(load_spec(spec_path())),
        model(derive(spec)),
        sym(model),
        program(make_program_model(spec)),
        rb(to_dh_table(spec)) {}
  ModelSpec spec;
  SymbolicModel model;
  SymbolicEvaluator sym;
  ProgramModel program;
  RigidBodyModel rb;
};
const Sides& sides() {
  static const Sides s;
  return s;
}

// State k: angles in [−π, π]; velocities in [−5, 5] for even k, within ±3 v of 0 for odd k.
struct Sample {
  VectorXd q, qd, u;
};
Sample sample(StateSampler& s, int k) {
  Sample r{s.angles(2), s.velocities(2), s.torques(1)};
  if (k % 2) {
    r.qd[0] = s.uniform(1, -3 * kArm.v, 3 * kArm.v)[0];
    r.qd[1] = s.uniform(1, -3 * kPendulum.v, 3 * kPendulum.v)[0];
  }
  return r;
}

VectorXd program_Q(const ProgramModel& p, const VectorXd& qd, const VectorXd& u) {
  VectorXd Q(2);
  double* out[] = {Q.data()};
  p.run(KernelId::kGeneralizedForces, nullptr, qd.data(), u.data(), out);
  return Q;
}

TEST(CoulombFriction, SpecReadsTheMapping) {
  const ModelSpec& spec = sides().spec;
  const DhRow& arm = spec.rows[0];
  const DhRow& pendulum = spec.rows[2];
  EXPECT_DOUBLE_EQ(spec.evaluate(arm.friction), kArm.b);
  EXPECT_DOUBLE_EQ(spec.evaluate(arm.coulomb), kArm.f);
  EXPECT_DOUBLE_EQ(spec.evaluate(arm.smoothing), kArm.v);
  EXPECT_DOUBLE_EQ(spec.evaluate(arm.offset), kArm.tau0);
  EXPECT_EQ(arm.coulomb.key, "dh[0].friction.coulomb");
  EXPECT_EQ(pendulum.smoothing.where.line, 47);
  EXPECT_DOUBLE_EQ(spec.evaluate(pendulum.offset), kPendulum.tau0);
  // The fixed row keeps the defaults.
  EXPECT_TRUE(spec.rows[1].coulomb.value.is_zero());
  EXPECT_TRUE((spec.rows[1].smoothing.value - GiNaC::numeric(1, 100)).is_zero());
}

// The float model with baked parameters: the same forces to float precision (the Coulomb
// and offset numbers are literals there). Bound: float rounding (6e-8) of terms up to ~5 N·m
// in a Q as small as ~0.03 N·m is ~1e-5 relative at worst (measured ~1e-6).
TEST(CoulombFriction, FloatBakedModelAgrees) {
  using F = single_coulomb_float::Model;
  const F::Parameters p{};
  StateSampler s(99u);
  double worst = 0;
  for (int k = 0; k < kStates; ++k) {
    const Sample x = sample(s, k);
    const float qd[2] = {float(x.qd[0]), float(x.qd[1])}, u[1] = {float(x.u[0])};
    float Q[2];
    F::generalized_forces(qd, u, p, Q);
    const VectorXd ref = formula_Q(VectorXd(Eigen::Vector2d(qd[0], qd[1])), u[0]);
    worst = std::max(worst, rel_err(vec2(Q[0], Q[1]), ref, kFloor));
  }
  std::printf("  float baked Q vs formula %.2e\n", worst);
  EXPECT_LT(worst, 1e-5);
}

// RigidBodyModel, given a table directly, refuses a smooth sign it cannot evaluate.
TEST(CoulombFriction, RigidBodyModelRejectsNonPositiveSmoothing) {
  DhTable chain = to_dh_table(sides().spec);
  chain.rows[2].smoothing = 0;
  EXPECT_THROW(RigidBodyModel{chain}, std::invalid_argument);
  chain.rows[2].coulomb = 0;  // no Coulomb friction: the smoothing is not used
  EXPECT_NO_THROW(RigidBodyModel{chain});
}

TEST(CoulombFriction, GeneratedProgramSymbolicAndRigidBodyAgree) {
  const Sides& S = sides();
  const M::Parameters p{};
  StateSampler s(20261218u);
  double worst_Q = 0, worst_f = 0, worst_sym = 0;
  for (int k = 0; k < kStates; ++k) {
    const Sample x = sample(s, k);
    const VectorXd Qf = formula_Q(x.qd, x.u[0]);
    VectorXd Qrb(2);
    S.rb.generalized_forces(x.qd, x.u, Qrb);
    const NumericDynamics nd = S.sym.evaluate(x.q, x.qd, x.u);
    for (const VectorXd& Q : {G::Q(x.qd, x.u, p), program_Q(S.program, x.qd, x.u), Qrb, nd.Q})
      worst_Q = std::max(worst_Q, rel_err(Q, Qf, kFloor));

    const VectorXd xs = interleave(x.q, x.qd);
    const VectorXd fg = G::f(xs, x.u, p);
    VectorXd fp(4), fr(4);
    S.program.dynamics(xs.data(), x.u.data(), fp.data());
    RigidBodyData d(S.rb);
    S.rb.state_derivative(d, xs.data(), x.u.data(), fr.data());
    worst_f = std::max({worst_f, rel_err(fg, fr, kFloor), rel_err(fp, fr, kFloor)});
    const VectorXd fs = interleave(x.qd, nd.qdd);
    worst_sym = std::max(worst_sym, rel_err(fs, fr, kFloor));
  }
  std::printf("  Q (4 sides vs formula) %.2e, f gen/program vs rbd %.2e, symbolic vs rbd %.2e\n",
              worst_Q, worst_f, worst_sym);
  EXPECT_LT(worst_Q, kTol);
  EXPECT_LT(worst_f, kTol);
  EXPECT_LT(worst_sym, kTol);
}

// The new parameters are run-time parameters of the generated code and the program.
TEST(CoulombFriction, ParametersChangeAtRunTime) {
  const Sides& S = sides();
  M::Parameters p{};
  p.fc2 = 0.05;
  p.v1 = 0.2;
  p.tau01 = 0.04;
  ProgramModel program = make_program_model(S.spec);
  program.set_parameter("fc2", 0.05);
  program.set_parameter("v1", 0.2);
  program.set_parameter("tau01", 0.04);
  const VectorXd qd = vec2(0.07, -0.003), u = VectorXd::Constant(1, 0.5);
  const VectorXd Q = vec2(0.5 - 0.1 * 0.07 - 0.2 * std::tanh(0.07 / 0.2) + 0.04,
                          -1e-3 * -0.003 - 0.05 * std::tanh(-0.003 / 0.01) + 0.05 / 4);
  EXPECT_LT(rel_err(G::Q(qd, u, p), Q, kFloor), kTol);
  EXPECT_LT(rel_err(program_Q(program, qd, u), Q, kFloor), kTol);
  // And the unchanged model differs: the test would see a parameter that is ignored.
  EXPECT_GT(rel_err(G::Q(qd, u), Q, kFloor), 1e-2);
}

TEST(CoulombFriction, JacobiansMatchDifferencesProgramAndSymbolic) {
  const Sides& S = sides();
  const M::Parameters p{};
  StateSampler s(777u);
  double worst_fd = 0, worst_prog = 0, worst_sym = 0;
  for (int k = 0; k < 300; ++k) {
    const Sample x = sample(s, k);
    const VectorXd xs = interleave(x.q, x.qd);
    double xd[4], A[16], B[4];
    M::dynamics_jacobians(xs.data(), x.u.data(), p, xd, A, B);
    const MatrixXd Ag = from_row_major(A, 4, 4), Bg = from_row_major(B, 4, 1);
    MatrixXd Afd(4, 4), Bfd(4, 1);
    for (int j = 0; j < 4; ++j) {
      const double h = (j % 2 ? 1e-7 : 1e-6) * std::max(1.0, std::abs(xs[j]));
      VectorXd up = xs, dn = xs;
      up[j] += h, dn[j] -= h;
      Afd.col(j) = (G::f(up, x.u, p) - G::f(dn, x.u, p)) / (2 * h);
    }
    const double hu = 1e-6;
    const VectorXd uu = x.u.array() + hu, ud = x.u.array() - hu;
    Bfd.col(0) = (G::f(xs, uu, p) - G::f(xs, ud, p)) / (2 * hu);
    const double scale = std::max(Ag.cwiseAbs().maxCoeff(), 1.0);
    worst_fd = std::max({worst_fd, (Afd - Ag).cwiseAbs().maxCoeff() / scale,
                         (Bfd - Bg).cwiseAbs().maxCoeff() / std::max(Bg.cwiseAbs().maxCoeff(), 1.0)});

    double pxd[4], pA[16], pB[4];
    S.program.dynamics_jacobians(xs.data(), x.u.data(), pxd, pA, pB);
    worst_prog = std::max({worst_prog, rel_err(from_row_major(pA, 4, 4), Ag, 1.0),
                           rel_err(from_row_major(pB, 4, 1), Bg, 1.0)});
    MatrixXd As, Bs;
    S.sym.jacobians(x.q, x.qd, x.u, As, Bs);
    worst_sym = std::max({worst_sym, rel_err(Ag, As, 1.0), rel_err(Bg, Bs, 1.0)});
  }
  std::printf("  Jacobians: vs differences %.2e, vs program %.2e, vs symbolic %.2e\n", worst_fd,
              worst_prog, worst_sym);
  EXPECT_LT(worst_fd, 1e-6);
  EXPECT_LT(worst_prog, kTol);
  EXPECT_LT(worst_sym, 1e-10);
}

TEST(CoulombFriction, EnergyBalanceAlongASimulatedRun) {
  const M::Parameters p{};
  // State: x (4), then W = ∫ q̇ᵀQ, and its Coulomb and offset parts Wc, Wo.
  constexpr int nz = 7;
  const auto torque = [](double t) { return 0.3 * std::sin(2 * t); };
  CvodeIntegrator::Options opt;
  opt.rtol = 1e-12;
  opt.atol = 1e-12;
  CvodeIntegrator ode(
      nz,
      [&](double t, const double* z, double* zd) {
        const double u[1] = {torque(t)};
        M::dynamics(z, u, p, zd);
        const VectorXd qd = vec2(z[1], z[3]);
        zd[4] = qd.dot(formula_Q(qd, u[0]));
        zd[5] = -kArm.f * std::tanh(qd[0] / kArm.v) * qd[0] -
                kPendulum.f * std::tanh(qd[1] / kPendulum.v) * qd[1];
        zd[6] = kArm.tau0 * qd[0] + kPendulum.tau0 * qd[1];
      },
      opt);
  double z[nz] = {0.0, 2.0, kPi / 2, 0.0, 0.0, 0.0, 0.0};
  ode.reset(0.0, z);
  const auto energy = [&](const double* x) {
    const double q[2] = {x[0], x[2]}, qd[2] = {x[1], x[3]};
    return M::total_energy(q, qd, p);
  };
  const double E0 = energy(z);
  double worst = 0, Tmin = 1e300, Tmax = -1e300;
  int reversals = 0;
  double last_qd1 = z[3];
  for (int k = 1; k <= 1000; ++k) {
    ode.advance_to(0.01 * k, z);
    worst = std::max(worst, std::abs(energy(z) - E0 - z[4]));
    const double q[2] = {z[0], z[2]}, qd[2] = {z[1], z[3]};
    const double T = M::kinetic_energy(q, qd, p);
    Tmin = std::min(Tmin, T), Tmax = std::max(Tmax, T);
    if ((z[3] > 0) != (last_qd1 > 0)) ++reversals;
    last_qd1 = z[3];
  }
  const double S = Tmax - Tmin;
  std::printf("  E(0) = %.4f J, exchanged %.4f J, W(10 s) = %.4f J (Coulomb %.4f, offset %.4f),"
              " %d pendulum reversals, balance error %.2e J\n",
              E0, S, z[4], z[5], z[6], reversals, worst);
  ASSERT_GT(S, 0.05);
  ASSERT_GE(reversals, 4);
  const double bound = 1e-8 * std::max(std::abs(E0), S);
  EXPECT_LT(worst, bound);
  // Without the Coulomb or the offset term the balance would miss by |Wc| or |Wo|.
  EXPECT_GT(std::abs(z[5]), 1e4 * bound);
  EXPECT_GT(std::abs(z[6]), 1e3 * bound);
}

}  // namespace
}  // namespace furuta
