// Shared pieces of the Riccati solvers: checks, symplectic balancing, Stein/Lyapunov solves.
//
// The Stein and Lyapunov solvers follow R. H. Bartels and G. W. Stewart, "Solution of the
// matrix equation AX + XB = C", Comm. ACM 15(9):820–826, 1972, doi:10.1145/361573.361582, on
// the complex Schur form (so the quasi-triangular 2×2 blocks of the real form do not arise).
#include "detail/riccati_detail.hpp"

#include <algorithm>
#include <cmath>
#include <complex>
#include <limits>
#include <stdexcept>
#include <string>

#include "detail/checks.hpp"
#include "furuta/runtime/control/controllability.hpp"

namespace furuta::riccati_detail {
namespace {

using detail::num;
using Eigen::MatrixXcd;
using Eigen::MatrixXd;
using Eigen::VectorXd;

constexpr double kEps = std::numeric_limits<double>::epsilon();

std::string prefix(const char* who) { return std::string(who) + ": "; }

// Eigenvalues of a symmetric matrix, ascending.
VectorXd symmetric_eigenvalues(const ConstMatrixRef& S) {
  return Eigen::SelfAdjointEigenSolver<MatrixXd>(S, Eigen::EigenvaluesOnly).eigenvalues();
}

// Throws unless ‖M − Mᵀ‖_F ≤ 1e-10 ‖M‖_F.
void require_symmetric(const char* who, const char* name, const ConstMatrixRef& M,
                       const char* what) {
  const double asym = (M - M.transpose()).norm(), size = M.norm();
  if (asym > 1e-10 * size)
    throw std::invalid_argument(prefix(who) + name + " must be symmetric " + what +
                                ": ‖" + name + " − " + name + "ᵀ‖_F = " + num(asym) +
                                " (‖" + name + "‖_F = " + num(size) + ")");
}

}  // namespace

double min_eigenvalue(const ConstMatrixRef& M) {
  if (M.size() == 0) return 0.0;
  return symmetric_eigenvalues(detail::symmetrized(M))(0);
}

void check_arguments(const char* who, Time time, const ConstMatrixRef& A, const ConstMatrixRef& B,
                     const ConstMatrixRef& Q, const ConstMatrixRef& R, bool stabilisability) {
  using detail::require_finite;
  using detail::require_size;
  detail::require_square(who, "A", A);
  const Eigen::Index n = A.rows(), m = B.cols();
  if (n < 1) throw std::invalid_argument(prefix(who) + "A must have at least one state");
  if (B.rows() != n || m < 1)
    throw std::invalid_argument(prefix(who) + "B must be " + std::to_string(n) +
                                "×m with m ≥ 1 (n = rows of A), got " + detail::dims(B));
  require_size(who, "Q", Q, n, n);
  require_size(who, "R", R, m, m);
  require_finite(who, "A", A);
  require_finite(who, "B", B);
  require_finite(who, "Q", Q);
  require_finite(who, "R", R);

  // R = Rᵀ ≻ 0, numerically invertible: λ_min(R) > m ε λ_max(R).
  require_symmetric(who, "R", R, "positive definite");
  const VectorXd r = symmetric_eigenvalues(detail::symmetrized(R));
  if (!(r(0) > static_cast<double>(m) * kEps * r(m - 1)) || r(m - 1) <= 0.0)
    throw std::invalid_argument(prefix(who) +
                                "R must be symmetric positive definite: its smallest "
                                "eigenvalue is " +
                                num(r(0)) + " (largest " + num(r(m - 1)) + ")");

  // Q = Qᵀ ⪰ 0: λ_min(Q) ≥ −1e-12 ‖Q‖₂.
  require_symmetric(who, "Q", Q, "positive semi-definite");
  const VectorXd q = symmetric_eigenvalues(detail::symmetrized(Q));
  const double q_norm = std::max(std::abs(q(0)), std::abs(q(n - 1)));
  if (q(0) < -1e-12 * q_norm)
    throw std::invalid_argument(prefix(who) +
                                "Q must be symmetric positive semi-definite: its smallest "
                                "eigenvalue is " +
                                num(q(0)) + " (largest " + num(q(n - 1)) + ")");

  if (stabilisability) check_stabilisable(who, time, A, B);
}

void check_stabilisable(const char* who, Time time, const ConstMatrixRef& A,
                        const ConstMatrixRef& B) {
  // Stabilisable: the PBH test passes for every mode that is not asymptotically stable.
  for (const PbhMode& mode : pbh_controllability(A, B)) {
    const std::complex<double> l = mode.eigenvalue;
    const bool unstable = time == Time::Discrete
                              ? std::abs(l) >= 1.0 - 1e-10
                              : l.real() >= -1e-10 * std::max(1.0, std::abs(l));
    if (unstable && !mode.full_rank)
      throw std::invalid_argument(
          prefix(who) + "(A, B) is not stabilisable: the mode λ = " + num(l) +
          (time == Time::Discrete ? " (|λ| = " + num(std::abs(l)) + " ≥ 1)"
                                  : " (Re λ = " + num(l.real()) + " ≥ 0)") +
          " is uncontrollable, its PBH margin σ_min([λI − A, B])/‖[A B]‖₂ = " +
          num(mode.margin) + " ≤ " + num(kPbhTolerance));
  }
}

void check_residual_arguments(const char* who, const ConstMatrixRef& A, const ConstMatrixRef& B,
                              const ConstMatrixRef& Q, const ConstMatrixRef& R,
                              const ConstMatrixRef& X) {
  detail::require_square(who, "A", A);
  const Eigen::Index n = A.rows();
  detail::require_size(who, "B", B, n, B.cols());
  detail::require_size(who, "Q", Q, n, n);
  detail::require_size(who, "R", R, B.cols(), B.cols());
  detail::require_size(who, "X", X, n, n);
}

MatrixXd gain_matrix(const ConstMatrixRef& B, const ConstMatrixRef& R) {
  // G = B R⁻¹ Bᵀ through the Cholesky factor R = L Lᵀ: G = (L⁻¹Bᵀ)ᵀ (L⁻¹Bᵀ).
  const Eigen::LLT<MatrixXd> llt(detail::symmetrized(R));
  const MatrixXd LinvBt = llt.matrixL().solve(B.transpose());
  return LinvBt.transpose() * LinvBt;
}

VectorXd symplectic_balance(const ConstMatrixRef& A, const ConstMatrixRef& G,
                            const ConstMatrixRef& Q) {
  const Eigen::Index n = A.rows();
  VectorXd d = VectorXd::Ones(n);
  // Working copies of |Ã|, |G̃|, |Q̃|; scaling d_i by f divides row i of Ã and G̃ by f and
  // multiplies column i of Ã and Q̃ by f (G̃ and Q̃ symmetric).
  MatrixXd a = A.cwiseAbs(), g = G.cwiseAbs(), q = Q.cwiseAbs();
  for (int sweep = 0; sweep < 100; ++sweep) {
    bool changed = false;
    for (Eigen::Index i = 0; i < n; ++i) {
      // c: off-diagonal 1-norm of column i of [Ã; Q̃]; r: of row i of [Ã, G̃].
      const double c = a.col(i).sum() - a(i, i) + q.col(i).sum() - q(i, i);
      const double r = a.row(i).sum() - a(i, i) + g.row(i).sum() - g(i, i);
      if (c == 0.0 || r == 0.0) continue;
      // After scaling: c f + r / f, smallest at f = √(r/c); rounded to a power of two.
      const double f = std::exp2(std::round(0.5 * std::log2(r / c)));
      if (f == 1.0 || c * f + r / f >= 0.95 * (c + r)) continue;
      a.row(i) /= f;
      a.col(i) *= f;
      g.row(i) /= f;
      g.col(i) /= f;
      q.row(i) *= f;
      q.col(i) *= f;
      d(i) *= f;
      changed = true;
    }
    if (!changed) break;
  }
  return d;
}

MatrixXd solve_stein(const ConstMatrixRef& A, const ConstMatrixRef& W) {
  const Eigen::Index n = A.rows();
  // A = U T U*, so Aᵀ = U T* U* and, with Y = U* X U, C = U* W U:  Y − T* Y T = C.
  const Eigen::ComplexSchur<MatrixXcd> schur(A.cast<std::complex<double>>());
  const MatrixXcd& U = schur.matrixU();
  const MatrixXcd& T = schur.matrixT();
  const MatrixXcd C = U.adjoint() * W * U;
  const MatrixXcd Tstar = T.adjoint();  // lower triangular
  MatrixXcd Y(n, n);
  for (Eigen::Index j = 0; j < n; ++j) {
    // Column j: (I − t_jj T*) y_j = c_j + T* Σ_{k<j} y_k t_kj.
    Eigen::VectorXcd rhs = C.col(j);
    if (j > 0) rhs += Tstar * (Y.leftCols(j) * T.col(j).head(j));
    MatrixXcd L = -T(j, j) * Tstar;
    L.diagonal().array() += 1.0;
    Y.col(j) = L.triangularView<Eigen::Lower>().solve(rhs);
  }
  // X = U Y U*.
  return detail::symmetrized((U * Y * U.adjoint()).real());
}

MatrixXd solve_lyapunov(const ConstMatrixRef& A, const ConstMatrixRef& W) {
  const Eigen::Index n = A.rows();
  // A = U T U*: AᵀX + XA = W becomes T* Y + Y T = C with Y = U* X U, C = U* W U.
  const Eigen::ComplexSchur<MatrixXcd> schur(A.cast<std::complex<double>>());
  const MatrixXcd& U = schur.matrixU();
  const MatrixXcd& T = schur.matrixT();
  const MatrixXcd C = U.adjoint() * W * U;
  const MatrixXcd Tstar = T.adjoint();
  MatrixXcd Y(n, n);
  for (Eigen::Index j = 0; j < n; ++j) {
    // Column j: (T* + t_jj I) y_j = c_j − Σ_{k<j} y_k t_kj.
    Eigen::VectorXcd rhs = C.col(j);
    if (j > 0) rhs -= Y.leftCols(j) * T.col(j).head(j);
    MatrixXcd L = Tstar;
    L.diagonal().array() += T(j, j);
    Y.col(j) = L.triangularView<Eigen::Lower>().solve(rhs);
  }
  return detail::symmetrized((U * Y * U.adjoint()).real());
}

}  // namespace furuta::riccati_detail
