// A sampled simulation of the rig: the nonlinear model integrated by CVODE between samples,
// with a zero-order-hold input, actuator saturation and disturbance, torque pulses, and
// noisy quantised encoders.
//
// Sample k at t_k = t0 + k T. The reading y(k) is formed when the plant reaches t_k; then
// step(u(k)) applies, over [t_k, t_k + T),
//   τ(k) = sat(u(k) + w(k)),   w(k) ~ N(0, σ_w²) per input (drawn once per sample),
//   sat(τ) = max(−τmax, min(τmax, τ)), τmax the spec's torque limit or the config's
//   override (none if 0),
// held constant (ZOH), plus the torque pulses active in the sample (external torques on a
// joint, not limited by the motor, entering as q̈ += H(q)⁻¹ e_j τ_pulse). CVODE (BDF, the
// model's analytic Jacobian, rtol 1e-8, atol 1e-10 by default) — or, with
// PlantIntegrator::kExplicitRk, ARKODE's explicit 5(4) pair at the same tolerances — is
// restarted at t_k and at every pulse edge inside the sample, since the right-hand side
// jumps there.
//
// Readings, per sensor j of the spec on joint q_j, with Δ = 2π/counts (counts from the spec,
// or PlantConfig::counts_per_rev for every sensor; 0 = ideal, no quantisation) and
// v ~ N(0, σ_v²) drawn once per sample:
//   EncoderNoise::NoiseThenCount:  y = Q(q_j + v)   (the reading is always a whole count)
//   EncoderNoise::CountThenNoise:  y = Q(q_j) + v   (an incremental encoder counts the true
//                                                     angle; the noise is added to the count)
//   EncoderRounding::Nearest:  Q(θ) = Δ·round(θ/Δ)  (|Q(θ) − θ| ≤ Δ/2)
//   EncoderRounding::Floor:    Q(θ) = Δ·floor(θ/Δ)  (an incremental encoder's count of the
//                                                     edges passed, 0 ≤ θ − Q(θ) < Δ)
// Angles are not wrapped: encoders count whole revolutions. A spec without sensors measures
// every joint (as PlantSpec::measurement_matrix), ideally unless counts_per_rev is set.
// During a pulse CVODE's Newton matrix uses the model's Jacobian without the pulse term
// (an approximation that affects only the convergence rate, not the accuracy).
//
// Random numbers: each noise source has its own NoiseStream (random.hpp) from the config's
// seed: input i uses stream kActuatorStream + i, sensor j stream kSensorStream + j, so a
// change of σ_w leaves the sensor noise sequence unchanged and vice versa. reset() restarts
// every stream, so the same seed and inputs reproduce the run bit for bit.
#pragma once

#include <Eigen/Dense>

#include <cstdint>
#include <memory>
#include <optional>
#include <vector>

#include "furuta/runtime/numerics/erk_integrator.hpp"
#include "furuta/runtime/numerics/integrator.hpp"
#include "furuta/runtime/model/model.hpp"
#include "furuta/runtime/model/plant_spec.hpp"

namespace furuta {

/// An external torque pulse on a joint: amplitude N·m over [start, start + duration).
struct TorquePulse {
  double start = 0.0;      ///< s
  double duration = 0.0;   ///< s
  double amplitude = 0.0;  ///< N·m
  int joint = 0;           ///< joint index into q (0 = the arm)
};

enum class EncoderNoise { NoiseThenCount, CountThenNoise };
enum class EncoderRounding { Nearest, Floor };

/// kCvode: SUNDIALS CVODE (BDF, Newton with the analytic Jacobian); kExplicitRk: SUNDIALS
/// ARKODE's explicit Cash–Karp 5(4) pair (erk_integrator.hpp), several times faster per
/// sample for these non-stiff models at the same tolerances.
enum class PlantIntegrator { kCvode, kExplicitRk };

struct PlantConfig {
  double sample_period = 0.01;  ///< T, s
  PlantIntegrator integrator = PlantIntegrator::kCvode;
  /// CVODE settings: BDF, rtol 1e-8, atol 1e-10, 10⁵ steps per sample, no step limit.
  CvodeOptions cvode{1e-8, 1e-10, CvodeMethod::BDF, 100000, 0.0};
  /// ARKODE settings (kExplicitRk): rtol 1e-8, atol 1e-10.
  ErkOptions erk{1e-8, 1e-10, 100000};
  double actuator_sigma = 0.0;  ///< σ_w, N·m, per input
  double sensor_sigma = 0.0;    ///< σ_v, rad, per sensor
  /// Overrides every sensor's counts per revolution; 0 = ideal sensors; unset = the spec's.
  std::optional<long> counts_per_rev;
  EncoderNoise encoder_noise = EncoderNoise::NoiseThenCount;
  EncoderRounding encoder_rounding = EncoderRounding::Nearest;
  /// Overrides the spec's torque limit (N·m, 0 = none); unset = the spec's.
  std::optional<double> torque_limit;
  std::vector<TorquePulse> pulses;
  std::uint64_t seed = 1;
};

inline constexpr std::uint64_t kActuatorStream = 0x100;
inline constexpr std::uint64_t kSensorStream = 0x200;

class Plant {
 public:
  /// The model is held by reference and must outlive the plant. The state starts at x = 0,
  /// t = 0 until reset().
  /// @throws std::invalid_argument when the sample period is not positive and finite, a σ
  /// is negative or not finite, a count or torque limit is negative, a sensor, actuator or
  /// pulse names a joint outside the model, or a pulse has a negative duration or a
  /// non-finite field.
  Plant(const DynamicsModel& model, const PlantSpec& spec, const PlantConfig& config = {});
  ~Plant();
  Plant(Plant&&) noexcept;
  Plant& operator=(Plant&&) noexcept;

  /// Restarts at (t0, x0) (nx entries) and restarts the noise streams; forms y(0).
  /// @throws std::invalid_argument for a wrong size or a non-finite entry.
  void reset(const Eigen::VectorXd& x0, double t0 = 0.0);
  /// The reading y(k) at the current sample (ny entries, one per sensor, in spec order).
  const Eigen::VectorXd& measure() const;
  /// Applies u(k) (nu entries) over the sample and advances to t_{k+1}; forms y(k+1).
  /// @throws std::invalid_argument for a wrong size or a non-finite entry;
  /// std::runtime_error when CVODE fails.
  void step(const Eigen::VectorXd& u);

  const Eigen::VectorXd& state() const;
  double time() const;
  long sample_index() const;
  /// τ(k) = sat(u + w) of the last step (zero before the first).
  const Eigen::VectorXd& applied_input() const;
  /// The actuator disturbance w(k) of the last step.
  const Eigen::VectorXd& actuator_disturbance() const;

  const DynamicsModel& model() const;
  const PlantConfig& config() const;
  /// D (ny×nx) with y ≈ D x.
  const Eigen::MatrixXd& output_matrix() const;
  /// The counts per revolution in use, per sensor (0 = ideal).
  const std::vector<long>& counts_per_rev() const;
  /// The measured joints, per sensor.
  const std::vector<int>& measured_joints() const;
  /// The torque limit in use (0 = none).
  double torque_limit() const;
  double sample_period() const;
  int num_outputs() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace furuta
