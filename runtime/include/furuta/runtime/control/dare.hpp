// The discrete-time algebraic Riccati equation (DARE) of the infinite-horizon LQR
// x(k+1) = A x + B u, J = Σ xᵀQx + uᵀRu:
//
//   X = AᵀXA − AᵀXB (R + BᵀXB)⁻¹ BᵀXA + Q,
//
// A n×n, B n×m, Q n×n symmetric ⪰ 0, R m×m symmetric ≻ 0. solve_dare returns the
// stabilising solution X = Xᵀ ⪰ 0, for which A − BK, K = (R + BᵀXB)⁻¹BᵀXA, has every
// eigenvalue inside the unit circle (it exists and is unique when (A, B) is stabilisable and
// no mode of A on the unit circle is unobservable from Q).
//
// Method: symplectic balancing, then the structure-preserving doubling algorithm (SDA) of
// Chu, Fan, Lin & Wang (2004) on X = AᵀX(I + GX)⁻¹A + Q with G = BR⁻¹Bᵀ, then Newton (Hewer)
// refinement on the original data. SDA needs no inverse of A (A may be singular) and
// converges quadratically at the rate of ρ(A − BK)^(2ᵏ).
//
// Relative residual (the quality measure reported and used by the refinement):
//   ‖AᵀXA − X − AᵀXB(R+BᵀXB)⁻¹BᵀXA + Q‖_F
//   / (‖Q‖_F + ‖AᵀXA‖_F + ‖X‖_F + ‖AᵀXB(R+BᵀXB)⁻¹BᵀXA‖_F),
// evaluated in long double (a 64-bit significand on x86-64), since for ill-conditioned
// problems the rounding of a double evaluation would exceed the residual of X itself.
#pragma once

#include <Eigen/Dense>

#include "furuta/runtime/numerics/eigen_ref.hpp"

namespace furuta {

struct RiccatiSolution {
  Eigen::MatrixXd X;           ///< the stabilising solution, n×n, symmetric ⪰ 0
  double residual = 0.0;       ///< relative residual of X (see above)
  int iterations = 0;          ///< doubling (DARE) or sign-function (CARE) steps
  int refinement_steps = 0;    ///< Newton steps that were accepted
};

struct RiccatiOptions {
  int max_iterations = 100;      ///< doubling / sign-function steps before giving up
  double tolerance = 1e-13;      ///< stop when the relative change of the iterate is ≤ this
  int max_refinement_steps = 5;  ///< Newton steps (each kept only if it lowers the residual)
  bool balance = true;           ///< symplectic balancing before the iteration
};

/// Stabilising solution of the DARE above.
/// @throws std::invalid_argument if A is not n×n with n ≥ 1, B not n×m with m ≥ 1, Q not
///         n×n or R not m×m, or an entry is not finite.
/// @throws std::invalid_argument if R is not symmetric positive definite (the message gives
///         its smallest eigenvalue).
/// @throws std::invalid_argument if Q is not symmetric positive semi-definite (smallest
///         eigenvalue given).
/// @throws std::invalid_argument if (A, B) is not stabilisable: a mode with |λ| ≥ 1 fails
///         the PBH test (the message gives λ and its margin).
/// @throws std::runtime_error if the doubling iteration does not converge within
///         options.max_iterations, or its result is not a stabilising PSD solution (e.g. a
///         unit-circle mode unobservable from Q).
RiccatiSolution solve_dare(const ConstMatrixRef& A, const ConstMatrixRef& B,
                           const ConstMatrixRef& Q, const ConstMatrixRef& R,
                           const RiccatiOptions& options = {});

/// The relative DARE residual of a candidate X (formula above); 0 when every term is 0.
/// @throws std::invalid_argument if the sizes do not match (as for solve_dare) or
///         R + BᵀXB is singular.
double dare_residual(const ConstMatrixRef& A, const ConstMatrixRef& B, const ConstMatrixRef& Q,
                     const ConstMatrixRef& R, const ConstMatrixRef& X);

}  // namespace furuta
