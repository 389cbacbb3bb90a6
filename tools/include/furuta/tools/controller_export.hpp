// `furuta generate SPEC --controller [CONFIG]`: the controller for firmware as dependency-free
// C++17 through templates/controller.in.{hpp,cpp}, with the data it needs computed here by
// the runtime (double precision) and baked in:
//   the LQR gain K from the DARE of the ZOH discretisation about upright at the sample period;
//   the EKF's noise covariances W = σ_w², V = σ_v² + Δ²/12 (Δ = 2π/counts) and P̂(0);
//   the swing-up's energies U_h (pendulum horizontal) and E_d, and the sign of the coupling
//   κ = H21 at upright (which way the arm must accelerate to pump energy);
//   the spec's torque limit, encoders and motor.
// The model kernels the controller calls (dynamics_jacobians, total_energy) are written too,
// with parameters baked in, in the controller's scalar type.
#pragma once

#include <string>

#include "furuta/tools/controller_config.hpp"
#include "furuta/modeler/emit_cpp.hpp"

namespace furuta {

struct ControllerFiles {
  GeneratedFiles model;       ///< <base>.hpp/.cpp
  GeneratedFiles controller;  ///< <base>_controller.hpp/.cpp
};

/// Throws SpecError (file "controller config" or the spec) when the model cannot have this
/// controller: not one actuated joint, no pendulum link, no encoder with counts, no torque
/// limit, weights of the wrong size.
ControllerFiles generate_controller(const ModelSpec& spec, const ControllerConfig& config,
                                    const std::string& basename = "");

}  // namespace furuta
