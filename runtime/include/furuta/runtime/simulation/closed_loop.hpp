// The sampled control loop: a Controller reads the plant's sensors once per sample and
// returns the input to hold over it; run_closed_loop drives a Plant with it and logs.
//
// Sample k (t_k = t0 + k T), in the thesis's order (§2.1.2):
//   y(k) = plant.measure()                      noisy, quantised readings
//   {u(k), x̂(k), mode} = controller.update(t_k, y(k))
//   plant.step(u(k))                            τ = sat(u + w) held over [t_k, t_{k+1})
// and the log gets the row (t_k, x(k), x̂(k), y(k), u(k), τ(k), mode, E(x(k))).
#pragma once

#include <Eigen/Dense>

#include <string>

#include "furuta/runtime/simulation/plant.hpp"
#include "furuta/runtime/simulation/simulation_log.hpp"

namespace furuta {

struct ControlOutput {
  Eigen::VectorXd u;      ///< input to hold over the sample (nu)
  Eigen::VectorXd x_hat;  ///< the state estimate used (nx), empty when there is none
  int mode = 0;           ///< controller mode, logged (e.g. ControlMode)
};

/// Modes reported by the controllers of controllers.hpp.
enum ControlMode : int { kModeOpenLoop = 0, kModeStateFeedback = 1 };

class Controller {
 public:
  virtual ~Controller() = default;
  /// Called once per sample with the time t_k and the reading y(k).
  virtual ControlOutput update(double t, const Eigen::VectorXd& y) = 0;
};

/// Resets the plant to (t0, x0), runs round(duration / T) samples and returns the log (with
/// the final state at t0 + N T). The controller is used as given (construct a fresh one per
/// run). @throws std::invalid_argument for a negative or non-finite duration, a wrong size
/// of x0, or a controller output of the wrong size; whatever the plant or controller throw.
/// The run stops early, with SimulationLog::stop_reason() set, when a state leaves
/// |x_i| ≤ divergence_limit or is not finite (the plant has run away), or when the plant or
/// the controller throws std::runtime_error (an integrator failure, a filter whose
/// covariance lost its meaning): the rows so far are kept.
SimulationLog run_closed_loop(Plant& plant, Controller& controller, const Eigen::VectorXd& x0,
                              double duration, double t0 = 0.0, double divergence_limit = 1e4);

}  // namespace furuta
