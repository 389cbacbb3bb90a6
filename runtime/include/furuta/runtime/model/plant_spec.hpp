// What the runtime needs to know of a rig beyond its dynamics: sensors, actuator, motor.
// Plain data, filled from a spec by furuta::to_plant_spec (modeler) or by hand.
#pragma once

#include <Eigen/Dense>

#include <optional>
#include <string>
#include <vector>

namespace furuta {

struct SensorSpec {
  int joint = 0;              ///< index into q
  long counts_per_rev = 0;    ///< 0 = ideal (no quantisation)
};

/// DC motor: τ = Kt i, V = R i + Ke θ̇ with Ke = 60 / (2π Kv) (Kv in rpm/V).
struct MotorSpec {
  double kt = 0;              ///< N·m/A
  double resistance = 0;      ///< Ω
  double kv_rpm_per_volt = 0; ///< rpm/V
  double supply_voltage = 0;  ///< V
  double no_load_current = 0; ///< A
  double ke() const;          ///< back-EMF constant, V·s/rad
};

struct ActuatorSpec {
  int joint = 0;                 ///< index into q
  double torque_limit = 0;       ///< N·m, |τ| ≤ limit; 0 = none
  std::optional<MotorSpec> motor;
};

struct PlantSpec {
  std::string name;
  std::vector<std::string> joint_names;
  std::vector<SensorSpec> sensors;     ///< measured joints, in spec order
  std::optional<ActuatorSpec> actuator;

  /// y = D x for position measurements: one row per sensor (all joints if there is no
  /// sensor), selecting θ_k from x = [θ0, θ̇0, θ1, θ̇1, …]; D is (sensors × 2·num_joints).
  Eigen::MatrixXd measurement_matrix(int num_joints) const;
};

}  // namespace furuta
