// A RAII wrapper of SUNDIALS ARKODE's explicit Runge–Kutta stepper (ERKStep, 6.x) for
// dx/dt = f(t, x), x ∈ ℝⁿ: the fast alternative to CvodeIntegrator for the plant's
// zero-order-hold samples of a non-stiff model.
//
// Why: the plant restarts its integrator at every sample (the held input jumps). CVODE's
// multistep methods then restart at order 1 from a small step and need ~10–25 steps and a
// Newton iteration per 10 ms sample; a one-step explicit method restarts for free. Here the
// embedded Cash–Karp 6-stage 5(4) pair with ARKODE's error control (same rtol/atol meaning
// as CVODE's), stopped exactly at each requested time (no interpolation), and the first step
// after a reset is the last accepted step before it (valid for a one-step method).
//
// Errors: a negative ARKODE flag throws std::runtime_error naming the function and flag; an
// exception thrown by `rhs` is rethrown from advance_to; a non-finite derivative is a
// recoverable failure (ARKODE retries with a smaller step).
#pragma once

#include <functional>
#include <memory>

namespace furuta {

struct ErkOptions {
  double rtol = 1e-8;           ///< relative tolerance
  double atol = 1e-10;          ///< absolute tolerance (scalar, all components)
  long max_num_steps = 100000;  ///< internal steps allowed per advance_to call
};

struct ErkStats {
  long steps = 0;      ///< accepted internal steps
  long rhs_evals = 0;  ///< calls of rhs
};

class ErkIntegrator {
 public:
  using Options = ErkOptions;
  using Stats = ErkStats;
  /// rhs(t, x, xdot): writes f(t, x) into xdot (n entries).
  using Rhs = std::function<void(double t, const double* x, double* xdot)>;

  /// Throws std::invalid_argument for n < 1, an empty rhs or non-positive tolerances.
  ErkIntegrator(int n, Rhs rhs, const Options& options = Options());
  ~ErkIntegrator();
  ErkIntegrator(ErkIntegrator&&) noexcept;
  ErkIntegrator& operator=(ErkIntegrator&&) noexcept;
  ErkIntegrator(const ErkIntegrator&) = delete;
  ErkIntegrator& operator=(const ErkIntegrator&) = delete;

  /// Restarts the integration at (t0, x0) (n entries).
  void reset(double t0, const double* x0);
  /// Integrates to exactly time t and writes x(t) to x_out.
  void advance_to(double t, double* x_out);
  double time() const;
  int size() const;
  Stats stats() const;

 private:
  struct Impl;
  Impl& live() const;  // throws std::logic_error after a move
  std::unique_ptr<Impl> impl_;
};

}  // namespace furuta
