// furuta chain --links N [-o FILE]: writes the spec of an n-link Furuta pendulum.
#include <fstream>
#include <iostream>

#include "cli_common.hpp"
#include "furuta/modeler/n_link_spec.hpp"

namespace furuta::cli {

void add_chain_command(CLI::App& app) {
  auto links = std::make_shared<int>(2);
  auto out = std::make_shared<std::string>();
  CLI::App* cmd = app.add_subcommand(
      "chain", "Write the spec of an n-link Furuta pendulum (slender bars), for scaling studies");
  cmd->add_option("-n,--links", *links, "Number of pendulum links (1 to 12)")
      ->check(CLI::Range(1, 12));
  CLI::Option* output = cmd->add_option("-o,--output", *out, "Output file (default: standard output)");
  cmd->callback([links, out, output] {
    exit_code() = run_guarded([&] {
      const std::string text = make_n_link_spec(*links);
      if (output->count() == 0) {
        std::cout << text;
        return 0;
      }
      const size_t slash = out->find_last_of('/');
      if (out->empty() || slash + 1 == out->size())
        throw UsageError("-o: expected a file name, found '" + *out + "'");
      write_files_atomically(slash == std::string::npos ? "." : out->substr(0, slash),
                             {{slash == std::string::npos ? *out : out->substr(slash + 1), text}});
      return 0;
    });
  });
}

}  // namespace furuta::cli
