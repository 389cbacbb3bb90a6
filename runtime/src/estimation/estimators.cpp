#include "furuta/runtime/estimation/estimators.hpp"

#include "detail/checks.hpp"
#include "detail/filter_start.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

namespace furuta {
namespace {

constexpr double kTwoPi = 6.283185307179586476925286766559;

void check_sigma(double sigma, const char* where) {
  if (!(sigma >= 0.0) || !std::isfinite(sigma))
    throw std::invalid_argument(std::string(where) + ": sigma must be finite and >= 0, got " +
                                std::to_string(sigma));
}

}  // namespace

StateEstimator::StateEstimator(int nx, int ny, int nu) : nx_(nx), ny_(ny), nu_(nu) {}

const Eigen::VectorXd& StateEstimator::correct(const Eigen::VectorXd& y) {
  detail::require_finite_size("StateEstimator::correct", "y", y, ny_);
  if (corrected_)
    throw std::logic_error(name() + ": correct() called twice; call predict() in between");
  const Eigen::VectorXd& x = do_correct(y);
  corrected_ = true;
  return x;
}

void StateEstimator::predict(const Eigen::VectorXd& u) {
  detail::require_finite_size("StateEstimator::predict", "u", u, nu_);
  if (!corrected_)
    throw std::logic_error(name() + ": predict() called without a preceding correct()");
  do_predict(u);
  corrected_ = false;
}

double quantisation_variance(long counts_per_rev) {
  if (counts_per_rev < 0)
    throw std::invalid_argument("quantisation_variance: counts_per_rev must be >= 0, got " +
                                std::to_string(counts_per_rev));
  if (counts_per_rev == 0) return 0.0;
  const double delta = kTwoPi / static_cast<double>(counts_per_rev);
  return delta * delta / 12.0;
}

Eigen::MatrixXd sensor_covariance(double sigma_v, const std::vector<long>& counts_per_rev,
                                  bool include_quantisation) {
  check_sigma(sigma_v, "sensor_covariance");
  const Eigen::Index ny = static_cast<Eigen::Index>(counts_per_rev.size());
  Eigen::MatrixXd V = Eigen::MatrixXd::Zero(ny, ny);
  for (Eigen::Index j = 0; j < ny; ++j) {
    const double q = quantisation_variance(counts_per_rev[static_cast<size_t>(j)]);
    V(j, j) = sigma_v * sigma_v + (include_quantisation ? q : 0.0);
  }
  return V;
}

Eigen::MatrixXd actuator_covariance(double sigma_w, int nu) {
  check_sigma(sigma_w, "actuator_covariance");
  if (nu < 1)
    throw std::invalid_argument("actuator_covariance: nu must be >= 1, got " +
                                std::to_string(nu));
  return Eigen::MatrixXd::Identity(nu, nu) * (sigma_w * sigma_w);
}

namespace detail {

void start_filter(const ConstVectorRef& x0, const ConstMatrixRef& P0, Eigen::Index nx,
                  const char* where, Eigen::VectorXd& x_bar, Eigen::VectorXd& x_hat,
                  Eigen::MatrixXd& P_bar, Eigen::MatrixXd& P_hat) {
  require_finite_size(where, "x0", x0, nx);
  require_finite_size(where, "P0", P0, nx, nx);
  require_covariance(where, "P0", P0, false);
  x_bar = x0;
  x_hat = x0;
  P_bar = P0;
  symmetrize(P_bar);
  P_hat = P_bar;
}

}  // namespace detail
}  // namespace furuta
