// furuta linearize SPEC [--at …] [--dt T] [--json]
#include <iostream>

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
  bool json = false;
};

int run(const Options& o) {
  const LoadedModel m = load_model(o.spec);
  const DynamicsModel& model = *m.model;
  const Eigen::VectorXd x = operating_point(model, o.at);
  const Linearization lin = linearize(model, x, Eigen::VectorXd::Zero(model.num_inputs()));
  const Discretization d = c2d(lin.F, lin.G, o.dt);
  const Eigen::MatrixXd D = m.plant.measurement_matrix(model.num_joints());
  const NumericalRank rc = numerical_rank(controllability_matrix(d.Phi, d.Gamma));
  const NumericalRank ro = numerical_rank(observability_matrix(d.Phi, D));
  const std::vector<PbhMode> pbh = pbh_controllability_in_best_units(d.Phi, d.Gamma);
  const Eigen::VectorXcd eig = eigenvalues(d.Phi);

  nlohmann::json warnings = nlohmann::json::array();
  nlohmann::json modes = nlohmann::json::array();
  for (const PbhMode& p : pbh) {
    modes.push_back({{"eigenvalue", {p.eigenvalue.real(), p.eigenvalue.imag()}},
                     {"margin", p.margin},
                     {"scaled_margin", p.scaled_margin},
                     {"controllable", p.full_rank}});
    if (nearly_uncontrollable(p))
      warnings.push_back("mode " + std::to_string(p.eigenvalue.real()) +
                         (p.eigenvalue.imag() != 0 ? "±" + std::to_string(std::abs(p.eigenvalue.imag())) + "i" : "") +
                         " is nearly uncontrollable (PBH margin " + std::to_string(p.scaled_margin) + " in the best units" +
                         "): expect very large feedback gains");
  }
  if (o.json) {
    nlohmann::json j;
    j["state"] = model.state_names();
    j["at"] = o.at;
    j["x"] = to_json(x);
    j["dt"] = o.dt;
    j["F"] = to_json(lin.F);
    j["G"] = to_json(lin.G);
    j["Phi"] = to_json(d.Phi);
    j["Gamma"] = to_json(d.Gamma);
    j["Gamma0"] = to_json(d.Gamma0);
    j["D"] = to_json(D);
    j["eig_Phi"] = to_json(eig);
    j["rank_controllability"] = rc.rank;
    j["rank_observability"] = ro.rank;
    j["singular_values_controllability"] = to_json(rc.singular_values);
    j["rank_tolerance"] = rc.tolerance;
    j["pbh"] = modes;
    j["warnings"] = warnings;
    std::cout << j.dump(2) << "\n";
    return 0;
  }
  std::cout << "Linearisation of " << model.name() << " at " << o.at << ", state [";
  const auto names = model.state_names();
  for (size_t i = 0; i < names.size(); ++i) std::cout << (i ? ", " : "") << names[i];
  std::cout << "]\n\nF =\n" << to_text(lin.F) << "\nG =\n" << to_text(lin.G)
            << "\n\nZero-order hold, T = " << o.dt << " s\nPhi =\n" << to_text(d.Phi)
            << "\nGamma =\n" << to_text(d.Gamma) << "\n\neig(Phi) =";
  for (int i = 0; i < eig.size(); ++i) std::cout << " " << eig[i];
  std::cout << "\nrank of the controllability matrix: " << rc.rank << " of " << d.Phi.rows()
            << "\nrank of the observability matrix:   " << ro.rank << " of " << d.Phi.rows()
            << " (outputs: " << D.rows() << " joint angles)\n";
  for (const auto& w : warnings) std::cout << "warning: " << w.get<std::string>() << "\n";
  return 0;
}

}  // namespace

void add_linearize_command(CLI::App& app) {
  auto o = std::make_shared<Options>();
  CLI::App* cmd = app.add_subcommand(
      "linearize", "Linearise at an equilibrium (analytic Jacobians), discretise by zero-order "
                   "hold, controllability and observability");
  add_spec_options(*cmd, o->spec);
  add_operating_point_options(*cmd, o->at, o->dt);
  cmd->add_flag("--json", o->json,
                "JSON: state, F, G, Phi, Gamma, eig_Phi ([re, im]), rank_controllability, "
                "rank_observability, pbh, warnings");
  cmd->callback([o] { exit_code() = run_guarded([o] { return run(*o); }); });
}

}  // namespace furuta::cli
