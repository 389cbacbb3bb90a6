// furuta: from a DH spec file to symbolic dynamics, generated C++, and control studies.
#include <CLI/CLI.hpp>

#include <iostream>

#include "cli_common.hpp"

#ifndef FURUTA_VERSION
#define FURUTA_VERSION "0.0.0"
#endif

int main(int argc, char** argv) {
  CLI::App app{"furuta " FURUTA_VERSION
               ": models, code and controllers for n-link rotary (Furuta) pendulums.\n"
               "Every command that takes a SPEC accepts --set NAME=VALUE to override a "
               "parameter.\nExit codes: 0 ok, 1 failure, 2 bad input.",
               "furuta"};
  app.set_version_flag("--version", FURUTA_VERSION);
  app.require_subcommand(1);
  furuta::cli::add_generate_command(app);
  furuta::cli::add_inspect_command(app);
  furuta::cli::add_eval_command(app);
  furuta::cli::add_verify_command(app);
  furuta::cli::add_chain_command(app);
  furuta::cli::add_linearize_command(app);
  furuta::cli::add_lqr_command(app);
  furuta::cli::add_place_command(app);
  furuta::cli::add_simulate_command(app);
  furuta::cli::add_plan_command(app);
  furuta::cli::add_sweep_command(app);
  furuta::cli::add_excite_command(app);
  furuta::cli::add_identify_command(app);
  // A first word that is not an option must name a command ("furuta sweeps --help" would
  // otherwise print the general help and succeed).
  if (argc > 1 && argv[1][0] != '-') {
    bool known = false;
    for (const CLI::App* sub : app.get_subcommands([](CLI::App*) { return true; }))
      known = known || sub->get_name() == argv[1];
    if (!known) {
      std::cerr << "furuta: error: unknown command '" << argv[1]
                << "' (furuta --help lists the commands)\n";
      return furuta::cli::kExitBadInput;
    }
  }
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::Success& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    app.exit(e);
    return furuta::cli::kExitBadInput;
  }
  return furuta::cli::exit_code();
}
