#include "furuta/runtime/estimation/kalman.hpp"

#include <stdexcept>
#include <string>

#include "furuta/runtime/control/dare.hpp"
#include "detail/checks.hpp"
#include "detail/filter_start.hpp"

namespace furuta {
namespace {

int states_of(const ConstMatrixRef& Phi, const char* where) {
  if (Phi.rows() < 1 || Phi.rows() != Phi.cols())
    throw std::invalid_argument(std::string(where) + ": Phi must be square and non-empty, got " +
                                std::to_string(Phi.rows()) + "x" + std::to_string(Phi.cols()));
  return static_cast<int>(Phi.rows());
}

// Checks the linear model and the noise covariances; returns Γw W Γwᵀ.
Eigen::MatrixXd checked_process_noise(const ConstMatrixRef& Phi, const ConstMatrixRef& Gamma,
                                      const ConstMatrixRef& D, const ConstMatrixRef& W,
                                      const ConstMatrixRef& V, const ConstMatrixRef& Gamma_w,
                                      const char* where) {
  const Eigen::Index nx = states_of(Phi, where);
  if (Gamma.cols() < 1 || D.rows() < 1)
    throw std::invalid_argument(std::string(where) + ": Gamma and D must be non-empty");
  detail::require_finite_size(where, "Phi", Phi, nx, nx);
  detail::require_finite_size(where, "Gamma", Gamma, nx, Gamma.cols());
  detail::require_finite_size(where, "D", D, D.rows(), nx);
  const Eigen::MatrixXd& Gw = Gamma_w.size() == 0 ? Gamma : Gamma_w;
  if (Gw.cols() < 1)
    throw std::invalid_argument(std::string(where) + ": Gamma_w must have at least one column");
  detail::require_finite_size(where, "Gamma_w", Gw, nx, Gw.cols());
  detail::require_finite_size(where, "W", W, Gw.cols(), Gw.cols());
  detail::require_covariance(where, "W", W, false);
  detail::require_finite_size(where, "V", V, D.rows(), D.rows());
  detail::require_covariance(where, "V", V, true);
  Eigen::MatrixXd Qd = Gw * W * Gw.transpose();
  detail::symmetrize(Qd);
  return Qd;
}

}  // namespace

// --- KalmanCorrector ---------------------------------------------------------------------

KalmanCorrector::KalmanCorrector(const ConstMatrixRef& D, const ConstMatrixRef& V) : D_(D), V_(V) {
  constexpr const char* kWhere = "KalmanCorrector";
  if (D.rows() < 1 || D.cols() < 1)
    throw std::invalid_argument(std::string(kWhere) + ": D must be non-empty");
  const Eigen::Index ny = D.rows(), nx = D.cols();
  detail::require_finite_size(kWhere, "D", D, ny, nx);
  detail::require_finite_size(kWhere, "V", V, ny, ny);
  detail::require_covariance(kWhere, "V", V, true);
  S_.resize(ny, ny);
  DP_.resize(ny, nx);
  LcT_.resize(ny, nx);
  Lc_ = Eigen::MatrixXd::Zero(nx, ny);
  IKD_.resize(nx, nx);
  tmp_.resize(nx, nx);
  LcV_.resize(nx, ny);
  e_ = Eigen::VectorXd::Zero(ny);
  Se_.resize(ny);
  // The factorisation's storage, sized once: a factorisation of the identity (an LLT made by
  // its size constructor leaves its status m_info uninitialised, and assigning it reads it).
  llt_.compute(Eigen::MatrixXd::Identity(ny, ny));
}

void KalmanCorrector::correct(const Eigen::VectorXd& x_bar, const Eigen::MatrixXd& P_bar,
                              const Eigen::VectorXd& y, Eigen::VectorXd& x_hat,
                              Eigen::MatrixXd& P_hat) {
  // e = y − D x̄
  e_ = y;
  e_.noalias() -= D_ * x_bar;
  // S = D P̄ Dᵀ + V
  DP_.noalias() = D_ * P_bar;
  S_.noalias() = DP_ * D_.transpose();
  S_ += V_;
  detail::symmetrize(S_);
  llt_.compute(S_);
  if (llt_.info() != Eigen::Success)
    throw std::runtime_error("KalmanCorrector: D P̄ Dᵀ + V is not positive definite "
                             "(the covariance has lost its meaning; check W, V and P0)");
  // Lc = P̄ Dᵀ S⁻¹, formed as Lcᵀ = S⁻¹ (D P̄) since P̄ is symmetric.
  LcT_ = DP_;
  llt_.solveInPlace(LcT_);
  Lc_ = LcT_.transpose();
  // x̂ = x̄ + Lc e
  x_hat = x_bar;
  x_hat.noalias() += Lc_ * e_;
  // NIS = eᵀ S⁻¹ e
  Se_ = e_;
  llt_.solveInPlace(Se_);
  nis_ = e_.dot(Se_);
  // P̂ = (I − Lc D) P̄ (I − Lc D)ᵀ + Lc V Lcᵀ
  IKD_.setIdentity();
  IKD_.noalias() -= Lc_ * D_;
  tmp_.noalias() = IKD_ * P_bar;
  P_hat.noalias() = tmp_ * IKD_.transpose();
  LcV_.noalias() = Lc_ * V_;
  P_hat.noalias() += LcV_ * Lc_.transpose();
  detail::symmetrize(P_hat);
}

// --- KalmanFilter ------------------------------------------------------------------------

KalmanFilter::KalmanFilter(const ConstMatrixRef& Phi, const ConstMatrixRef& Gamma,
                           const ConstMatrixRef& D, const ConstMatrixRef& W,
                           const ConstMatrixRef& V, const ConstVectorRef& x0,
                           const ConstMatrixRef& P0, const ConstMatrixRef& Gamma_w)
    : StateEstimator(states_of(Phi, "KalmanFilter"), static_cast<int>(D.rows()),
                     static_cast<int>(Gamma.cols())),
      Phi_(Phi),
      Gamma_(Gamma),
      Qd_(checked_process_noise(Phi, Gamma, D, W, V, Gamma_w, "KalmanFilter")),
      corrector_(D, V) {
  const Eigen::Index nx = num_states();
  x_hat_.resize(nx);
  P_hat_.resize(nx, nx);
  tmp_.resize(nx, nx);
  reset(x0, P0);
}

void KalmanFilter::reset(const ConstVectorRef& x0, const ConstMatrixRef& P0) {
  detail::start_filter(x0, P0, num_states(), "KalmanFilter::reset", x_bar_, x_hat_, P_bar_, P_hat_);
  restart();
}

const Eigen::VectorXd& KalmanFilter::do_correct(const Eigen::VectorXd& y) {
  corrector_.correct(x_bar_, P_bar_, y, x_hat_, P_hat_);
  return x_hat_;
}

void KalmanFilter::do_predict(const Eigen::VectorXd& u) {
  // x̄(k+1) = Φ x̂ + Γ u
  x_bar_.noalias() = Phi_ * x_hat_;
  x_bar_.noalias() += Gamma_ * u;
  // P̄(k+1) = Φ P̂ Φᵀ + Γw W Γwᵀ
  tmp_.noalias() = Phi_ * P_hat_;
  P_bar_.noalias() = tmp_ * Phi_.transpose();
  P_bar_ += Qd_;
  detail::symmetrize(P_bar_);
}

// --- steady state ------------------------------------------------------------------------

SteadyStateKalman steady_state_kalman(const ConstMatrixRef& Phi, const ConstMatrixRef& Gamma,
                                      const ConstMatrixRef& D, const ConstMatrixRef& W,
                                      const ConstMatrixRef& V, const ConstMatrixRef& Gamma_w) {
  const Eigen::MatrixXd Qd =
      checked_process_noise(Phi, Gamma, D, W, V, Gamma_w, "steady_state_kalman");
  // The filter DARE is the control DARE of the dual system (Φᵀ, Dᵀ):
  //   P̄ = Φ P̄ Φᵀ − Φ P̄ Dᵀ (V + D P̄ Dᵀ)⁻¹ D P̄ Φᵀ + Γw W Γwᵀ.
  const RiccatiSolution dare = solve_dare(Phi.transpose(), D.transpose(), Qd, V);
  SteadyStateKalman ss;
  ss.P_bar = dare.X;
  detail::symmetrize(ss.P_bar);
  ss.residual = dare.residual;
  // Lc = P̄ Dᵀ (D P̄ Dᵀ + V)⁻¹ and P̂ = (I − Lc D) P̄ (Joseph form), by one correction.
  KalmanCorrector corrector(D, V);
  const Eigen::Index nx = Phi.rows();
  Eigen::VectorXd x_hat(nx);
  ss.P_hat.resize(nx, nx);
  corrector.correct(Eigen::VectorXd::Zero(nx), ss.P_bar, Eigen::VectorXd::Zero(D.rows()), x_hat,
                    ss.P_hat);
  ss.Lc = corrector.gain();
  ss.Lp = Phi * ss.Lc;
  return ss;
}

SteadyStateKalmanFilter::SteadyStateKalmanFilter(const ConstMatrixRef& Phi,
                                                 const ConstMatrixRef& Gamma,
                                                 const ConstMatrixRef& D, const ConstMatrixRef& W,
                                                 const ConstMatrixRef& V, const ConstVectorRef& x0,
                                                 const ConstMatrixRef& Gamma_w)
    : StateEstimator(states_of(Phi, "SteadyStateKalmanFilter"), static_cast<int>(D.rows()),
                     static_cast<int>(Gamma.cols())),
      Phi_(Phi),
      Gamma_(Gamma),
      D_(D),
      ss_(steady_state_kalman(Phi, Gamma, D, W, V, Gamma_w)) {
  x_hat_.resize(num_states());
  e_ = Eigen::VectorXd::Zero(num_outputs());
  reset(x0);
}

void SteadyStateKalmanFilter::reset(const ConstVectorRef& x0) {
  detail::require_finite_size("SteadyStateKalmanFilter::reset", "x0", x0, num_states());
  x_bar_ = x0;
  x_hat_ = x0;
  restart();
}

const Eigen::VectorXd& SteadyStateKalmanFilter::do_correct(const Eigen::VectorXd& y) {
  // x̂ = x̄ + Lc (y − D x̄)
  e_ = y;
  e_.noalias() -= D_ * x_bar_;
  x_hat_ = x_bar_;
  x_hat_.noalias() += ss_.Lc * e_;
  return x_hat_;
}

void SteadyStateKalmanFilter::do_predict(const Eigen::VectorXd& u) {
  // x̄(k+1) = Φ x̂ + Γ u
  x_bar_.noalias() = Phi_ * x_hat_;
  x_bar_.noalias() += Gamma_ * u;
}

}  // namespace furuta
