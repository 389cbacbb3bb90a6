// A RAII wrapper of SUNDIALS CVODE (6.x) for dx/dt = f(t, x), x ∈ ℝⁿ, with a dense direct
// linear solver for the Newton iteration and an optional analytic Jacobian.
//
// Use for plant simulation with a zero-order-hold input: set the input captured by `rhs`,
// call reset(t_k, x_k) (CVodeReInit — the right-hand side changed discontinuously, so the
// integration history must be discarded), then advance_to(t_k + T, x). Without a reset the
// integrator continues from its internal state; CVODE may step beyond the requested time and
// interpolate back, so `rhs` must be defined slightly past it (it is, for a held input).
//
// Errors: a negative CVODE return flag throws std::runtime_error naming the CVODE function,
// the flag's name and CVODE's message. An exception thrown by `rhs` or `jac` is caught
// inside the C callback, CVODE is stopped and the exception is rethrown from advance_to.
// A non-finite derivative from `rhs` is reported to CVODE as a recoverable failure (it retries
// with a smaller step, and throws if that keeps failing).
#pragma once

#include <functional>
#include <memory>

namespace furuta {

enum class CvodeMethod { BDF, Adams };

struct CvodeOptions {
  double rtol = 1e-8;                     ///< relative tolerance
  double atol = 1e-10;                    ///< absolute tolerance (scalar, all components)
  CvodeMethod method = CvodeMethod::BDF;  ///< BDF (stiff) or Adams–Moulton; both use Newton
  long max_num_steps = 100000;            ///< internal steps allowed per advance_to call
  double max_step = 0.0;                  ///< largest internal step, 0 = no limit
};

/// Counters accumulated since construction (over all resets).
struct CvodeStats {
  long steps = 0;      ///< internal time steps
  long rhs_evals = 0;  ///< calls of rhs, including those for a difference-quotient Jacobian
  long jac_evals = 0;  ///< Jacobian evaluations (analytic calls, or difference quotients)
};

class CvodeIntegrator {
 public:
  using Method = CvodeMethod;
  using Options = CvodeOptions;
  using Stats = CvodeStats;

  /// rhs(t, x, xdot): writes f(t, x) into xdot (n entries).
  using Rhs = std::function<void(double t, const double* x, double* xdot)>;
  /// jac(t, x, J): writes ∂f/∂x, n×n column-major (J[i + n j] = ∂f_i/∂x_j).
  using Jacobian = std::function<void(double t, const double* x, double* J)>;

  /// Creates the CVODE objects for n states. The initial state is t = 0, x = 0 until reset()
  /// is called. An empty `jac` selects CVODE's internal difference-quotient Jacobian.
  /// Throws std::invalid_argument for n < 1, an empty rhs or non-positive tolerances.
  CvodeIntegrator(int n, Rhs rhs, Jacobian jac = {}, const Options& options = Options());
  CvodeIntegrator(int n, Rhs rhs, const Options& options)
      : CvodeIntegrator(n, std::move(rhs), Jacobian{}, options) {}
  ~CvodeIntegrator();
  CvodeIntegrator(CvodeIntegrator&&) noexcept;
  CvodeIntegrator& operator=(CvodeIntegrator&&) noexcept;
  CvodeIntegrator(const CvodeIntegrator&) = delete;
  CvodeIntegrator& operator=(const CvodeIntegrator&) = delete;

  /// Restarts the integration at (t0, x0) (n entries), discarding the step history.
  void reset(double t0, const double* x0);
  /// Integrates to time t (CV_NORMAL: interpolated at exactly t) and writes x(t) to x_out.
  void advance_to(double t, double* x_out);
  /// The time of the last reset or advance_to.
  double time() const;
  int size() const;
  Stats stats() const;

 private:
  struct Impl;
  Impl& live() const;  // throws std::logic_error after a move
  std::unique_ptr<Impl> impl_;
};

}  // namespace furuta
