// furuta verify SPEC [--samples N] [--seed S] [--json] [--no-compile]
#include <cstdio>
#include <iostream>
#include <nlohmann/json.hpp>

#include "cli_common.hpp"
#include "furuta/tools/verify.hpp"

namespace furuta::cli {
namespace {

struct VerifyCliOptions {
  SpecOptions spec;
  VerifyOptions verify;
  bool json = false;
};

int run_verify(const VerifyCliOptions& o) {
  const ModelSpec spec = load(o.spec);
  if (o.verify.samples < 1) throw UsageError("--samples: expected a positive number");
  const VerifyReport r = verify_model(spec, o.verify);
  if (o.json) {
    nlohmann::json j;
    j["model"] = r.model;
    j["samples"] = r.samples;
    j["passed"] = r.passed();
    for (const VerifyCheck& c : r.checks)
      j["checks"].push_back({{"name", c.name}, {"worst", c.worst}, {"tolerance", c.tolerance},
                             {"passed", c.passed}, {"skipped", c.skipped}, {"note", c.note}});
    std::cout << j.dump(2) << "\n";
  } else {
    std::printf("Verification of %s at %d random states\n\n", r.model.c_str(), r.samples);
    std::printf("  %-72s %10s %10s  %s\n", "check", "worst", "tolerance", "result");
    for (const VerifyCheck& c : r.checks) {
      if (c.skipped) {
        std::printf("  %-72s %10s %10s  skipped (%s)\n", c.name.c_str(), "-", "-", c.note.c_str());
        continue;
      }
      std::printf("  %-72s %10.2e %10.0e  %s%s%s\n", c.name.c_str(), c.worst, c.tolerance,
                  c.passed ? "ok" : "FAILED", c.note.empty() ? "" : "  ", c.note.c_str());
    }
    std::printf("\n%s\n", r.passed() ? "All checks passed." : "Some checks FAILED.");
  }
  return r.passed() ? 0 : kExitFailure;
}

}  // namespace

void add_verify_command(CLI::App& app) {
  auto o = std::make_shared<VerifyCliOptions>();
  CLI::App* cmd = app.add_subcommand(
      "verify",
      "Prove a model right: generated code = symbolic model = Newton-Euler/CRBA, physics "
      "invariants, Jacobians, energy conservation; non-zero exit on failure");
  add_spec_options(*cmd, o->spec);
  cmd->add_option("--samples", o->verify.samples, "Random states to check (default 1000)");
  cmd->add_option("--seed", o->verify.seed, "Random seed (default 1)");
  cmd->add_flag("--json", o->json, "Report as JSON");
  cmd->add_flag("!--no-compile", o->verify.compile,
                "Skip compiling the generated code (checks the symbolic model only)");
  cmd->add_option("--compiler", o->verify.compiler,
                  "C++ compiler for the generated code (default: $CXX, else the build's)");
  cmd->add_option("--keep", o->verify.work_dir,
                  "Compile in this directory and keep the files (default: a temporary one)");
  cmd->add_option("--compiled-set", o->verify.compiled_overrides,
                  "Override a parameter in the compiled code only, NAME=VALUE: a deliberate "
                  "mismatch that the equivalence checks must catch")
      ->allow_extra_args(false);
  cmd->callback([o] { exit_code() = run_guarded([o] { return run_verify(*o); }); });
}

}  // namespace furuta::cli
