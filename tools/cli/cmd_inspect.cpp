// furuta inspect SPEC [--latex]: the derived equations, readable.
#include <iostream>

#include "cli_common.hpp"
#include "furuta/modeler/present.hpp"

namespace furuta::cli {

void add_inspect_command(CLI::App& app) {
  struct Options {
    SpecOptions spec;
    bool latex = false;
  };
  auto o = std::make_shared<Options>();
  CLI::App* cmd = app.add_subcommand(
      "inspect", "Print the derived H(q), h(q, qd), g(q), Q and the energy, as text or LaTeX");
  add_spec_options(*cmd, o->spec);
  cmd->add_flag("--latex", o->latex, "LaTeX (aligned environments) instead of plain text");
  cmd->callback([o] {
    exit_code() = run_guarded([o] {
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
