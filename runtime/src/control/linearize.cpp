// linearize, equilibrium_residual, equilibrium: operating points and the Jacobians there.
#include "furuta/runtime/control/linearize.hpp"

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <stdexcept>
#include <vector>

#include "detail/checks.hpp"

namespace furuta {
namespace {

constexpr double kPi = 3.14159265358979323846;

void check_point(const char* who, const DynamicsModel& model, const ConstVectorRef& x,
                 const ConstVectorRef& u) {
  if (x.size() != model.num_states())
    throw std::invalid_argument(std::string(who) + ": wrong argument size for x: expected " +
                                std::to_string(model.num_states()) + ", got " +
                                std::to_string(x.size()));
  if (u.size() != model.num_inputs())
    throw std::invalid_argument(std::string(who) + ": wrong argument size for u: expected " +
                                std::to_string(model.num_inputs()) + ", got " +
                                std::to_string(u.size()));
}

// Splits "a, b,c" at commas, trimming spaces and tabs around each item.
std::vector<std::string> split_list(const std::string& s) {
  std::vector<std::string> items;
  std::string::size_type start = 0;
  while (true) {
    const std::string::size_type comma = s.find(',', start);
    std::string item = s.substr(start, comma == std::string::npos ? comma : comma - start);
    const auto first = item.find_first_not_of(" \t");
    const auto last = item.find_last_not_of(" \t");
    items.push_back(first == std::string::npos ? "" : item.substr(first, last - first + 1));
    if (comma == std::string::npos) return items;
    start = comma + 1;
  }
}

}  // namespace

double equilibrium_residual(const DynamicsModel& model, const ConstVectorRef& x,
                            const ConstVectorRef& u) {
  check_point("equilibrium_residual", model, x, u);
  // ‖f(x, u)‖∞.
  return model.f(x, u).cwiseAbs().maxCoeff();
}

Linearization linearize(const DynamicsModel& model, const ConstVectorRef& x,
                        const ConstVectorRef& u, const LinearizeOptions& options) {
  check_point("linearize", model, x, u);
  if (options.require_equilibrium) {
    const double r = equilibrium_residual(model, x, u);
    if (!(r <= options.equilibrium_tolerance))
      throw std::invalid_argument("linearize: (x, u) of " + model.name() +
                                  " is not an equilibrium: ‖f‖∞ = " + detail::num(r) + " > " +
                                  detail::num(options.equilibrium_tolerance));
  }
  Linearization lin;
  lin.x = x;
  lin.u = u;
  // F = ∂f/∂x, G = ∂f/∂u at (x̄, ū), analytic.
  model.jacobians(x, u, lin.F, lin.G);
  return lin;
}

Eigen::VectorXd equilibrium(const DynamicsModel& model, const std::string& which) {
  const int nq = model.num_joints();
  Eigen::VectorXd q = Eigen::VectorXd::Zero(nq);
  if (which == "upright") {
    // q = 0.
  } else if (which == "downward") {
    if (nq < 2)
      throw std::invalid_argument("equilibrium: \"downward\" needs a pendulum link, but " +
                                  model.name() + " has " + std::to_string(nq) + " joint(s)");
    // First link hanging (π); the others relative to it, so 0 keeps them hanging too.
    q[1] = kPi;
  } else {
    const std::vector<std::string> items = split_list(which);
    if (static_cast<int>(items.size()) != nq)
      throw std::invalid_argument(
          "equilibrium: expected \"upright\", \"downward\" or " + std::to_string(nq) +
          " comma-separated joint angles in rad for " + model.name() + ", got \"" + which +
          "\" (" + std::to_string(items.size()) + " item(s))");
    for (int k = 0; k < nq; ++k) {
      const std::string& item = items[static_cast<std::size_t>(k)];
      char* end = nullptr;
      errno = 0;
      const double v = std::strtod(item.c_str(), &end);
      if (item.empty() || end != item.c_str() + item.size() || errno == ERANGE ||
          !std::isfinite(v))
        throw std::invalid_argument("equilibrium: joint angle " + std::to_string(k + 1) +
                                    " of \"" + which + "\" is not a finite number: \"" + item +
                                    "\"");
      q[k] = v;
    }
  }
  // x = [q0, 0, q1, 0, …].
  Eigen::VectorXd x = Eigen::VectorXd::Zero(2 * nq);
  for (int k = 0; k < nq; ++k) x[2 * k] = q[k];
  return x;
}

}  // namespace furuta
