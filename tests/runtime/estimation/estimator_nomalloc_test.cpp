// The Kalman filter's correction and prediction and the EKF's correction and both of its
// predictions (the exact ZOH one through the matrix exponential's preallocated workspace, and
// the integrating one) run without heap allocation (Eigen's run-time malloc guard; this test
// compiles the runtime's sources itself with EIGEN_RUNTIME_NO_MALLOC).
#include <gtest/gtest.h>

#include "furuta/runtime/estimation/ekf.hpp"
#include "furuta/runtime/model/generated_model.hpp"
#include "furuta/runtime/estimation/kalman.hpp"
#include "furuta_single.hpp"

namespace furuta {
namespace {

using Eigen::MatrixXd;
using Eigen::VectorXd;

struct NoMalloc {
  NoMalloc() { Eigen::internal::set_is_malloc_allowed(false); }
  ~NoMalloc() { Eigen::internal::set_is_malloc_allowed(true); }
};

TEST(EstimatorNoMallocDeathTest, TheGuardIsActive) {
  EXPECT_DEATH(
      {
        NoMalloc guard;
        MatrixXd m = MatrixXd::Identity(20, 20);
        m(0, 0) = 2;
      },
      "heap allocation");
}

TEST(EstimatorNoMalloc, KalmanFilterStepDoesNotAllocate) {
  MatrixXd Phi = MatrixXd::Identity(4, 4), G = MatrixXd::Ones(4, 1), D = MatrixXd::Zero(2, 4);
  Phi(0, 1) = Phi(2, 3) = 0.01;
  D(0, 0) = D(1, 2) = 1;
  KalmanFilter kf(Phi, G, D, MatrixXd::Identity(1, 1), MatrixXd::Identity(2, 2) * 1e-4,
                  VectorXd::Zero(4), MatrixXd::Identity(4, 4));
  const VectorXd y = VectorXd::Constant(2, 0.1), u = VectorXd::Constant(1, 0.2);
  for (int k = 0; k < 3; ++k) {
    NoMalloc guard;
    kf.correct(y);
    kf.predict(u);
  }
  EXPECT_TRUE(kf.estimate().allFinite());
}

TEST(EstimatorNoMalloc, EkfStepDoesNotAllocate) {
  GeneratedModel<furuta_single::Model> model;
  MatrixXd D = MatrixXd::Zero(2, 4);
  D(0, 0) = D(1, 2) = 1;
  ExtendedKalmanFilter ekf(model, D, MatrixXd::Identity(1, 1), MatrixXd::Identity(2, 2) * 1e-4,
                           VectorXd::Zero(4), MatrixXd::Identity(4, 4));
  const VectorXd y = VectorXd::Constant(2, 0.01), u = VectorXd::Constant(1, 0.2);
  for (int k = 0; k < 3; ++k) {
    NoMalloc guard;  // correction and prediction, the matrix exponential included
    ekf.correct(y);
    ekf.predict(u);
  }
  EXPECT_TRUE(ekf.estimate().allFinite());
  // Both prediction variants.
  EkfOptions rk4;
  rk4.prediction = EkfPrediction::RungeKutta4;
  ExtendedKalmanFilter ekf4(model, D, MatrixXd::Identity(1, 1), MatrixXd::Identity(2, 2) * 1e-4,
                            VectorXd::Zero(4), MatrixXd::Identity(4, 4), rk4);
  for (int k = 0; k < 3; ++k) {
    NoMalloc guard;
    ekf4.correct(y);
    ekf4.predict(u);
  }
  EXPECT_TRUE(ekf4.estimate().allFinite());
}

}  // namespace
}  // namespace furuta
