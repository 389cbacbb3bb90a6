// c2d: zero-order hold through one exponential of the augmented matrix [F I; 0 0] T
// (C. F. Van Loan, "Computing integrals involving the matrix exponential", IEEE Trans.
// Automat. Control 23(3):395–404, 1978, doi:10.1109/TAC.1978.1101743, Theorem 1).
#include "furuta/runtime/control/c2d.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

#include "detail/checks.hpp"
#include "furuta/runtime/numerics/expm.hpp"

namespace furuta {

using detail::num;

Discretization c2d(const ConstMatrixRef& F, const ConstMatrixRef& G, double T) {
  const Eigen::Index n = F.rows();
  detail::require_square("c2d", "F", F);
  if (G.rows() != n)
    throw std::invalid_argument("c2d: G must have " + std::to_string(n) +
                                " rows (those of F), got " + detail::dims(G));
  if (!(std::isfinite(T) && T > 0.0))
    throw std::invalid_argument("c2d: the sample period T must be finite and > 0, got " +
                                num(T));
  detail::require_finite("c2d", "F", F);
  detail::require_finite("c2d", "G", G);

  // M = [F I; 0 0] T  (2n×2n).
  Eigen::MatrixXd M = Eigen::MatrixXd::Zero(2 * n, 2 * n);
  M.topLeftCorner(n, n) = F * T;
  M.topRightCorner(n, n).diagonal().setConstant(T);

  // e^M = [Φ Γ0; 0 I].
  const Eigen::MatrixXd E = expm(M);

  Discretization d;
  d.Phi = E.topLeftCorner(n, n);
  d.Gamma0 = E.topRightCorner(n, n);
  // Γ = Γ0 G.
  d.Gamma = d.Gamma0 * G;
  d.dt = T;
  return d;
}

}  // namespace furuta
