// Kalman controllability/observability matrices, numerical rank by SVD, and the PBH test
// (M. L. J. Hautus, "Controllability and observability conditions of linear autonomous
// systems", Indag. Math. 31:443–448, 1969; margins as in C. C. Paige, IEEE TAC 26(1), 1981).
#include "furuta/runtime/control/controllability.hpp"

#include <algorithm>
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

// PBH for (A, B): M(λ) = [λI − A, B]. The observability test calls it with (Aᵀ, Cᵀ), since
// σ([λI − A; C]) = σ([λI − Aᵀ, Cᵀ]) and eig(Aᵀ) = eig(A).
std::vector<PbhMode> pbh(const ConstMatrixRef& A, const ConstMatrixRef& B, double tolerance) {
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

std::vector<PbhMode> pbh_controllability(const ConstMatrixRef& A, const ConstMatrixRef& B,
                                         double tolerance) {
  check_pair("pbh_controllability", A, B, true);
  detail::require_finite("pbh_controllability", "A", A);
  detail::require_finite("pbh_controllability", "B", B);
  return pbh(A, B, tolerance);
}

std::vector<PbhMode> pbh_observability(const ConstMatrixRef& A, const ConstMatrixRef& C,
                                       double tolerance) {
  check_pair("pbh_observability", A, C, false);
  detail::require_finite("pbh_observability", "A", A);
  detail::require_finite("pbh_observability", "C", C);
  return pbh(A.transpose(), C.transpose(), tolerance);
}

}  // namespace furuta
