// dlqr, lqr, tracking_feedforward, eigenvalues (thesis §1.3.1; Franklin, Powell & Workman,
// "Digital Control of Dynamic Systems", 3rd ed., §9.3 for the discrete gain formula).
#include "furuta/runtime/control/lqr.hpp"

#include <algorithm>
#include <limits>
#include <stdexcept>

#include "detail/checks.hpp"
#include "furuta/runtime/control/care.hpp"

namespace furuta {

using Eigen::MatrixXd;

Eigen::VectorXcd eigenvalues(const ConstMatrixRef& M) {
  detail::require_square("eigenvalues", "M", M);
  detail::require_finite("eigenvalues", "M", M);
  if (M.size() == 0) return Eigen::VectorXcd(0);
  return Eigen::EigenSolver<MatrixXd>(M, false).eigenvalues();
}

LqrResult dlqr(const ConstMatrixRef& Phi, const ConstMatrixRef& Gamma, const ConstMatrixRef& Q,
               const ConstMatrixRef& R, const RiccatiOptions& options) {
  // S: stabilising solution of the DARE (checks every argument).
  const RiccatiSolution sol = solve_dare(Phi, Gamma, Q, R, options);
  LqrResult r;
  r.S = sol.X;
  r.residual = sol.residual;
  // K = (R + ΓᵀSΓ)⁻¹ ΓᵀSΦ, by Cholesky (R + ΓᵀSΓ ≻ 0).
  const MatrixXd SGamma = r.S * Gamma;
  const MatrixXd Rs = 0.5 * (R + R.transpose());
  r.K = (Rs + Gamma.transpose() * SGamma).llt().solve(SGamma.transpose() * Phi);
  // eig(Φ − ΓK).
  r.closed_loop_eigenvalues = eigenvalues(Phi - Gamma * r.K);
  return r;
}

LqrResult lqr(const ConstMatrixRef& F, const ConstMatrixRef& G, const ConstMatrixRef& Q,
              const ConstMatrixRef& R, const RiccatiOptions& options) {
  // S: stabilising solution of the CARE (checks every argument).
  const RiccatiSolution sol = solve_care(F, G, Q, R, options);
  LqrResult r;
  r.S = sol.X;
  r.residual = sol.residual;
  // K = R⁻¹ GᵀS.
  const MatrixXd Rs = 0.5 * (R + R.transpose());
  r.K = Rs.llt().solve(G.transpose() * r.S);
  // eig(F − GK).
  r.closed_loop_eigenvalues = eigenvalues(F - G * r.K);
  return r;
}

Eigen::VectorXd tracking_feedforward(const ConstMatrixRef& Phi, const ConstMatrixRef& Gamma,
                                     const ConstVectorRef& x_d) {
  detail::require_square("tracking_feedforward", "Phi", Phi);
  const Eigen::Index n = Phi.rows();
  detail::require_size("tracking_feedforward", "Gamma", Gamma, n, Gamma.cols());
  detail::require_size("tracking_feedforward", "x_d", x_d, n, 1);
  // u_ff = pinv(Γ)(I − Φ) x_d: the SVD's minimum-norm least-squares solve.
  const Eigen::VectorXd rhs = x_d - Phi * x_d;
  Eigen::JacobiSVD<MatrixXd> svd(Gamma, Eigen::ComputeThinU | Eigen::ComputeThinV);
  svd.setThreshold(static_cast<double>(std::max(n, Gamma.cols())) *
                   std::numeric_limits<double>::epsilon());
  return svd.solve(rhs);
}

}  // namespace furuta
