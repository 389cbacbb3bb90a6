// acker (declared in place.hpp): Ackermann's formula K = e_nᵀ 𝒞⁻¹ p(A)
// (J. Ackermann, "Der Entwurf linearer Regelungssysteme im Zustandsraum",
// Regelungstechnik 20(7):297–300, 1972; Franklin, Powell & Workman, "Digital Control of
// Dynamic Systems", 3rd ed., §8.1.3).
#include <complex>
#include <stdexcept>
#include <string>
#include <vector>

#include "detail/checks.hpp"
#include "furuta/runtime/control/controllability.hpp"
#include "furuta/runtime/control/place.hpp"
#include "detail/pole_detail.hpp"

namespace furuta {

using Eigen::MatrixXd;

MatrixXd acker(const ConstMatrixRef& A, const ConstMatrixRef& B,
               const std::vector<std::complex<double>>& poles) {
  detail::require_square("acker", "A", A);
  const Eigen::Index n = A.rows();
  if (n < 1) throw std::invalid_argument("acker: A must have at least one state");
  detail::require_size("acker", "B", B, n, 1);
  detail::require_finite("acker", "A", A);
  detail::require_finite("acker", "B", B);
  const std::vector<std::complex<double>> p = pole_detail::normalize_poles("acker", poles, n);

  // 𝒞 = [B AB … Aⁿ⁻¹B] must be invertible.
  const MatrixXd C = controllability_matrix(A, B);
  const NumericalRank rank = numerical_rank(C);
  if (rank.rank < n)
    throw std::invalid_argument(
        "acker: (A, B) is not controllable: [B AB … Aⁿ⁻¹B] has numerical rank " +
        std::to_string(rank.rank) + " < " + std::to_string(n) + " (σ_min/σ_max = " +
        detail::num(rank.singular_values(n - 1) / rank.singular_values(0)) + ")");

  // p(s) = Π (s − pᵢ) = sⁿ + c_{n−1}sⁿ⁻¹ + … + c₀, coefficients c_k (real: p is closed under
  // conjugation).
  Eigen::VectorXcd c = Eigen::VectorXcd::Zero(n + 1);
  c(0) = 1.0;  // the polynomial 1, c(k) the coefficient of s^k
  for (Eigen::Index i = 0; i < n; ++i) {
    // c(s) ← c(s) (s − pᵢ).
    for (Eigen::Index k = i + 1; k >= 1; --k) c(k) = c(k - 1) - p[static_cast<std::size_t>(i)] * c(k);
    c(0) = -p[static_cast<std::size_t>(i)] * c(0);
  }
  // p(A) by Horner: P ← P A + c_k I for k = n−1 … 0, from P = I.
  MatrixXd P = MatrixXd::Identity(n, n);
  for (Eigen::Index k = n - 1; k >= 0; --k) {
    P = P * A;
    P.diagonal().array() += c(k).real();
  }
  // K = e_nᵀ 𝒞⁻¹ p(A) = wᵀ p(A) with 𝒞ᵀ w = e_n.
  const Eigen::VectorXd e_n = Eigen::VectorXd::Unit(n, n - 1);
  const Eigen::VectorXd w = C.transpose().fullPivLu().solve(e_n);
  return w.transpose() * P;
}

}  // namespace furuta
