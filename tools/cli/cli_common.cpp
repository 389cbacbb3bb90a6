#include "cli_common.hpp"

#include "furuta/tools/atomic_files.hpp"

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>
#include <unistd.h>

namespace furuta::cli {

void add_spec_options(CLI::App& cmd, SpecOptions& options) {
  cmd.add_option("SPEC", options.path, "Model spec file (YAML), see docs/spec-format.md")
      ->required();
  cmd.add_option("--set", options.overrides,
                 "Override a parameter: NAME=VALUE (repeatable; VALUE may be an expression)")
      ->take_all()
      ->allow_extra_args(false);
}

ModelSpec load(const SpecOptions& options) {
  std::vector<Override> overrides;
  for (const std::string& o : options.overrides) overrides.push_back(parse_override(o));
  try {
    return load_spec(options.path, overrides);
  } catch (const SpecError&) {
    throw;
  } catch (const std::runtime_error& e) {  // the file cannot be read: bad input
    throw UsageError(e.what());
  }
}

double parse_number(const std::string& text, const std::string& option) {
  // Decimal only: strtod would also take hexadecimal, "nan" and "inf".
  const bool decimal = !text.empty() && text.find_first_not_of("0123456789.eE+-") == std::string::npos;
  errno = 0;
  char* end = nullptr;
  const double v = decimal ? std::strtod(text.c_str(), &end) : 0.0;
  if (!decimal || end != text.c_str() + text.size())
    throw UsageError(option + ": expected a number, found '" + text + "'");
  if (!std::isfinite(v) || (errno == ERANGE && std::fabs(v) > 1.0))
    throw UsageError(option + ": expected a finite number, found '" + text + "' (out of range)");
  return v;
}

CLI::Validator finite_number(double lo, double hi, bool lo_open, const std::string& what) {
  return CLI::Validator(
      [=](std::string& text) -> std::string {
        double v = 0;
        try {
          v = parse_number(text, "value");
        } catch (const UsageError&) {
          return "expected " + what + ", found '" + text + "'";
        }
        if (v > hi || v < lo || (lo_open && v == lo))
          return "expected " + what + ", found " + text;
        return "";
      },
      what);
}

std::vector<double> parse_list(const std::string& text, const std::string& option, int expected) {
  std::vector<double> values;
  std::stringstream ss(text);
  std::string item;
  while (std::getline(ss, item, ',')) values.push_back(parse_number(item, option));
  if (expected >= 0 && static_cast<int>(values.size()) != expected)
    throw UsageError(option + ": expected " + std::to_string(expected) + " comma-separated values, found " +
                     std::to_string(values.size()));
  return values;
}

int& exit_code() {
  static int code = 0;
  return code;
}

int run_guarded(const std::function<int()>& body) {
  try {
    return body();
  } catch (const SpecError& e) {
    std::cerr << e.what() << "\n";
    return kExitBadInput;
  } catch (const UsageError& e) {
    std::cerr << "furuta: error: " << e.what() << "\n";
    return kExitBadInput;
  } catch (const std::exception& e) {
    std::cerr << "furuta: error: " << e.what() << "\n";
    return kExitFailure;
  }
}

void write_files_atomically(const std::string& dir,
                            const std::vector<std::pair<std::string, std::string>>& files) {
  try {
    furuta::write_files_atomically(dir, files);
  } catch (const OutputError& e) {
    throw UsageError(e.what());
  }
}

}  // namespace furuta::cli
