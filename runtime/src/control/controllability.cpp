// Kalman controllability/observability matrices, numerical rank by SVD, and the PBH test
// (M. L. J. Hautus, "Controllability and observability conditions of linear autonomous
// systems", Indag. Math. 31:443–448, 1969; margins as in C. C. Paige, IEEE TAC 26(1), 1981).
#include "furuta/runtime/control/controllability.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#include "detail/checks.hpp"

namespace furuta {
namespace {

using Eigen::MatrixXcd;
using Eigen::MatrixXd;

void check_pair(const char* who, const ConstMatrixRef& A, const ConstMatrixRef& B, bool B_right) {
  detail::require_square(who, "A", A);
  const Eigen::Index n = A.rows();
  if (B_right && B.rows() != n)
    throw std::invalid_argument(std::string(who) + ": B must have " + std::to_string(n) +
                                " rows (those of A), got " + detail::dims(B));
  if (!B_right && B.cols() != n)
    throw std::invalid_argument(std::string(who) + ": C must have " + std::to_string(n) +
                                " columns (those of A), got " + detail::dims(B));
}

// σ_min of a complex matrix with n = min(rows, cols) singular values: the n-th.
double sigma_min(const MatrixXcd& M) {
  const Eigen::JacobiSVD<MatrixXcd> svd(M);
  return svd.singularValues()(svd.singularValues().size() - 1);
}

// The PBH margin of the eigenvalue λ of (A, B) scaled by the positive diagonal D (states) and
// S (inputs): A' = D⁻¹AD, B' = D⁻¹BS, margin σ_min([λI − A', B']) / ‖[A' B']‖₂ (λ is an
// eigenvalue of A' too). t holds log₂ of the n entries of D, then the m of S.
double scaled_margin(const ConstMatrixRef& A, const ConstMatrixRef& B, std::complex<double> lambda,
                     const Eigen::VectorXd& t) {
  const Eigen::Index n = A.rows(), m = B.cols();
  MatrixXd AB(n, n + m);
  for (Eigen::Index i = 0; i < n; ++i) {
    for (Eigen::Index j = 0; j < n; ++j) AB(i, j) = A(i, j) * std::exp2(t(j) - t(i));
    for (Eigen::Index k = 0; k < m; ++k) AB(i, n + k) = B(i, k) * std::exp2(t(n + k) - t(i));
  }
  const double norm = Eigen::JacobiSVD<MatrixXd>(AB).singularValues()(0);
  if (!(norm > 0.0)) return 0.0;
  MatrixXcd M = AB.cast<std::complex<double>>();
  M.leftCols(n) = -M.leftCols(n);
  M.leftCols(n).diagonal().array() += lambda;
  return sigma_min(M) / norm;
}

// max over D, S of scaled_margin (the margin of the mode λ in its best units): a pattern
// search on the log₂ scales from D = I, S = I with steps h = 4, 2, 1, …, 1/128 (a factor
// 2^(1/128) ≈ 1.005 at the end). At each h, every coordinate is moved by ±h while that
// improves; when none does, every pair of coordinates by (±h, ±h) — σ_min is not smooth
// where singular values cross, and a ridge there can run diagonally. Scales stay in 2^±40.
double best_scaled_margin(const ConstMatrixRef& A, const ConstMatrixRef& B, std::complex<double> lambda) {
  const Eigen::Index k = A.rows() + B.cols();
  Eigen::VectorXd t = Eigen::VectorXd::Zero(k);
  double best = scaled_margin(A, B, lambda, t);
  // Moves t by `step` (a few nonzero entries); keeps the move if it improves.
  auto try_move = [&](const Eigen::VectorXd& step) {
    const Eigen::VectorXd next = t + step;
    if (next.cwiseAbs().maxCoeff() > 40.0) return false;
    const double v = scaled_margin(A, B, lambda, next);
    if (!(v > best * (1 + 1e-12))) return false;
    best = v;
    t = next;
    return true;
  };
  for (double h = 4.0; h >= 1.0 / 128; h /= 2) {
    for (bool improved = true; improved;) {
      improved = false;
      for (Eigen::Index c = 0; c < k; ++c)
        for (const double sign : {1.0, -1.0}) improved |= try_move(sign * h * Eigen::VectorXd::Unit(k, c));
      for (Eigen::Index c = 0; c < k && !improved; ++c)
        for (Eigen::Index e = c + 1; e < k && !improved; ++e)
          for (const double sc : {1.0, -1.0})
            for (const double se : {1.0, -1.0})
              if (!improved)
                improved = try_move(h * (sc * Eigen::VectorXd::Unit(k, c) + se * Eigen::VectorXd::Unit(k, e)));
    }
  }
  return best;
}

// PBH for (A, B): M(λ) = [λI − A, B]. The observability test calls it with (Aᵀ, Cᵀ), since
// σ([λI − A; C]) = σ([λI − Aᵀ, Cᵀ]) and eig(Aᵀ) = eig(A); a diagonal scaling of Aᵀ's states
// and of Cᵀ's columns is one of A's states and of C's outputs.
std::vector<PbhMode> pbh(const ConstMatrixRef& A, const ConstMatrixRef& B, double tolerance,
                         bool best_units) {
  const Eigen::Index n = A.rows(), m = B.cols();
  std::vector<PbhMode> modes;
  if (n == 0) return modes;
  // ‖[A B]‖₂ = σ_max([A B]).
  MatrixXd AB(n, n + m);
  AB << A, B;
  const double scale = Eigen::JacobiSVD<MatrixXd>(AB).singularValues()(0);
  const Eigen::VectorXcd lambdas = Eigen::EigenSolver<MatrixXd>(A, false).eigenvalues();
  MatrixXcd M(n, n + m);
  M.rightCols(m) = B.cast<std::complex<double>>();
  for (Eigen::Index i = 0; i < n; ++i) {
    const std::complex<double> lambda = lambdas(i);
    // M(λ) = [λI − A, B]; margin = σ_min(M(λ)) / ‖[A B]‖₂ (0 when A = 0 and B = 0).
    M.leftCols(n) = -A.cast<std::complex<double>>();
    M.leftCols(n).diagonal().array() += lambda;
    PbhMode mode;
    mode.eigenvalue = lambda;
    mode.margin = scale > 0.0 ? sigma_min(M) / scale : 0.0;
    mode.full_rank = mode.margin > tolerance;
    if (best_units)
      mode.scaled_margin = m > 0 ? std::max(mode.margin, best_scaled_margin(A, B, lambda)) : mode.margin;
    modes.push_back(mode);
  }
  return modes;
}

}  // namespace

MatrixXd controllability_matrix(const ConstMatrixRef& A, const ConstMatrixRef& B) {
  check_pair("controllability_matrix", A, B, true);
  const Eigen::Index n = A.rows(), m = B.cols();
  MatrixXd C(n, n * m);
  if (n == 0 || m == 0) return C;
  // Block k is Aᵏ B = A (Aᵏ⁻¹ B).
  C.leftCols(m) = B;
  for (Eigen::Index k = 1; k < n; ++k) C.middleCols(k * m, m) = A * C.middleCols((k - 1) * m, m);
  return C;
}

MatrixXd observability_matrix(const ConstMatrixRef& A, const ConstMatrixRef& C) {
  check_pair("observability_matrix", A, C, false);
  // 𝒪(A, C) = 𝒞(Aᵀ, Cᵀ)ᵀ.
  return controllability_matrix(A.transpose(), C.transpose()).transpose();
}

NumericalRank numerical_rank(const ConstMatrixRef& M, double tolerance) {
  detail::require_finite("numerical_rank", "M", M);
  NumericalRank r;
  r.singular_values = Eigen::JacobiSVD<MatrixXd>(M).singularValues();
  const double sigma_max = r.singular_values.size() > 0 ? r.singular_values(0) : 0.0;
  // Default tol = max(rows, cols) · ε · σ_max.
  r.tolerance = tolerance >= 0.0 ? tolerance
                                 : static_cast<double>(std::max(M.rows(), M.cols())) *
                                       std::numeric_limits<double>::epsilon() * sigma_max;
  r.rank = static_cast<int>((r.singular_values.array() > r.tolerance).count());
  return r;
}

namespace {

// The argument checks of the public PBH functions, then pbh() on (A, B) or, for
// observability, on (Aᵀ, Cᵀ).
std::vector<PbhMode> checked_pbh(const char* who, const ConstMatrixRef& A, const ConstMatrixRef& BC,
                                 bool controllability, double tolerance, bool best_units) {
  check_pair(who, A, BC, controllability);
  detail::require_finite(who, "A", A);
  detail::require_finite(who, controllability ? "B" : "C", BC);
  return controllability ? pbh(A, BC, tolerance, best_units)
                         : pbh(A.transpose(), BC.transpose(), tolerance, best_units);
}

}  // namespace

std::vector<PbhMode> pbh_controllability(const ConstMatrixRef& A, const ConstMatrixRef& B,
                                         double tolerance) {
  return checked_pbh("pbh_controllability", A, B, true, tolerance, false);
}

std::vector<PbhMode> pbh_controllability_in_best_units(const ConstMatrixRef& A, const ConstMatrixRef& B,
                                                       double tolerance) {
  return checked_pbh("pbh_controllability_in_best_units", A, B, true, tolerance, true);
}

std::vector<PbhMode> pbh_observability(const ConstMatrixRef& A, const ConstMatrixRef& C,
                                       double tolerance) {
  return checked_pbh("pbh_observability", A, C, false, tolerance, false);
}

}  // namespace furuta
