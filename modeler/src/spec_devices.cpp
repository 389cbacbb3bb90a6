// `sensors:` (encoders on revolute joints) and `actuator:` (torque limit and DC motor).
#include "spec_builder.hpp"

#include <cctype>

namespace furuta::detail {
namespace {

const std::vector<std::string> kSensorKeys = {"joint", "counts_per_rev"};
const std::vector<std::string> kActuatorKeys = {"joint", "torque_limit", "motor"};
const std::vector<std::string> kMotorKeys = {"kt", "resistance", "kv", "supply_voltage",
                                             "no_load_current"};
// Counts per revolution: an encoder is read as a 32-bit counter, whose differences and quarter
// turn (the exported controller's jump guard) must stay well inside int32.
constexpr long kMaxCounts = 1L << 30;

}  // namespace

/// The row a sensor or the actuator names; must be a revolute row (actuated if asked).
int SpecBuilder::joint_reference(const YamlMap& map, bool must_be_actuated) const {
  const YamlEntry& joint = map.require("joint", "the name of a revolute DH row");
  const std::string key = map.path("joint");
  const std::string expected =
      must_be_actuated ? "an actuated revolute joint (" + revolute_names(true) + ")"
                       : "a revolute joint (" + revolute_names(false) + ")";
  if (!joint.value.IsScalar()) ctx.fail(joint.value_at, key, expected, describe(joint.value));
  const std::string name = joint.value.Scalar();
  const int row = find_row(name);
  if (row < 0) {
    std::vector<std::string> names;
    for (const DhRow& r : spec.rows) names.push_back(r.name);
    const std::string hint = closest_match(name, names);
    ctx.fail(joint.value_at, key, expected + (hint.empty() ? "" : "; did you mean '" + hint + "'?"),
             "unknown joint '" + name + "'");
  }
  const DhRow& r = spec.rows[static_cast<std::size_t>(row)];
  if (r.type != JointType::kRevolute)
    ctx.fail(joint.value_at, key, expected, "'" + name + "', a fixed row");
  if (must_be_actuated && !r.actuated)
    ctx.fail(joint.value_at, key, expected, "'" + name + "', a joint that is not actuated");
  return row;
}

void SpecBuilder::read_sensors(const YamlMap& root) {
  const YamlEntry* entry = root.find("sensors");
  if (entry == nullptr || entry->value.IsNull()) return;
  require_list(ctx, entry->value, "sensors", "sensors ({joint: NAME, counts_per_rev: N})",
               entry->value_at, true);
  for (std::size_t i = 0; i < entry->value.size(); ++i) {
    const std::string path = "sensors[" + std::to_string(i) + "]";
    const YamlMap map(ctx, entry->value[i], path, kSensorKeys, "a sensor", entry->value_at);
    Sensor s;
    s.where = map.where();
    s.row = joint_reference(map, false);
    s.joint = spec.rows[static_cast<std::size_t>(s.row)].name;
    for (const Sensor& other : spec.sensors) {
      if (other.row == s.row) {
        ctx.fail(map.require("joint", "").value_at, map.path("joint"), "one sensor per joint",
                 "a second sensor on '" + s.joint + "' (first at line " +
                     std::to_string(other.where.line) + ")");
      }
    }
    if (const YamlEntry* counts = map.find("counts_per_rev")) {
      const std::string text = counts->value.IsScalar() ? counts->value.Scalar() : "";
      std::size_t start = !text.empty() && text[0] == '+' ? 1 : 0;
      bool integer = text.size() > start && text.size() - start <= 11;
      for (std::size_t k = start; integer && k < text.size(); ++k)
        integer = std::isdigit(static_cast<unsigned char>(text[k])) != 0;
      const long long value = integer ? std::stoll(text.substr(start)) : 0;  // ≤ 11 digits: fits
      if (integer && value <= kMaxCounts) s.counts_per_rev = static_cast<long>(value);
      if (!integer || value > kMaxCounts) {
        const bool negative = !text.empty() && text[0] == '-';
        ctx.fail(counts->value_at, map.path("counts_per_rev"),
                 "a non-negative integer number of counts per revolution, at most 2^30 "
                 "(0 = ideal sensor)",
                 describe(counts->value) + (negative ? ", a negative number" : ""));
      }
    }
    spec.sensors.push_back(std::move(s));
  }
}

void SpecBuilder::read_actuator(const YamlMap& root) {
  const YamlEntry* entry = root.find("actuator");
  if (entry == nullptr) return;
  const YamlMap map(ctx, *entry, "actuator", kActuatorKeys, "the actuator");
  Actuator a;
  a.where = map.where();
  a.row = joint_reference(map, true);
  a.joint = spec.rows[static_cast<std::size_t>(a.row)].name;
  a.torque_limit = required_expression(map, "torque_limit", "the torque saturation in N*m, > 0");
  if (const YamlEntry* motor = map.find("motor")) {
    const YamlMap m(ctx, *motor, map.path("motor"), kMotorKeys,
                    "a DC motor ({kt, resistance, kv, supply_voltage, no_load_current})");
    Motor data;
    data.where = m.where();
    data.kt = required_expression(m, "kt", "torque constant in N*m/A");
    data.resistance = required_expression(m, "resistance", "armature resistance in ohm");
    data.kv = required_expression(m, "kv", "speed constant in rpm/V");
    data.supply_voltage = required_expression(m, "supply_voltage", "supply voltage in V");
    data.no_load_current = optional_expression(m, "no_load_current");
    a.motor = std::move(data);
  }
  spec.actuator = std::move(a);
}

}  // namespace furuta::detail
