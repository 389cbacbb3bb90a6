// The linearisation of a model as a DynamicsModel: ẋ = F (x − x̄) + G (u − ū) + f(x̄, ū),
// F = ∂f/∂x, G = ∂f/∂u at (x̄, ū). Simulated by the Plant with the input held over each
// sample, it reproduces the discrete system x(k+1) = Φ x(k) + Γ u(k) of its ZOH
// discretisation — the thesis's linear studies (§2.1.1, MATLAB's dlsim). Energy, mass matrix
// and names are those of the nonlinear model at the same state, for plots.
#pragma once

#include "furuta/runtime/control/linearize.hpp"
#include "furuta/runtime/model/model.hpp"
#include "furuta/runtime/numerics/eigen_ref.hpp"

namespace furuta {

class LinearModel final : public DynamicsModel {
 public:
  /// Linearises `model` (held by reference; it must outlive this) at (x, u).
  LinearModel(const DynamicsModel& model, const ConstVectorRef& x, const ConstVectorRef& u);

  std::string name() const override { return model_.name() + "_linear"; }
  int num_joints() const override { return model_.num_joints(); }
  int num_inputs() const override { return model_.num_inputs(); }
  std::vector<std::string> joint_names() const override { return model_.joint_names(); }
  void dynamics(const double* x, const double* u, double* xdot) const override;
  void dynamics_jacobians(const double* x, const double* u, double* xdot, double* A,
                          double* B) const override;
  void mass_matrix(const double* q, double* H) const override { model_.mass_matrix(q, H); }
  double kinetic_energy(const double* q, const double* qd) const override {
    return model_.kinetic_energy(q, qd);
  }
  double potential_energy(const double* q) const override { return model_.potential_energy(q); }

 private:
  const DynamicsModel& model_;
  Linearization lin_;
  Eigen::VectorXd f0_;
};

}  // namespace furuta
