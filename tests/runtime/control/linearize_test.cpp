// linearize, equilibrium and equilibrium_residual on a hand-written pendulum and the shipped
// Furuta models.
#include "furuta/runtime/control/linearize.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>
#include <string>

#include "control_test_util.hpp"
#include "furuta/runtime/model/generated_model.hpp"
#include "furuta_double.hpp"
#include "furuta_single.hpp"

namespace furuta {
namespace {

using Eigen::MatrixXd;
using Eigen::VectorXd;
using test::kPi;

// A plain pendulum with one joint: θ̈ = −(g/l) sin θ − c θ̇ + u (θ = 0 hanging here), with its
// Jacobians written by hand.
class HandPendulum final : public DynamicsModel {
 public:
  static constexpr double w2 = 9.81 / 0.5, c = 0.2;
  std::string name() const override { return "hand_pendulum"; }
  int num_joints() const override { return 1; }
  int num_inputs() const override { return 1; }
  std::vector<std::string> joint_names() const override { return {"theta"}; }
  void dynamics(const double* x, const double* u, double* xd) const override {
    xd[0] = x[1];
    xd[1] = -w2 * std::sin(x[0]) - c * x[1] + u[0];
  }
  void dynamics_jacobians(const double* x, const double* u, double* xd, double* A,
                          double* B) const override {
    dynamics(x, u, xd);
    A[0] = 0, A[1] = 1, A[2] = -w2 * std::cos(x[0]), A[3] = -c;  // row-major
    B[0] = 0, B[1] = 1;
  }
  void mass_matrix(const double*, double* H) const override { H[0] = 1; }
  double kinetic_energy(const double*, const double* qd) const override {
    return 0.5 * qd[0] * qd[0];
  }
  double potential_energy(const double* q) const override { return w2 * (1 - std::cos(q[0])); }
};

TEST(Linearize, HandPendulumMatchesItsJacobian) {
  HandPendulum p;
  const VectorXd x = VectorXd::Zero(2), u = VectorXd::Zero(1);
  LinearizeOptions opt;
  opt.require_equilibrium = true;
  const Linearization lin = linearize(p, x, u, opt);
  MatrixXd F(2, 2), G(2, 1);
  F << 0, 1, -HandPendulum::w2, -HandPendulum::c;
  G << 0, 1;
  EXPECT_EQ(lin.F, F);
  EXPECT_EQ(lin.G, G);
  EXPECT_EQ(lin.x, x);
  EXPECT_EQ(lin.u, u);
}

TEST(Linearize, FurutaJacobiansAgreeWithCentralDifferences) {
  // The analytic F, G against (f(x + h eⱼ) − f(x − h eⱼ))/2h at a generic state.
  GeneratedModel<furuta_double::Model> model;
  VectorXd x(6), u(1);
  x << 0.3, -0.2, 0.4, 0.5, -0.6, 0.1;
  u << 0.7;
  const Linearization lin = linearize(model, x, u);
  const double h = 1e-6;
  for (int j = 0; j < 6; ++j) {
    VectorXd xp = x, xm = x;
    xp[j] += h, xm[j] -= h;
    const VectorXd col = (model.f(xp, u) - model.f(xm, u)) / (2 * h);
    EXPECT_LT((lin.F.col(j) - col).cwiseAbs().maxCoeff(), 1e-6 * (1 + col.norm())) << j;
  }
  const VectorXd colu = (model.f(x, u + VectorXd::Constant(1, h)) -
                         model.f(x, u - VectorXd::Constant(1, h))) / (2 * h);
  EXPECT_LT((lin.G.col(0) - colu).cwiseAbs().maxCoeff(), 1e-6 * (1 + colu.norm()));
}

TEST(Linearize, SinglePendulumUprightIsUnstableAndDownwardIsStable) {
  GeneratedModel<furuta_single::Model> model;
  const VectorXd u = VectorXd::Zero(1);
  LinearizeOptions opt;
  opt.require_equilibrium = true;
  const Linearization up = linearize(model, equilibrium(model, "upright"), u, opt);
  const Linearization down = linearize(model, equilibrium(model, "downward"), u, opt);
  // Position rows are velocity selectors: ∂θ̇/∂x = eᵀ of the velocity, no input.
  for (const Linearization* lin : {&up, &down}) {
    EXPECT_EQ(lin->F.row(0), (VectorXd(4) << 0, 1, 0, 0).finished().transpose());
    EXPECT_EQ(lin->F.row(2), (VectorXd(4) << 0, 0, 0, 1).finished().transpose());
    EXPECT_EQ(lin->G(0, 0), 0.0);
    EXPECT_EQ(lin->G(2, 0), 0.0);
    EXPECT_EQ(lin->F.col(0), VectorXd::Zero(4));  // the arm angle is cyclic
  }
  const Eigen::VectorXcd e_up = Eigen::EigenSolver<MatrixXd>(up.F).eigenvalues();
  const Eigen::VectorXcd e_down = Eigen::EigenSolver<MatrixXd>(down.F).eigenvalues();
  EXPECT_GT(e_up.real().maxCoeff(), 1.0);      // upright: a real unstable pole
  EXPECT_LT(e_down.real().maxCoeff(), 1e-12);  // hanging: nothing unstable (0 for the arm)
  // Gravity pulls back when hanging and away when upright: ∂θ̈2/∂θ2 changes sign.
  EXPECT_GT(up.F(3, 2), 0.0);
  EXPECT_LT(down.F(3, 2), 0.0);
}

TEST(Equilibrium, NamedAndListedStates) {
  GeneratedModel<furuta_double::Model> model;
  EXPECT_EQ(equilibrium(model, "upright"), VectorXd::Zero(6));
  VectorXd down = VectorXd::Zero(6);
  down[2] = kPi;  // θ2 = π, θ3 = 0 (relative): both links hanging
  EXPECT_EQ(equilibrium(model, "downward"), down);
  VectorXd listed = VectorXd::Zero(6);
  listed[4] = 3.14159;
  EXPECT_EQ(equilibrium(model, "0,0,3.14159"), listed);
  EXPECT_EQ(equilibrium(model, " 0 , 0,\t3.14159 "), listed);
  EXPECT_EQ(equilibrium(model, "0.5,-1e-1,2"), (VectorXd(6) << 0.5, 0, -0.1, 0, 2, 0).finished());
}

TEST(Equilibrium, ResidualIsZeroAtEquilibriaAndSmallNearThem) {
  GeneratedModel<furuta_double::Model> model;
  const VectorXd u = VectorXd::Zero(1);
  EXPECT_LE(equilibrium_residual(model, equilibrium(model, "upright"), u), 1e-15);
  EXPECT_LE(equilibrium_residual(model, equilibrium(model, "downward"), u), 1e-12);
  EXPECT_LE(equilibrium_residual(model, equilibrium(model, "0,0,3.141592653589793"), u), 1e-12);
  // θ3 = 3.14159 is 2.65e-6 from π: ‖f‖∞ is of that order times the gravity stiffness.
  const double r = equilibrium_residual(model, equilibrium(model, "0,0,3.14159"), u);
  EXPECT_GT(r, 1e-6);
  EXPECT_LT(r, 1e-3);
  // A torque on the arm is never an equilibrium: θ̈1 ≠ 0.
  EXPECT_GT(equilibrium_residual(model, VectorXd::Zero(6), VectorXd::Ones(1)), 1.0);
}

TEST(Linearize, ThrowsWhenAskedForAnEquilibriumThatIsNot) {
  GeneratedModel<furuta_double::Model> model;
  const VectorXd x = equilibrium(model, "0,0,3.14159"), u = VectorXd::Zero(1);
  LinearizeOptions opt;
  opt.require_equilibrium = true;
  try {
    linearize(model, x, u, opt);
    ADD_FAILURE() << "no exception";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("is not an equilibrium: ‖f‖∞ = "), std::string::npos)
        << e.what();
  }
  // Without the check the same point linearises, and a looser tolerance accepts it.
  EXPECT_NO_THROW(linearize(model, x, u));
  opt.equilibrium_tolerance = 1e-3;
  EXPECT_NO_THROW(linearize(model, x, u, opt));
}

TEST(Linearize, ThrowsForWrongSizes) {
  GeneratedModel<furuta_single::Model> model;
  EXPECT_THROW(linearize(model, VectorXd::Zero(3), VectorXd::Zero(1)), std::invalid_argument);
  EXPECT_THROW(linearize(model, VectorXd::Zero(4), VectorXd::Zero(2)), std::invalid_argument);
  EXPECT_THROW(equilibrium_residual(model, VectorXd::Zero(6), VectorXd::Zero(1)),
               std::invalid_argument);
  EXPECT_THROW(equilibrium_residual(model, VectorXd::Zero(4), VectorXd::Zero(0)),
               std::invalid_argument);
}

TEST(Equilibrium, ThrowsForUnknownNamesAndBadLists) {
  GeneratedModel<furuta_double::Model> model;
  EXPECT_THROW(equilibrium(model, "sideways"), std::invalid_argument);
  EXPECT_THROW(equilibrium(model, "0,0"), std::invalid_argument);        // 2 of 3 angles
  EXPECT_THROW(equilibrium(model, "0,0,0,0"), std::invalid_argument);    // 4 of 3
  EXPECT_THROW(equilibrium(model, "0,abc,0"), std::invalid_argument);    // not a number
  EXPECT_THROW(equilibrium(model, "0,,0"), std::invalid_argument);       // empty item
  EXPECT_THROW(equilibrium(model, "0,1x,0"), std::invalid_argument);     // trailing junk
  EXPECT_THROW(equilibrium(model, "0,inf,0"), std::invalid_argument);    // not finite
  EXPECT_THROW(equilibrium(model, ""), std::invalid_argument);
}

TEST(Equilibrium, ThrowsForDownwardWithoutAPendulumLink) {
  HandPendulum p;  // one joint: no "first pendulum link" after the arm
  EXPECT_THROW(equilibrium(p, "downward"), std::invalid_argument);
  EXPECT_EQ(equilibrium(p, "upright"), VectorXd::Zero(2));
}

}  // namespace
}  // namespace furuta
