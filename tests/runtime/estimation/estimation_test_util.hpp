// Shared pieces of the estimator tests: a linear DynamicsModel, Gaussian vectors, chi-square
// bounds, and the single Furuta pendulum linearised and discretised about upright.
#pragma once

#include <Eigen/Dense>

#include <cmath>
#include <string>
#include <vector>

#include "furuta/runtime/control/c2d.hpp"
#include "furuta/runtime/control/linearize.hpp"
#include "furuta/runtime/control/lqr.hpp"
#include "furuta/runtime/model/model.hpp"
#include "furuta/runtime/numerics/random.hpp"

namespace furuta::test {

/// ẋ = F x + G u as a DynamicsModel (nx even), for checks against the linear filter.
class LinearModel final : public DynamicsModel {
 public:
  LinearModel(Eigen::MatrixXd F, Eigen::MatrixXd G) : F_(std::move(F)), G_(std::move(G)) {}
  std::string name() const override { return "linear"; }
  int num_joints() const override { return static_cast<int>(F_.rows() / 2); }
  int num_inputs() const override { return static_cast<int>(G_.cols()); }
  std::vector<std::string> joint_names() const override {
    std::vector<std::string> n;
    for (int k = 0; k < num_joints(); ++k) n.push_back("q" + std::to_string(k));
    return n;
  }
  void dynamics(const double* x, const double* u, double* xdot) const override {
    Eigen::Map<Eigen::VectorXd>(xdot, F_.rows()) =
        F_ * Eigen::Map<const Eigen::VectorXd>(x, F_.rows()) +
        G_ * Eigen::Map<const Eigen::VectorXd>(u, G_.cols());
  }
  void dynamics_jacobians(const double* x, const double* u, double* xdot, double* A,
                          double* B) const override {
    dynamics(x, u, xdot);
    using RowMajor = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;
    Eigen::Map<RowMajor>(A, F_.rows(), F_.cols()) = F_;
    Eigen::Map<RowMajor>(B, G_.rows(), G_.cols()) = G_;
  }
  void mass_matrix(const double*, double* H) const override {
    const int n = num_joints();
    for (int i = 0; i < n * n; ++i) H[i] = (i % (n + 1) == 0) ? 1.0 : 0.0;
  }
  double kinetic_energy(const double*, const double* qd) const override {
    double t = 0;
    for (int k = 0; k < num_joints(); ++k) t += 0.5 * qd[k] * qd[k];
    return t;
  }
  double potential_energy(const double*) const override { return 0.0; }

 private:
  Eigen::MatrixXd F_, G_;
};

/// A draw of N(0, P): L z with P = L Lᵀ (P positive definite), z standard normal.
inline Eigen::VectorXd gaussian(NoiseStream& s, const Eigen::MatrixXd& P) {
  Eigen::VectorXd z(P.rows());
  for (Eigen::Index i = 0; i < z.size(); ++i) z[i] = s.standard_normal();
  return Eigen::MatrixXd(P.llt().matrixL()) * z;
}

/// Quantile p of χ²(k) by the Wilson–Hilferty approximation (Wilson & Hilferty 1931,
/// PNAS 17:684): k (1 − 2/(9k) + z_p √(2/(9k)))³, z_p the standard normal quantile; within
/// 0.5% of the exact quantile for k ≥ 30 at the 2.5% and 97.5% points.
inline double chi_square_quantile(double k, double z_p) {
  const double c = 2.0 / (9.0 * k);
  return k * std::pow(1.0 - c + z_p * std::sqrt(c), 3);
}
inline constexpr double kZ975 = 1.959963984540054;  // Φ⁻¹(0.975)
inline constexpr double kZ995 = 2.575829303548901;  // Φ⁻¹(0.995)

/// Bounds on the mean of n independent χ²(dof) samples at two-sided level given by z.
struct MeanBounds {
  double lo, hi;
};
inline MeanBounds chi_square_mean_bounds(long n, int dof, double z) {
  const double k = static_cast<double>(n) * dof;
  return {chi_square_quantile(k, -z) / static_cast<double>(n),
          chi_square_quantile(k, z) / static_cast<double>(n)};
}

/// x̃ᵀ P⁻¹ x̃.
inline double nees(const Eigen::VectorXd& err, const Eigen::MatrixXd& P) {
  return err.dot(P.ldlt().solve(err));
}

/// The single pendulum's upright linearisation, discretised with T, with an LQR gain.
struct UprightDesign {
  Eigen::MatrixXd F, G, Phi, Gamma, D, K;
};
inline UprightDesign upright_design(const DynamicsModel& model, double T,
                                    const Eigen::MatrixXd& Q, const Eigen::MatrixXd& R) {
  const int nx = model.num_states(), nu = model.num_inputs();
  const Linearization lin =
      linearize(model, Eigen::VectorXd::Zero(nx), Eigen::VectorXd::Zero(nu));
  const Discretization d = c2d(lin.F, lin.G, T);
  UprightDesign u;
  u.F = lin.F;
  u.G = lin.G;
  u.Phi = d.Phi;
  u.Gamma = d.Gamma;
  u.D = Eigen::MatrixXd::Zero(model.num_joints(), nx);
  for (int j = 0; j < model.num_joints(); ++j) u.D(j, 2 * j) = 1.0;
  u.K = dlqr(u.Phi, u.Gamma, Q, R).K;
  return u;
}

}  // namespace furuta::test
