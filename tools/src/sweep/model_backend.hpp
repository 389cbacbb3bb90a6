// The model a study's runs use, with parameters that change from run to run (private to the
// tools library): the spec's generated C++ compiled and loaded, or its kernels interpreted
// (ProgramModel). Both take a parameter by name; derived parameters follow.
#pragma once

#include <memory>
#include <string>

#include "furuta/modeler/spec.hpp"
#include "furuta/runtime/model/model.hpp"
#include "furuta/tools/sweep/study_runner.hpp"

namespace furuta::sweep {

class ParametricModel {
 public:
  virtual ~ParametricModel() = default;
  virtual const DynamicsModel& model() const = 0;
  /// Sets an independent spec parameter; std::invalid_argument when the dynamics do not have it.
  virtual void set(const std::string& name, double value) = 0;
  /// A copy with its own parameters (a worker's plant model).
  virtual std::unique_ptr<ParametricModel> clone() const = 0;
  /// "compiled" or "interpreted".
  virtual std::string backend() const = 0;
};

/// kAuto: compiled when the host compiler builds the model, interpreted otherwise.
/// @throws std::runtime_error with the compiler's message for kCompiled when it fails.
std::unique_ptr<ParametricModel> make_parametric_model(const ModelSpec& spec, ModelBackend backend);

}  // namespace furuta::sweep
