// Time-varying discrete LQR: the backward Riccati recursion of tvlqr.hpp.
#include "furuta/runtime/control/tvlqr.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

#include "detail/checks.hpp"
#include "furuta/runtime/control/c2d.hpp"

namespace furuta {

using Eigen::MatrixXd;
using Eigen::VectorXd;

TvlqrResult tvlqr(const DynamicsModel& model, const std::vector<VectorXd>& x,
                  const std::vector<VectorXd>& u, double T, const ConstMatrixRef& Q,
                  const ConstMatrixRef& R, const ConstMatrixRef& S_N) {
  constexpr const char* who = "tvlqr";
  const int nx = model.num_states(), nu = model.num_inputs();
  if (x.size() < 2)
    throw std::invalid_argument(std::string(who) + ": the trajectory needs at least 2 states, got " +
                                std::to_string(x.size()));
  const std::size_t N = x.size() - 1;
  if (u.size() != N && u.size() != N + 1)
    throw std::invalid_argument(std::string(who) + ": " + std::to_string(N + 1) + " states need " +
                                std::to_string(N) + " or " + std::to_string(N + 1) + " inputs, got " +
                                std::to_string(u.size()));
  if (!(T > 0) || !std::isfinite(T))
    throw std::invalid_argument(std::string(who) + ": the sample period must be finite and > 0, got " +
                                detail::num(T));
  detail::require_covariance(who, "Q", Q, false);
  detail::require_size(who, "Q", Q, nx, nx);
  detail::require_covariance(who, "R", R, true);
  detail::require_size(who, "R", R, nu, nu);
  detail::require_covariance(who, "S_N", S_N, false);
  detail::require_size(who, "S_N", S_N, nx, nx);
  for (std::size_t k = 0; k <= N; ++k) {
    detail::require_finite_size(who, "x[k]", x[k], nx);
    if (k < u.size()) detail::require_finite_size(who, "u[k]", u[k], nu);
  }

  TvlqrResult r;
  r.K.resize(N);
  r.S.resize(N + 1);
  r.Phi.resize(N);
  r.Gamma.resize(N);
  for (std::size_t k = 0; k < N; ++k) {
    MatrixXd F, G;
    model.jacobians(x[k], u[k], F, G);
    Discretization d = c2d(F, G, T);
    r.Phi[k] = std::move(d.Phi);
    r.Gamma[k] = std::move(d.Gamma);
  }
  r.S[N] = detail::symmetrized(S_N);
  for (std::size_t k = N; k-- > 0;) {
    const MatrixXd& Phi = r.Phi[k];
    const MatrixXd& Gamma = r.Gamma[k];
    const MatrixXd SG = r.S[k + 1] * Gamma;                 // nx×nu
    const MatrixXd M = R + Gamma.transpose() * SG;          // nu×nu, ≻ 0 when R ≻ 0, S ⪰ 0
    const Eigen::LLT<MatrixXd> llt(detail::symmetrized(M));
    if (llt.info() != Eigen::Success)
      throw std::invalid_argument(std::string(who) + ": R + ΓᵀSΓ is not positive definite at step " +
                                  std::to_string(k));
    r.K[k] = llt.solve(SG.transpose() * Phi);               // nu×nx
    MatrixXd S = Q + Phi.transpose() * r.S[k + 1] * (Phi - Gamma * r.K[k]);
    detail::symmetrize(S);
    r.S[k] = std::move(S);
  }
  return r;
}

}  // namespace furuta
