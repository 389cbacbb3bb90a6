// furuta plan SPEC --from EQ --to EQ [--duration T | --free-time] [--knots K]
//   [--torque-limit U] [--arm-limit A] [-o traj.json|traj.csv] [--json]
// A minimum-effort trajectory between two equilibria by Hermite–Simpson collocation (IPOPT),
// checked by an open-loop replay (runtime/include/furuta/runtime/planning/collocation.hpp).
#include <cmath>
#include <filesystem>
#include <iostream>
#include <limits>
#include <sstream>

#include "cli_json.hpp"
#include "cli_model.hpp"
#include "furuta/runtime/planning/collocation.hpp"

namespace furuta::cli {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

struct Options {
  SpecOptions spec;
  std::string from = "hanging", to = "upright";
  double duration = -1;
  bool free_time = false;
  double time_weight = -1;
  double max_duration = 10;
  int knots = 101;
  double torque_limit = -1, arm_limit = -1;
  std::string output;
  bool json = false;
};

std::string g(double v) {
  std::ostringstream os;
  os << v;
  return os.str();
}

// A duration that swings the shipped pendulums up with their 5 N·m: 1 s plus 0.5 s per link.
double default_duration(const DynamicsModel& model) { return 1.0 + 0.5 * (model.num_joints() - 1); }

int run(const Options& o) {
  const std::string ext = o.output.empty() ? "" : std::filesystem::path(o.output).extension().string();
  if (!o.output.empty() && ext != ".json" && ext != ".csv")
    throw UsageError("-o: expected a file name ending in .json or .csv, found '" + o.output + "'");
  if (o.free_time && o.duration > o.max_duration)
    throw UsageError("--duration: the initial duration " + g(o.duration) + " s exceeds --max-duration " +
                     g(o.max_duration) + " s");
  const LoadedModel m = load_model(o.spec);
  const DynamicsModel& model = *m.model;
  if (model.num_joints() < 2) throw UsageError("SPEC: " + model.name() + " has no pendulum link to plan for");
  if (model.num_inputs() < 1) throw UsageError("SPEC: " + model.name() + " has no actuated joint");
  Eigen::VectorXd x_from, x_to;
  try {
    x_from = planning_equilibrium(model, o.from);
  } catch (const std::invalid_argument& e) {
    throw UsageError(std::string("--from: ") + e.what());
  }
  try {
    x_to = planning_equilibrium(model, o.to);
  } catch (const std::invalid_argument& e) {
    throw UsageError(std::string("--to: ") + e.what());
  }
  PlanOptions po;
  po.intervals = o.knots - 1;
  po.duration = o.duration > 0 ? o.duration : default_duration(model);
  if (o.free_time) {
    po.free_time = true;
    po.max_duration = o.max_duration;
    po.min_duration = std::min(0.1, po.duration);
    po.duration = std::min(po.duration, po.max_duration);
    po.time_weight = o.time_weight >= 0 ? o.time_weight : 1.0;
  } else if (o.time_weight >= 0) {
    po.time_weight = o.time_weight;  // a constant: changes J, not the plan
  }
  double limit = kInf;
  std::string limit_source = "none";
  if (o.torque_limit > 0) {
    limit = o.torque_limit;
    limit_source = "--torque-limit";
  } else if (m.plant.actuator && m.plant.actuator->torque_limit > 0) {
    limit = m.plant.actuator->torque_limit;
    limit_source = "the spec's actuator.torque_limit";
  }
  po.torque_limit = limit;
  if (o.arm_limit > 0) po.arm_limit = o.arm_limit;

  const PlanResult r = plan_trajectory(model, x_from, x_to, po);
  const Trajectory& tr = r.trajectory;
  const ReplayResult replay = replay_open_loop(model, tr);
  const std::vector<std::string> states = model.state_names();
  std::vector<std::string> inputs;
  for (int j = 0; j < model.num_inputs(); ++j) inputs.push_back("u" + std::to_string(j));
  const TrajectoryNames names{states, inputs};

  const std::string limit_text = std::isfinite(limit) ? "|u| <= " + g(limit) + " N·m" : "unbounded u";
  std::string failure;
  if (!r.converged) {
    failure = "no trajectory from " + o.from + " to " + o.to + " within " + limit_text +
              (std::isfinite(po.arm_limit) ? " and |theta1 - theta1(0)| <= " + g(po.arm_limit) + " rad" : "") +
              (o.free_time ? " in T <= " + g(po.max_duration) + " s" : " in T = " + g(po.duration) + " s") +
              ": IPOPT reports " + r.status + " after " + std::to_string(r.total_iterations) +
              " iterations from " + std::to_string(r.guesses_tried) + " initial guesses; " + r.diagnosis;
  }

  nlohmann::json j;
  j["model"] = model.name();
  j["from"] = o.from;
  j["to"] = o.to;
  j["x_from"] = to_json(x_from);
  j["x_to"] = to_json(x_to);
  j["knots"] = o.knots;
  j["duration"] = tr.duration();
  j["free_time"] = o.free_time;
  j["torque_limit"] = std::isfinite(limit) ? nlohmann::json(limit) : nlohmann::json();
  j["torque_limit_source"] = limit_source;
  j["arm_limit"] = std::isfinite(po.arm_limit) ? nlohmann::json(po.arm_limit) : nlohmann::json();
  j["converged"] = r.converged;
  j["status"] = r.status;
  j["iterations"] = r.iterations;
  j["total_iterations"] = r.total_iterations;
  j["guesses_tried"] = r.guesses_tried;
  j["solve_seconds"] = r.solve_seconds;
  j["objective"] = r.objective;
  j["max_abs_u"] = r.max_abs_u;
  j["max_defect"] = r.max_defect;
  j["max_defect_relative"] = r.max_defect_relative;
  j["replay_error"] = replay.max_local_error;
  j["replay_open_loop_error"] = replay.max_error;
  j["replay_open_loop_final_error"] = replay.final_error;
  j["replay_open_loop_horizon"] = replay.horizon;
  if (!r.converged) j["error"] = failure;
  nlohmann::json t = nlohmann::json::array(), xs = nlohmann::json::array(), us = nlohmann::json::array(),
                 um = nlohmann::json::array();
  for (std::size_t k = 0; k < tr.x.size(); ++k) {
    t.push_back(tr.dt * static_cast<double>(k));
    xs.push_back(to_json(tr.x[k]));
    us.push_back(to_json(tr.u[k]));
  }
  for (const auto& u : tr.u_mid) um.push_back(to_json(u));
  j["trajectory"] = {{"dt", tr.dt}, {"state_names", states}, {"input_names", inputs},
                     {"t", t}, {"x", xs}, {"u", us}, {"u_mid", um}};
  if (r.converged && !o.output.empty()) {
    const std::filesystem::path p(o.output);
    write_files_atomically(p.parent_path().string(),
                           {{p.filename().string(), ext == ".json" ? trajectory_to_json(tr, names)
                                                                   : trajectory_to_csv(tr, names)}});
    j["output"] = o.output;
  }

  if (o.json) {
    std::cout << j.dump(2) << "\n";
  } else {
    std::cout << "plan " << model.name() << ": " << o.from << " -> " << o.to << ", " << o.knots
              << " knots, T = " << g(tr.duration()) << " s" << (o.free_time ? " (free)" : "") << ", "
              << limit_text << (std::isfinite(po.arm_limit) ? ", |theta1 - theta1(0)| <= " + g(po.arm_limit) + " rad" : "")
              << "\n";
    std::cout << "status " << r.status << " after " << r.iterations << " IPOPT iterations (initial guess "
              << r.guesses_tried << ", " << r.total_iterations << " iterations in all), "
              << g(r.solve_seconds) << " s\n";
    std::cout << "objective integral of u^2 dt" << (po.time_weight > 0 ? " + w T" : "") << " = "
              << g(r.objective) << ", max |u| = " << g(r.max_abs_u) << " N·m\n";
    std::cout << "max collocation defect " << g(r.max_defect) << " (relative " << g(r.max_defect_relative) << ")\n";
    std::cout << "replay error (explicit RK 5(4), each interval from its knot): " << g(replay.max_local_error)
              << "\nopen-loop replay from x(0): within 1e-3 relative up to t = " << g(replay.horizon)
              << " s; max error " << g(replay.max_error) << ", at T " << g(replay.final_error)
              << " (the target is unstable: open-loop errors grow)\n";
    if (r.converged) {
      std::cout << "trajectory (every " << std::max<std::size_t>(1, tr.x.size() / 10) << " knots):\n  t";
      for (const auto& s : states) std::cout << "  " << s;
      for (const auto& s : inputs) std::cout << "  " << s;
      std::cout << "\n";
      const std::size_t step = std::max<std::size_t>(1, tr.x.size() / 10);
      for (std::size_t k = 0; k < tr.x.size(); k += step) {
        std::ostringstream row;
        row.precision(4);
        row << "  " << tr.dt * static_cast<double>(k);
        for (int i = 0; i < tr.x[k].size(); ++i) row << "  " << tr.x[k][i];
        for (int i = 0; i < tr.u[k].size(); ++i) row << "  " << tr.u[k][i];
        std::cout << row.str() << "\n";
      }
    }
    if (r.converged && !o.output.empty()) std::cout << "wrote " << o.output << "\n";
  }
  if (!r.converged) {
    std::cerr << "furuta: error: " << failure << "\n";
    return kExitFailure;
  }
  return 0;
}

}  // namespace

void add_plan_command(CLI::App& app) {
  auto o = std::make_shared<Options>();
  CLI::App* cmd = app.add_subcommand(
      "plan", "Minimum-effort trajectory between equilibria (swing-up): Hermite-Simpson "
              "collocation solved by IPOPT, checked by an open-loop replay");
  add_spec_options(*cmd, o->spec);
  cmd->add_option("--from", o->from,
                  "Start equilibrium: hanging, upright, up/down per link joined by '-' (e.g. "
                  "down-up: first link down, second up), or pendulum joint angles a1,a2,... in rad "
                  "(relative, as in the spec); default hanging");
  cmd->add_option("--to", o->to, "Target equilibrium, as --from (default upright)");
  cmd->add_option("--duration", o->duration,
                  "Duration T, s (default 1 s + 0.5 s per pendulum link; with --free-time the "
                  "initial value)")
      ->check(finite_number(0, 1000, true, "a duration in (0, 1000] s"));
  cmd->add_flag("--free-time", o->free_time,
                "Make T a decision variable in [0.1, --max-duration] s, minimising "
                "integral of u^2 dt + w T");
  cmd->add_option("--time-weight", o->time_weight, "w in integral of u^2 dt + w T (default 1 with --free-time, else 0)")
      ->check(finite_number(0, 1e6, false, "a weight in [0, 1e6]"));
  cmd->add_option("--max-duration", o->max_duration, "Upper bound on T with --free-time, s (default 10)")
      ->check(finite_number(0.1, 1000, false, "a duration in [0.1, 1000] s"));
  cmd->add_option("--knots", o->knots, "Knots N+1 of the time grid (default 101)")
      ->check(CLI::Range(3, 2001));
  cmd->add_option("--torque-limit", o->torque_limit,
                  "|u| bound, N·m (default: the spec's actuator torque limit, if any)")
      ->check(finite_number(0, 1e6, true, "a torque in (0, 1e6] N·m"));
  cmd->add_option("--arm-limit", o->arm_limit, "|theta1 - theta1(0)| bound, rad (default none)")
      ->check(finite_number(0, 1e3, true, "an angle in (0, 1000] rad"));
  cmd->add_option("-o,--output", o->output, "Write the trajectory, FILE.json or FILE.csv");
  cmd->add_flag("--json", o->json, "Print the result and the trajectory as JSON");
  cmd->callback([o] { exit_code() = run_guarded([o] { return run(*o); }); });
}

}  // namespace furuta::cli
