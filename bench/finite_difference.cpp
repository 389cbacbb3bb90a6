#include "finite_difference.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace furuta::bench {

FiniteDifferenceJacobians::FiniteDifferenceJacobians(const RigidBodyModel& chain, Method method)
    : chain_(chain),
      data_(chain),
      method_(method),
      n_(chain.num_joints()),
      m_(chain.num_inputs()),
      q_(n_),
      qd_(n_),
      u_(m_),
      qdd_(n_),
      xp_(2 * n_),
      up_(m_),
      fp_(2 * n_) {}

void FiniteDifferenceJacobians::f(const double* x, const double* u, double* xdot) {
  for (int k = 0; k < n_; ++k) {
    q_[k] = x[2 * k];
    qd_[k] = x[2 * k + 1];
  }
  for (int j = 0; j < m_; ++j) u_[j] = u[j];
  if (method_ == Method::kCrba)
    chain_.forward_dynamics(data_, q_, qd_, u_, qdd_);
  else
    chain_.forward_dynamics_aba(data_, q_, qd_, u_, qdd_);
  for (int k = 0; k < n_; ++k) {
    xdot[2 * k] = qd_[k];
    xdot[2 * k + 1] = qdd_[k];
  }
}

void FiniteDifferenceJacobians::evaluate(const double* x, const double* u, double* xdot,
                                         double* A, double* B) {
  const int nx = 2 * n_;
  const double sqrt_eps = std::sqrt(std::numeric_limits<double>::epsilon());
  f(x, u, xdot);
  // h is rounded to the difference the perturbed argument really has.
  auto step = [sqrt_eps](double v) {
    const volatile double vp = v + sqrt_eps * std::max(1.0, std::abs(v));
    return vp - v;
  };
  std::copy(x, x + nx, xp_.data());
  for (int j = 0; j < nx; ++j) {
    const double h = step(x[j]);
    xp_[j] = x[j] + h;
    f(xp_.data(), u, fp_.data());
    xp_[j] = x[j];
    for (int i = 0; i < nx; ++i) A[i * nx + j] = (fp_[i] - xdot[i]) / h;
  }
  std::copy(u, u + m_, up_.data());
  for (int j = 0; j < m_; ++j) {
    const double h = step(u[j]);
    up_[j] = u[j] + h;
    f(x, up_.data(), fp_.data());
    up_[j] = u[j];
    for (int i = 0; i < nx; ++i) B[i * m_ + j] = (fp_[i] - xdot[i]) / h;
  }
}

}  // namespace furuta::bench
