// solve_care: symplectic balancing + matrix sign function + Newton–Kleinman refinement.
//
// Algorithm: J. D. Roberts, "Linear model reduction and solution of the algebraic Riccati
// equation by use of the sign function", Int. J. Control 32(4):677–687, 1980,
// doi:10.1080/00207178008922881; determinant scaling from R. Byers, "Solving the algebraic
// Riccati equation with the matrix sign function", Linear Algebra Appl. 85:267–279, 1987,
// doi:10.1016/0024-3795(87)90222-9. Refinement: D. L. Kleinman, "On an iterative technique
// for Riccati equation computations", IEEE TAC 13(1):114–115, 1968,
// doi:10.1109/TAC.1968.1098829 (Newton's method).
#include "furuta/runtime/control/care.hpp"

#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#include "detail/checks.hpp"
#include "detail/riccati_detail.hpp"

namespace furuta {
namespace {

using detail::num;
using Eigen::MatrixXd;
using Eigen::VectorXd;

// Res(X) = AᵀX + XA − XGX + Q and its relative size, evaluated in long double (64-bit
// significand on x86-64) so that the rounding of the evaluation does not mask the residual of
// a badly conditioned X (see dare.cpp).
struct Residual {
  MatrixXd Res;
  double relative = 0.0;
};

using MatrixXld = Eigen::Matrix<long double, Eigen::Dynamic, Eigen::Dynamic>;

Residual care_terms(const ConstMatrixRef& A0, const ConstMatrixRef& B0, const ConstMatrixRef& Q0,
                    const ConstMatrixRef& R0, const ConstMatrixRef& X0) {
  const MatrixXld A = A0.cast<long double>(), B = B0.cast<long double>();
  const MatrixXld Q = Q0.cast<long double>(), X = X0.cast<long double>();
  const MatrixXld R = (0.5L * (R0 + R0.transpose()).cast<long double>()).eval();
  // XGX = (L⁻¹BᵀX)ᵀ(L⁻¹BᵀX) with R = LLᵀ.
  const Eigen::LLT<MatrixXld> llt(R);
  const MatrixXld LinvBtX = llt.matrixL().solve(B.transpose() * X);
  const MatrixXld XGX = LinvBtX.transpose() * LinvBtX;
  const MatrixXld AtX = A.transpose() * X;
  MatrixXld Res = AtX + AtX.transpose() - XGX + Q;
  Res = (0.5L * (Res + Res.transpose())).eval();
  const long double scale = Q.norm() + 2.0L * AtX.norm() + XGX.norm();
  Residual r;
  r.Res = Res.cast<double>();
  r.relative = scale > 0.0L ? static_cast<double>(Res.norm() / scale) : 0.0;
  return r;
}

double max_real_part(const ConstMatrixRef& M) {
  return Eigen::EigenSolver<MatrixXd>(M, false).eigenvalues().real().maxCoeff();
}

}  // namespace

double care_residual(const ConstMatrixRef& A, const ConstMatrixRef& B, const ConstMatrixRef& Q,
                     const ConstMatrixRef& R, const ConstMatrixRef& X) {
  riccati_detail::check_residual_arguments("care_residual", A, B, Q, R, X);
  if (Eigen::LLT<MatrixXd>(detail::symmetrized(R)).info() != Eigen::Success)
    throw std::invalid_argument("care_residual: R must be symmetric positive definite");
  return care_terms(A, B, Q, R, X).relative;
}

RiccatiSolution solve_care(const ConstMatrixRef& A, const ConstMatrixRef& B,
                           const ConstMatrixRef& Q, const ConstMatrixRef& R,
                           const RiccatiOptions& options) {
  riccati_detail::check_arguments("solve_care", riccati_detail::Time::Continuous, A, B, Q, R);
  const Eigen::Index n = A.rows();
  const MatrixXd Qs = detail::symmetrized(Q);
  const MatrixXd G = riccati_detail::gain_matrix(B, R);

  // Balancing D = diag(d): Ã = D⁻¹AD, G̃ = D⁻¹GD⁻¹, Q̃ = DQD.
  const VectorXd d =
      options.balance ? riccati_detail::symplectic_balance(A, G, Qs) : VectorXd::Ones(n);
  const VectorXd dinv = d.cwiseInverse();
  const MatrixXd As = dinv.asDiagonal() * A * d.asDiagonal();
  const MatrixXd Gs = dinv.asDiagonal() * G * dinv.asDiagonal();
  const MatrixXd Qb = d.asDiagonal() * Qs * d.asDiagonal();

  // Z₀ = H = [Ã −G̃; −Q̃ −Ãᵀ].
  MatrixXd Z(2 * n, 2 * n);
  Z << As, -Gs, -Qb, -As.transpose();

  RiccatiSolution sol;
  bool converged = false, scaling = true;
  double change = 0.0, previous = std::numeric_limits<double>::infinity();
  for (int k = 1; k <= options.max_iterations && !converged; ++k) {
    const Eigen::PartialPivLU<MatrixXd> lu(Z);
    // c = |det Z|^(1/2n), from the LU diagonal to avoid overflow; 1 once converging.
    double c = 1.0;
    if (scaling) {
      const double log_det = lu.matrixLU().diagonal().cwiseAbs().array().log().sum();
      c = std::exp(log_det / static_cast<double>(2 * n));
      if (!(std::isfinite(c) && c > 0.0)) c = 1.0;
    }
    // Z_{k+1} = (Z_k / c + c Z_k⁻¹) / 2.
    const MatrixXd Z_next = 0.5 * (Z / c + c * lu.inverse());
    sol.iterations = k;
    if (!Z_next.allFinite())
      throw std::runtime_error("solve_care: the sign iteration broke down at step " +
                               std::to_string(k) +
                               " (the Hamiltonian has an eigenvalue on the imaginary axis)");
    const double z = Z_next.cwiseAbs().colwise().sum().maxCoeff();
    change = (Z_next - Z).cwiseAbs().colwise().sum().maxCoeff() / z;
    Z = Z_next;
    if (change < 1e-2) scaling = false;
    // Converged at the tolerance, or at rounding level (change no longer shrinks
    // quadratically once below 1e-8; the Newton refinement takes it from there).
    converged = change <= options.tolerance || (change <= 1e-8 && change > 0.5 * previous);
    previous = change;
  }
  if (!converged)
    throw std::runtime_error("solve_care: the sign iteration did not converge in " +
                             std::to_string(options.max_iterations) +
                             " steps (last relative change " + num(change) +
                             "; the Hamiltonian may have eigenvalues near the imaginary axis)");

  // W = sign(H) is −I on the stable subspace span [I; X̃]:  (W + I)[I; X̃] = 0, i.e.
  // [W₁₂; W₂₂ + I] X̃ = −[W₁₁ + I; W₂₁] (least squares, 2n×n).
  MatrixXd lhs(2 * n, n), rhs(2 * n, n);
  lhs << Z.topRightCorner(n, n), Z.bottomRightCorner(n, n) + MatrixXd::Identity(n, n);
  rhs << Z.topLeftCorner(n, n) + MatrixXd::Identity(n, n), Z.bottomLeftCorner(n, n);
  const MatrixXd Xs = lhs.colPivHouseholderQr().solve(-rhs);
  // X = D⁻¹ X̃ D⁻¹.
  sol.X = detail::symmetrized(dinv.asDiagonal() * Xs * dinv.asDiagonal());
  if (!sol.X.allFinite())
    throw std::runtime_error("solve_care: the stable subspace of the Hamiltonian is not a "
                             "graph [I; X] (no stabilising solution)");

  Residual res = care_terms(A, B, Qs, R, sol.X);
  double re = max_real_part(A - G * sol.X);
  if (!(re < 0.0))
    throw std::runtime_error(
        "solve_care: no stabilising solution: A − BK has an eigenvalue with real part " +
        num(re) + " ≥ 0 (is a mode on the imaginary axis unobservable from Q?)");

  // Newton–Kleinman refinement: with A_c = A − GX, the step Δ solves
  // A_cᵀΔ + ΔA_c = −Res(X), and X ← X + Δ; a step is kept only if it lowers the residual.
  for (int s = 0; s < options.max_refinement_steps; ++s) {
    if (res.relative <= std::numeric_limits<double>::epsilon()) break;
    const MatrixXd Ac = A - G * sol.X;
    const MatrixXd X_new =
        detail::symmetrized(sol.X + riccati_detail::solve_lyapunov(Ac, -res.Res));
    if (!X_new.allFinite()) break;
    const Residual res_new = care_terms(A, B, Qs, R, X_new);
    if (!(res_new.relative < res.relative)) break;
    sol.X = X_new;
    res = res_new;
    ++sol.refinement_steps;
  }
  sol.residual = res.relative;

  re = max_real_part(A - G * sol.X);
  if (!(re < 0.0))
    throw std::runtime_error("solve_care: the refined solution is not stabilising (largest "
                             "real part of eig(A − BK) = " +
                             num(re) + ")");
  const double x_min = riccati_detail::min_eigenvalue(sol.X);
  const double x_norm = sol.X.norm();
  if (x_min < -1e-9 * x_norm)
    throw std::runtime_error("solve_care: the solution is not positive semi-definite "
                             "(smallest eigenvalue " +
                             num(x_min) + ", ‖X‖_F = " + num(x_norm) + ")");
  return sol;
}

}  // namespace furuta
