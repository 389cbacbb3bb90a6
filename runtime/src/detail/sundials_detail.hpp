// What the SUNDIALS wrappers (integrator.cpp: CVODE, erk_integrator.cpp: ARKODE) share:
// calling the user's right-hand side from the C callback, and turning a failed call into an
// exception. Private to the runtime.
#pragma once

#include <nvector/nvector_serial.h>

#include <cmath>
#include <cstdlib>
#include <exception>
#include <functional>
#include <stdexcept>
#include <string>
#include <utility>

namespace furuta::detail {

using SundialsRhs = std::function<void(double t, const double* x, double* xdot)>;

/// Calls rhs(t, y, ydot) for a SUNDIALS callback: 0 on success, 1 (recoverable: the solver
/// retries with a smaller step) for a non-finite derivative, −1 (unrecoverable) when rhs
/// throws, the exception kept in `error` for the wrapper to rethrow.
inline int call_rhs(const SundialsRhs& rhs, std::exception_ptr& error, int n, double t, N_Vector y,
                    N_Vector ydot) {
  try {
    rhs(t, N_VGetArrayPointer(y), N_VGetArrayPointer(ydot));
  } catch (...) {
    error = std::current_exception();
    return -1;
  }
  for (int i = 0; i < n; ++i)
    if (!std::isfinite(N_VGetArrayPointer(ydot)[i])) return 1;
  return 0;
}

/// After a SUNDIALS call: rethrows a callback's exception, else throws std::runtime_error
/// "<who>: <fn> failed with flag F (<name>): <message>" for a negative flag. `flag_name` is
/// the solver's GetReturnFlagName (a malloc'ed string, freed here); the message is consumed.
template <class FlagName>
void check_flag(int flag, const char* who, const char* fn, FlagName flag_name,
                std::exception_ptr& error, std::string& message) {
  if (error) std::rethrow_exception(std::exchange(error, nullptr));
  if (flag >= 0) return;
  std::string what = std::string(who) + ": " + fn + " failed with flag " + std::to_string(flag);
  if (char* name = flag_name(flag)) {
    what += std::string(" (") + name + ")";
    std::free(name);
  }
  if (!message.empty()) what += ": " + std::exchange(message, std::string());
  throw std::runtime_error(what);
}

/// The text of a SUNDIALS error handler's report.
inline std::string error_text(const char* module, const char* function, const char* msg) {
  return std::string(module ? module : "") + "::" + (function ? function : "") + ": " + (msg ? msg : "");
}

}  // namespace furuta::detail
