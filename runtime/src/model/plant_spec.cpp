#include "furuta/runtime/model/plant_spec.hpp"

#include <cmath>

namespace furuta {

double MotorSpec::ke() const { return kv_rpm_per_volt > 0 ? 60.0 / (2 * M_PI * kv_rpm_per_volt) : 0.0; }

}  // namespace furuta

namespace furuta {

Eigen::MatrixXd PlantSpec::measurement_matrix(int num_joints) const {
  std::vector<int> joints;
  for (const SensorSpec& s : sensors) joints.push_back(s.joint);
  if (joints.empty())
    for (int k = 0; k < num_joints; ++k) joints.push_back(k);
  Eigen::MatrixXd D = Eigen::MatrixXd::Zero(static_cast<Eigen::Index>(joints.size()), 2 * num_joints);
  for (size_t i = 0; i < joints.size(); ++i) D(static_cast<Eigen::Index>(i), 2 * joints[i]) = 1;
  return D;
}

}  // namespace furuta
