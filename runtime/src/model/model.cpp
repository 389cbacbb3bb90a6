#include "furuta/runtime/model/model.hpp"

#include <stdexcept>

namespace furuta {
namespace {

using RowMajor = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;

void check(const Eigen::VectorXd& v, int n, const char* what) {
  if (v.size() != n)
    throw std::invalid_argument(std::string("DynamicsModel: wrong argument size for ") + what +
                                ": expected " + std::to_string(n) + ", got " +
                                std::to_string(v.size()));
}

void split(const Eigen::VectorXd& x, int n, Eigen::VectorXd& q, Eigen::VectorXd& qd) {
  q.resize(n);
  qd.resize(n);
  for (int k = 0; k < n; ++k) q[k] = x[2 * k], qd[k] = x[2 * k + 1];
}

}  // namespace

std::vector<std::string> DynamicsModel::state_names() const {
  std::vector<std::string> names;
  for (const std::string& j : joint_names()) {
    names.push_back(j);
    names.push_back(j + "_dot");
  }
  return names;
}

Eigen::VectorXd DynamicsModel::f(const Eigen::VectorXd& x, const Eigen::VectorXd& u) const {
  check(x, num_states(), "x");
  check(u, num_inputs(), "u");
  Eigen::VectorXd xdot(num_states());
  dynamics(x.data(), u.data(), xdot.data());
  return xdot;
}

void DynamicsModel::jacobians(const Eigen::VectorXd& x, const Eigen::VectorXd& u,
                              Eigen::MatrixXd& A, Eigen::MatrixXd& B) const {
  check(x, num_states(), "x");
  check(u, num_inputs(), "u");
  const int nx = num_states(), nu = num_inputs();
  RowMajor a(nx, nx), b(nx, nu);
  Eigen::VectorXd xdot(nx);
  dynamics_jacobians(x.data(), u.data(), xdot.data(), a.data(), b.data());
  A = a;
  B = b;
}

double DynamicsModel::energy(const Eigen::VectorXd& x) const {
  check(x, num_states(), "x");
  Eigen::VectorXd q, qd;
  split(x, num_joints(), q, qd);
  return kinetic_energy(q.data(), qd.data()) + potential_energy(q.data());
}

double DynamicsModel::potential(const Eigen::VectorXd& x) const {
  check(x, num_states(), "x");
  Eigen::VectorXd q, qd;
  split(x, num_joints(), q, qd);
  return potential_energy(q.data());
}

}  // namespace furuta
