#include "detail/checks.hpp"

#include <algorithm>

namespace furuta::detail {

void require_covariance(const char* who, const char* name,
                        const Eigen::Ref<const Eigen::MatrixXd>& M, bool definite) {
  const double scale = std::max(M.cwiseAbs().maxCoeff(), 1e-300);
  if ((M - M.transpose()).cwiseAbs().maxCoeff() > 1e-10 * scale)
    throw std::invalid_argument(std::string(who) + ": " + name + " must be symmetric");
  const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eig(M, Eigen::EigenvaluesOnly);
  const double lo = eig.eigenvalues().minCoeff();
  if (definite ? !(lo > 0.0) : lo < -1e-12 * scale)
    throw std::invalid_argument(std::string(who) + ": " + name + " must be positive " +
                                (definite ? "definite" : "semidefinite") +
                                " (smallest eigenvalue " + std::to_string(lo) + ")");
}

}  // namespace furuta::detail
