// A spec read at run time as a runtime model: the generated kernels interpreted
// (ProgramModel, no compiler needed), the plant data, and the operating point named by --at.
#pragma once

#include <memory>
#include <string>

#include "cli_common.hpp"
#include "furuta/runtime/model/plant_spec.hpp"
#include "furuta/tools/program_model.hpp"

namespace furuta::cli {

struct LoadedModel {
  ModelSpec spec;
  std::unique_ptr<ProgramModel> model;
  PlantSpec plant;
};

LoadedModel load_model(const SpecOptions& options);

/// The state named by --at: "upright", "downward" or comma-separated joint angles (rad).
/// Throws UsageError if it is not an equilibrium of the model (with u = 0).
Eigen::VectorXd operating_point(const DynamicsModel& model, const std::string& at);

/// Adds --at (default upright) and --dt (default 0.01 s) to a subcommand.
void add_operating_point_options(CLI::App& cmd, std::string& at, double& dt);

}  // namespace furuta::cli
