// Linear-quadratic regulators, with the sign convention u = −K x (thesis §1.3.1).
//
// Discrete (dlqr): x(k+1) = Φ x + Γ u, J = Σ xᵀQx + uᵀRu,
//   S from the DARE S = ΦᵀSΦ − ΦᵀSΓ(R + ΓᵀSΓ)⁻¹ΓᵀSΦ + Q (solve_dare),
//   K = (R + ΓᵀSΓ)⁻¹ ΓᵀSΦ (m×n), closed loop Φ − ΓK (eigenvalues inside the unit circle).
// Continuous (lqr): ẋ = F x + G u, J = ∫ xᵀQx + uᵀRu dt,
//   S from the CARE FᵀS + SF − SGR⁻¹GᵀS + Q = 0 (solve_care),
//   K = R⁻¹GᵀS, closed loop F − GK (eigenvalues in the open left half-plane).
// Sizes: Φ, F n×n; Γ, G n×m; Q n×n symmetric ⪰ 0; R m×m symmetric ≻ 0.
//
// Tracking a constant x_d (thesis §1.3.1): u = −K (x − x_d) + u_ff with
// u_ff = pinv(Γ)(I − Φ) x_d, the input that holds x_d still (x_d = Φ x_d + Γ u_ff) when
// (I − Φ)x_d lies in the range of Γ, and the least-squares compromise otherwise.
#pragma once

#include <Eigen/Dense>

#include "furuta/runtime/control/dare.hpp"
#include "furuta/runtime/numerics/eigen_ref.hpp"

namespace furuta {

struct LqrResult {
  Eigen::MatrixXd K;                          ///< gain, m×n, u = −K x
  Eigen::MatrixXd S;                          ///< Riccati solution, n×n, symmetric ⪰ 0
  Eigen::VectorXcd closed_loop_eigenvalues;   ///< eig(Φ − ΓK) or eig(F − GK), n
  double residual = 0.0;                      ///< relative Riccati residual of S
};

/// Discrete-time LQR (see above).
/// @throws std::invalid_argument for the argument errors of solve_dare (sizes, R not
///         symmetric positive definite, Q not symmetric PSD, (Φ, Γ) not stabilisable).
/// @throws std::runtime_error if solve_dare does not converge.
LqrResult dlqr(const ConstMatrixRef& Phi, const ConstMatrixRef& Gamma, const ConstMatrixRef& Q,
               const ConstMatrixRef& R, const RiccatiOptions& options = {});

/// Continuous-time LQR (see above).
/// @throws std::invalid_argument for the argument errors of solve_care (sizes, R not
///         symmetric positive definite, Q not symmetric PSD, (F, G) not stabilisable).
/// @throws std::runtime_error if solve_care does not converge.
LqrResult lqr(const ConstMatrixRef& F, const ConstMatrixRef& G, const ConstMatrixRef& Q,
              const ConstMatrixRef& R, const RiccatiOptions& options = {});

/// u_ff = pinv(Γ)(I − Φ) x_d (m), the minimum-norm least-squares solution of
/// Γ u = (I − Φ) x_d (singular values below max(n, m) ε σ_max treated as zero).
/// @throws std::invalid_argument if Φ is not n×n, Γ not n×m or x_d not of size n.
Eigen::VectorXd tracking_feedforward(const ConstMatrixRef& Phi, const ConstMatrixRef& Gamma,
                                     const ConstVectorRef& x_d);

/// Eigenvalues of a square real matrix (real Schur form, Eigen::EigenSolver), in the
/// solver's order; complex ones come in conjugate pairs.
/// @throws std::invalid_argument if M is not square or has a non-finite entry.
Eigen::VectorXcd eigenvalues(const ConstMatrixRef& M);

}  // namespace furuta
