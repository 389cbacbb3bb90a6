// `furuta generate SPEC --controller [CONFIG]`: the controller for firmware as dependency-free
// C++17. The controller itself is the header-only code of firmware/include/furuta/firmware/
// (written beside the generated files, under furuta/firmware/); templates/controller.in.hpp
// gives it the constants of this model and config, templates/controller.in.cpp instantiates
// it. The constants are computed here by the runtime (double precision) and baked in:
//   the LQR gain K from the DARE of the ZOH discretisation about upright at the sample period;
//   the EKF's noise covariances W = σ_w², V = σ_v² + Δ²/12 (Δ = 2π/counts) and P̂(0);
//   the swing-up's terms as the runtime's SwingUpLaw computes them on the model: U_h (pendulum
//   horizontal), E_d, the sign of the coupling κ = H21 at upright (which way the arm must
//   accelerate to pump energy), ω_c², 2 ζ_c ω_c;
//   the spec's torque limit, encoders and motor.
// The model kernels the controller calls (dynamics_jacobians, total_energy) are written too,
// with parameters baked in, in the controller's scalar type.
#pragma once

#include <string>
#include <utility>
#include <vector>

#include "furuta/tools/controller_config.hpp"
#include "furuta/modeler/emit_cpp.hpp"

namespace furuta {

struct ControllerFiles {
  GeneratedFiles model;       ///< <base>.hpp/.cpp
  GeneratedFiles controller;  ///< <base>_controller.hpp/.cpp
  /// The header-only controller (file name, text), to be written to furuta/firmware/<name>
  /// under the output directory, which then compiles on its own.
  std::vector<std::pair<std::string, std::string>> firmware_headers;
};

/// Throws SpecError (file "controller config" or the spec) when the model cannot have this
/// controller: not one actuated joint, no pendulum link, no encoder with counts, no torque
/// limit, weights of the wrong size.
ControllerFiles generate_controller(const ModelSpec& spec, const ControllerConfig& config,
                                    const std::string& basename = "");

}  // namespace furuta
