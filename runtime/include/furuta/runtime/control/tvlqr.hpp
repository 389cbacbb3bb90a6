// Time-varying discrete LQR along a trajectory (x̄_k, ū_k), k = 0..N, sampled at T:
//
//   δx_{k+1} ≈ Φ_k δx_k + Γ_k δu_k,   δx = x − x̄_k, δu = u − ū_k,
//   Φ_k = e^{F_k T}, Γ_k = ∫₀ᵀ e^{F_k s} ds G_k   (ZOH of F_k = ∂f/∂x, G_k = ∂f/∂u at (x̄_k, ū_k),
//                                                  the model's analytic Jacobians; c2d.hpp)
//
// minimising Σ_{k<N} (δx_kᵀ Q δx_k + δu_kᵀ R δu_k) + δx_Nᵀ S_N δx_N. The backward Riccati
// recursion (Anderson & Moore, "Optimal Control: Linear Quadratic Methods", §2.4)
//
//   K_k = (R + Γ_kᵀ S_{k+1} Γ_k)⁻¹ Γ_kᵀ S_{k+1} Φ_k
//   S_k = Q + Φ_kᵀ S_{k+1} (Φ_k − Γ_k K_k)          (symmetrised)
//
// gives the tracking law u_k = ū_k − K_k (x_k − x̄_k). With S_N the DARE's solution at the
// target equilibrium, the cost-to-go at the end of the trajectory is that of the LQR that
// takes over there, so the gains join it smoothly.
#pragma once

#include <Eigen/Dense>

#include <vector>

#include "furuta/runtime/model/model.hpp"
#include "furuta/runtime/numerics/eigen_ref.hpp"

namespace furuta {

struct TvlqrResult {
  std::vector<Eigen::MatrixXd> K;    ///< N gains, nu×nx: u_k = ū_k − K_k (x_k − x̄_k), k < N
  std::vector<Eigen::MatrixXd> S;    ///< N + 1 cost-to-go matrices, nx×nx, S.back() = S_N
  std::vector<Eigen::MatrixXd> Phi;  ///< N transition matrices Φ_k, nx×nx
  std::vector<Eigen::MatrixXd> Gamma;///< N input matrices Γ_k, nx×nu
};

/// The recursion above for the trajectory x (N + 1 states, nx each) and u (N or N + 1 inputs,
/// nu each; u_N, if given, is not used), sample period T, weights Q (nx×nx, symmetric ⪰ 0),
/// R (nu×nu, symmetric ≻ 0) and terminal weight S_N (nx×nx, symmetric ⪰ 0).
/// @throws std::invalid_argument for fewer than 2 states, sizes that do not match the model,
///         T not finite > 0, Q, R or S_N not symmetric (relative 1e-10) or R not positive
///         definite, non-finite entries, or a step whose R + ΓᵀSΓ is not positive definite.
TvlqrResult tvlqr(const DynamicsModel& model, const std::vector<Eigen::VectorXd>& x,
                  const std::vector<Eigen::VectorXd>& u, double T, const ConstMatrixRef& Q,
                  const ConstMatrixRef& R, const ConstMatrixRef& S_N);

}  // namespace furuta
