// furuta lqr SPEC --dt T --q-diag w1,…,w2n --r R [--at …] [--continuous] [--json]
#include <algorithm>
#include <cmath>
#include <iostream>
#include <sstream>

#include "cli_json.hpp"
#include "cli_model.hpp"
#include "furuta/runtime/control/c2d.hpp"
#include "furuta/runtime/control/controllability.hpp"
#include "furuta/runtime/control/linearize.hpp"
#include "furuta/runtime/control/lqr.hpp"

namespace furuta::cli {
namespace {

struct Options {
  SpecOptions spec;
  std::string at = "upright";
  double dt = 0.01;
  std::string q_diag, r = "1";
  bool continuous = false;
  bool json = false;
};

int run(const Options& o) {
  const LoadedModel m = load_model(o.spec);
  const DynamicsModel& model = *m.model;
  const int nx = model.num_states(), nu = model.num_inputs();
  const Eigen::VectorXd x = operating_point(model, o.at);
  const Linearization lin = linearize(model, x, Eigen::VectorXd::Zero(nu));
  const std::vector<double> q = parse_list(o.q_diag, "--q-diag", nx);
  const std::vector<double> r = parse_list(o.r, "--r", nu);
  // Weights the Riccati solvers can use: Q ≥ 0; R > 0, within 12 decades of the largest weight
  // (a smaller R makes the problem numerically singular).
  const auto g = [](double v) {
    std::ostringstream os;
    os << v;
    return os.str();
  };
  double largest = 0;
  for (double w : q) largest = std::max(largest, std::fabs(w));
  for (double w : r) largest = std::max(largest, std::fabs(w));
  for (double w : q)
    if (w < 0) throw UsageError("--q-diag: expected weights >= 0, found " + g(w));
  for (double w : r)
    if (!(w >= 1e-12 * largest) || w <= 0)
      throw UsageError("--r: expected input weights (the diagonal of R) > 0 and at least 1e-12 times the largest weight (" +
                       g(largest) + "), found " + g(w));
  Eigen::MatrixXd Q = Eigen::MatrixXd::Zero(nx, nx), R = Eigen::MatrixXd::Zero(nu, nu);
  for (int i = 0; i < nx; ++i) Q(i, i) = q[i];
  for (int i = 0; i < nu; ++i) R(i, i) = r[i];
  LqrResult res;
  std::vector<PbhMode> pbh;
  try {
    if (o.continuous) {
      res = lqr(lin.F, lin.G, Q, R);
      pbh = pbh_controllability_in_best_units(lin.F, lin.G);
    } else {
      const Discretization d = c2d(lin.F, lin.G, o.dt);
      res = dlqr(d.Phi, d.Gamma, Q, R);
      pbh = pbh_controllability_in_best_units(d.Phi, d.Gamma);
    }
  } catch (const std::invalid_argument& e) {
    throw UsageError(e.what());
  }
  double min_margin = 1, min_scaled = 1;
  for (const PbhMode& p : pbh) min_margin = std::min(min_margin, p.margin), min_scaled = std::min(min_scaled, p.scaled_margin);
  const std::string warning =
      min_scaled < kNearlyUncontrollableMargin ? "a mode is nearly uncontrollable (PBH margin " + std::to_string(min_scaled) + " in the best units" +
                              "): the gains are very large, expect saturation and sensitivity to noise"
                        : "";
  if (o.json) {
    nlohmann::json j;
    j["state"] = model.state_names();
    j["time"] = o.continuous ? "continuous" : "discrete";
    if (!o.continuous) j["dt"] = o.dt;
    j["K"] = to_json(res.K);
    j["S"] = to_json(res.S);
    j["eig_closed_loop"] = to_json(res.closed_loop_eigenvalues);
    j["riccati_residual"] = res.residual;
    j["min_pbh_margin"] = min_margin;
    j["min_pbh_margin_best_units"] = min_scaled;
    if (!warning.empty()) j["warning"] = warning;
    std::cout << j.dump(2) << "\n";
    return 0;
  }
  std::cout << (o.continuous ? "Continuous" : "Discrete") << " LQR of " << model.name() << " at "
            << o.at;
  if (!o.continuous) std::cout << ", T = " << o.dt << " s";
  std::cout
            << "; u = -K x\nK =\n" << to_text(res.K) << "\nclosed-loop eigenvalues:";
  for (int i = 0; i < res.closed_loop_eigenvalues.size(); ++i) std::cout << " " << res.closed_loop_eigenvalues[i];
  std::cout << "\nRiccati residual (relative): " << res.residual << "\n";
  if (!warning.empty()) std::cout << "warning: " << warning << "\n";
  return 0;
}

}  // namespace

void add_lqr_command(CLI::App& app) {
  auto o = std::make_shared<Options>();
  CLI::App* cmd = app.add_subcommand(
      "lqr", "Linear-quadratic regulator at an equilibrium: discrete (DARE, default) or continuous");
  add_spec_options(*cmd, o->spec);
  add_operating_point_options(*cmd, o->at, o->dt);
  cmd->add_option("--q-diag", o->q_diag, "State weights w1,...,w2n (diagonal of Q), state order as linearize")
      ->required();
  cmd->add_option("--r", o->r, "Input weight(s), diagonal of R (default 1)");
  cmd->add_flag("--continuous", o->continuous, "Continuous-time LQR (CARE) instead of discrete");
  cmd->add_flag("--json", o->json, "JSON: K, S, eig_closed_loop ([re, im]), riccati_residual");
  cmd->callback([o] { exit_code() = run_guarded([o] { return run(*o); }); });
}

}  // namespace furuta::cli
