// Hermite–Simpson collocation: closed-form minimum-effort transfers (the double integrator),
// the shipped double and triple pendulums from hanging to upright (converged, defect,
// bounds, boundary states, open-loop replay), convergence order, infeasible requests.
#include "furuta/runtime/planning/collocation.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>

#include "furuta/runtime/model/generated_model.hpp"
#include "furuta_double.hpp"
#include "furuta_single.hpp"
#include "furuta_triple.hpp"

namespace furuta {
namespace {

constexpr double kPi = 3.14159265358979323846;

// q̈ = u (optionally q̈ = u − c q̇): one joint, one input.
class DoubleIntegrator final : public DynamicsModel {
 public:
  explicit DoubleIntegrator(double c = 0) : c_(c) {}
  std::string name() const override { return "double_integrator"; }
  int num_joints() const override { return 1; }
  int num_inputs() const override { return 1; }
  std::vector<std::string> joint_names() const override { return {"q"}; }
  void dynamics(const double* x, const double* u, double* xdot) const override {
    xdot[0] = x[1];
    xdot[1] = u[0] - c_ * x[1];
  }
  void dynamics_jacobians(const double* x, const double* u, double* xdot, double* A,
                          double* B) const override {
    dynamics(x, u, xdot);
    A[0] = 0, A[1] = 1, A[2] = 0, A[3] = -c_;
    B[0] = 0, B[1] = 1;
  }
  void mass_matrix(const double*, double* H) const override { H[0] = 1; }
  double kinetic_energy(const double*, const double* qd) const override { return 0.5 * qd[0] * qd[0]; }
  double potential_energy(const double*) const override { return 0; }

 private:
  double c_;
};

void expect_bounds_and_ends(const PlanResult& r, const Eigen::VectorXd& from, const Eigen::VectorXd& to,
                            double limit) {
  const Trajectory& tr = r.trajectory;
  EXPECT_LE((tr.x.front() - from).lpNorm<Eigen::Infinity>(), 1e-12);
  EXPECT_LE((tr.x.back() - to).lpNorm<Eigen::Infinity>(), 1e-12);
  for (const auto& u : tr.u) EXPECT_LE(u.lpNorm<Eigen::Infinity>(), limit * (1 + 1e-9));
  for (const auto& u : tr.u_mid) EXPECT_LE(u.lpNorm<Eigen::Infinity>(), limit * (1 + 1e-9));
}

TEST(Collocation, DoubleIntegratorMinimumEnergyIsTheClosedForm) {
  // Rest to rest, q: 0 → d in T: u*(t) = 6d/T² (1 − 2t/T), q*(t) = d (3 s² − 2 s³), J* = 12 d²/T³.
  // u* is linear and q* cubic, which Hermite–Simpson represents exactly: the discrete optimum
  // is the continuous one at every knot and midpoint.
  DoubleIntegrator model;
  const double d = 1.5, T = 2.0;
  PlanOptions o;
  o.zero_final_input = false;  // the closed form has u ≠ 0 at the end
  o.intervals = 10;
  o.duration = T;
  const Eigen::Vector2d from(0, 0), to(d, 0);
  const PlanResult r = plan_trajectory(model, from, to, o);
  ASSERT_TRUE(r.converged) << r.status;
  EXPECT_NEAR(r.objective, 12 * d * d / (T * T * T), 1e-9);
  const Trajectory& tr = r.trajectory;
  for (int k = 0; k <= o.intervals; ++k) {
    const double t = k * tr.dt, s = t / T;
    EXPECT_NEAR(tr.u[k][0], 6 * d / (T * T) * (1 - 2 * s), 1e-8) << k;
    EXPECT_NEAR(tr.x[k][0], d * (3 * s * s - 2 * s * s * s), 1e-9) << k;
    EXPECT_NEAR(tr.x[k][1], d * (6 * s - 6 * s * s) / T, 1e-9) << k;
  }
  for (int k = 0; k < o.intervals; ++k)
    EXPECT_NEAR(tr.u_mid[k][0], 6 * d / (T * T) * (1 - 2 * (k + 0.5) * tr.dt / T), 1e-8) << k;
  EXPECT_LE(r.max_defect, 1e-10);
  // The interpolants between the knots are the closed form too.
  EXPECT_NEAR(tr.input_at(0.37)[0], 6 * d / (T * T) * (1 - 2 * 0.37 / T), 1e-8);
  const double s = 0.37 / T;
  EXPECT_NEAR(tr.state_at(0.37)[0], d * (3 * s * s - 2 * s * s * s), 1e-9);
  expect_bounds_and_ends(r, from, to, 1e300);
}

TEST(Collocation, ZeroFinalInputEndsAtTheEquilibriumInput) {
  // Rest to rest with u_N = 0: the optimum under the extra condition costs more than the free
  // one (12 d²/T³) and its last input is exactly 0.
  DoubleIntegrator model;
  PlanOptions o;
  o.intervals = 20;
  o.duration = 2.0;
  o.zero_final_input = true;
  const PlanResult r = plan_trajectory(model, Eigen::Vector2d(0, 0), Eigen::Vector2d(1.5, 0), o);
  ASSERT_TRUE(r.converged) << r.status;
  EXPECT_EQ(r.trajectory.u.back()[0], 0.0);
  EXPECT_NE(r.trajectory.u.front()[0], 0.0);
  EXPECT_GT(r.objective, 12 * 1.5 * 1.5 / 8.0 * (1 + 1e-6));
  EXPECT_LE(r.max_defect, 1e-10);
}

TEST(Collocation, AGivenInitialGuessIsResampledAndUsedFirst) {
  // The 10-interval optimum as the guess of a 20-interval problem: converged from it (guess −1),
  // to the same closed form.
  DoubleIntegrator model;
  PlanOptions o;
  o.zero_final_input = false;  // the closed form has u ≠ 0 at the end
  o.intervals = 10;
  o.duration = 2.0;
  const Eigen::Vector2d from(0, 0), to(1.5, 0);
  PlanOptions o2 = o;
  o2.intervals = 20;
  o2.initial_guess = plan_trajectory(model, from, to, o).trajectory;
  const PlanResult r = plan_trajectory(model, from, to, o2);
  ASSERT_TRUE(r.converged) << r.status;
  EXPECT_EQ(r.guess_used, -1);
  EXPECT_EQ(r.guesses_tried, 1);
  EXPECT_NEAR(r.objective, 12 * 1.5 * 1.5 / 8.0, 1e-9);
  EXPECT_EQ(r.trajectory.x.size(), 21u);
}

TEST(Collocation, DoubleIntegratorTorqueBoundIsActive) {
  // |u| ≤ U with U below the unconstrained peak 6d/T² = 2.25: the optimum saturates at the ends.
  DoubleIntegrator model;
  PlanOptions o;
  o.zero_final_input = false;  // the closed form has u ≠ 0 at the end
  o.intervals = 40;
  o.duration = 2.0;
  o.torque_limit = 2.0;
  const PlanResult r = plan_trajectory(model, Eigen::Vector2d(0, 0), Eigen::Vector2d(1.5, 0), o);
  ASSERT_TRUE(r.converged) << r.status;
  EXPECT_NEAR(r.max_abs_u, 2.0, 1e-6);
  EXPECT_GT(r.objective, 12 * 1.5 * 1.5 / 8.0);  // the constrained optimum costs more
  expect_bounds_and_ends(r, Eigen::Vector2d(0, 0), Eigen::Vector2d(1.5, 0), 2.0);
}

TEST(Collocation, DoubleIntegratorInfeasibleTorqueIsDiagnosed) {
  // Rest to rest over d needs peak |u| ≥ 4d/T² (bang-bang): 1.5 for d = 1.5, T = 2.
  DoubleIntegrator model;
  PlanOptions o;
  o.zero_final_input = false;  // the closed form has u ≠ 0 at the end
  o.intervals = 20;
  o.duration = 2.0;
  o.torque_limit = 1.0;
  o.guess_arm_amplitudes = {0.0};
  const PlanResult r = plan_trajectory(model, Eigen::Vector2d(0, 0), Eigen::Vector2d(1.5, 0), o);
  EXPECT_FALSE(r.converged);
  EXPECT_NE(r.diagnosis.find("torque limit"), std::string::npos) << r.diagnosis;
}

TEST(Collocation, FreeTimeWithTimeWeightMatchesTheClosedForm) {
  // J(T) = 12 d²/T³ + w T is least at T* = (36 d²/w)^(1/4).
  DoubleIntegrator model;
  PlanOptions o;
  o.zero_final_input = false;  // the closed form has u ≠ 0 at the end
  o.intervals = 10;
  o.duration = 2.0;
  o.free_time = true;
  o.time_weight = 0.5;
  const double d = 1.0;
  const PlanResult r = plan_trajectory(model, Eigen::Vector2d(0, 0), Eigen::Vector2d(d, 0), o);
  ASSERT_TRUE(r.converged) << r.status;
  const double Tstar = std::pow(36 * d * d / o.time_weight, 0.25);
  EXPECT_NEAR(r.trajectory.duration(), Tstar, 1e-5);
  EXPECT_NEAR(r.objective, 12 * d * d / std::pow(Tstar, 3) + o.time_weight * Tstar, 1e-8);
}

struct SwingUp {
  PlanResult r;
  ReplayResult replay;
};

template <class M>
SwingUp swing_up(const PlanOptions& o) {
  GeneratedModel<M> model;
  const Eigen::VectorXd from = planning_equilibrium(model, "hanging"), to = planning_equilibrium(model, "upright");
  SwingUp s;
  s.r = plan_trajectory(model, from, to, o);
  s.replay = replay_open_loop(model, s.r.trajectory);
  std::printf("%s: %s, %d iterations (%d guesses, %d total), %.3f s, defect %.3g (rel %.3g), J %.6g, "
              "max|u| %.4g, replay local %.3g, open loop max %.3g final %.3g horizon %.3g s\n",
              model.name().c_str(), s.r.status.c_str(), s.r.iterations, s.r.guesses_tried,
              s.r.total_iterations, s.r.solve_seconds, s.r.max_defect, s.r.max_defect_relative,
              s.r.objective, s.r.max_abs_u, s.replay.max_local_error, s.replay.max_error, s.replay.final_error,
              s.replay.horizon);
  EXPECT_TRUE(s.r.converged) << s.r.status << ": " << s.r.diagnosis;
  EXPECT_LE(s.r.max_defect_relative, 1e-8);
  expect_bounds_and_ends(s.r, from, to, o.torque_limit);
  return s;
}

TEST(Collocation, DiscretisationErrorIsFourthOrder) {
  // q̈ = u − q̇ (exponentials: not represented exactly). Hermite–Simpson's one-interval error
  // is O(h⁵): halving h divides it by about 32 (at least 20 asserted).
  DoubleIntegrator model(1.0);
  double err[2];
  for (int i = 0; i < 2; ++i) {
    PlanOptions o;
    o.zero_final_input = false;
    o.intervals = 10 << i;
    o.duration = 2.0;
    const PlanResult r = plan_trajectory(model, Eigen::Vector2d(0, 0), Eigen::Vector2d(1, 0), o);
    ASSERT_TRUE(r.converged) << r.status;
    EXPECT_LE(r.max_defect, 1e-12);
    err[i] = replay_open_loop(model, r.trajectory).max_local_error;
  }
  EXPECT_GT(err[0], 1e-9);  // not exact, so the ratio means something
  EXPECT_GT(err[0] / err[1], 20.0) << err[0] << " " << err[1];
}

TEST(Collocation, NamedEquilibria) {
  GeneratedModel<furuta_double::Model> model;
  const auto q = [&](const std::string& name) {
    const Eigen::VectorXd x = planning_equilibrium(model, name);
    EXPECT_EQ(x.size(), 6);
    EXPECT_EQ(x[1], 0);
    EXPECT_EQ(x[3], 0);
    EXPECT_EQ(x[5], 0);
    return Eigen::Vector3d(x[0], x[2], x[4]);
  };
  EXPECT_EQ(q("hanging"), Eigen::Vector3d(0, kPi, 0));  // θ3 relative to the first link
  EXPECT_EQ(q("upright"), Eigen::Vector3d(0, 0, 0));
  EXPECT_EQ(q("down-up"), Eigen::Vector3d(0, kPi, -kPi));
  EXPECT_EQ(q("up-down"), Eigen::Vector3d(0, 0, kPi));
  EXPECT_EQ(q("down-down"), Eigen::Vector3d(0, kPi, 0));
  EXPECT_EQ(q("0.5,-1"), Eigen::Vector3d(0, 0.5, -1));
  // Each is an equilibrium with u = 0.
  for (const char* name : {"hanging", "upright", "down-up", "up-down"})
    EXPECT_LE(model.f(planning_equilibrium(model, name), Eigen::VectorXd::Zero(1)).lpNorm<Eigen::Infinity>(), 1e-12)
        << name;
  GeneratedModel<furuta_triple::Model> triple;
  const Eigen::VectorXd x = planning_equilibrium(triple, "down-up-down");
  EXPECT_EQ(Eigen::Vector4d(x[0], x[2], x[4], x[6]), Eigen::Vector4d(0, kPi, -kPi, kPi));
  for (const char* bad : {"sideways", "up-up-up", "1,2,3", "up", "1,x"})
    EXPECT_THROW(planning_equilibrium(model, bad), std::invalid_argument) << bad;
}

TEST(Collocation, RejectsBadOptions) {
  DoubleIntegrator model;
  const Eigen::Vector2d a(0, 0), b(1, 0);
  PlanOptions o;
  o.zero_final_input = false;  // the closed form has u ≠ 0 at the end
  o.intervals = 1;
  EXPECT_THROW(plan_trajectory(model, a, b, o), std::invalid_argument);
  o = PlanOptions();
  o.duration = 0;
  EXPECT_THROW(plan_trajectory(model, a, b, o), std::invalid_argument);
  o = PlanOptions();
  o.torque_limit = 0;
  EXPECT_THROW(plan_trajectory(model, a, b, o), std::invalid_argument);
  o = PlanOptions();
  o.arm_limit = 0.5;  // the target is 1 rad away
  EXPECT_THROW(plan_trajectory(model, a, b, o), std::invalid_argument);
  EXPECT_THROW(plan_trajectory(model, Eigen::Vector3d(0, 0, 0), b, PlanOptions()), std::invalid_argument);
}

// The shipped models as they are (b2 = b3 (= b4) = 0.1 N·m·s/rad on the passive joints), the
// motor's 5 N·m, the default knots (101) and guesses; T = 2 s (double), 2.5 s (triple).
// Replay: each interval integrated from its knot agrees with the next knot to 1e-3 of the
// largest state entry (≈ 20 rad/s); the open-loop replay from x(0) stays within 1e-3 of it
// for at least 1 s (after which the unstable upright amplifies the remaining error).
TEST(Collocation, DoublePendulumSwingsUpFromHanging) {
  PlanOptions o;
  o.torque_limit = 5.0;
  o.duration = 2.0;
  const SwingUp s = swing_up<furuta_double::Model>(o);
  EXPECT_NEAR(s.r.max_abs_u, 5.0, 1e-9);  // the limit is active
  double xmax = 0;
  for (const auto& x : s.r.trajectory.x) xmax = std::max(xmax, x.lpNorm<Eigen::Infinity>());
  EXPECT_LE(s.replay.max_local_error, 1e-3 * xmax);
  EXPECT_GE(s.replay.horizon, 1.0);
}

TEST(Collocation, TriplePendulumSwingsUpFromHanging) {
  PlanOptions o;
  o.torque_limit = 5.0;
  o.duration = 2.5;
  const SwingUp s = swing_up<furuta_triple::Model>(o);
  double xmax = 0;
  for (const auto& x : s.r.trajectory.x) xmax = std::max(xmax, x.lpNorm<Eigen::Infinity>());
  EXPECT_LE(s.replay.max_local_error, 1e-3 * xmax);
  EXPECT_GE(s.replay.horizon, 1.0);
}

TEST(Collocation, InfeasibleSwingUpNamesTheActiveBound) {
  // 0.2 N·m cannot swing the double up in 1 s.
  GeneratedModel<furuta_double::Model> model;
  PlanOptions o;
  o.torque_limit = 0.2;
  o.duration = 1.0;
  o.intervals = 40;
  o.guess_arm_amplitudes = {0.0};
  const PlanResult r = plan_trajectory(model, planning_equilibrium(model, "hanging"),
                                       planning_equilibrium(model, "upright"), o);
  EXPECT_FALSE(r.converged);
  EXPECT_GT(r.max_defect, 1e-3);
  EXPECT_NE(r.diagnosis.find("torque limit"), std::string::npos) << r.diagnosis;
  std::printf("%s: %s\n", r.status.c_str(), r.diagnosis.c_str());
}

}  // namespace
}  // namespace furuta
