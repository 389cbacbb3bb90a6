#include "furuta/tools/plant_from_spec.hpp"

#include <algorithm>

namespace furuta {

PlantSpec to_plant_spec(const ModelSpec& spec) {
  PlantSpec p;
  p.name = spec.name;
  const std::vector<int> rows = spec.joint_rows();
  for (int r : rows) p.joint_names.push_back(spec.rows[r].name);
  auto joint_of_row = [&](int row) {
    return static_cast<int>(std::find(rows.begin(), rows.end(), row) - rows.begin());
  };
  for (const Sensor& s : spec.sensors) p.sensors.push_back({joint_of_row(s.row), s.counts_per_rev});
  if (spec.actuator) {
    ActuatorSpec a;
    a.joint = joint_of_row(spec.actuator->row);
    a.torque_limit = spec.evaluate(spec.actuator->torque_limit);
    if (spec.actuator->motor) {
      const Motor& m = *spec.actuator->motor;
      MotorSpec ms;
      ms.kt = spec.evaluate(m.kt);
      ms.resistance = spec.evaluate(m.resistance);
      ms.kv_rpm_per_volt = spec.evaluate(m.kv);
      ms.supply_voltage = spec.evaluate(m.supply_voltage);
      ms.no_load_current = spec.evaluate(m.no_load_current);
      a.motor = ms;
    }
    p.actuator = a;
  }
  return p;
}

}  // namespace furuta
