// furuta inspect SPEC [--latex | --base-parameters]: the derived equations, readable, or the
// base inertial parameters (cmd_inspect_base.cpp).
#include <iostream>

#include "cli_common.hpp"
#include "furuta/modeler/present.hpp"

namespace furuta::cli {

std::string base_parameters_text(const ModelSpec& spec,
                                 const std::string& regressor_dir);  // cmd_inspect_base.cpp

void add_inspect_command(CLI::App& app) {
  struct Options {
    SpecOptions spec;
    bool latex = false;
    bool base_parameters = false;
    std::string regressor_dir;
  };
  auto o = std::make_shared<Options>();
  CLI::App* cmd = app.add_subcommand(
      "inspect", "Print the derived H(q), h(q, qd), g(q), Q and the energy, as text or LaTeX");
  add_spec_options(*cmd, o->spec);
  cmd->add_flag("--latex", o->latex, "LaTeX (aligned environments) instead of plain text");
  cmd->add_flag("--base-parameters", o->base_parameters,
                "The base inertial parameters: combinations, values, count and numerical rank")
      ->excludes("--latex");
  cmd->add_option("--regressor-out", o->regressor_dir,
                  "With --base-parameters: write the generated Y_base(q, qd, qdd, sigma) "
                  "(<spec>_regressor.hpp/.cpp) to this directory")
      ->needs("--base-parameters");
  cmd->callback([o] {
    exit_code() = run_guarded([o] {
      if (o->base_parameters) {
        std::cout << base_parameters_text(load(o->spec), o->regressor_dir);
        return 0;
      }
      DeriveOptions d;
      d.jacobians = false;
      const SymbolicModel model = derive(load(o->spec), d);
      const Presentation p = present(model);
      std::cout << (o->latex ? presentation_latex(model, p) : presentation_text(model, p));
      return 0;
    });
  });
}

}  // namespace furuta::cli
