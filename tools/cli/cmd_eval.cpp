// furuta eval SPEC --q ... --qd ... --tau ... [--json]: numbers from the symbolic model.
#include <iostream>
#include <nlohmann/json.hpp>

#include "cli_common.hpp"
#include "cli_json.hpp"
#include "furuta/modeler/symbolic_eval.hpp"

namespace furuta::cli {
namespace {

struct EvalOptions {
  SpecOptions spec;
  std::string q, qd, tau;
  bool json = false;
};

int run_eval(const EvalOptions& o) {
  DeriveOptions d;
  d.jacobians = false;
  const SymbolicModel model = derive(load(o.spec), d);
  const int n = model.n, m = model.m;
  auto vec = [](const std::vector<double>& v) {
    return Eigen::Map<const Eigen::VectorXd>(v.data(), static_cast<Eigen::Index>(v.size())).eval();
  };
  const Eigen::VectorXd q = vec(parse_list(o.q, "--q", n));
  const Eigen::VectorXd qd = o.qd.empty() ? Eigen::VectorXd::Zero(n) : vec(parse_list(o.qd, "--qd", n));
  const Eigen::VectorXd u = o.tau.empty() ? Eigen::VectorXd::Zero(m) : vec(parse_list(o.tau, "--tau", m));
  const NumericDynamics r = SymbolicEvaluator(model).evaluate(q, qd, u);
  if (o.json) {
    nlohmann::json j;
    j["H"] = to_json(r.H);
    j["h"] = to_json(r.h);
    j["g"] = to_json(r.g);
    j["Q"] = to_json(r.Q);
    j["qdd"] = to_json(r.qdd);
    j["kinetic"] = r.kinetic;
    j["potential"] = r.potential;
    j["energy"] = r.energy();
    std::cout << j.dump(2) << "\n";
    return 0;
  }
  const Eigen::IOFormat fmt(10, 0, ", ", "\n", "    [", "]");
  std::cout << "H =\n" << r.H.format(fmt) << "\n"
            << "h   = " << r.h.transpose().format(fmt) << "\n"
            << "g   = " << r.g.transpose().format(fmt) << "\n"
            << "Q   = " << r.Q.transpose().format(fmt) << "\n"
            << "qdd = " << r.qdd.transpose().format(fmt) << "\n"
            << "kinetic = " << r.kinetic << ", potential = " << r.potential
            << ", energy = " << r.energy() << "\n";
  return 0;
}

}  // namespace

void add_eval_command(CLI::App& app) {
  auto o = std::make_shared<EvalOptions>();
  CLI::App* cmd = app.add_subcommand(
      "eval", "Evaluate H, h, g, Q, qdd and the energy of the symbolic model at a state");
  add_spec_options(*cmd, o->spec);
  cmd->add_option("--q", o->q, "Joint angles, rad: v1,v2,... (one per joint)")->required();
  cmd->add_option("--qd", o->qd, "Joint velocities, rad/s (default 0)");
  cmd->add_option("--tau", o->tau, "Input torques, N*m, one per actuated joint (default 0)");
  cmd->add_flag("--json", o->json,
                "JSON with keys H, h, g, Q, qdd, kinetic, potential, energy");
  cmd->callback([o] { exit_code() = run_guarded([o] { return run_eval(*o); }); });
}

}  // namespace furuta::cli
