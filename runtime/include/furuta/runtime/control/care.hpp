// The continuous-time algebraic Riccati equation (CARE) of the infinite-horizon LQR
// ẋ = A x + B u, J = ∫ xᵀQx + uᵀRu dt:
//
//   AᵀX + XA − XBR⁻¹BᵀX + Q = 0,
//
// A n×n, B n×m, Q n×n symmetric ⪰ 0, R m×m symmetric ≻ 0. solve_care returns the
// stabilising solution X = Xᵀ ⪰ 0, for which A − BK, K = R⁻¹BᵀX, has every eigenvalue in
// the open left half-plane (it exists and is unique when (A, B) is stabilisable and no mode of
// A on the imaginary axis is unobservable from Q).
//
// Method: symplectic balancing; the matrix sign function of the Hamiltonian
// H = [A −G; −Q −Aᵀ], G = BR⁻¹Bᵀ, by Newton's iteration Z ← (Z/c + c Z⁻¹)/2 with
// determinant scaling c = |det Z|^(1/2n); X from the stable invariant subspace,
// [W₁₂; W₂₂ + I] X = −[W₁₁ + I; W₂₁] with W = sign(H) (least squares); then Newton–Kleinman
// refinement on the original data.
//
// Relative residual: ‖AᵀX + XA − XGX + Q‖_F / (‖Q‖_F + 2‖AᵀX‖_F + ‖XGX‖_F), evaluated in
// long double as for the DARE (dare.hpp).
#pragma once

#include <Eigen/Dense>

#include "furuta/runtime/control/dare.hpp"  // RiccatiSolution, RiccatiOptions
#include "furuta/runtime/numerics/eigen_ref.hpp"

namespace furuta {

/// Stabilising solution of the CARE above. `iterations` counts sign-function steps.
/// @throws std::invalid_argument if A is not n×n with n ≥ 1, B not n×m with m ≥ 1, Q not
///         n×n or R not m×m, or an entry is not finite.
/// @throws std::invalid_argument if R is not symmetric positive definite (the message gives
///         its smallest eigenvalue).
/// @throws std::invalid_argument if Q is not symmetric positive semi-definite (smallest
///         eigenvalue given).
/// @throws std::invalid_argument if (A, B) is not stabilisable: a mode with Re λ ≥ 0 fails
///         the PBH test (the message gives λ and its margin).
/// @throws std::runtime_error if the sign iteration does not converge within
///         options.max_iterations (H has eigenvalues on or near the imaginary axis), or its
///         result is not a stabilising PSD solution.
RiccatiSolution solve_care(const ConstMatrixRef& A, const ConstMatrixRef& B,
                           const ConstMatrixRef& Q, const ConstMatrixRef& R,
                           const RiccatiOptions& options = {});

/// The relative CARE residual of a candidate X (formula above); 0 when every term is 0.
/// @throws std::invalid_argument if the sizes do not match (as for solve_care) or R is not
///         symmetric positive definite.
double care_residual(const ConstMatrixRef& A, const ConstMatrixRef& B, const ConstMatrixRef& Q,
                     const ConstMatrixRef& R, const ConstMatrixRef& X);

}  // namespace furuta
