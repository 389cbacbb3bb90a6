// The kernels of a model as a runtime Tape (furuta/runtime/tape.hpp): the same straight-line
// program that generated C++ is emitted from, for TapeModel to interpret.
#pragma once

#include "furuta/modeler/codegen.hpp"
#include "furuta/runtime/model/plant_spec.hpp"
#include "furuta/tools/tape.hpp"

namespace furuta {

/// Converts `program` (built from `model`) to a Tape. Parameters keep their spec values
/// (after overrides) unless the program was built with baked parameters.
Tape make_tape(const SymbolicModel& model, const Program& program);

/// derive + build_program (double, symbolic parameters) + make_tape.
Tape make_tape(const ModelSpec& spec);

/// Sensors, actuator and motor of the spec, with numbers.
PlantSpec to_plant_spec(const ModelSpec& spec);

}  // namespace furuta
