// Test logs for identification: the spec's plant (runtime Plant, the spec's kernels
// interpreted by ProgramModel) driven open loop from hanging at rest by a sum of sines,
// written in the project's CSV log format.
#pragma once

#include <cmath>
#include <filesystem>
#include <string>
#include <vector>

#include "furuta/modeler/spec.hpp"
#include "furuta/runtime/simulation/closed_loop.hpp"
#include "furuta/tools/plant_from_spec.hpp"
#include "furuta/tools/program_model.hpp"

namespace furuta::test {

struct Sine {
  double amplitude, frequency, phase;  // N·m, Hz, rad
};

/// u(t) = Σ A sin(2π f t + φ), the same on every input; ignores the readings.
class SineTorque final : public Controller {
 public:
  SineTorque(std::vector<Sine> sines, int nu) : sines_(std::move(sines)), nu_(nu) {}
  ControlOutput update(double t, const Eigen::VectorXd&) override {
    double u = 0;
    for (const Sine& s : sines_) u += s.amplitude * std::sin(2 * M_PI * s.frequency * t + s.phase);
    return {Eigen::VectorXd::Constant(nu_, u), {}, kModeOpenLoop};
  }

 private:
  std::vector<Sine> sines_;
  int nu_;
};

/// The default excitation: three sines between 0.4 and 2.1 Hz, at most 1.86 N·m.
inline std::vector<Sine> default_sines() {
  return {{0.9, 0.4, 0.0}, {0.6, 1.3, 1.0}, {0.36, 2.1, 2.0}};
}

/// A plant configuration: 1 kHz, ideal sensors, no noise, tight integration tolerances
/// (ARKODE's explicit 5(4) pair at rtol 1e-12, atol 1e-14).
inline PlantConfig ideal_config() {
  PlantConfig c;
  c.sample_period = 1e-3;
  c.integrator = PlantIntegrator::kExplicitRk;
  c.erk.rtol = 1e-12;
  c.erk.atol = 1e-14;
  c.counts_per_rev = 0;
  return c;
}

/// Simulates `duration` s from hanging at rest (every pendulum angle π) and writes the
/// CSV log to `path`.
inline void write_simulated_log(const ModelSpec& spec, const PlantConfig& config,
                                const std::vector<Sine>& sines, double duration,
                                const std::filesystem::path& path) {
  const ProgramModel model = make_program_model(spec);
  Plant plant(model, to_plant_spec(spec), config);
  SineTorque u(sines, model.num_inputs());
  Eigen::VectorXd x0 = Eigen::VectorXd::Zero(2 * model.num_joints());
  for (int i = 1; i < model.num_joints(); ++i) x0(2 * i) = M_PI;
  const SimulationLog log = run_closed_loop(plant, u, x0, duration);
  if (!log.stop_reason().empty()) throw std::runtime_error("simulation stopped: " + log.stop_reason());
  log.write_csv(path.string());
}

}  // namespace furuta::test
