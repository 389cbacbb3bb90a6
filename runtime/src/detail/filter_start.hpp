// Private to the runtime: the Kalman filters' common reset.
#pragma once

#include <Eigen/Dense>

#include "furuta/runtime/numerics/eigen_ref.hpp"

namespace furuta::detail {

/// Checks x0 (nx, finite) and the covariance P0 (nx×nx, symmetric positive semidefinite), then
/// x̄ = x̂ = x0 and P̄ = P̂ = (P0 + P0ᵀ)/2.
void start_filter(const ConstVectorRef& x0, const ConstMatrixRef& P0, Eigen::Index nx,
                  const char* where, Eigen::VectorXd& x_bar, Eigen::VectorXd& x_hat,
                  Eigen::MatrixXd& P_bar, Eigen::MatrixXd& P_hat);

}  // namespace furuta::detail
