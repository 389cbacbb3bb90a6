// Excitation trajectories for identifying the inertial and friction parameters of a Furuta
// chain (the base parameters of base_parameters.hpp).
//
// Only the arm is actuated, so the excitation is a torque, not a trajectory: a finite
// Fourier series with zero mean,
//   u(t) = Σ_{k=1..N} a_k sin(k ω t) + b_k cos(k ω t),   ω = 2π / P,
// applied from hanging at rest (x0 = the model's "downward" equilibrium, linearize.hpp) to the
// spec's nominal model, simulated by the runtime's Plant (ideal sensors, no noise, ZOH at
// the sample period T_s, default 1 ms). Row k of the log holds x(t_k) and u(t_k).
//
// Figure of merit: the 2-norm condition number σ_max / σ_min of the stacked base regressor
//   W = [Y_base(q_k, q̇_k, q̈_k, σ_k)]_k   ((n · samples) × n_base),
// q̈_k from the model, f(x_k, u_k) (the acceleration just after t_k, where the ZOH input u_k
// acts), σ_k,i = tanh(q̇_k,i / v_i) with v_i the spec's friction smoothing of joint i.
// Y_base is the columns of the regressor that find_base_parameters keeps (regressor.hpp), in
// the units of the spec (no column scaling), as in Gautier and Khalil's criterion. A small
// condition number bounds the amplification of torque and measurement errors into the least
// squares estimate of π_base from W π_base = [B u_k]_k.
//
// Limits, checked at every sample: |u_k| ≤ torque limit, |q̇_k,i| ≤ max_speed for every
// joint, |θ1_k| ≤ arm_travel (θ1 the arm, q_0, starting at 0). The torque limit is kept
// exactly by scaling: the optimiser's coefficients c are scaled by min(1, limit / max_k |u_c(t_k)|)
// (the series is linear in c). Speed and travel enter as a penalty: an infeasible run scores
//   J = kInfeasible + Σ_limits max(0, peak / limit − 1)
// (kInfeasible = 100, above log10 of any condition number met), a feasible one
//   J = log10 cond(W),
// so the optimiser (nelder_mead.hpp) is pulled back into the feasible set and, inside it,
// minimises the condition number. A run whose peak exceeds 4 × a limit (or whose integration
// fails) is stopped there.
#pragma once

#include <Eigen/Dense>

#include <cmath>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "furuta/modeler/base_parameters.hpp"
#include "furuta/modeler/regressor.hpp"
#include "furuta/modeler/spec.hpp"
#include "furuta/runtime/model/model.hpp"
#include "furuta/runtime/model/plant_spec.hpp"
#include "furuta/runtime/simulation/plant.hpp"
#include "furuta/runtime/simulation/simulation_log.hpp"

namespace furuta {

/// u(t) = Σ_k a_k sin(k ω t) + b_k cos(k ω t), ω = 2π / period; a, b of size N ≥ 1.
struct FourierTorque {
  double period = 1.0;  ///< P, s
  Eigen::VectorXd a, b;
  double operator()(double t) const;
  int harmonics() const { return static_cast<int>(a.size()); }
  /// [a; b] (2N) and back.
  Eigen::VectorXd coefficients() const;
  static FourierTorque from_coefficients(double period, const Eigen::VectorXd& c);
};

struct ExcitationLimits {
  double torque = 0.0;       ///< N·m, > 0
  double max_speed = 20.0;   ///< rad/s, every joint
  double arm_travel = M_PI;  ///< rad, |θ1| either way
};

struct ExcitationOptions {
  double duration = 10.0;        ///< T, s, > 0
  double sample_period = 0.001;  ///< T_s, s
  int harmonics = 5;             ///< N ≥ 1
  double period = 0.0;           ///< P, s; 0 = duration / 2
  std::uint64_t seed = 1;        ///< initial guess and the optimiser's restarts
  int evaluations = 300;         ///< simulations the optimiser may run
  /// During the optimisation W stacks every `stride`-th sample only (the simulation is at
  /// every sample all the same); the reported condition numbers use every sample.
  int stride = 10;
  PlantIntegrator integrator = PlantIntegrator::kExplicitRk;
  ExcitationLimits limits;
};

/// One simulated excitation and its figures.
struct ExcitationRun {
  FourierTorque torque;     ///< as applied (after the torque scaling)
  SimulationLog log;
  /// cond(W) to 10 significant digits (+inf when rank deficient or stopped early). Rounded
  /// because W's entries differ between processes in their last bits, so that the optimiser's
  /// path and the output are the same on every run.
  double condition = 0.0;
  int rank = 0;             ///< numerical rank of W (relative tolerance 1e-12)
  double peak_torque = 0.0;       ///< max_k |u_k|
  Eigen::VectorXd peak_speed;     ///< max_k |q̇_k,i| per joint
  double peak_travel = 0.0;       ///< max_k |θ1_k|
  bool feasible = false;          ///< every limit kept (and the run complete)
  bool completed = false;         ///< ran for the whole duration
  double score = 0.0;             ///< J above
};

struct ExcitationResult {
  ExcitationRun initial, optimised;  ///< at every sample
  int evaluations = 0;               ///< simulations of the optimiser (initial guess's search included)
  int runs = 0;                      ///< Nelder–Mead runs (1 + restarts)
};

/// The model, its regressor and base parameters, and the simulation of excitations.
class ExcitationDesign {
 public:
  /// `model` is held by reference and must outlive this object; it must have one input.
  /// @throws std::invalid_argument when the model has more than one input or fewer than two
  /// joints (no pendulum to hang), or the spec and model disagree in their joints.
  ExcitationDesign(const ModelSpec& spec, const DynamicsModel& model, const PlantSpec& plant);

  /// Simulates `torque` scaled into the torque limit (none if already within), W at every
  /// `stride`-th sample. @throws std::invalid_argument for bad options (as optimise).
  ExcitationRun simulate(const FourierTorque& torque, const ExcitationOptions& options, int stride) const;

  /// The initial guess (a_k, b_k ~ N(0, 1) / k from the seed, scaled into the torque limit,
  /// then halved until speed and travel are kept, at most 30 times), then Nelder–Mead on
  /// the 2N coefficients (steps 0.2 · limit / k) from it with 3 restarts.
  /// @throws std::invalid_argument for duration ≤ 0, harmonics < 1, period ≤ 0 after the
  /// default, a harmonic at or above the Nyquist frequency (N / P ≥ 1 / (2 T_s)), a limit ≤ 0,
  /// evaluations < 1, stride < 1, sample period ≤ 0 or > duration.
  ExcitationResult optimise(const ExcitationOptions& options) const;

  /// W of a log (every `stride`-th row; q̈ from f(x, u_applied)).
  Eigen::MatrixXd stacked_base_regressor(const SimulationLog& log, int stride = 1) const;

  const Regressor& regressor() const { return *regressor_; }
  const BaseParameters& base() const { return base_; }
  /// x0: hanging at rest.
  const Eigen::VectorXd& initial_state() const { return x0_; }

 private:
  const DynamicsModel& model_;
  PlantSpec plant_;
  std::unique_ptr<Regressor> regressor_;
  std::unique_ptr<RegressorEvaluator> evaluator_;
  BaseParameters base_;
  std::vector<double> smoothing_;
  Eigen::VectorXd x0_;
};

/// σ_max / σ_min of W (+inf when σ_min ≤ 1e-12 σ_max or W is empty); `rank` (optional) the
/// number of singular values above that threshold.
double condition_number(const Eigen::MatrixXd& W, int* rank = nullptr);

/// The checks of `optimise` on its options, with the period defaulted (throws as there).
ExcitationOptions validated(const ExcitationOptions& options);

}  // namespace furuta
