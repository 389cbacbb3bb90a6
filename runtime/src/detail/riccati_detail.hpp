// Internal pieces shared by solve_dare (dare.cpp) and solve_care (care.cpp): the argument
// checks, symplectic balancing, and the Stein/Lyapunov solvers of the Newton refinement.
// Not installed.
#pragma once

#include <Eigen/Dense>

#include "furuta/runtime/numerics/eigen_ref.hpp"

namespace furuta::riccati_detail {

enum class Time { Discrete, Continuous };

/// Checks the data of a Riccati equation and throws std::invalid_argument, prefixed with
/// `who`, naming the violated condition and by how much:
///  - sizes A n×n (n ≥ 1), B n×m (m ≥ 1), Q n×n, R m×m, all entries finite;
///  - R symmetric (‖R − Rᵀ‖_F ≤ 1e-10 ‖R‖_F) positive definite (λ_min(R) > m ε λ_max(R));
///  - Q symmetric, positive semi-definite (λ_min(Q) ≥ −1e-12 ‖Q‖₂);
///  - with `stabilisability`, (A, B) stabilisable (check_stabilisable).
void check_arguments(const char* who, Time time, const ConstMatrixRef& A,
                     const ConstMatrixRef& B, const ConstMatrixRef& Q,
                     const ConstMatrixRef& R, bool stabilisability = true);

/// Throws std::invalid_argument unless (A, B) is stabilisable: every eigenvalue with
/// |λ| ≥ 1 − 1e-10 (Discrete) or Re λ ≥ −1e-10 max(1, |λ|) (Continuous) passes the PBH test
/// (kPbhTolerance). A solver that found a stabilising solution has shown it; one that failed
/// calls this first, so that an unstabilisable pair gets this error rather than the failure.
void check_stabilisable(const char* who, Time time, const ConstMatrixRef& A,
                        const ConstMatrixRef& B);

/// The sizes of a residual evaluation's data: A n×n, B n×m, Q n×n, R m×m, X n×n; throws
/// std::invalid_argument prefixed with `who` otherwise.
void check_residual_arguments(const char* who, const ConstMatrixRef& A, const ConstMatrixRef& B,
                              const ConstMatrixRef& Q, const ConstMatrixRef& R,
                              const ConstMatrixRef& X);

/// G = B R⁻¹ Bᵀ (n×n, symmetric) for R symmetric positive definite.
Eigen::MatrixXd gain_matrix(const ConstMatrixRef& B, const ConstMatrixRef& R);

/// Symplectic balancing (P. Benner, "Symplectic balancing of Hamiltonian matrices", SIAM J.
/// Sci. Comput. 22(5):1885–1904, 2001): powers of two
/// d₁ … dₙ such that, with D = diag(d), the similarity diag(D⁻¹, D) · [A G; Q Aᵀ] ·
/// diag(D, D⁻¹) = [D⁻¹AD, D⁻¹GD⁻¹; DQD, (D⁻¹AD)ᵀ] has off-diagonal row and column 1-norms
/// of similar size. It keeps the (Hamiltonian or symplectic) structure: the scaled equation is
/// the same Riccati equation for Ã = D⁻¹AD, G̃ = D⁻¹GD⁻¹, Q̃ = DQD, and X = D⁻¹X̃D⁻¹.
Eigen::VectorXd symplectic_balance(const ConstMatrixRef& A, const ConstMatrixRef& G,
                                   const ConstMatrixRef& Q);

/// Solves the Stein equation X − AᵀXA = W (A n×n with no eigenvalue pair λᵢλⱼ = 1, W
/// symmetric) by Bartels–Stewart on the complex Schur form A = U T U*. Returns a symmetric X.
Eigen::MatrixXd solve_stein(const ConstMatrixRef& A, const ConstMatrixRef& W);

/// Solves the Lyapunov equation AᵀX + XA = W (A n×n with no pair λᵢ + λⱼ = 0, W symmetric)
/// by Bartels–Stewart on the complex Schur form. Returns a symmetric X.
Eigen::MatrixXd solve_lyapunov(const ConstMatrixRef& A, const ConstMatrixRef& W);

/// λ_min of the symmetric part of M.
double min_eigenvalue(const ConstMatrixRef& M);

}  // namespace furuta::riccati_detail
