// Proof that a model is right: the checks behind `furuta verify`, run on any spec.
//
// At `samples` random states (angles uniform in [−π, π], velocities in [−5, 5] rad/s,
// inputs in [−τ_max, τ_max] or [−5, 5] N·m, seeded):
//  - equivalence: the generated C++ (compiled with the host compiler and loaded) against
//    the symbolic model (GiNaC evaluation) against an independent numeric implementation
//    (RigidBodyModel: CRBA for H, recursive Newton–Euler for h and g, ABA for q̈) —
//    H, h, g, Q, q̈, T, U; error = ‖a − b‖∞ / ‖b‖∞ per quantity (‖a − b‖∞ where b = 0),
//    worst over quantities and states;
//  - physics: H symmetric positive definite; Ḣ − 2C skew-symmetric (C from Christoffel
//    symbols); h = C q̇; dE/dt = q̇ᵀQ;
//  - analytic Jacobians ∂f/∂x, ∂f/∂u of the generated code against central differences;
//  - energy conservation: the friction-free (viscous, Coulomb and offset terms zero),
//    torque-free generated model integrated by
//    CVODE (BDF, rtol = atol = 1e−12, analytic Jacobian) for 10 s: relative drift;
//  - the generated files compile without warnings under -Wall -Wextra -Wpedantic.
#pragma once

#include <string>
#include <vector>

#include "furuta/modeler/spec.hpp"

namespace furuta {

struct VerifyOptions {
  int samples = 1000;
  unsigned seed = 1;
  bool compile = true;          ///< compile and check the generated code
  std::string compiler;         ///< C++ compiler; "" = $CXX, else the build's compiler
  std::string work_dir;         ///< where to compile; "" = a fresh temporary directory
  /// Parameter overrides applied to the compiled code only (NAME=VALUE): makes the
  /// equivalence checks fail on purpose, to show that they can.
  std::vector<std::string> compiled_overrides;
};

struct VerifyCheck {
  std::string name;
  double worst = 0;        ///< worst error (or the check's figure of merit)
  double tolerance = 0;    ///< passes when worst ≤ tolerance
  bool passed = false;
  bool skipped = false;
  std::string note;        ///< e.g. where the worst error occurred, or why skipped
};

struct VerifyReport {
  std::string model;
  int samples = 0;
  std::vector<VerifyCheck> checks;
  bool passed() const;
};

VerifyReport verify_model(const ModelSpec& spec, const VerifyOptions& options);

}  // namespace furuta
