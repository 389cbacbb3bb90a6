// Shared helpers of the control tests: seeded random matrices, the shipped pendulums
// linearised and sampled, and residuals computed independently of the solvers.
#pragma once

#include <Eigen/Dense>

#include <algorithm>
#include <complex>
#include <random>
#include <vector>

#include "furuta/runtime/control/c2d.hpp"
#include "furuta/runtime/control/linearize.hpp"
#include "furuta/runtime/model/model.hpp"

namespace furuta::test {

using Eigen::MatrixXd;
using Eigen::VectorXd;

constexpr double kPi = 3.14159265358979323846;

/// Entries uniform in [lo, hi], from a fixed seed (deterministic tests).
inline MatrixXd random_matrix(std::mt19937& rng, Eigen::Index rows, Eigen::Index cols,
                              double lo = -1.0, double hi = 1.0) {
  std::uniform_real_distribution<double> dist(lo, hi);
  MatrixXd M(rows, cols);
  for (Eigen::Index j = 0; j < cols; ++j)
    for (Eigen::Index i = 0; i < rows; ++i) M(i, j) = dist(rng);
  return M;
}

/// ‖M‖₁ = max column sum of |m_ij|.
inline double norm1(const MatrixXd& M) { return M.cwiseAbs().colwise().sum().maxCoeff(); }

/// max |a_ij − b_ij| / max(1, max |b_ij|).
inline double rel_error(const MatrixXd& a, const MatrixXd& b) {
  return (a - b).cwiseAbs().maxCoeff() / std::max(1.0, b.cwiseAbs().maxCoeff());
}

/// Discrete DARE residual in double, written here independently of dare.cpp:
/// ‖Q + AᵀXA − X − AᵀXB K‖_F / (‖Q‖_F + ‖AᵀXA‖_F + ‖X‖_F + ‖AᵀXBK‖_F), K = (R+BᵀXB)⁻¹BᵀXA.
inline double dare_residual_double(const MatrixXd& A, const MatrixXd& B, const MatrixXd& Q,
                                   const MatrixXd& R, const MatrixXd& X) {
  const MatrixXd K = (R + B.transpose() * X * B).ldlt().solve(B.transpose() * X * A);
  const MatrixXd AtXA = A.transpose() * X * A, coupling = A.transpose() * X * B * K;
  return (Q + AtXA - X - coupling).norm() /
         (Q.norm() + AtXA.norm() + X.norm() + coupling.norm());
}

/// Continuous CARE residual in double: ‖AᵀX + XA − KᵀRK + Q‖_F / (‖Q‖_F + 2‖AᵀX‖_F +
/// ‖KᵀRK‖_F) with K = R⁻¹BᵀX (XBR⁻¹BᵀX = KᵀRK).
inline double care_residual_double(const MatrixXd& A, const MatrixXd& B, const MatrixXd& Q,
                                   const MatrixXd& R, const MatrixXd& X) {
  const MatrixXd K = R.ldlt().solve(B.transpose() * X);
  const MatrixXd AtX = A.transpose() * X, KRK = K.transpose() * R * K;
  return (AtX + AtX.transpose() - KRK + Q).norm() / (Q.norm() + 2 * AtX.norm() + KRK.norm());
}

/// Spectral radius max |λᵢ|.
inline double spectral_radius(const MatrixXd& M) {
  return Eigen::EigenSolver<MatrixXd>(M, false).eigenvalues().cwiseAbs().maxCoeff();
}

/// λ sorted by real part, then imaginary part (for comparing spectra).
inline std::vector<std::complex<double>> sorted(const Eigen::VectorXcd& v) {
  std::vector<std::complex<double>> s(v.data(), v.data() + v.size());
  std::sort(s.begin(), s.end(), [](std::complex<double> a, std::complex<double> b) {
    return a.real() != b.real() ? a.real() < b.real() : a.imag() < b.imag();
  });
  return s;
}
inline std::vector<std::complex<double>> sorted(std::vector<std::complex<double>> s) {
  return sorted(Eigen::Map<const Eigen::VectorXcd>(s.data(), static_cast<Eigen::Index>(s.size())));
}

/// Largest distance between two spectra matched greedily (each element of `want` to the
/// nearest unused element of `got`).
inline double spectrum_distance(const Eigen::VectorXcd& got,
                                const std::vector<std::complex<double>>& want) {
  std::vector<bool> used(static_cast<std::size_t>(got.size()), false);
  double worst = 0.0;
  for (const std::complex<double>& w : want) {
    double best = 1e300;
    std::size_t arg = 0;
    for (std::size_t i = 0; i < used.size(); ++i)
      if (!used[i] && std::abs(got(static_cast<Eigen::Index>(i)) - w) < best)
        best = std::abs(got(static_cast<Eigen::Index>(i)) - w), arg = i;
    used[arg] = true;
    worst = std::max(worst, best);
  }
  return worst;
}

/// A model linearised at an equilibrium (ū = 0) and sampled with period T (ZOH).
struct SampledModel {
  Linearization lin;
  Discretization d;
};
inline SampledModel linearize_and_sample(const DynamicsModel& model, const char* which,
                                         double T) {
  SampledModel s;
  LinearizeOptions opt;
  opt.require_equilibrium = true;
  s.lin = linearize(model, equilibrium(model, which), VectorXd::Zero(model.num_inputs()), opt);
  s.d = c2d(s.lin.F, s.lin.G, T);
  return s;
}

}  // namespace furuta::test
