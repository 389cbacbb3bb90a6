// Pole placement by state feedback u = −K x: K such that eig(A − BK) = the given poles, and
// the dual observer gain L with eig(A − LC) = poles. Pole placement only moves eigenvalues,
// so the same routines serve continuous (ẋ = Ax + Bu, poles in the left half-plane) and
// discrete systems (x⁺ = Φx + Γu, poles inside the unit circle; thesis §1.3: all at 0.95).
//
// Poles are given as std::complex<double> and must be closed under conjugation (each pole
// with |Im p| > 1e-8 max(1, |p|) needs a partner within that distance of p̄; smaller
// imaginary parts are taken as 0), so that K is real. Poles closer than 1e-8 max(1, |p|)
// count as repeated.
//
// - acker (Ackermann's formula, single input, B n×1): K = e_nᵀ 𝒞⁻¹ p(A), 𝒞 = [B AB … Aⁿ⁻¹B],
//   p(s) = Π (s − pᵢ). Exact in exact arithmetic, but 𝒞 is often badly conditioned and the
//   closed loop of a repeated pole is a Jordan block (its eigenvalues are very sensitive), so
//   prefer place for n > 4 or for poles that must be accurate.
// - place (multi-input, B n×m of rank m): the robust eigenstructure assignment of Kautsky,
//   Nichols & Van Dooren (1985), method 0, as MATLAB's place: chooses closed-loop eigenvectors
//   X as well conditioned as it can, then K = Z⁻¹U₀ᵀ(A − XΛX⁻¹) with B = U₀Z. A pole can be
//   repeated at most m times (the closed loop stays diagonalisable).
#pragma once

#include <Eigen/Dense>

#include <complex>
#include <vector>

#include "furuta/runtime/numerics/eigen_ref.hpp"

namespace furuta {

/// Ackermann's formula for single-input (A n×n, B n×1): K (1×n) with eig(A − BK) = poles.
/// @throws std::invalid_argument if A is not square, B is not n×1, or an entry is not finite.
/// @throws std::invalid_argument if poles does not have n entries, or they are not closed
///         under complex conjugation.
/// @throws std::invalid_argument if (A, B) is not controllable: the numerical rank of 𝒞
///         (default tolerance, numerical_rank) is below n.
Eigen::MatrixXd acker(const ConstMatrixRef& A, const ConstMatrixRef& B,
                      const std::vector<std::complex<double>>& poles);

/// Robust pole placement (KNV method 0): K (m×n) with eig(A − BK) = poles.
/// @throws std::invalid_argument if A is not square, B is not n×m with m ≥ 1, or an entry
///         is not finite.
/// @throws std::invalid_argument if B does not have full column rank m.
/// @throws std::invalid_argument if poles does not have n entries, or they are not closed
///         under complex conjugation.
/// @throws std::invalid_argument if a pole is repeated more than m times ("pole 0.9 repeated
///         3 times exceeds the number of inputs (2)").
/// @throws std::invalid_argument if (A, B) is not controllable (a mode fails the PBH test
///         with kPbhTolerance).
/// @throws std::runtime_error if the eigenvector matrix X it builds is numerically singular
///         (rcond ≤ 1e-14), so that no reliable K exists for these poles.
Eigen::MatrixXd place(const ConstMatrixRef& A, const ConstMatrixRef& B,
                      const std::vector<std::complex<double>>& poles);

/// Observer gain L (n×p) with eig(A − LC) = poles, for A n×n and C p×n (p outputs):
/// L = place(Aᵀ, Cᵀ, poles)ᵀ. For the thesis's predictive estimator
/// x̄(k+1) = Φx̄ + Γu + L(y − Dx̄), call observer_gain(Φ, D, poles).
/// @throws std::invalid_argument if A is not square or C does not have n columns.
/// @throws std::invalid_argument and std::runtime_error as place, with "outputs" for
///         "inputs" and (A, C) observable for (A, B) controllable.
Eigen::MatrixXd observer_gain(const ConstMatrixRef& A, const ConstMatrixRef& C,
                              const std::vector<std::complex<double>>& poles);

}  // namespace furuta
