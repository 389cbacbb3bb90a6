#include "furuta/runtime/numerics/erk_integrator.hpp"

#include <arkode/arkode_erkstep.h>
#include <nvector/nvector_serial.h>
#include <sundials/sundials_context.h>

#include <cmath>
#include <cstdlib>
#include <exception>
#include <stdexcept>
#include <string>
#include <utility>

#include "detail/sundials_detail.hpp"

namespace furuta {

struct ErkIntegrator::Impl {
  int n = 0;
  Rhs rhs;
  SUNContext ctx = nullptr;
  N_Vector y = nullptr;
  void* mem = nullptr;
  double t = 0.0;
  Stats base;                // counters of the segments before the last reset
  std::exception_ptr error;  // exception thrown by the user callback
  std::string message;       // last ARKODE error message

  ~Impl() {
    if (mem) ERKStepFree(&mem);
    if (y) N_VDestroy(y);
    if (ctx) SUNContext_Free(&ctx);
  }

  void check(int flag, const char* fn) {
    detail::check_flag(flag, "ErkIntegrator", fn, ERKStepGetReturnFlagName, error, message);
  }

  Stats current() const {
    long nst = 0, nfe = 0;
    ERKStepGetNumSteps(mem, &nst);
    ERKStepGetNumRhsEvals(mem, &nfe);
    return Stats{nst, nfe};
  }

  static int rhs_cb(realtype t, N_Vector y, N_Vector ydot, void* data) {
    auto* self = static_cast<Impl*>(data);
    return detail::call_rhs(self->rhs, self->error, self->n, t, y, ydot);
  }

  static void err_cb(int, const char* module, const char* function, char* msg, void* data) {
    static_cast<Impl*>(data)->message = detail::error_text(module, function, msg);
  }

  void configure(const Options& o) {
    check(ERKStepSetErrHandlerFn(mem, &Impl::err_cb, this), "ERKStepSetErrHandlerFn");
    check(ERKStepSetUserData(mem, this), "ERKStepSetUserData");
    check(ERKStepSStolerances(mem, o.rtol, o.atol), "ERKStepSStolerances");
    check(ERKStepSetMaxNumSteps(mem, o.max_num_steps), "ERKStepSetMaxNumSteps");
    check(ERKStepSetTableNum(mem, ARKODE_CASH_KARP_6_4_5), "ERKStepSetTableNum");
  }
};

ErkIntegrator::ErkIntegrator(int n, Rhs rhs, const Options& options) : impl_(std::make_unique<Impl>()) {
  if (n < 1) throw std::invalid_argument("ErkIntegrator: n must be at least 1");
  if (!rhs) throw std::invalid_argument("ErkIntegrator: empty right-hand side");
  if (!(options.rtol > 0.0) || !(options.atol > 0.0))
    throw std::invalid_argument("ErkIntegrator: tolerances must be positive");
  Impl& m = *impl_;
  m.n = n;
  m.rhs = std::move(rhs);
  m.check(SUNContext_Create(nullptr, &m.ctx), "SUNContext_Create");
  m.y = N_VNew_Serial(static_cast<sunindextype>(n), m.ctx);
  if (!m.y) throw std::runtime_error("ErkIntegrator: N_VNew_Serial failed");
  N_VConst(0.0, m.y);
  m.mem = ERKStepCreate(&Impl::rhs_cb, 0.0, m.y, m.ctx);
  if (!m.mem) throw std::runtime_error("ErkIntegrator: ERKStepCreate failed");
  m.configure(options);
}

ErkIntegrator::~ErkIntegrator() = default;
ErkIntegrator::ErkIntegrator(ErkIntegrator&&) noexcept = default;
ErkIntegrator& ErkIntegrator::operator=(ErkIntegrator&&) noexcept = default;

ErkIntegrator::Impl& ErkIntegrator::live() const {
  if (!impl_) throw std::logic_error("ErkIntegrator: used after being moved from");
  return *impl_;
}

void ErkIntegrator::reset(double t0, const double* x0) {
  Impl& m = live();
  const Stats s = m.current();
  realtype h_last = 0;
  if (s.steps > 0) ERKStepGetLastStep(m.mem, &h_last);
  double* y = N_VGetArrayPointer(m.y);
  for (int i = 0; i < m.n; ++i) y[i] = x0[i];
  m.check(ERKStepReInit(m.mem, &Impl::rhs_cb, t0, m.y), "ERKStepReInit");
  // A one-step method has no history: the last accepted step is a good first guess.
  if (h_last > 0) m.check(ERKStepSetInitStep(m.mem, h_last), "ERKStepSetInitStep");
  m.base.steps += s.steps;
  m.base.rhs_evals += s.rhs_evals;
  m.t = t0;
}

void ErkIntegrator::advance_to(double t, double* x_out) {
  Impl& m = live();
  double* y = N_VGetArrayPointer(m.y);
  if (t != m.t) {
    m.check(ERKStepSetStopTime(m.mem, t), "ERKStepSetStopTime");
    realtype tret = m.t;
    m.check(ERKStepEvolve(m.mem, t, m.y, &tret, ARK_NORMAL), "ERKStepEvolve");
    m.t = t;
  }
  for (int i = 0; i < m.n; ++i) x_out[i] = y[i];
}

double ErkIntegrator::time() const { return live().t; }
int ErkIntegrator::size() const { return live().n; }

ErkIntegrator::Stats ErkIntegrator::stats() const {
  const Impl& m = live();
  const Stats s = m.current();
  return Stats{m.base.steps + s.steps, m.base.rhs_evals + s.rhs_evals};
}

}  // namespace furuta
