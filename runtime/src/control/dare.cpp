// solve_dare: symplectic balancing + structure-preserving doubling + Newton refinement.
//
// Algorithm: E. K.-W. Chu, H.-Y. Fan, W.-W. Lin, C.-S. Wang, "Structure-preserving algorithms
// for periodic discrete-time algebraic Riccati equations", Int. J. Control 77(8):767–788,
// 2004 (the SDA for X = AᵀX(I + GX)⁻¹A + H, here with A₀ = A, G₀ = BR⁻¹Bᵀ, H₀ = Q;
// H_k → X quadratically). Refinement: G. A. Hewer, "An iterative
// technique for the computation of the steady state gains for the discrete optimal
// regulator", IEEE TAC 16(4):382–384, 1971, doi:10.1109/TAC.1971.1099755 (Newton's method).
#include "furuta/runtime/control/dare.hpp"

#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#include "detail/checks.hpp"
#include "furuta/runtime/estimation/estimators.hpp"
#include "detail/riccati_detail.hpp"

namespace furuta {
namespace {

using detail::num;
using Eigen::MatrixXd;
using Eigen::VectorXd;

// The DARE residual matrix Res(X) = Q + AᵀXA − X − AᵀXB(R + BᵀXB)⁻¹BᵀXA, the relative
// residual, and the gain K = (R + BᵀXB)⁻¹BᵀXA used by Newton's step. Evaluated in long double
// (64-bit significand on x86-64): for badly conditioned problems (‖X‖ ~ 1e10 for the thesis's
// double pendulum) the rounding of a double evaluation, not X, would set the residual, and
// the Newton step would chase that noise.
struct Residual {
  MatrixXd Res, K;
  double relative = 0.0;
};

using MatrixXld = Eigen::Matrix<long double, Eigen::Dynamic, Eigen::Dynamic>;

Residual dare_terms(const ConstMatrixRef& A0, const ConstMatrixRef& B0, const ConstMatrixRef& Q0,
                    const ConstMatrixRef& R0, const ConstMatrixRef& X0) {
  const MatrixXld A = A0.cast<long double>(), B = B0.cast<long double>();
  const MatrixXld Q = Q0.cast<long double>(), R = R0.cast<long double>();
  const MatrixXld X = X0.cast<long double>();
  const MatrixXld XA = X * A, XB = X * B;
  const MatrixXld AtXA = A.transpose() * XA;
  // R + BᵀXB (m×m); singular only for an X far from ⪰ 0.
  const Eigen::PartialPivLU<MatrixXld> lu(R + B.transpose() * XB);
  if (!(lu.rcond() > std::numeric_limits<double>::epsilon()))
    throw std::invalid_argument("dare_residual: R + BᵀXB is singular (rcond " +
                                num(static_cast<double>(lu.rcond())) + ")");
  // K = (R + BᵀXB)⁻¹ BᵀXA.
  const MatrixXld K = lu.solve(XB.transpose() * A);
  // AᵀXB(R + BᵀXB)⁻¹BᵀXA = AᵀXB K.
  const MatrixXld coupling = A.transpose() * XB * K;
  MatrixXld Res = Q + AtXA - X - coupling;
  Res = (0.5L * (Res + Res.transpose())).eval();
  const long double scale = Q.norm() + AtXA.norm() + X.norm() + coupling.norm();
  Residual r;
  r.Res = Res.cast<double>();
  r.K = K.cast<double>();
  r.relative = scale > 0.0L ? static_cast<double>(Res.norm() / scale) : 0.0;
  return r;
}

double spectral_radius(const ConstMatrixRef& M) {
  return Eigen::EigenSolver<MatrixXd>(M, false).eigenvalues().cwiseAbs().maxCoeff();
}

}  // namespace

double dare_residual(const ConstMatrixRef& A, const ConstMatrixRef& B, const ConstMatrixRef& Q,
                     const ConstMatrixRef& R, const ConstMatrixRef& X) {
  riccati_detail::check_residual_arguments("dare_residual", A, B, Q, R, X);
  return dare_terms(A, B, Q, R, X).relative;
}

RiccatiSolution solve_dare(const ConstMatrixRef& A, const ConstMatrixRef& B,
                           const ConstMatrixRef& Q, const ConstMatrixRef& R,
                           const RiccatiOptions& options) {
  // Stabilisability is checked only when the solution fails (a stabilising X proves it).
  riccati_detail::check_arguments("solve_dare", riccati_detail::Time::Discrete, A, B, Q, R, false);
  auto fail = [&](const std::string& what) {
    riccati_detail::check_stabilisable("solve_dare", riccati_detail::Time::Discrete, A, B);
    throw std::runtime_error(what);
  };
  const Eigen::Index n = A.rows();
  const MatrixXd Qs = detail::symmetrized(Q), Rs = detail::symmetrized(R);
  const MatrixXd I = MatrixXd::Identity(n, n);

  // G = B R⁻¹ Bᵀ; balancing D = diag(d): Ã = D⁻¹AD, G̃ = D⁻¹GD⁻¹, Q̃ = DQD.
  const MatrixXd G = riccati_detail::gain_matrix(B, Rs);
  const VectorXd d =
      options.balance ? riccati_detail::symplectic_balance(A, G, Qs) : VectorXd::Ones(n);
  const VectorXd dinv = d.cwiseInverse();
  MatrixXd A_k = dinv.asDiagonal() * A * d.asDiagonal();
  MatrixXd G_k = dinv.asDiagonal() * G * dinv.asDiagonal();
  MatrixXd H_k = d.asDiagonal() * Qs * d.asDiagonal();

  RiccatiSolution sol;
  bool converged = false;
  double change = 0.0;
  // Workspace, allocated once: the iteration runs on it without further allocation.
  MatrixXd W(n, n), WinvA(n, n), WinvG(n, n), T(n, n), dH(n, n);
  Eigen::PartialPivLU<MatrixXd> lu(n);
  for (int k = 1; k <= options.max_iterations && !converged; ++k) {
    // W_k = I + G_k H_k (nonsingular: G_k, H_k ⪰ 0).
    W.noalias() = G_k * H_k;
    W += I;
    lu.compute(W);
    WinvA = lu.solve(A_k);
    WinvG = lu.solve(G_k);
    // H_{k+1} = H_k + A_kᵀ H_k W_k⁻¹ A_k.
    T.noalias() = H_k * WinvA;
    dH.noalias() = A_k.transpose() * T;
    detail::symmetrize(dH);
    H_k += dH;
    // G_{k+1} = G_k + A_k W_k⁻¹ G_k A_kᵀ.
    T.noalias() = WinvG * A_k.transpose();
    G_k.noalias() += A_k * T;
    detail::symmetrize(G_k);
    // A_{k+1} = A_k W_k⁻¹ A_k.
    T.noalias() = A_k * WinvA;
    A_k.swap(T);
    sol.iterations = k;
    if (!H_k.allFinite() || !G_k.allFinite() || !A_k.allFinite())
      fail("solve_dare: the doubling iteration overflowed at step " + std::to_string(k));
    // Converged when ‖H_{k+1} − H_k‖₁ ≤ tol ‖H_{k+1}‖₁ (the increment itself → 0).
    const double h = H_k.cwiseAbs().colwise().sum().maxCoeff();
    change = h > 0.0 ? dH.cwiseAbs().colwise().sum().maxCoeff() / h : 0.0;
    converged = change <= options.tolerance;
  }
  if (!converged)
    fail("solve_dare: the doubling iteration did not converge in " +
         std::to_string(options.max_iterations) + " steps (last relative change " + num(change) + ")");

  // X = D⁻¹ X̃ D⁻¹.
  sol.X = detail::symmetrized(dinv.asDiagonal() * H_k * dinv.asDiagonal());
  Residual res = dare_terms(A, B, Qs, Rs, sol.X);
  double rho = spectral_radius(A - B * res.K);
  if (!(rho < 1.0))
    fail("solve_dare: no stabilising solution: the closed loop A − BK has spectral radius " +
         num(rho) + " ≥ 1 (is a mode on the unit circle unobservable from Q?)");

  // Newton (Hewer) refinement: with A_c = A − BK(X), the step Δ solves
  // Δ − A_cᵀ Δ A_c = Res(X), and X ← X + Δ; a step is kept only if it lowers the residual.
  for (int s = 0; s < options.max_refinement_steps; ++s) {
    if (res.relative <= std::numeric_limits<double>::epsilon()) break;
    const MatrixXd Ac = A - B * res.K;
    const MatrixXd X_new = detail::symmetrized(sol.X + riccati_detail::solve_stein(Ac, res.Res));
    if (!X_new.allFinite()) break;
    const Residual res_new = dare_terms(A, B, Qs, Rs, X_new);
    if (!(res_new.relative < res.relative)) break;
    sol.X = X_new;
    res = res_new;
    ++sol.refinement_steps;
  }
  sol.residual = res.relative;

  // The result must be a stabilising, positive semi-definite solution.
  rho = spectral_radius(A - B * res.K);
  if (!(rho < 1.0))
    fail("solve_dare: the refined solution is not stabilising (spectral radius of A − BK = " +
         num(rho) + ")");
  const double x_min = riccati_detail::min_eigenvalue(sol.X);
  const double x_norm = sol.X.norm();
  if (x_min < -1e-9 * x_norm)
    throw std::runtime_error("solve_dare: the solution is not positive semi-definite "
                             "(smallest eigenvalue " +
                             num(x_min) + ", ‖X‖_F = " + num(x_norm) + ")");
  return sol;
}

}  // namespace furuta
