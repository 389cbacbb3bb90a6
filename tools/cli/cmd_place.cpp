// furuta place SPEC --dt T --poles p1,… [--at …] [--json]
#include <algorithm>
#include <cmath>
#include <complex>
#include <iostream>
#include <regex>
#include <sstream>

#include "cli_json.hpp"
#include "cli_model.hpp"
#include "furuta/runtime/control/c2d.hpp"
#include "furuta/runtime/control/linearize.hpp"
#include "furuta/runtime/control/lqr.hpp"
#include "furuta/runtime/control/place.hpp"

namespace furuta::cli {
namespace {

struct Options {
  SpecOptions spec;
  std::string at = "upright";
  double dt = 0.01;
  std::string poles;
  bool json = false;
};

// "0.95", "0.9+0.1j", "0.9-0.1i"
std::vector<std::complex<double>> parse_poles(const std::string& text) {
  std::vector<std::complex<double>> poles;
  const std::regex re(R"(\s*([-+]?[0-9]*\.?[0-9]+(?:[eE][-+]?[0-9]+)?)(?:\s*([-+])\s*([0-9]*\.?[0-9]+(?:[eE][-+]?[0-9]+)?)\s*[ij])?\s*)");
  std::stringstream ss(text);
  std::string item;
  while (std::getline(ss, item, ',')) {
    std::smatch m;
    if (!std::regex_match(item, m, re))
      throw UsageError("--poles: expected a number or a complex number like 0.9+0.1j, found '" + item + "'");
    double im = 0;
    if (m[2].matched) im = (m[2] == "-" ? -1 : 1) * parse_number(m[3], "--poles");
    poles.emplace_back(parse_number(m[1], "--poles"), im);
  }
  return poles;
}

// What a user should hear about the poles asked for, though they can be placed: a pole on
// or outside the unit circle makes the closed loop (marginally) unstable; a repeated pole
// gives a Jordan block, whose eigenvalues move as the square root (or a higher root) of a
// model error, so the design is fragile; and poles the placement missed.
std::vector<std::string> pole_warnings(const std::vector<std::complex<double>>& poles,
                                       const Eigen::VectorXcd& achieved) {
  std::vector<std::string> w;
  auto text = [](std::complex<double> p) {
    std::ostringstream os;
    os << p.real();
    if (p.imag() != 0) os << (p.imag() < 0 ? "-" : "+") << std::abs(p.imag()) << "j";
    return os.str();
  };
  for (size_t i = 0; i < poles.size(); ++i) {
    if (std::abs(poles[i]) >= 1)
      w.push_back("pole " + text(poles[i]) + " is not inside the unit circle (|p| = " +
                  std::to_string(std::abs(poles[i])) + "): the closed loop is not asymptotically stable");
    for (size_t j = 0; j < i; ++j)
      if (std::abs(poles[i] - poles[j]) <= 1e-9 * std::max(1.0, std::abs(poles[i]))) {
        w.push_back("pole " + text(poles[i]) + " is repeated: the closed loop has a Jordan block, "
                    "whose eigenvalues move with the root of any model error");
        break;
      }
  }
  // Each requested pole against the nearest achieved eigenvalue.
  double worst = 0;
  for (const auto& p : poles) {
    double nearest = INFINITY;
    for (int i = 0; i < achieved.size(); ++i) nearest = std::min(nearest, std::abs(achieved[i] - p));
    worst = std::max(worst, nearest / std::max(1.0, std::abs(p)));
  }
  if (worst > 1e-6)
    w.push_back("the achieved eigenvalues differ from the poles asked for by up to " + std::to_string(worst) +
                " (relative): the placement is ill-conditioned for these poles");
  return w;
}

int run(const Options& o) {
  const LoadedModel m = load_model(o.spec);
  const DynamicsModel& model = *m.model;
  const int nx = model.num_states();
  const std::vector<std::complex<double>> poles = parse_poles(o.poles);
  if (static_cast<int>(poles.size()) != nx)
    throw UsageError("--poles: expected " + std::to_string(nx) + " poles (one per state), found " +
                     std::to_string(poles.size()));
  const Eigen::VectorXd x = operating_point(model, o.at);
  const Linearization lin = linearize(model, x, Eigen::VectorXd::Zero(model.num_inputs()));
  const Discretization d = c2d(lin.F, lin.G, o.dt);
  Eigen::MatrixXd K;
  try {
    K = model.num_inputs() == 1 ? acker(d.Phi, d.Gamma, poles) : place(d.Phi, d.Gamma, poles);
  } catch (const std::invalid_argument& e) {
    throw UsageError(e.what());
  }
  const Eigen::VectorXcd achieved = eigenvalues(d.Phi - d.Gamma * K);
  const std::vector<std::string> warnings = pole_warnings(poles, achieved);
  if (o.json) {
    nlohmann::json j;
    j["state"] = model.state_names();
    j["dt"] = o.dt;
    j["K"] = to_json(K);
    j["eig_closed_loop"] = to_json(achieved);
    j["warnings"] = warnings;
    std::cout << j.dump(2) << "\n";
    return 0;
  }
  for (const std::string& w : warnings) std::cout << "warning: " << w << "\n";
  std::cout << "Pole placement for " << model.name() << " at " << o.at << ", T = " << o.dt
            << " s; u = -K x\nK =\n" << to_text(K) << "\nachieved eigenvalues:";
  for (int i = 0; i < achieved.size(); ++i) std::cout << " " << achieved[i];
  std::cout << "\n";
  return 0;
}

}  // namespace

void add_place_command(CLI::App& app) {
  auto o = std::make_shared<Options>();
  CLI::App* cmd = app.add_subcommand(
      "place", "Discrete pole placement at an equilibrium (Ackermann for one input)");
  add_spec_options(*cmd, o->spec);
  add_operating_point_options(*cmd, o->at, o->dt);
  cmd->add_option("--poles", o->poles, "Desired closed-loop poles (z-plane): p1,p2,... e.g. 0.95,0.9+0.1j,0.9-0.1j")
      ->required();
  cmd->add_flag("--json", o->json, "JSON: K, eig_closed_loop");
  cmd->callback([o] { exit_code() = run_guarded([o] { return run(*o); }); });
}

}  // namespace furuta::cli
