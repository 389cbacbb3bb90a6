#include "furuta/runtime/numerics/integrator.hpp"

#include <cvode/cvode.h>
#include <nvector/nvector_serial.h>
#include <sundials/sundials_context.h>
#include <sunlinsol/sunlinsol_dense.h>
#include <sunmatrix/sunmatrix_dense.h>

#include <cmath>
#include <cstdlib>
#include <exception>
#include <stdexcept>
#include <string>
#include <utility>

#include "detail/sundials_detail.hpp"

namespace furuta {

struct CvodeIntegrator::Impl {
  int n = 0;
  Rhs rhs;
  Jacobian jac;
  SUNContext ctx = nullptr;
  N_Vector y = nullptr;
  SUNMatrix A = nullptr;
  SUNLinearSolver LS = nullptr;
  void* mem = nullptr;
  double t = 0.0;
  Stats base;                     // counters of the segments before the last reset
  std::exception_ptr error;       // exception thrown by a user callback
  std::string message;            // last CVODE error message

  ~Impl() {
    if (mem) CVodeFree(&mem);
    if (LS) SUNLinSolFree(LS);
    if (A) SUNMatDestroy(A);
    if (y) N_VDestroy(y);
    if (ctx) SUNContext_Free(&ctx);
  }

  // Throws for a negative CVODE flag (or a rethrown callback exception).
  void check(int flag, const char* fn) {
    detail::check_flag(flag, "CvodeIntegrator", fn, CVodeGetReturnFlagName, error, message);
  }

  Stats current() const {
    long nst = 0, nfe = 0, nfels = 0, nje = 0;
    CVodeGetNumSteps(mem, &nst);
    CVodeGetNumRhsEvals(mem, &nfe);
    CVodeGetNumLinRhsEvals(mem, &nfels);
    CVodeGetNumJacEvals(mem, &nje);
    return Stats{nst, nfe + nfels, nje};
  }

  static int rhs_cb(realtype t, N_Vector y, N_Vector ydot, void* data) {
    auto* self = static_cast<Impl*>(data);
    return detail::call_rhs(self->rhs, self->error, self->n, t, y, ydot);
  }

  static int jac_cb(realtype t, N_Vector y, N_Vector /*fy*/, SUNMatrix J, void* data,
                    N_Vector, N_Vector, N_Vector) {
    auto* self = static_cast<Impl*>(data);
    try {
      self->jac(t, N_VGetArrayPointer(y), SUNDenseMatrix_Data(J));  // column-major, ld = n
    } catch (...) {
      self->error = std::current_exception();
      return -1;
    }
    return 0;
  }

  static void err_cb(int /*code*/, const char* module, const char* function, char* msg,
                     void* data) {
    static_cast<Impl*>(data)->message = detail::error_text(module, function, msg);
  }
};

CvodeIntegrator::CvodeIntegrator(int n, Rhs rhs, Jacobian jac, const Options& options)
    : impl_(std::make_unique<Impl>()) {
  if (n < 1) throw std::invalid_argument("CvodeIntegrator: n must be at least 1");
  if (!rhs) throw std::invalid_argument("CvodeIntegrator: empty right-hand side");
  if (!(options.rtol > 0.0) || !(options.atol > 0.0))
    throw std::invalid_argument("CvodeIntegrator: tolerances must be positive");
  if (options.max_step < 0.0) throw std::invalid_argument("CvodeIntegrator: max_step < 0");
  Impl& m = *impl_;
  m.n = n;
  m.rhs = std::move(rhs);
  m.jac = std::move(jac);
  m.check(SUNContext_Create(nullptr, &m.ctx), "SUNContext_Create");
  m.y = N_VNew_Serial(static_cast<sunindextype>(n), m.ctx);
  if (!m.y) throw std::runtime_error("CvodeIntegrator: N_VNew_Serial failed");
  N_VConst(0.0, m.y);
  m.mem = CVodeCreate(options.method == Method::BDF ? CV_BDF : CV_ADAMS, m.ctx);
  if (!m.mem) throw std::runtime_error("CvodeIntegrator: CVodeCreate failed");
  m.check(CVodeSetErrHandlerFn(m.mem, &Impl::err_cb, &m), "CVodeSetErrHandlerFn");
  m.check(CVodeInit(m.mem, &Impl::rhs_cb, 0.0, m.y), "CVodeInit");
  m.check(CVodeSetUserData(m.mem, &m), "CVodeSetUserData");
  m.check(CVodeSStolerances(m.mem, options.rtol, options.atol), "CVodeSStolerances");
  m.check(CVodeSetMaxNumSteps(m.mem, options.max_num_steps), "CVodeSetMaxNumSteps");
  if (options.max_step > 0.0)
    m.check(CVodeSetMaxStep(m.mem, options.max_step), "CVodeSetMaxStep");
  const auto ni = static_cast<sunindextype>(n);
  m.A = SUNDenseMatrix(ni, ni, m.ctx);
  if (!m.A) throw std::runtime_error("CvodeIntegrator: SUNDenseMatrix failed");
  m.LS = SUNLinSol_Dense(m.y, m.A, m.ctx);
  if (!m.LS) throw std::runtime_error("CvodeIntegrator: SUNLinSol_Dense failed");
  m.check(CVodeSetLinearSolver(m.mem, m.LS, m.A), "CVodeSetLinearSolver");
  if (m.jac) m.check(CVodeSetJacFn(m.mem, &Impl::jac_cb), "CVodeSetJacFn");
}

CvodeIntegrator::~CvodeIntegrator() = default;
CvodeIntegrator::CvodeIntegrator(CvodeIntegrator&&) noexcept = default;
CvodeIntegrator& CvodeIntegrator::operator=(CvodeIntegrator&&) noexcept = default;

CvodeIntegrator::Impl& CvodeIntegrator::live() const {
  if (!impl_) throw std::logic_error("CvodeIntegrator: used after being moved from");
  return *impl_;
}

void CvodeIntegrator::reset(double t0, const double* x0) {
  Impl& m = live();
  const Stats s = m.current();
  double* y = N_VGetArrayPointer(m.y);
  for (int i = 0; i < m.n; ++i) y[i] = x0[i];
  m.check(CVodeReInit(m.mem, t0, m.y), "CVodeReInit");
  m.base.steps += s.steps;
  m.base.rhs_evals += s.rhs_evals;
  m.base.jac_evals += s.jac_evals;
  m.t = t0;
}

void CvodeIntegrator::advance_to(double t, double* x_out) {
  Impl& m = live();
  double* y = N_VGetArrayPointer(m.y);
  if (t != m.t) {
    realtype tret = m.t;
    m.check(CVode(m.mem, t, m.y, &tret, CV_NORMAL), "CVode");
    m.t = t;
  }
  for (int i = 0; i < m.n; ++i) x_out[i] = y[i];
}

double CvodeIntegrator::time() const { return live().t; }

int CvodeIntegrator::size() const { return live().n; }

CvodeIntegrator::Stats CvodeIntegrator::stats() const {
  const Impl& m = live();
  const Stats s = m.current();
  return Stats{m.base.steps + s.steps, m.base.rhs_evals + s.rhs_evals,
               m.base.jac_evals + s.jac_evals};
}

}  // namespace furuta
