#include "furuta/runtime/estimation/luenberger.hpp"

#include <stdexcept>
#include "detail/checks.hpp"

namespace furuta {
namespace {

constexpr const char* kWhere = "LuenbergerEstimator";

int states_of(const ConstMatrixRef& Phi) {
  if (Phi.rows() < 1 || Phi.rows() != Phi.cols())
    throw std::invalid_argument(std::string(kWhere) + ": Phi must be square and non-empty, got " +
                                std::to_string(Phi.rows()) + "x" + std::to_string(Phi.cols()));
  return static_cast<int>(Phi.rows());
}

}  // namespace

LuenbergerEstimator::LuenbergerEstimator(const ConstMatrixRef& Phi, const ConstMatrixRef& Gamma,
                                         const ConstMatrixRef& D, const ConstMatrixRef& Lp,
                                         const ConstVectorRef& x0)
    : StateEstimator(states_of(Phi), static_cast<int>(D.rows()), static_cast<int>(Gamma.cols())),
      Phi_(Phi),
      Gamma_(Gamma),
      D_(D),
      Lp_(Lp) {
  const int nx = num_states(), ny = num_outputs(), nu = num_inputs();
  if (ny < 1 || nu < 1)
    throw std::invalid_argument(std::string(kWhere) + ": D and Gamma must be non-empty");
  detail::require_finite_size(kWhere, "Phi", Phi, nx, nx);
  detail::require_finite_size(kWhere, "Gamma", Gamma, nx, nu);
  detail::require_finite_size(kWhere, "D", D, ny, nx);
  detail::require_finite_size(kWhere, "Lp", Lp, nx, ny);
  e_ = Eigen::VectorXd::Zero(ny);
  tmp_.resize(nx);
  reset(x0);
}

void LuenbergerEstimator::reset(const ConstVectorRef& x0) {
  detail::require_finite_size(kWhere, "x0", x0, num_states());
  x_bar_ = x0;
  e_.setZero();
  restart();
}

const Eigen::VectorXd& LuenbergerEstimator::do_correct(const Eigen::VectorXd& y) {
  // e = y(k) − D x̄(k); the control at k uses x̄(k) itself.
  e_ = y;
  e_.noalias() -= D_ * x_bar_;
  return x_bar_;
}

void LuenbergerEstimator::do_predict(const Eigen::VectorXd& u) {
  // x̄(k+1) = Φ x̄(k) + Γ u(k) + Lp e(k)
  tmp_.noalias() = Phi_ * x_bar_;
  tmp_.noalias() += Gamma_ * u;
  tmp_.noalias() += Lp_ * e_;
  x_bar_.swap(tmp_);
}

}  // namespace furuta
