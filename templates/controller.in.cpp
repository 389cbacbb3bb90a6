{{BANNER}}

#include "{{HEADER}}"

#include <cmath>

#include "{{MODEL_HEADER}}"

namespace {{NAMESPACE}} {
namespace {

namespace model = {{MODEL_NAMESPACE}};

constexpr int NX = kNumStates;
constexpr int NY = kNumSensors;
constexpr int NQ = NX / 2;
constexpr int NA = NX + 2;  // augmented matrix for the exponential: [F G f; 0 0 0]

// --- data baked in ----------------------------------------------------------------------
constexpr Scalar kK[NX] = { {{K}} };                  // LQR gain, u = −K (x − x_ref)
constexpr int kMeasuredJoint[NY] = { {{MEASURED}} };  // joint read by each encoder
constexpr Scalar kZeroAngle[NY] = { {{ZERO_ANGLES}} };  // joint angle at count 0, rad
constexpr Scalar kV[NY] = { {{V_DIAG}} };             // sensor noise variances (σ² + Δ²/12)
constexpr Scalar kW = {{W}};                          // actuator noise variance, N²·m²
constexpr Scalar kP0 = {{P0}};                        // initial variance
constexpr Scalar kUh = {{U_H}};                       // potential with the pendulum horizontal, J
constexpr Scalar kEd = {{E_D}};                       // upright energy above that, J
constexpr Scalar kPumpSign = {{PUMP_SIGN}};           // sign of κ = H21 at upright
constexpr bool kAstromLaw = {{ASTROM_LAW}};           // swing-up law: Åström–Furuta, else thesis
constexpr Scalar kSwingGain = {{SWING_GAIN}};         // rad/s² (Åström–Furuta) or N·m (thesis)
constexpr Scalar kAccelLimit = {{ACCEL_LIMIT}};       // rad/s², pumping acceleration limit
constexpr Scalar kCenterStiffness = {{CENTER_K}}, kCenterDamping = {{CENTER_D}};  // ω², 2ζω
constexpr Scalar kCatchAngle = {{CATCH_ANGLE}}, kCatchSpeed = {{CATCH_SPEED}};
constexpr Scalar kReleaseAngle = {{RELEASE_ANGLE}}, kSmoothingTime = {{SMOOTHING}};
constexpr bool kOffOnLeavingWindow = {{OFF_ON_LEAVING}};
constexpr int kDeadBand = {{DEAD_BAND}};
constexpr Scalar kMaxSpeed = {{MAX_SPEED}};
constexpr bool kHasMotor = {{HAS_MOTOR}};
constexpr Scalar kResistance = {{R}}, kKt = {{KT}}, kKe = {{KE}}, kSupply = {{SUPPLY}};
constexpr Scalar kPi = {{PI}};

// --- small fixed-size linear algebra (row-major) -----------------------------------------
template <int R, int K, int C>
void mul(const Scalar* a, const Scalar* b, Scalar* out) {  // out = a b, out ≠ a, b
  for (int i = 0; i < R; ++i)
    for (int j = 0; j < C; ++j) {
      Scalar s = 0;
      for (int k = 0; k < K; ++k) s += a[i * K + k] * b[k * C + j];
      out[i * C + j] = s;
    }
}

template <int R, int K, int C>
void mul_transposed(const Scalar* a, const Scalar* b, Scalar* out) {  // out = a bᵀ
  for (int i = 0; i < R; ++i)
    for (int j = 0; j < C; ++j) {
      Scalar s = 0;
      for (int k = 0; k < K; ++k) s += a[i * K + k] * b[j * K + k];
      out[i * C + j] = s;
    }
}

// E = e^A (NA×NA): A/2^s with ‖A/2^s‖₁ ≤ 1/2, Taylor series to the 12th power (truncation
// below 10⁻¹¹ relative, far below float's precision), then s squarings.
void exponential(const Scalar* A, Scalar* E) {
  Scalar norm = 0;
  for (int j = 0; j < NA; ++j) {
    Scalar col = 0;
    for (int i = 0; i < NA; ++i) col += std::fabs(A[i * NA + j]);
    norm = norm > col ? norm : col;
  }
  int s = 0;
  Scalar scale = 1;
  while (norm * scale > Scalar(0.5) && s < 30) scale *= Scalar(0.5), ++s;
  Scalar X[NA * NA], term[NA * NA], tmp[NA * NA];
  for (int i = 0; i < NA * NA; ++i) X[i] = A[i] * scale;
  for (int i = 0; i < NA * NA; ++i) E[i] = term[i] = (i % (NA + 1) == 0) ? Scalar(1) : Scalar(0);
  for (int k = 1; k <= 12; ++k) {
    mul<NA, NA, NA>(term, X, tmp);
    for (int i = 0; i < NA * NA; ++i) term[i] = tmp[i] / Scalar(k), E[i] += term[i];
  }
  for (int k = 0; k < s; ++k) {
    mul<NA, NA, NA>(E, E, tmp);
    for (int i = 0; i < NA * NA; ++i) E[i] = tmp[i];
  }
}

// x = S⁻¹ b for the symmetric positive definite innovation covariance S (NY×NY), by
// Cholesky; false if S is not positive definite.
template <int N>
bool cholesky_solve(const Scalar* S, const Scalar* b, Scalar* x, int ncols) {
  Scalar L[N * N] = {};
  for (int j = 0; j < N; ++j) {
    Scalar d = S[j * N + j];
    for (int k = 0; k < j; ++k) d -= L[j * N + k] * L[j * N + k];
    if (!(d > 0)) return false;
    L[j * N + j] = std::sqrt(d);
    for (int i = j + 1; i < N; ++i) {
      Scalar v = S[i * N + j];
      for (int k = 0; k < j; ++k) v -= L[i * N + k] * L[j * N + k];
      L[i * N + j] = v / L[j * N + j];
    }
  }
  for (int c = 0; c < ncols; ++c) {  // columns of b (N×ncols)
    Scalar y[N];
    for (int i = 0; i < N; ++i) {
      Scalar v = b[i * ncols + c];
      for (int k = 0; k < i; ++k) v -= L[i * N + k] * y[k];
      y[i] = v / L[i * N + i];
    }
    for (int i = N - 1; i >= 0; --i) {
      Scalar v = y[i];
      for (int k = i + 1; k < N; ++k) v -= L[k * N + i] * x[k * ncols + c];
      x[i * ncols + c] = v / L[i * N + i];
    }
  }
  return true;
}

Scalar wrap(Scalar a) {  // to (−π, π]
  a = std::fmod(a + kPi, 2 * kPi);
  if (a <= 0) a += 2 * kPi;
  return a - kPi;
}

Scalar clamp(Scalar v, Scalar limit) { return v > limit ? limit : v < -limit ? -limit : v; }

bool finite_state(const Scalar* x) {
  for (int i = 0; i < NX; ++i)
    if (!std::isfinite(x[i])) return false;
  for (int k = 0; k < NQ; ++k)
    if (std::fabs(x[2 * k + 1]) > kMaxSpeed) return false;
  return true;
}

void restart_filter(Controller& c, const Scalar* y) {
  for (int i = 0; i < NX; ++i) c.x_bar[i] = 0;
  c.x_bar[2] = kPi;  // hanging (further links relative to it: 0), unless measured below
  for (int j = 0; j < NY; ++j) c.x_bar[2 * kMeasuredJoint[j]] = y[j];
  for (int i = 0; i < NX * NX; ++i) c.P[i] = (i % (NX + 1) == 0) ? kP0 : Scalar(0);
}

// Measurement update (Joseph form): L = P̄ Dᵀ S⁻¹, S = D P̄ Dᵀ + V, x̂ = x̄ + L (y − D x̄),
// P̂ = (I − L D) P̄ (I − L D)ᵀ + L V Lᵀ. D selects the measured angles.
bool correct(Controller& c, const Scalar* y) {
  Scalar PDt[NX * NY], S[NY * NY], L[NX * NY], Lt[NY * NX];
  for (int i = 0; i < NX; ++i)
    for (int j = 0; j < NY; ++j) PDt[i * NY + j] = c.P[i * NX + 2 * kMeasuredJoint[j]];
  for (int i = 0; i < NY; ++i)
    for (int j = 0; j < NY; ++j) S[i * NY + j] = PDt[2 * kMeasuredJoint[i] * NY + j] + (i == j ? kV[i] : Scalar(0));
  // Lᵀ = S⁻¹ (P̄ Dᵀ)ᵀ
  Scalar DP[NY * NX];
  for (int i = 0; i < NY; ++i)
    for (int j = 0; j < NX; ++j) DP[i * NX + j] = PDt[j * NY + i];
  if (!cholesky_solve<NY>(S, DP, Lt, NX)) return false;
  for (int i = 0; i < NX; ++i)
    for (int j = 0; j < NY; ++j) L[i * NY + j] = Lt[j * NX + i];
  for (int i = 0; i < NX; ++i) {
    Scalar v = c.x_bar[i];
    for (int j = 0; j < NY; ++j) v += L[i * NY + j] * (y[j] - c.x_bar[2 * kMeasuredJoint[j]]);
    c.x_hat[i] = v;
  }
  Scalar IKD[NX * NX], tmp[NX * NX], Pn[NX * NX];
  for (int i = 0; i < NX; ++i)
    for (int j = 0; j < NX; ++j) {
      Scalar v = (i == j) ? Scalar(1) : Scalar(0);
      for (int m = 0; m < NY; ++m)
        if (2 * kMeasuredJoint[m] == j) v -= L[i * NY + m];
      IKD[i * NX + j] = v;
    }
  mul<NX, NX, NX>(IKD, c.P, tmp);
  mul_transposed<NX, NX, NX>(tmp, IKD, Pn);
  for (int i = 0; i < NX; ++i)
    for (int j = 0; j < NX; ++j) {
      Scalar v = 0;
      for (int m = 0; m < NY; ++m) v += L[i * NY + m] * kV[m] * L[j * NY + m];
      Pn[i * NX + j] += v;
    }
  for (int i = 0; i < NX; ++i)
    for (int j = 0; j < NX; ++j) c.P[i * NX + j] = Scalar(0.5) * (Pn[i * NX + j] + Pn[j * NX + i]);
  return true;
}

// Time update over dt with the command u (thesis §2.1.2, Van Loan's augmented exponential).
void predict(Controller& c, Scalar u, Scalar dt) {
  Scalar f[NX], A[NX * NX], B[NX], M[NA * NA] = {}, E[NA * NA];
  model::dynamics_jacobians(c.x_hat, &u, model::Parameters{}, f, A, B);
  for (int i = 0; i < NX; ++i) {
    for (int j = 0; j < NX; ++j) M[i * NA + j] = A[i * NX + j] * dt;
    M[i * NA + NX] = B[i] * dt;
    M[i * NA + NX + 1] = f[i] * dt;
  }
  exponential(M, E);
  Scalar Phi[NX * NX], G[NX], tmp[NX * NX], Pn[NX * NX];
  for (int i = 0; i < NX; ++i) {
    for (int j = 0; j < NX; ++j) Phi[i * NX + j] = E[i * NA + j];
    G[i] = E[i * NA + NX];
    c.x_bar[i] = c.x_hat[i] + E[i * NA + NX + 1];  // x̂ + Γ̂0 f(x̂, u)
  }
  mul<NX, NX, NX>(Phi, c.P, tmp);
  // P̂ is in c.P after correct(); P̄ = Φ P̂ Φᵀ + Γ W Γᵀ
  mul_transposed<NX, NX, NX>(tmp, Phi, Pn);
  for (int i = 0; i < NX; ++i)
    for (int j = 0; j < NX; ++j) c.P[i * NX + j] = Scalar(0.5) * (Pn[i * NX + j] + Pn[j * NX + i]) + G[i] * kW * G[j];
}

// E = T + U − U_h: the total energy (thesis law) or the pendulum's energy with the arm at
// rest (Åström–Furuta law: the arm's kinetic energy does not lift the pendulum).
Scalar energy(const Scalar* x) {
  Scalar q[NQ], qd[NQ];
  for (int k = 0; k < NQ; ++k) q[k] = x[2 * k], qd[k] = x[2 * k + 1];
  if (kAstromLaw) qd[0] = 0;
  return model::total_energy(q, qd, model::Parameters{}) - kUh;
}

// Swing-up command (N·m) on the estimate x. The pumping sign sgn(κ cos θ2 θ̇2) makes the
// arm's acceleration feed energy into the pendulum (dE_p/dt = −H21 θ̇2 θ̈1, H21 = κ cos θ2).
Scalar swing_up(const Scalar* x) {
  const Scalar s = kPumpSign * std::cos(x[2]) * x[3];
  const Scalar pump = (energy(x) - kEd) / kEd * (s >= 0 ? Scalar(1) : Scalar(-1));
  if (kAstromLaw) {
    // Arm acceleration: saturated pumping, plus a spring-damper that keeps the arm near 0.
    const Scalar a = clamp(kSwingGain * pump, kAccelLimit) - kCenterStiffness * x[0] -
                     kCenterDamping * x[1];
    // The torque that gives it: θ̈1 is affine in τ, θ̈1 = f1(x, 0) + (f1(x, 1) − f1(x, 0)) τ.
    const Scalar zero = 0, one = 1;
    Scalar f0[NX], f1[NX];
    model::dynamics(x, &zero, model::Parameters{}, f0);
    model::dynamics(x, &one, model::Parameters{}, f1);
    return (a - f0[1]) / (f1[1] - f0[1]);
  }
  Scalar u = kSwingGain * pump;                                       // thesis: U1
  if (std::fabs(x[0]) > kPi / 2) u -= 2 * kTorqueLimit * x[0] / kPi;  // end of travel
  return u;
}

Scalar lqr(const Controller& c) {
  Scalar u = 0;
  for (int i = 0; i < NX; ++i) {
    Scalar e = c.x_hat[i] - c.x_ref[i];
    if (i % 2 == 0 && i > 0) e = wrap(e);
    u -= kK[i] * e;
  }
  return u;
}

Command make_command(Scalar u, const Controller& c, std::uint8_t faults) {
  if (!std::isfinite(u)) u = 0;
  u = clamp(u, kTorqueLimit);
  Command cmd{u, 0, Scalar(2.5), c.mode, faults};
  const bool driven = c.mode != Mode::kOff && c.mode != Mode::kFault;
  if (kHasMotor && driven) {
    const Scalar speed = std::isfinite(c.x_hat[1]) ? c.x_hat[1] : Scalar(0);
    cmd.voltage = clamp(kResistance * u / kKt + kKe * speed, kSupply);
    cmd.amplifier = Scalar(2.5) + Scalar(2.5) * cmd.voltage / kSupply;
  }
  return cmd;
}

}  // namespace

void reset(Controller& c) noexcept {
  for (int j = 0; j < NY; ++j) c.last_counts[j] = 0;
  Scalar y[NY];
  for (int j = 0; j < NY; ++j) y[j] = kZeroAngle[j];
  restart_filter(c, y);
  for (int i = 0; i < NX; ++i) c.x_hat[i] = c.x_bar[i], c.x_ref[i] = 0;
  c.mode_time = 0;
  c.mode = Mode::kSwingUp;
  c.latched = kNoFault;
  c.started = true;
}

Command step(Controller& c, const std::int32_t counts[kNumSensors], Scalar dt,
             bool operator_stop) noexcept {
  std::uint8_t faults = c.latched;
  if (!c.started) reset(c);
  if (!(dt > 0 && dt <= 10 * kSamplePeriod)) dt = kSamplePeriod, faults |= kBadPeriod;
  // 1. Counts → angles, with the dead band and a guard against impossible jumps.
  Scalar y[NY];
  for (int j = 0; j < NY; ++j) {
    std::int32_t raw = counts[j];
    const long jump = static_cast<long>(raw) - static_cast<long>(c.last_counts[j]);
    if (jump > kCountsPerRev[j] / 4 || -jump > kCountsPerRev[j] / 4) raw = c.last_counts[j], faults |= kBadInput;
    const bool still = raw == c.last_counts[j];
    c.last_counts[j] = raw;
    const std::int32_t n = (still && raw < kDeadBand && -raw < kDeadBand) ? 0 : raw;
    y[j] = Scalar(n) * (2 * kPi / Scalar(kCountsPerRev[j])) + kZeroAngle[j];
  }
  // 2. Correction.
  if (!correct(c, y) || !finite_state(c.x_hat)) {
    restart_filter(c, y);
    for (int i = 0; i < NX; ++i) c.x_hat[i] = c.x_bar[i];
    faults |= kBadEstimate;
    predict(c, 0, dt);
    return make_command(0, c, faults);
  }
  // 3. Supervisor.
  if (operator_stop) c.latched |= kOperatorStop;
  Scalar u = 0;
  const Scalar th2 = wrap(c.x_hat[2]);
  const bool slow = std::fabs(c.x_hat[1]) < kCatchSpeed && std::fabs(c.x_hat[3]) < kCatchSpeed;
  c.mode_time += dt;
  if (c.latched & kOperatorStop) {
    c.mode = Mode::kOff;
  } else if (c.mode == Mode::kFault) {
    // latched off by the window
  } else if (c.mode == Mode::kSwingUp) {
    if (std::fabs(th2) < kCatchAngle && slow) {
      c.mode = kSmoothingTime > 0 ? Mode::kCatch : Mode::kBalance;
      c.mode_time = 0;
      for (int i = 0; i < NX; ++i) c.x_ref[i] = 0;
      c.x_ref[0] = c.x_hat[0];  // balance about the arm angle of the catch
    }
  } else if (std::fabs(th2) > kReleaseAngle) {
    c.mode = kOffOnLeavingWindow ? Mode::kFault : Mode::kSwingUp;
    if (kOffOnLeavingWindow) c.latched |= kLeftWindow;
    faults |= kLeftWindow;
    c.mode_time = 0;
  } else if (c.mode == Mode::kCatch && c.mode_time >= kSmoothingTime) {
    c.mode = Mode::kBalance;
  }
  switch (c.mode) {
    case Mode::kSwingUp: u = swing_up(c.x_hat); break;
    case Mode::kCatch: {
      const Scalar a = c.mode_time / kSmoothingTime;
      u = (1 - a) * clamp(swing_up(c.x_hat), kTorqueLimit) + a * lqr(c);
      break;
    }
    case Mode::kBalance: u = lqr(c); break;
    case Mode::kOff:
    case Mode::kFault: u = 0; break;
  }
  const Command cmd = make_command(u, c, faults | c.latched);
  // 4. Prediction with the command applied.
  predict(c, cmd.torque, dt);
  return cmd;
}

}  // namespace {{NAMESPACE}}
