// The extended Kalman filter of the controller on the generated nonlinear model (thesis
// §2.1.2), in fixed-size arrays. Dependency-free C++17.
//
// Template arguments:
//   M  the generated model struct (`Model` of a generated header): M::Scalar, M::kNumStates,
//      M::Parameters, M::dynamics_jacobians(x, u, p, f, A, B) with A nx×nx row-major, B nx×1;
//   N  the noise constants: N::kNumSensors (ny), N::kMeasuredJoint[ny] (the joint each
//      sensor reads: y_j = θ of that joint, D the selection matrix ny×nx), N::kV[ny] (the
//      diagonal of V, rad²), N::kW (actuator noise variance W, N²·m²), N::kP0 (P̂(0) = kP0 I).
// With w the actuator disturbance (ẋ = f(x, u + w), w ~ N(0, W)) and y = D x + v,
// v ~ N(0, V), one sample is
//   correct   S = D P̄ Dᵀ + V (ny×ny), L = P̄ Dᵀ S⁻¹ (nx×ny, by Cholesky),
//             x̂ = x̄ + L (y − D x̄), P̂ = (I − L D) P̄ (I − L D)ᵀ + L V Lᵀ (Joseph form),
//             symmetrised;
//   predict   F̂ = ∂f/∂x, Ĝ = ∂f/∂u at (x̂, u), exp([F̂ Ĝ f; 0 0 0] dt) = [Φ̂ Γ̂ Γ̂0 f; 0 1 0; 0 0 1]
//             ((nx+2)², Van Loan's augmented exponential), x̄ = x̂ + Γ̂0 f(x̂, u),
//             P̄ = sym(Φ̂ P̂ Φ̂ᵀ) + Γ̂ W Γ̂ᵀ.
// P is nx×nx row-major; P̄ before correct(), P̂ after it, P̄ again after predict().
#ifndef FURUTA_FIRMWARE_EKF_HPP_
#define FURUTA_FIRMWARE_EKF_HPP_

#include "conventions.hpp"
#include "matrix.hpp"

namespace furuta {
namespace firmware {

template <class M, class N>
struct Ekf {
  using S = typename M::Scalar;
  static constexpr int NX = M::kNumStates;
  static constexpr int NY = N::kNumSensors;
  static constexpr int NA = NX + 2;  // [F G f; 0 0 0]

  /// x̄ = the hanging rest state (θ2 = π, everything else 0) with the measured angles y
  /// (ny) in place; P̄ = kP0 I.
  static void restart(S* x_bar, S* P, const S* y) noexcept {
    for (int i = 0; i < NX; ++i) x_bar[i] = 0;
    x_bar[kLinkAngle] = kPi<S>;  // hanging (further links relative to it: 0), unless measured
    for (int j = 0; j < NY; ++j) x_bar[angle_index(N::kMeasuredJoint[j])] = y[j];
    for (int i = 0; i < NX * NX; ++i) P[i] = (i % (NX + 1) == 0) ? N::kP0 : S(0);
  }

  /// Measurement update with y (ny): x̂ from x̄, P̄ → P̂ in place. False (nothing written)
  /// when S is not positive definite.
  static bool correct(const S* x_bar, S* P, const S* y, S* x_hat) noexcept {
    S PDt[NX * NY], Sm[NY * NY], L[NX * NY], Lt[NY * NX];
    for (int i = 0; i < NX; ++i)
      for (int j = 0; j < NY; ++j) PDt[i * NY + j] = P[i * NX + angle_index(N::kMeasuredJoint[j])];
    for (int i = 0; i < NY; ++i)
      for (int j = 0; j < NY; ++j)
        Sm[i * NY + j] = PDt[angle_index(N::kMeasuredJoint[i]) * NY + j] + (i == j ? N::kV[i] : S(0));
    S DP[NY * NX];  // (P̄ Dᵀ)ᵀ; Lᵀ = S⁻¹ D P̄
    for (int i = 0; i < NY; ++i)
      for (int j = 0; j < NX; ++j) DP[i * NX + j] = PDt[j * NY + i];
    if (!cholesky_solve<S, NY>(Sm, DP, Lt, NX)) return false;
    for (int i = 0; i < NX; ++i)
      for (int j = 0; j < NY; ++j) L[i * NY + j] = Lt[j * NX + i];
    for (int i = 0; i < NX; ++i) {
      S v = x_bar[i];
      for (int j = 0; j < NY; ++j) v += L[i * NY + j] * (y[j] - x_bar[angle_index(N::kMeasuredJoint[j])]);
      x_hat[i] = v;
    }
    S IKD[NX * NX], tmp[NX * NX], Pn[NX * NX];
    for (int i = 0; i < NX; ++i)
      for (int j = 0; j < NX; ++j) {
        S v = (i == j) ? S(1) : S(0);
        for (int m = 0; m < NY; ++m)
          if (angle_index(N::kMeasuredJoint[m]) == j) v -= L[i * NY + m];
        IKD[i * NX + j] = v;
      }
    mul<S, NX, NX, NX>(IKD, P, tmp);
    mul_transposed<S, NX, NX, NX>(tmp, IKD, Pn);
    for (int i = 0; i < NX; ++i)
      for (int j = 0; j < NX; ++j) {
        S v = 0;
        for (int m = 0; m < NY; ++m) v += L[i * NY + m] * N::kV[m] * L[j * NY + m];
        Pn[i * NX + j] += v;
      }
    for (int i = 0; i < NX; ++i)
      for (int j = 0; j < NX; ++j) P[i * NX + j] = S(0.5) * (Pn[i * NX + j] + Pn[j * NX + i]);
    return true;
  }

  /// Time update over dt with the input u held: x̄ from x̂, P̂ → P̄ in place.
  static void predict(const S* x_hat, S* P, S u, S dt, S* x_bar) noexcept {
    S f[NX], A[NX * NX], B[NX], Mx[NA * NA] = {}, E[NA * NA];
    M::dynamics_jacobians(x_hat, &u, typename M::Parameters{}, f, A, B);
    for (int i = 0; i < NX; ++i) {
      for (int j = 0; j < NX; ++j) Mx[i * NA + j] = A[i * NX + j] * dt;
      Mx[i * NA + NX] = B[i] * dt;
      Mx[i * NA + NX + 1] = f[i] * dt;
    }
    exponential<S, NA>(Mx, E);
    S Phi[NX * NX], G[NX], tmp[NX * NX], Pn[NX * NX];
    for (int i = 0; i < NX; ++i) {
      for (int j = 0; j < NX; ++j) Phi[i * NX + j] = E[i * NA + j];
      G[i] = E[i * NA + NX];
      x_bar[i] = x_hat[i] + E[i * NA + NX + 1];  // x̂ + Γ̂0 f(x̂, u)
    }
    mul<S, NX, NX, NX>(Phi, P, tmp);
    mul_transposed<S, NX, NX, NX>(tmp, Phi, Pn);
    for (int i = 0; i < NX; ++i)
      for (int j = 0; j < NX; ++j)
        P[i * NX + j] = S(0.5) * (Pn[i * NX + j] + Pn[j * NX + i]) + G[i] * N::kW * G[j];
  }
};

}  // namespace firmware
}  // namespace furuta

#endif  // FURUTA_FIRMWARE_EKF_HPP_
