// Shared pieces of the furuta subcommands: spec loading with --set overrides, error
// reporting and exit codes, atomic file output.
//
// Exit codes: 0 success, 1 a check failed or an internal error, 2 bad input (spec file,
// --set override, command-line value); bad input leaves every output file untouched.
#pragma once

#include <CLI/CLI.hpp>

#include <functional>
#include <stdexcept>
#include <string>
#include <vector>

#include "furuta/modeler/spec.hpp"

namespace furuta::cli {

constexpr int kExitFailure = 1;
constexpr int kExitBadInput = 2;

/// Bad command-line input other than the spec (exit code 2).
class UsageError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Options every SPEC-taking command shares.
struct SpecOptions {
  std::string path;
  std::vector<std::string> overrides;  ///< NAME=VALUE
};

/// A decimal number (no hex, no nan/inf), finite as a double; UsageError naming `option`
/// otherwise (e.g. "--dt: expected a finite decimal number, found 'nan'").
double parse_number(const std::string& text, const std::string& option);

/// A validator for a numeric option: a finite decimal number in [lo, hi] (in (lo, hi] when
/// `lo_open`), described as `what` in the message ("a sample period in (0, 10] s").
CLI::Validator finite_number(double lo, double hi, bool lo_open, const std::string& what);

/// Adds the SPEC positional and --set NAME=VALUE (repeatable) to a subcommand.
void add_spec_options(CLI::App& cmd, SpecOptions& options);

/// Loads and validates the spec with its overrides (throws SpecError).
ModelSpec load(const SpecOptions& options);

/// Parses "v1,v2,..." into exactly `expected` numbers (any count if expected < 0).
std::vector<double> parse_list(const std::string& text, const std::string& option, int expected);

/// The exit code the selected subcommand left (its callback stores it here).
int& exit_code();

/// Runs a command body, mapping exceptions to messages on stderr and exit codes.
int run_guarded(const std::function<int()>& body);

/// Writes all files or none: every target must be a file or absent; each goes to a temporary
/// file beside its target first, and only when every one is written are they renamed into
/// place. Creates `dir` (and the subdirectories in names such as "furuta/firmware/x.hpp") if needed. An output that cannot be written is a UsageError (exit 2)
/// with the operating system's reason, read when the error happened.
void write_files_atomically(const std::string& dir,
                            const std::vector<std::pair<std::string, std::string>>& files);

// Subcommand registration (one per file).
void add_generate_command(CLI::App& app);
void add_inspect_command(CLI::App& app);
void add_eval_command(CLI::App& app);
void add_verify_command(CLI::App& app);
void add_chain_command(CLI::App& app);
void add_linearize_command(CLI::App& app);
void add_lqr_command(CLI::App& app);
void add_place_command(CLI::App& app);
void add_simulate_command(CLI::App& app);
void add_plan_command(CLI::App& app);
void add_sweep_command(CLI::App& app);
void add_excite_command(CLI::App& app);
void add_identify_command(CLI::App& app);

}  // namespace furuta::cli
