#include "cli_model.hpp"

#include <cmath>

#include "furuta/tools/plant_from_spec.hpp"
#include "furuta/tools/program_model.hpp"
#include "furuta/runtime/control/linearize.hpp"

namespace furuta::cli {

LoadedModel load_model(const SpecOptions& options) {
  LoadedModel m{load(options), nullptr, {}};
  m.model = std::make_unique<ProgramModel>(make_program_model(m.spec));
  m.plant = to_plant_spec(m.spec);
  return m;
}

Eigen::VectorXd operating_point(const DynamicsModel& model, const std::string& at) {
  Eigen::VectorXd x;
  try {
    x = equilibrium(model, at);
  } catch (const std::invalid_argument& e) {
    throw UsageError(std::string("--at: ") + e.what());
  }
  const double residual = equilibrium_residual(model, x, Eigen::VectorXd::Zero(model.num_inputs()));
  if (residual > 1e-9)
    throw UsageError("--at " + at + ": expected an equilibrium, found |f(x, 0)| = " +
                     std::to_string(residual));
  return x;
}

void add_operating_point_options(CLI::App& cmd, std::string& at, double& dt) {
  cmd.add_option("--at", at,
                 "Operating point: upright (all links up), downward (all hanging), or joint "
                 "angles in rad, e.g. 0,0,3.14159 (default upright)");
  cmd.add_option("--dt", dt, "Sample period of the zero-order hold, s (default 0.01)")
      ->check(finite_number(0, 10, true, "a sample period in (0, 10] s"));
}

}  // namespace furuta::cli
