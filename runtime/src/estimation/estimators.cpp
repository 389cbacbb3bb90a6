#include "furuta/runtime/estimation/estimators.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

namespace furuta {
namespace {

constexpr double kTwoPi = 6.283185307179586476925286766559;

std::string dims(Eigen::Index r, Eigen::Index c) {
  return std::to_string(r) + "x" + std::to_string(c);
}

void check_sigma(double sigma, const char* where) {
  if (!(sigma >= 0.0) || !std::isfinite(sigma))
    throw std::invalid_argument(std::string(where) + ": sigma must be finite and >= 0, got " +
                                std::to_string(sigma));
}

}  // namespace

StateEstimator::StateEstimator(int nx, int ny, int nu) : nx_(nx), ny_(ny), nu_(nu) {}

const Eigen::VectorXd& StateEstimator::correct(const Eigen::VectorXd& y) {
  detail::check_size(y, ny_, "StateEstimator::correct", "y");
  if (corrected_)
    throw std::logic_error(name() + ": correct() called twice; call predict() in between");
  const Eigen::VectorXd& x = do_correct(y);
  corrected_ = true;
  return x;
}

void StateEstimator::predict(const Eigen::VectorXd& u) {
  detail::check_size(u, nu_, "StateEstimator::predict", "u");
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

void check_size(const Eigen::MatrixXd& M, Eigen::Index rows, Eigen::Index cols,
                const char* where, const char* what) {
  if (M.rows() != rows || M.cols() != cols)
    throw std::invalid_argument(std::string(where) + ": wrong size of " + what + ": expected " +
                                dims(rows, cols) + ", got " + dims(M.rows(), M.cols()));
  if (!M.allFinite())
    throw std::invalid_argument(std::string(where) + ": " + what + " has non-finite entries");
}

void check_size(const Eigen::VectorXd& v, Eigen::Index n, const char* where, const char* what) {
  if (v.size() != n)
    throw std::invalid_argument(std::string(where) + ": wrong size of " + what + ": expected " +
                                std::to_string(n) + ", got " + std::to_string(v.size()));
  if (!v.allFinite())
    throw std::invalid_argument(std::string(where) + ": " + what + " has non-finite entries");
}

void check_covariance(const Eigen::MatrixXd& M, bool definite, const char* where,
                      const char* what) {
  const double scale = std::max(M.cwiseAbs().maxCoeff(), 1e-300);
  if ((M - M.transpose()).cwiseAbs().maxCoeff() > 1e-10 * scale)
    throw std::invalid_argument(std::string(where) + ": " + what + " must be symmetric");
  const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eig(M, Eigen::EigenvaluesOnly);
  const double lo = eig.eigenvalues().minCoeff();
  if (definite ? !(lo > 0.0) : lo < -1e-12 * scale)
    throw std::invalid_argument(std::string(where) + ": " + what + " must be positive " +
                                (definite ? "definite" : "semidefinite") +
                                " (smallest eigenvalue " + std::to_string(lo) + ")");
}

void symmetrize(Eigen::MatrixXd& M) {
  for (Eigen::Index j = 0; j < M.cols(); ++j)
    for (Eigen::Index i = j + 1; i < M.rows(); ++i) M(i, j) = M(j, i) = 0.5 * (M(i, j) + M(j, i));
}

void start_filter(const Eigen::VectorXd& x0, const Eigen::MatrixXd& P0, Eigen::Index nx,
                  const char* where, Eigen::VectorXd& x_bar, Eigen::VectorXd& x_hat,
                  Eigen::MatrixXd& P_bar, Eigen::MatrixXd& P_hat) {
  check_size(x0, nx, where, "x0");
  check_size(P0, nx, nx, where, "P0");
  check_covariance(P0, false, where, "P0");
  x_bar = x0;
  x_hat = x0;
  P_bar = P0;
  symmetrize(P_bar);
  P_hat = P_bar;
}

}  // namespace detail
}  // namespace furuta
