// The plant data of a spec for the runtime: sensors, actuator and motor, with numbers.
#pragma once

#include "furuta/modeler/spec.hpp"
#include "furuta/runtime/model/plant_spec.hpp"

namespace furuta {

/// Sensors (joint index in q order, counts per revolution), the actuator (joint, torque
/// limit in N·m) and its motor (kt, resistance, kv, supply voltage, no-load current) of
/// the spec, every expression evaluated with the spec's parameter values.
PlantSpec to_plant_spec(const ModelSpec& spec);

}  // namespace furuta
