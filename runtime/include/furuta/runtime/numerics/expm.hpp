// The matrix exponential e^A = Σₖ Aᵏ/k!, by scaling and squaring with Padé approximants.
//
// Reference: N. J. Higham, "The scaling and squaring method for the matrix exponential
// revisited", SIAM J. Matrix Anal. Appl. 26(4):1179–1193, 2005, doi:10.1137/04061101X
// (Algorithm 2.3). The diagonal Padé approximant r_m(A) = q_m(A)⁻¹ p_m(A) of degree
// m ∈ {3, 5, 7, 9} is used directly when ‖A‖₁ ≤ θ_m; otherwise A is scaled by 2⁻ˢ so that
// ‖2⁻ˢA‖₁ ≤ θ₁₃ and e^A = r₁₃(2⁻ˢA)^(2ˢ). The thresholds θ_m bound the backward error of
// r_m by the unit roundoff of IEEE double (u = 2⁻⁵³): the result is the exact exponential of
// A + ΔA with ‖ΔA‖₁ ≤ u ‖A‖₁ in exact arithmetic, plus the rounding of the squarings.
#pragma once

#include <Eigen/Dense>

#include "furuta/runtime/numerics/eigen_ref.hpp"

namespace furuta {

/// e^A for a square A (n×n, n ≥ 0; a 0×0 A gives a 0×0 result). Cost ≈ (6 to 8) n³ flops
/// plus n³ per squaring, s = max(0, ⌈log₂(‖A‖₁/θ₁₃)⌉) squarings.
/// @throws std::invalid_argument if A is not square.
/// @throws std::invalid_argument if an entry of A is not finite (NaN or ±∞).
Eigen::MatrixXd expm(const ConstMatrixRef& A);

/// The same e^A, for repeated use at one size without heap allocation (e.g. once per EKF
/// step): the temporaries are allocated by the constructor and reused.
class ExpmWorkspace {
 public:
  explicit ExpmWorkspace(Eigen::Index n);
  Eigen::Index size() const { return n_; }
  /// E = e^A with A and E n×n; E must not alias A. Does not check A (see expm()).
  void compute(const ConstMatrixRef& A, Eigen::Ref<Eigen::MatrixXd> E);

 private:
  Eigen::Index n_;
  Eigen::MatrixXd As_, A2_, A4_, A6_, P_, T_, U_, V_;
  Eigen::PartialPivLU<Eigen::MatrixXd> lu_;
};

}  // namespace furuta
