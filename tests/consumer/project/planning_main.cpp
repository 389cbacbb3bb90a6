// furuta::planning from an installed furuta: the minimum-effort rest-to-rest transfer of a
// double integrator (q̈ = u, q: 0 → 1 in T = 1 s), whose optimum J = ∫u² dt = 12 the
// Hermite–Simpson collocation reproduces exactly; and the trajectory's JSON round trip.
#include <cmath>
#include <cstdio>

#include "furuta/runtime/planning/collocation.hpp"

namespace {

class DoubleIntegrator final : public furuta::DynamicsModel {
 public:
  std::string name() const override { return "double_integrator"; }
  int num_joints() const override { return 1; }
  int num_inputs() const override { return 1; }
  std::vector<std::string> joint_names() const override { return {"q"}; }
  void dynamics(const double* x, const double* u, double* xdot) const override {
    xdot[0] = x[1];
    xdot[1] = u[0];
  }
  void dynamics_jacobians(const double* x, const double* u, double* xdot, double* A,
                          double* B) const override {
    dynamics(x, u, xdot);
    A[0] = 0, A[1] = 1, A[2] = 0, A[3] = 0;
    B[0] = 0, B[1] = 1;
  }
  void mass_matrix(const double*, double* H) const override { H[0] = 1; }
  double kinetic_energy(const double*, const double* qd) const override { return 0.5 * qd[0] * qd[0]; }
  double potential_energy(const double*) const override { return 0; }
};

}  // namespace

int main() {
  DoubleIntegrator model;
  furuta::PlanOptions o;
  o.intervals = 8;
  o.duration = 1.0;
  const furuta::PlanResult r =
      furuta::plan_trajectory(model, Eigen::Vector2d(0, 0), Eigen::Vector2d(1, 0), o);
  const furuta::Trajectory back = furuta::trajectory_from_text(
      furuta::trajectory_to_json(r.trajectory, {{"q", "q_dot"}, {"u"}}));
  std::printf("planned: %s, J = %.12f (exact 12), %zu knots read back\n", r.status.c_str(),
              r.objective, back.x.size());
  return r.converged && std::abs(r.objective - 12) < 1e-8 && back.x.size() == 9 ? 0 : 1;
}
