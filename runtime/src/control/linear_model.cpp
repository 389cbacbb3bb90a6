#include "furuta/runtime/control/linear_model.hpp"

namespace furuta {

LinearModel::LinearModel(const DynamicsModel& model, const ConstVectorRef& x,
                         const ConstVectorRef& u)
    : model_(model), lin_(linearize(model, x, u)), f0_(model.f(x, u)) {}

void LinearModel::dynamics(const double* x, const double* u, double* xdot) const {
  const int nx = num_states(), nu = num_inputs();
  const Eigen::Map<const Eigen::VectorXd> xs(x, nx), us(u, nu);
  Eigen::Map<Eigen::VectorXd>(xdot, nx) = f0_ + lin_.F * (xs - lin_.x) + lin_.G * (us - lin_.u);
}

void LinearModel::dynamics_jacobians(const double* x, const double* u, double* xdot, double* A,
                                     double* B) const {
  dynamics(x, u, xdot);
  const int nx = num_states(), nu = num_inputs();
  using RowMajor = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;
  Eigen::Map<RowMajor>(A, nx, nx) = lin_.F;
  Eigen::Map<RowMajor>(B, nx, nu) = lin_.G;
}

}  // namespace furuta
