// Zero-order-hold discretisation of ẋ = F x + G u (thesis §1.3; Franklin, Powell & Workman,
// "Digital Control of Dynamic Systems", 3rd ed., §4.3.3).
//
// With u held constant over each sample period T,  x(k+1) = Φ x(k) + Γ u(k):
//   Φ  = e^{FT}                      (n×n)
//   Γ0 = ∫₀ᵀ e^{Fs} ds               (n×n; the EKF's prediction uses it, thesis §2.1.2)
//   Γ  = Γ0 G                        (n×m)
// all from one exponential of the augmented 2n×2n matrix
//   exp([F I; 0 0] T) = [Φ Γ0; 0 I],
// since [F I; 0 0]ᵏ = [Fᵏ Fᵏ⁻¹; 0 0] for k ≥ 1, so the top-right block is
// Σ_{k≥1} Fᵏ⁻¹ Tᵏ/k! = ∫₀ᵀ e^{Fs} ds. Forming Γ0 (rather than [F G; 0 0]) costs a larger
// exponential when m < n but returns Γ0 as well; Γ0 G is the same Γ.
#pragma once

#include <Eigen/Dense>

#include "furuta/runtime/numerics/eigen_ref.hpp"

namespace furuta {

struct Discretization {
  Eigen::MatrixXd Phi;     ///< Φ = e^{FT}, n×n
  Eigen::MatrixXd Gamma;   ///< Γ = Γ0 G, n×m
  Eigen::MatrixXd Gamma0;  ///< Γ0 = ∫₀ᵀ e^{Fs} ds, n×n
  double dt = 0.0;         ///< the sample period T, s
};

/// ZOH discretisation of (F, G) with sample period T (see above). F is n×n, G is n×m
/// (m ≥ 0; an n×0 G gives an n×0 Γ).
/// @throws std::invalid_argument if F is not square.
/// @throws std::invalid_argument if G does not have F's number of rows.
/// @throws std::invalid_argument if T is not a finite number > 0.
/// @throws std::invalid_argument if an entry of F or G is not finite.
Discretization c2d(const ConstMatrixRef& F, const ConstMatrixRef& G, double T);

}  // namespace furuta
