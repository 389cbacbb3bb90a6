#include "furuta/runtime/control/controllers.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "furuta/runtime/control/lqr.hpp"

namespace furuta {
namespace {

[[noreturn]] void fail(const char* where, const std::string& what) {
  throw std::invalid_argument(std::string(where) + ": " + what);
}

}  // namespace

void StateFeedbackLaw::validate(int nx) const {
  constexpr const char* kWhere = "StateFeedbackLaw";
  if (K.rows() < 1 || K.cols() != nx)
    fail(kWhere, "wrong size of K: expected nu x " + std::to_string(nx) + " with nu >= 1, got " +
                     std::to_string(K.rows()) + "x" + std::to_string(K.cols()));
  if (!K.allFinite()) fail(kWhere, "K has non-finite entries");
  if (x_d.size() != 0 && x_d.size() != nx)
    fail(kWhere, "wrong size of x_d: expected " + std::to_string(nx) + " or 0, got " +
                     std::to_string(x_d.size()));
  if (u_ff.size() != 0 && u_ff.size() != K.rows())
    fail(kWhere, "wrong size of u_ff: expected " + std::to_string(K.rows()) + " or 0, got " +
                     std::to_string(u_ff.size()));
  if (!(torque_limit >= 0.0) || !std::isfinite(torque_limit))
    fail(kWhere, "torque_limit must be finite and >= 0, got " + std::to_string(torque_limit));
}

Eigen::VectorXd StateFeedbackLaw::operator()(const ConstVectorRef& x) const {
  validate(static_cast<int>(x.size()));
  // u = u_ff − K (x − x_d)
  Eigen::VectorXd u = x_d.size() ? Eigen::VectorXd(-K * (x - x_d)) : Eigen::VectorXd(-K * x);
  if (u_ff.size()) u += u_ff;
  if (torque_limit > 0.0)
    for (Eigen::Index i = 0; i < u.size(); ++i)
      u[i] = std::clamp(u[i], -torque_limit, torque_limit);
  return u;
}

StateFeedbackLaw tracking_law(const ConstMatrixRef& K, const ConstMatrixRef& Phi,
                              const ConstMatrixRef& Gamma, const ConstVectorRef& x_d,
                              double torque_limit) {
  if (Phi.rows() != Phi.cols() || Gamma.rows() != Phi.rows() || x_d.size() != Phi.rows() ||
      K.rows() != Gamma.cols())
    fail("tracking_law", "inconsistent sizes: Phi " + std::to_string(Phi.rows()) + "x" +
                             std::to_string(Phi.cols()) + ", Gamma " +
                             std::to_string(Gamma.rows()) + "x" + std::to_string(Gamma.cols()) +
                             ", K " + std::to_string(K.rows()) + "x" + std::to_string(K.cols()) +
                             ", x_d " + std::to_string(x_d.size()));
  StateFeedbackLaw law(K, x_d, tracking_feedforward(Phi, Gamma, x_d), torque_limit);
  law.validate(static_cast<int>(Phi.rows()));
  return law;
}

FullStateFeedbackController::FullStateFeedbackController(const Plant& plant, StateFeedbackLaw law)
    : plant_(plant), law_(std::move(law)) {
  law_.validate(plant.model().num_states());
  if (law_.K.rows() != plant.model().num_inputs())
    fail("FullStateFeedbackController", "K has " + std::to_string(law_.K.rows()) +
                                            " rows, the model " +
                                            std::to_string(plant.model().num_inputs()) + " inputs");
}

ControlOutput FullStateFeedbackController::update(double, const Eigen::VectorXd&) {
  const Eigen::VectorXd& x = plant_.state();
  return {law_(x), x, kModeStateFeedback};
}

EstimatorFeedbackController::EstimatorFeedbackController(StateFeedbackLaw law,
                                                         std::unique_ptr<StateEstimator> estimator)
    : law_(std::move(law)), estimator_(std::move(estimator)) {
  constexpr const char* kWhere = "EstimatorFeedbackController";
  if (!estimator_) fail(kWhere, "null estimator");
  law_.validate(estimator_->num_states());
  if (law_.K.rows() != estimator_->num_inputs())
    fail(kWhere, "K has " + std::to_string(law_.K.rows()) + " rows, the estimator " +
                     std::to_string(estimator_->num_inputs()) + " inputs");
}

ControlOutput EstimatorFeedbackController::update(double, const Eigen::VectorXd& y) {
  ControlOutput out;
  out.x_hat = estimator_->correct(y);
  out.u = law_(out.x_hat);
  estimator_->predict(out.u);
  out.mode = kModeStateFeedback;
  return out;
}

OpenLoopController::OpenLoopController(int nu, std::unique_ptr<StateEstimator> estimator)
    : OpenLoopController(nu, [nu](double) { return Eigen::VectorXd::Zero(std::max(nu, 1)).eval(); },
                         std::move(estimator)) {}

OpenLoopController::OpenLoopController(int nu, Signal signal,
                                       std::unique_ptr<StateEstimator> estimator)
    : nu_(nu), signal_(std::move(signal)), estimator_(std::move(estimator)) {
  constexpr const char* kWhere = "OpenLoopController";
  if (nu_ < 1) fail(kWhere, "nu must be >= 1, got " + std::to_string(nu_));
  if (!signal_) fail(kWhere, "empty signal");
  if (estimator_ && estimator_->num_inputs() != nu_)
    fail(kWhere, "the estimator has " + std::to_string(estimator_->num_inputs()) +
                     " inputs, expected " + std::to_string(nu_));
}

ControlOutput OpenLoopController::update(double t, const Eigen::VectorXd& y) {
  ControlOutput out;
  out.u = signal_(t);
  if (out.u.size() != nu_)
    fail("OpenLoopController", "the signal returned " + std::to_string(out.u.size()) +
                                   " entries, expected " + std::to_string(nu_));
  if (estimator_) {
    out.x_hat = estimator_->correct(y);
    estimator_->predict(out.u);
  }
  out.mode = kModeOpenLoop;
  return out;
}

}  // namespace furuta
