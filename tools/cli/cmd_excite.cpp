// furuta excite SPEC --duration T [--harmonics N] [--period P] [--seed S] [-o traj.csv]:
// an excitation for identification (furuta/tools/identification/excitation.hpp): a zero-mean
// Fourier torque on the arm, optimised for the condition number of the stacked base
// regressor within the torque, speed and arm-travel limits; the simulated log as CSV (the
// format of furuta simulate --csv, for identification) and the coefficients as JSON beside it.
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <optional>

#include "cli_json.hpp"
#include "cli_model.hpp"
#include "furuta/tools/identification/excitation.hpp"

namespace furuta::cli {
namespace {

struct Options {
  SpecOptions spec;
  double duration = 0, period = 0, torque_limit = 0, max_speed = 20, arm_travel = M_PI;
  int harmonics = 5, evaluations = 300;
  std::uint64_t seed = 1;
  std::string out, integrator = "erk";
};

std::string fmt(const char* format, double v) {
  char b[64];
  std::snprintf(b, sizeof b, format, v);
  return b;
}

nlohmann::json run_json(const ExcitationRun& r, const std::vector<std::string>& joints) {
  nlohmann::json j;
  j["a"] = to_json(r.torque.a);
  j["b"] = to_json(r.torque.b);
  j["condition_number"] = r.condition;
  j["rank"] = r.rank;
  j["peak_abs_u"] = r.peak_torque;
  nlohmann::json speed = nlohmann::json::object();
  for (size_t i = 0; i < joints.size(); ++i) speed[joints[i] + "_dot"] = r.peak_speed[static_cast<Eigen::Index>(i)];
  j["peak_abs_speed"] = speed;
  j["peak_abs_arm_travel"] = r.peak_travel;
  j["feasible"] = r.feasible;
  return j;
}

int run(const Options& o) {
  const LoadedModel m = load_model(o.spec);
  const DynamicsModel& model = *m.model;
  ExcitationOptions eo;
  eo.duration = o.duration;
  eo.harmonics = o.harmonics;
  eo.period = o.period;
  eo.seed = o.seed;
  eo.evaluations = o.evaluations;
  eo.integrator = o.integrator == "cvode" ? PlantIntegrator::kCvode : PlantIntegrator::kExplicitRk;
  eo.limits.max_speed = o.max_speed;
  eo.limits.arm_travel = o.arm_travel;
  eo.limits.torque = o.torque_limit > 0 ? o.torque_limit
                                        : (m.plant.actuator ? m.plant.actuator->torque_limit : 0.0);
  if (!(eo.limits.torque > 0))
    throw UsageError(o.spec.path + ": the actuator has no torque limit: give --torque-limit");
  std::string csv_name, json_name, dir = ".";
  if (!o.out.empty()) {
    const std::filesystem::path p(o.out);
    if (p.extension() == ".json") throw UsageError("-o: expected a CSV file name (the coefficients go to a .json beside it), found '" + o.out + "'");
    if (p.filename().empty()) throw UsageError("-o: expected a file name, found '" + o.out + "'");
    if (p.has_parent_path()) dir = p.parent_path().string();
    csv_name = p.filename().string();
    json_name = std::filesystem::path(csv_name).replace_extension(".json").string();
  }
  std::unique_ptr<ExcitationDesign> design;
  std::optional<ExcitationResult> result;
  try {
    eo = validated(eo);
    design = std::make_unique<ExcitationDesign>(m.spec, model, m.plant);
    result.emplace(design->optimise(eo));
  } catch (const std::invalid_argument& e) {
    throw UsageError(e.what());
  }
  const ExcitationResult& r = *result;
  const ExcitationRun& best = r.optimised;
  const std::vector<std::string> joints = model.joint_names();

  nlohmann::json j;
  j["model"] = model.name();
  j["duration"] = eo.duration;
  j["sample_period"] = eo.sample_period;
  j["samples"] = best.log.size();
  j["period"] = eo.period;
  j["omega"] = 2 * M_PI / eo.period;
  j["harmonics"] = eo.harmonics;
  j["seed"] = eo.seed;
  j["signal"] = "u(t) = sum_k a_k sin(k omega t) + b_k cos(k omega t), k = 1..harmonics";
  j["initial_state"] = to_json(design->initial_state());
  j["limits"] = {{"torque", eo.limits.torque}, {"max_speed", eo.limits.max_speed}, {"arm_travel", eo.limits.arm_travel}};
  j["base_parameters"] = design->base().base.size();
  j["evaluations"] = r.evaluations;
  j["initial"] = run_json(r.initial, joints);
  j["optimised"] = run_json(best, joints);
  // Nothing is written when no excitation keeps the limits (exit 1).
  if (!csv_name.empty() && best.feasible) {
    j["csv"] = csv_name;
    write_files_atomically(dir, {{csv_name, best.log.csv()}, {json_name, j.dump(2) + "\n"}});
  }

  const std::size_t nb = design->base().base.size();
  std::cout << "Excitation of " << model.name() << ": " << eo.harmonics << " harmonics of "
            << fmt("%g", eo.period) << " s (omega = " << fmt("%.6g", 2 * M_PI / eo.period) << " rad/s), "
            << fmt("%g", eo.duration) << " s at " << fmt("%g", eo.sample_period) << " s ("
            << best.log.size() << " samples) from hanging at rest\n";
  std::cout << "Stacked base regressor: " << best.log.size() * joints.size() << " x " << nb
            << " (" << nb << " base parameters)\n";
  std::cout << "Condition number: initial guess " << fmt("%.6g", r.initial.condition) << ", optimised "
            << fmt("%.6g", best.condition) << " (rank " << best.rank << " of " << nb << "; "
            << r.evaluations << " simulations, " << r.runs << " Nelder-Mead runs)\n";
  std::cout << "Coefficients, N*m:\n   k            a_k            b_k\n";
  for (int k = 0; k < best.torque.harmonics(); ++k)
    std::cout << fmt("%4.0f", k + 1) << fmt(" %14.6g", best.torque.a[k]) << fmt(" %14.6g", best.torque.b[k]) << "\n";
  std::cout << "Limits' use (peak over the run, of the limit):\n";
  auto use = [](const std::string& what, double peak, double limit, const char* unit) {
    std::cout << "  " << what << fmt(" %10.4g", peak) << " of " << fmt("%g", limit) << " " << unit
              << fmt("  (%5.1f %%)", 100 * peak / limit) << "\n";
  };
  use("|u|            ", best.peak_torque, eo.limits.torque, "N*m");
  for (size_t i = 0; i < joints.size(); ++i) {
    std::string name = "|" + joints[i] + "_dot|";
    name.resize(std::max<std::size_t>(name.size(), 15), ' ');
    use(name, best.peak_speed[static_cast<Eigen::Index>(i)], eo.limits.max_speed, "rad/s");
  }
  std::string arm = "|" + joints[0] + "|";
  arm.resize(std::max<std::size_t>(arm.size(), 15), ' ');
  use(arm, best.peak_travel, eo.limits.arm_travel, "rad");
  if (!best.feasible) std::cout << "error: no excitation found within the limits; nothing written\n";
  if (!csv_name.empty() && best.feasible)
    std::cout << "wrote " << (std::filesystem::path(dir) / csv_name).string() << " and "
              << (std::filesystem::path(dir) / json_name).string() << "\n";
  return best.feasible ? 0 : kExitFailure;
}

}  // namespace

void add_excite_command(CLI::App& app) {
  auto o = std::make_shared<Options>();
  CLI::App* cmd = app.add_subcommand(
      "excite", "An excitation for identification: a zero-mean Fourier torque on the arm, from "
                "hanging at rest, optimised for the condition number of the stacked base regressor "
                "within the torque, speed and arm-travel limits; the simulated log as CSV and the "
                "coefficients as JSON");
  add_spec_options(*cmd, o->spec);
  cmd->add_option("--duration", o->duration, "Simulated time T, s (required)")
      ->required()
      ->check(finite_number(0, 3600, true, "a duration in (0, 3600] s"));
  cmd->add_option("--harmonics", o->harmonics, "Harmonics N of the torque (default 5)")->check(CLI::Range(1, 50));
  cmd->add_option("--period", o->period, "Fundamental period P, s (default T/2)")
      ->check(finite_number(0, 3600, true, "a period in (0, 3600] s"));
  cmd->add_option("--seed", o->seed, "Seed of the initial guess and the optimiser's restarts (default 1)");
  cmd->add_option("--evaluations", o->evaluations, "Simulations the optimiser may run (default 300)")
      ->check(CLI::Range(1, 100000));
  cmd->add_option("--torque-limit", o->torque_limit, "|u| limit, N*m (default: the spec's actuator torque limit)")
      ->check(finite_number(0, 1e6, true, "a torque in (0, 1e6] N*m"));
  cmd->add_option("--max-speed", o->max_speed, "|joint speed| limit for every joint, rad/s (default 20)")
      ->check(finite_number(0, 1e6, true, "a speed in (0, 1e6] rad/s"));
  cmd->add_option("--arm-travel", o->arm_travel, "|arm angle| limit either way, rad (default pi)")
      ->check(finite_number(0, 1e6, true, "an angle in (0, 1e6] rad"));
  cmd->add_option("--integrator", o->integrator,
                  "Plant integrator: erk (ARKODE explicit Runge-Kutta 5(4), default) or cvode (BDF)")
      ->check(CLI::IsMember({"cvode", "erk"}));
  cmd->add_option("-o,--output", o->out, "Write the log as CSV to FILE and the coefficients to FILE.json "
                                         "(FILE's extension replaced)");
  cmd->callback([o] {
    exit_code() = run_guarded([o] {
      if (o->spec.path.empty()) throw UsageError("SPEC: expected a spec file");
      return run(*o);
    });
  });
}

}  // namespace furuta::cli
