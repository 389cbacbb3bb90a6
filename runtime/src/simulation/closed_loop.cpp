#include "furuta/runtime/simulation/closed_loop.hpp"

#include <cmath>
#include <stdexcept>

namespace furuta {

SimulationLog run_closed_loop(Plant& plant, Controller& controller, const Eigen::VectorXd& x0,
                              double duration, double t0, double divergence_limit) {
  if (!(duration >= 0.0) || !std::isfinite(duration))
    throw std::invalid_argument("run_closed_loop: duration must be finite and >= 0, got " +
                                std::to_string(duration));
  const DynamicsModel& model = plant.model();
  const int nx = model.num_states(), nu = model.num_inputs();
  std::vector<std::string> outputs;
  const std::vector<std::string> joints = model.joint_names();
  for (int j : plant.measured_joints()) outputs.push_back("y_" + joints[static_cast<size_t>(j)]);
  SimulationLog log(model.state_names(), outputs, nu);

  plant.reset(x0, t0);
  const long n = std::lround(duration / plant.sample_period());
  for (long k = 0; k < n; ++k) {
    LogRow row;
    row.t = plant.time();
    row.x = plant.state();
    if (!(row.x.cwiseAbs().maxCoeff() <= divergence_limit)) {
      log.set_stop_reason("the state left |x| <= " + std::to_string(divergence_limit) +
                          " at t = " + std::to_string(row.t) + " s");
      break;
    }
    row.y = plant.measure();
    ControlOutput out;
    try {
      out = controller.update(row.t, row.y);
    } catch (const std::runtime_error& e) {
      log.set_stop_reason(std::string("controller failed at t = ") + std::to_string(row.t) +
                          " s: " + e.what());
      break;
    }
    if (out.u.size() != nu)
      throw std::invalid_argument("run_closed_loop: the controller returned u of size " +
                                  std::to_string(out.u.size()) + ", expected " +
                                  std::to_string(nu));
    if (out.x_hat.size() != 0 && out.x_hat.size() != nx)
      throw std::invalid_argument("run_closed_loop: the controller returned x_hat of size " +
                                  std::to_string(out.x_hat.size()) + ", expected " +
                                  std::to_string(nx) + " or 0");
    try {
      plant.step(out.u);
    } catch (const std::runtime_error& e) {
      log.set_stop_reason(std::string("plant integration failed at t = ") +
                          std::to_string(row.t) + " s: " + e.what());
      break;
    }
    row.u = std::move(out.u);
    row.x_hat = std::move(out.x_hat);
    row.u_applied = plant.applied_input();
    row.mode = out.mode;
    row.energy = model.energy(row.x);
    row.potential = model.potential(row.x);
    log.append(std::move(row));
  }
  log.set_final(plant.time(), plant.state());
  return log;
}

}  // namespace furuta
