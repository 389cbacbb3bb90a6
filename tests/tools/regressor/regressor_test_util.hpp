// What the regressor tests share: an independent rank of a stacked regressor.
#pragma once

#include <Eigen/Dense>

namespace furuta::test {

/// The rank of A by singular values, independent of the base parameters' QR: A's non-zero
/// columns scaled to unit norm, singular values above 1e-9 of the largest.
inline int svd_rank(const Eigen::MatrixXd& A) {
  Eigen::MatrixXd S(A.rows(), 0);
  for (Eigen::Index k = 0; k < A.cols(); ++k)
    if (A.col(k).norm() > 0) {
      S.conservativeResize(Eigen::NoChange, S.cols() + 1);
      S.col(S.cols() - 1) = A.col(k) / A.col(k).norm();
    }
  const Eigen::VectorXd sv = Eigen::JacobiSVD<Eigen::MatrixXd>(S).singularValues();
  int rank = 0;
  for (Eigen::Index i = 0; i < sv.size(); ++i) rank += sv[i] > 1e-9 * sv[0];
  return rank;
}

}  // namespace furuta::test
