// furuta identify SPEC --log run.csv [--log more.csv …] [--cutoff HZ] [--use-logged-rates]
//                 [-o identified.yaml] [--json]
// Identifies the spec's base parameters from logs (furuta/tools/identification/identify.hpp)
// and writes the spec with the identified values (identified_spec.hpp). Bad logs: exit 2,
// nothing written; an identified set that no physical bodies realise: exit 1, nothing
// written.
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>

#include "cli_common.hpp"
#include "furuta/modeler/base_parameters.hpp"
#include "furuta/tools/identification/identified_spec.hpp"
#include "furuta/tools/identification/identify.hpp"

namespace furuta::cli {
namespace {

struct IdentifyCliOptions {
  SpecOptions spec;
  std::vector<std::string> logs;
  double cutoff = 0;
  bool logged_rates = false;
  std::string output = "identified.yaml";
  bool json = false;
};

int run_identify(const IdentifyCliOptions& o) {
  const ModelSpec spec = load(o.spec);
  const Regressor r = derive_regressor(spec);
  const BaseParameters b = find_base_parameters(r);
  std::vector<std::string> joints;
  for (int row : spec.joint_rows()) joints.push_back(spec.rows[row].name);
  const int nu = static_cast<int>(spec.actuated_joints().size());
  IdentificationResult res;
  std::vector<IdentificationLog> logs;
  try {
    for (const std::string& path : o.logs)
      logs.push_back(read_identification_log(path, joints, nu, o.logged_rates));
    IdentifyOptions options;
    options.cutoff = o.cutoff;
    options.logged_rates = o.logged_rates;
    res = identify(spec, r, b, logs, options);
  } catch (const IdentificationError& e) {
    std::cerr << e.what() << "\n";
    return kExitBadInput;
  }
  const IdentifiedStandardParameters sp = identified_standard_parameters(r, b, res.theta);

  if (o.json) {
    nlohmann::json j;
    j["model"] = spec.name;
    for (const LogSummary& l : res.logs)
      j["logs"].push_back({{"path", l.path}, {"cutoff_hz", l.cutoff},
                           {"differentiation_cutoff_hz", l.differentiation_cutoff}, {"samples", l.samples},
                           {"dropped_each_end", l.dropped}});
    for (const IdentifiedParameter& p : res.parameters)
      j["parameters"].push_back({{"name", p.name}, {"value", p.value}, {"std_dev", p.std_dev},
                                 {"relative", p.relative}, {"spec_value", p.spec_value}});
    for (size_t i = 0; i < res.joints.size(); ++i)
      j["residual_rms"][res.joints[i]] = res.residual_rms[i];
    j["condition_number"] = res.condition;
    j["consistent"] = sp.problems.empty();
    j["problems"] = sp.problems;
    j["output"] = sp.problems.empty() ? o.output : "";
    std::cout << j.dump(2) << "\n";
  } else {
    std::printf("Identification of %s: %zu base parameters\n", spec.name.c_str(), res.parameters.size());
    for (const LogSummary& l : res.logs)
      std::printf("  log %s: cut-off %.4g Hz (angles %.4g Hz), %ld samples kept (%ld dropped at "
                  "each end)\n", l.path.c_str(), l.cutoff, l.differentiation_cutoff, l.samples, l.dropped);
    std::printf("\n  %-3s %-60s %15s %12s %10s %15s\n", "#", "base parameter", "value", "std dev",
                "relative", "spec");
    for (size_t j = 0; j < res.parameters.size(); ++j) {
      const IdentifiedParameter& p = res.parameters[j];
      std::printf("  %-3zu %-60s %15.8g %12.3g %10.3g %15.8g\n", j + 1, p.name.c_str(), p.value,
                  p.std_dev, p.relative, p.spec_value);
    }
    std::printf("\n  residual RMS:");
    for (size_t i = 0; i < res.joints.size(); ++i)
      std::printf(" %s %.3g N·m%s", res.joints[i].c_str(), res.residual_rms[i],
                  i + 1 < res.joints.size() ? "," : "\n");
    std::printf("  condition number (scaled, weighted regressor): %.4g\n", res.condition);
  }
  if (!sp.problems.empty()) {
    std::string msg = "the identified parameters are not physically consistent (minimum-norm "
                      "change from the spec), " + o.output + " not written:";
    for (const std::string& p : sp.problems) msg += "\n  " + p;
    std::cerr << "furuta: error: " << msg << "\n";
    return kExitFailure;
  }
  std::string header = "Identified from";
  for (const std::string& l : o.logs) header += " " + l;
  header += " by furuta identify: the geometry of " + spec.source_path +
            ", bodies and friction rewritten as numbers.";
  const std::filesystem::path out(o.output);
  write_files_atomically(out.has_parent_path() ? out.parent_path().string() : ".",
                         {{out.filename().string(), identified_spec_yaml(r, sp.pi, header)}});
  if (!o.json) std::printf("  wrote %s\n", o.output.c_str());
  return 0;
}

}  // namespace

void add_identify_command(CLI::App& app) {
  auto o = std::make_shared<IdentifyCliOptions>();
  CLI::App* cmd = app.add_subcommand(
      "identify",
      "Identify the base inertial and friction parameters from logs (weighted least squares) "
      "and write the spec with the identified values");
  add_spec_options(*cmd, o->spec);
  cmd->add_option("--log", o->logs, "A log (CSV: t, y_<joint>, u or u_applied); repeatable")
      ->required()
      ->allow_extra_args(false);
  cmd->add_option("--cutoff", o->cutoff,
                  "Cut-off of the zero-phase low-pass filter, Hz (default: chosen from the data)")
      ->check(finite_number(0, 1e9, true, "a frequency > 0 Hz"));
  cmd->add_flag("--use-logged-rates", o->logged_rates,
                "Take the joint rates from the logs' <joint>_dot columns");
  cmd->add_option("-o,--output", o->output, "The identified spec (default identified.yaml)");
  cmd->add_flag("--json", o->json, "Report as JSON");
  cmd->callback([o] { exit_code() = run_guarded([o] { return run_identify(*o); }); });
}

}  // namespace furuta::cli
