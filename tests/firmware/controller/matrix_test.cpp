// furuta/firmware/matrix.hpp against Eigen: products, the exponential (against the runtime's
// Padé expm), the Cholesky solve; in double and float.
#include "furuta/firmware/matrix.hpp"

#include <gtest/gtest.h>

#include <Eigen/Dense>

#include "furuta/runtime/numerics/expm.hpp"

namespace {

using RowMajor = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;

template <int R, int C>
RowMajor random_matrix(unsigned seed) {
  std::srand(seed);
  return RowMajor::Random(R, C);
}

TEST(FirmwareMatrix, ProductsAreTheMatrixProducts) {
  const RowMajor a = random_matrix<3, 4>(1), b = random_matrix<4, 5>(2), c = random_matrix<5, 4>(3);
  double ab[15], acT[15];
  furuta::firmware::mul<double, 3, 4, 5>(a.data(), b.data(), ab);
  furuta::firmware::mul_transposed<double, 3, 4, 5>(a.data(), c.data(), acT);
  const RowMajor ab_ref = a * b, acT_ref = a * c.transpose();
  for (int i = 0; i < 15; ++i) {
    EXPECT_NEAR(ab[i], ab_ref.data()[i], 1e-14);
    EXPECT_NEAR(acT[i], acT_ref.data()[i], 1e-14);
  }
}

TEST(FirmwareMatrix, ExponentialAgreesWithPadeInDoubleAndFloat) {
  // An augmented EKF matrix [F G f; 0 0 0]·T of a pendulum-like size, and a large one that
  // needs squarings (‖A‖₁ ≈ 40).
  for (double scale : {0.05, 1.0, 10.0}) {
    RowMajor A = random_matrix<6, 6>(7) * scale;
    A.bottomRows(2).setZero();
    double E[36];
    furuta::firmware::exponential<double, 6>(A.data(), E);
    const Eigen::MatrixXd ref = furuta::expm(Eigen::MatrixXd(A));
    const double norm = ref.cwiseAbs().maxCoeff();
    for (int i = 0; i < 6; ++i)
      for (int j = 0; j < 6; ++j) EXPECT_NEAR(E[i * 6 + j], ref(i, j), 1e-12 * norm) << scale;
    float Af[36], Ef[36];
    for (int i = 0; i < 36; ++i) Af[i] = static_cast<float>(A.data()[i]);
    furuta::firmware::exponential<float, 6>(Af, Ef);
    for (int i = 0; i < 6; ++i)
      for (int j = 0; j < 6; ++j) EXPECT_NEAR(Ef[i * 6 + j], ref(i, j), 1e-5 * norm) << scale;
  }
  // e^0 = I exactly.
  const double Z[9] = {};
  double I[9];
  furuta::firmware::exponential<double, 3>(Z, I);
  for (int i = 0; i < 9; ++i) EXPECT_EQ(I[i], i % 4 == 0 ? 1.0 : 0.0);
}

TEST(FirmwareMatrix, CholeskySolveAndItsFailure) {
  const RowMajor R = random_matrix<3, 3>(11);
  const RowMajor S = R * R.transpose() + RowMajor::Identity(3, 3);
  const RowMajor b = random_matrix<3, 4>(12);
  double x[12];
  ASSERT_TRUE((furuta::firmware::cholesky_solve<double, 3>(S.data(), b.data(), x, 4)));
  const RowMajor ref = Eigen::MatrixXd(S).llt().solve(Eigen::MatrixXd(b));
  for (int i = 0; i < 12; ++i) EXPECT_NEAR(x[i], ref.data()[i], 1e-13);
  // Not positive definite: refused, x untouched.
  const double indefinite[4] = {1, 2, 2, 1}, rhs[2] = {1, 1};
  double y[2] = {42, 42};
  EXPECT_FALSE((furuta::firmware::cholesky_solve<double, 2>(indefinite, rhs, y, 1)));
  EXPECT_EQ(y[0], 42);
  const double nan_matrix[1] = {std::nan("")}, one[1] = {1};
  EXPECT_FALSE((furuta::firmware::cholesky_solve<double, 1>(nan_matrix, one, y, 1)));
}

}  // namespace
