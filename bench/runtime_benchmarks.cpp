// Run-time benchmarks of the control library (furuta::runtime) on the example models, linked
// into furuta_benchmarks and registered at start-up. Names are <family>/<model>/<variant>;
// scripts/bench_report.py prints them with the ratios against each family's baseline:
//   dare/<model>/…      the LQR design about upright: ZOH at T = 0.01 s, the thesis's Q
//                       (nonlinear studies), R = 1
//     fixed_point         plain fixed-point Riccati iteration written here (baseline):
//                         P ← Q + AᵀPA − AᵀPB(R + BᵀPB)⁻¹BᵀPA from P = Q until the relative
//                         change ‖ΔP‖_F/‖P‖_F < 1e-12, then K
//     solve_dare          furuta::solve_dare (balancing + doubling + Newton refinement), then K
//     dlqr                furuta::dlqr (solve_dare, K and the closed-loop eigenvalues)
//   ekf/<model>/…       one filter sample, correct(y) + predict(u), replaying the readings
//                       and inputs of a closed-loop run of the model's scenario
//     kalman              the linear time-varying KalmanFilter on the upright (Φ, Γ) (baseline)
//     ekf                 the ExtendedKalmanFilter as the scenarios build it
//   loop/single/…       one closed-loop sample near upright
//     cvode_sample        the plant's CVODE integration over T alone, replaying the states and
//                         inputs of the recorded run (baseline)
//     closed_loop_sample  measure + EKF + LQR (EstimatorFeedbackController) + Plant::step,
//                         restarted every 1000 samples as run_10s
//   realtime/single/…   simulated seconds per wall second (counter realtime_factor)
//     run_10s             one 10 s run of the sensor-noise scenario (σ_v = 0.01 rad,
//                         512 counts), plant and controller built inside the timing
//     scenario_sensor_noise   furuta::run_scenario("sensor-noise"): design, 3 × 10 s runs,
//                         summaries (generated model)
//     scenario_sensor_noise_tape  the same on the interpreted ProgramModel (`furuta simulate`)
//   batch/single/…      1000 run_10s runs, seeds 1…1000, on std::threads (each worker its own
//                       model, plant and controller objects); counter runs_per_second
//     threads1 (baseline), threads2
//
// Before timing, each benchmark checks what it times and stops with SkipWithError when the
// check fails: the DARE variants must give the baseline's K (relative 1e-8), the replayed
// EKF must reproduce the run's estimates, run_10s must reproduce run_scenario's run, the
// closed loop must stay up, and the two-thread batch must give the one-thread batch's
// results run for run.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <array>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <memory>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

#include "bench_models.hpp"
#include "furuta/modeler/spec.hpp"
#include "furuta/tools/plant_from_spec.hpp"
#include "furuta/runtime/control/c2d.hpp"
#include "furuta/runtime/simulation/closed_loop.hpp"
#include "furuta/runtime/control/controllers.hpp"
#include "furuta/runtime/control/dare.hpp"
#include "furuta/runtime/estimation/ekf.hpp"
#include "furuta/runtime/model/generated_model.hpp"
#include "furuta/runtime/numerics/integrator.hpp"
#include "furuta/runtime/estimation/kalman.hpp"
#include "furuta/runtime/control/linearize.hpp"
#include "furuta/runtime/control/lqr.hpp"
#include "furuta/runtime/simulation/plant.hpp"
#include "furuta/tools/studies/scenarios.hpp"
#include "furuta/tools/program_model.hpp"
#include "furuta/tools/studies/thesis_defaults.hpp"

namespace furuta::bench {
namespace {

using Eigen::MatrixXd;
using Eigen::VectorXd;

constexpr double kSamplePeriod = 0.01;  // s
constexpr int kBatchRuns = 1000;

// --- The set-up of the scenarios ----------------------------------------------------------

/// The settings of the benchmarked run of a model's scenario.
struct RunSettings {
  double sensor_sigma = 0;    // σ_v, rad
  double actuator_sigma = 0;  // σ_w, N·m
  long counts = 0;            // encoder counts per revolution
  VectorXd x0;
  double duration = 0;        // s
};

/// What a scenario builds for a model: the design about upright and the run's settings.
struct Design {
  PlantSpec spec;
  Linearization lin;
  Discretization disc;
  MatrixXd Q, R;
  LqrResult lqr;
  double torque_limit = 0;
  RunSettings run;
};

template <class M>
const DynamicsModel& shared_model() {
  static const GeneratedModel<typename M::Generated> model;
  return model;
}

// single: the sensor-noise scenario's σ_v = 0.01 rad run (512 counts, no actuator noise,
// 0.1 rad on the pendulum, 10 s); double: double-lqr-ekf's Q2 = 1 run (σ_v = 0.001 rad,
// σ_w = 0.0001 N·m, 1024 counts, 0.02 rad on the first link, 15 s).
template <class M>
RunSettings run_settings();
template <>
RunSettings run_settings<Single>() {
  RunSettings r{0.01, 0.0, 512, VectorXd::Zero(4), 10.0};
  r.x0[2] = 0.1;
  return r;
}
template <>
RunSettings run_settings<Double>() {
  RunSettings r{0.001, 0.0001, 1024, VectorXd::Zero(6), 15.0};
  r.x0[2] = 0.02;
  return r;
}

template <class M>
const Design& design() {
  static const Design d = [] {
    const DynamicsModel& model = shared_model<M>();
    Design r;
    r.spec = to_plant_spec(load_spec(example_path(M::kSpec)));
    r.lin = linearize(model, VectorXd::Zero(model.num_states()),
                      VectorXd::Zero(model.num_inputs()));
    r.disc = c2d(r.lin.F, r.lin.G, kSamplePeriod);
    // The thesis's weights of the nonlinear studies: diag(1, 0, 1, 0) for the single
    // pendulum, diag(500, 0, 1000, 0, 1000, 0) for the double.
    r.Q = thesis_state_weights(model.num_joints(), false);
    r.R = MatrixXd::Identity(model.num_inputs(), model.num_inputs());
    r.lqr = dlqr(r.disc.Phi, r.disc.Gamma, r.Q, r.R);
    r.torque_limit = r.spec.actuator ? r.spec.actuator->torque_limit : 0.0;
    r.run = run_settings<M>();
    return r;
  }();
  return d;
}

PlantConfig plant_config(const Design& d, std::uint64_t seed,
                         PlantIntegrator integrator = PlantIntegrator::kCvode) {
  PlantConfig c;
  c.integrator = integrator;
  c.sample_period = kSamplePeriod;
  c.sensor_sigma = d.run.sensor_sigma;
  c.actuator_sigma = d.run.actuator_sigma;
  c.counts_per_rev = d.run.counts;
  c.seed = seed;
  return c;
}

/// The EKF of the scenarios (scenario_setup.cpp's make_ekf): W = max(σ_w, 10⁻³)² I,
/// V = σ_v² I + Δ²/12 + 10⁻¹² I, x̂(0) = 0, P(0) = 10⁻² I, the Linearized prediction.
std::unique_ptr<ExtendedKalmanFilter> make_ekf(const DynamicsModel& model, const Design& d,
                                               const Plant& plant) {
  const int nx = model.num_states(), ny = plant.num_outputs();
  const MatrixXd W = actuator_covariance(std::max(d.run.actuator_sigma, 1e-3), model.num_inputs());
  const MatrixXd V = sensor_covariance(d.run.sensor_sigma, plant.counts_per_rev(), true) +
                     MatrixXd::Identity(ny, ny) * 1e-12;
  EkfOptions o;
  o.sample_period = kSamplePeriod;
  return std::make_unique<ExtendedKalmanFilter>(model, plant.output_matrix(), W, V,
                                                VectorXd::Zero(nx), MatrixXd::Identity(nx, nx) * 1e-2,
                                                o);
}

/// LQR on the EKF's estimate, torque limited by the spec (scenario_setup.cpp's lqr_ekf).
std::unique_ptr<Controller> make_controller(const DynamicsModel& model, const Design& d,
                                            const Plant& plant) {
  return std::make_unique<EstimatorFeedbackController>(StateFeedbackLaw(d.lqr.K, d.torque_limit),
                                                       make_ekf(model, d, plant));
}

/// One run of the model's scenario with the given seed, as scenario::simulate runs it.
SimulationLog simulate_once(const DynamicsModel& model, const Design& d, std::uint64_t seed,
                            PlantIntegrator integrator = PlantIntegrator::kCvode) {
  Plant plant(model, d.spec, plant_config(d, seed, integrator));
  std::unique_ptr<Controller> controller = make_controller(model, d, plant);
  return run_closed_loop(plant, *controller, d.run.x0, d.run.duration);
}

/// Largest |θ| of the pendulum links over the rows, or +∞ when the run stopped early.
double max_pendulum_angle(const SimulationLog& log) {
  if (!log.stop_reason().empty()) return INFINITY;
  double m = 0;
  for (const LogRow& row : log.rows())
    for (Eigen::Index k = 2; k < row.x.size(); k += 2) m = std::max(m, std::abs(row.x[k]));
  return m;
}

double simulated_seconds(const SimulationLog& log) {
  return static_cast<double>(log.size()) * kSamplePeriod;
}

double relative_difference(const MatrixXd& got, const MatrixXd& want) {
  return (got - want).norm() / std::max(want.norm(), 1e-300);
}

// --- dare/<model>/… -----------------------------------------------------------------------

template <int N>
struct FixedPointResult {
  Eigen::Matrix<double, 1, N> K;
  int iterations = 0;
  bool converged = false;
};

/// The baseline: P ← Q + AᵀPA − AᵀPB(R + BᵀPB)⁻¹BᵀPA from P = Q, one input (m = 1),
/// fixed-size matrices, until ‖P⁺ − P‖_F / ‖P⁺‖_F < 1e-12; K = (R + BᵀPB)⁻¹BᵀPA.
template <int N>
FixedPointResult<N> fixed_point_dare(const Eigen::Matrix<double, N, N>& A,
                                     const Eigen::Matrix<double, N, 1>& B,
                                     const Eigen::Matrix<double, N, N>& Q, double R) {
  constexpr int kMaxIterations = 10000000;
  using Mat = Eigen::Matrix<double, N, N>;
  using Vec = Eigen::Matrix<double, N, 1>;
  FixedPointResult<N> r;
  Mat P = Q, Pn;
  for (r.iterations = 1; r.iterations <= kMaxIterations; ++r.iterations) {
    const Vec PB = P * B;
    const Vec AtPB = A.transpose() * PB;  // AᵀPB = (BᵀPA)ᵀ
    const double s = R + B.dot(PB);
    Pn.noalias() = A.transpose() * P * A;
    Pn += Q - AtPB * AtPB.transpose() / s;
    const double change = (Pn - P).norm() / Pn.norm();
    P = 0.5 * (Pn + Pn.transpose());
    if (change < 1e-12) {
      r.converged = true;
      break;
    }
  }
  const Vec PB = P * B;
  r.K = (A.transpose() * PB).transpose() / (R + B.dot(PB));
  return r;
}

template <class M>
FixedPointResult<2 * M::kJoints> fixed_point_of(const Design& d) {
  constexpr int N = 2 * M::kJoints;
  const Eigen::Matrix<double, N, N> A = d.disc.Phi, Q = d.Q;
  const Eigen::Matrix<double, N, 1> B = d.disc.Gamma;
  return fixed_point_dare<N>(A, B, Q, d.R(0, 0));
}

/// K = (R + BᵀXB)⁻¹BᵀXA.
MatrixXd gain_from(const Design& d, const MatrixXd& X) {
  const MatrixXd& A = d.disc.Phi;
  const MatrixXd& B = d.disc.Gamma;
  const MatrixXd XB = X * B;
  return (d.R + B.transpose() * XB).llt().solve(XB.transpose() * A);
}

/// Empty when the fixed-point K and dlqr's agree to 1e-8 (relative), else the message;
/// sets the counter K_rel_diff.
template <class M>
std::string check_gains(benchmark::State& st, const Design& d) {
  const FixedPointResult<2 * M::kJoints> fp = fixed_point_of<M>(d);
  if (!fp.converged) return "the fixed-point iteration did not converge";
  const double diff = relative_difference(MatrixXd(fp.K), d.lqr.K);
  st.counters["K_rel_diff"] = diff;
  if (!(diff <= 1e-8))
    return "the fixed-point K differs from dlqr's by " + std::to_string(diff) + " (relative)";
  return {};
}

template <class M>
void BM_dare_fixed_point(benchmark::State& st) {
  const Design& d = design<M>();
  const std::string err = check_gains<M>(st, d);
  if (!err.empty()) return st.SkipWithError(err.c_str());
  constexpr int N = 2 * M::kJoints;
  const Eigen::Matrix<double, N, N> A = d.disc.Phi, Q = d.Q;
  const Eigen::Matrix<double, N, 1> B = d.disc.Gamma;
  const double R = d.R(0, 0);
  int iterations = 0;
  for (auto _ : st) {
    benchmark::DoNotOptimize(A.data());
    const FixedPointResult<N> r = fixed_point_dare<N>(A, B, Q, R);
    iterations = r.iterations;
    benchmark::DoNotOptimize(r.K.data());
  }
  st.counters["riccati_iterations"] = iterations;
}

template <class M>
void BM_dare_solve(benchmark::State& st) {
  const Design& d = design<M>();
  const std::string err = check_gains<M>(st, d);
  if (!err.empty()) return st.SkipWithError(err.c_str());
  const RiccatiSolution check = solve_dare(d.disc.Phi, d.disc.Gamma, d.Q, d.R);
  if (!(relative_difference(gain_from(d, check.X), d.lqr.K) <= 1e-10))
    return st.SkipWithError("solve_dare's K differs from dlqr's");
  int iterations = 0, refinements = 0;
  for (auto _ : st) {
    const RiccatiSolution s = solve_dare(d.disc.Phi, d.disc.Gamma, d.Q, d.R);
    const MatrixXd K = gain_from(d, s.X);
    iterations = s.iterations;
    refinements = s.refinement_steps;
    benchmark::DoNotOptimize(K.data());
  }
  st.counters["doubling_steps"] = iterations;
  st.counters["newton_steps"] = refinements;
}

template <class M>
void BM_dlqr(benchmark::State& st) {
  const Design& d = design<M>();
  const std::string err = check_gains<M>(st, d);
  if (!err.empty()) return st.SkipWithError(err.c_str());
  for (auto _ : st) {
    const LqrResult r = dlqr(d.disc.Phi, d.disc.Gamma, d.Q, d.R);
    benchmark::DoNotOptimize(r.K.data());
  }
}

// --- ekf/<model>/… ------------------------------------------------------------------------

/// The times, true states, readings, commanded and applied inputs and EKF estimates of one
/// closed-loop run (seed 1) of the model's scenario.
struct Recording {
  std::vector<double> t;
  std::vector<VectorXd> x, y, u, u_applied, x_hat;
};

template <class M>
const Recording& recording() {
  static const Recording rec = [] {
    const DynamicsModel& model = shared_model<M>();
    const Design& d = design<M>();
    Recording r;
    const SimulationLog log = simulate_once(model, d, 1);
    for (const LogRow& row : log.rows()) {
      r.t.push_back(row.t);
      r.x.push_back(row.x);
      r.y.push_back(row.y);
      r.u.push_back(row.u);
      r.u_applied.push_back(row.u_applied);
      r.x_hat.push_back(row.x_hat);
    }
    return r;
  }();
  return rec;
}

/// Empty when a fresh filter replaying the recording reproduces the run's estimates.
template <class M>
std::string check_replay(const Recording& rec) {
  const DynamicsModel& model = shared_model<M>();
  const Design& d = design<M>();
  if (rec.y.size() < 100) return "the recorded run has fewer than 100 samples";
  const Plant plant(model, d.spec, plant_config(d, 1));
  std::unique_ptr<ExtendedKalmanFilter> ekf = make_ekf(model, d, plant);
  for (std::size_t k = 0; k < rec.y.size(); ++k) {
    const VectorXd& x_hat = ekf->correct(rec.y[k]);
    if (!(relative_difference(x_hat, rec.x_hat[k]) <= 1e-12))
      return "the replayed EKF differs from the run's at sample " + std::to_string(k);
    ekf->predict(rec.u[k]);
  }
  return {};
}

template <class M>
void BM_ekf(benchmark::State& st) {
  const DynamicsModel& model = shared_model<M>();
  const Design& d = design<M>();
  const Recording& rec = recording<M>();
  const std::string err = check_replay<M>(rec);
  if (!err.empty()) return st.SkipWithError(err.c_str());
  const Plant plant(model, d.spec, plant_config(d, 1));
  std::unique_ptr<ExtendedKalmanFilter> ekf = make_ekf(model, d, plant);
  const std::size_t n = rec.y.size();
  std::size_t k = 0;
  for (auto _ : st) {
    const VectorXd& x_hat = ekf->correct(rec.y[k]);
    benchmark::DoNotOptimize(x_hat.data());
    ekf->predict(rec.u[k]);
    if (++k == n) k = 0;  // the recording starts over; the filter runs on
  }
  st.counters["samples_replayed"] = static_cast<double>(n);
}

/// The linear time-varying Kalman filter on the upright (Φ, Γ), same D, W, V, x̂(0), P(0).
template <class M>
void BM_kalman(benchmark::State& st) {
  const DynamicsModel& model = shared_model<M>();
  const Design& d = design<M>();
  const Recording& rec = recording<M>();
  if (rec.y.size() < 100) return st.SkipWithError("the recorded run has fewer than 100 samples");
  const Plant plant(model, d.spec, plant_config(d, 1));
  const int nx = model.num_states(), ny = plant.num_outputs();
  const MatrixXd W = actuator_covariance(std::max(d.run.actuator_sigma, 1e-3), model.num_inputs());
  const MatrixXd V = sensor_covariance(d.run.sensor_sigma, plant.counts_per_rev(), true) +
                     MatrixXd::Identity(ny, ny) * 1e-12;
  KalmanFilter kf(d.disc.Phi, d.disc.Gamma, plant.output_matrix(), W, V, VectorXd::Zero(nx),
                  MatrixXd::Identity(nx, nx) * 1e-2);
  const std::size_t n = rec.y.size();
  std::size_t k = 0;
  for (auto _ : st) {
    const VectorXd& x_hat = kf.correct(rec.y[k]);
    benchmark::DoNotOptimize(x_hat.data());
    kf.predict(rec.u[k]);
    if (++k == n) k = 0;
  }
}

// --- loop/single/… ------------------------------------------------------------------------

/// The plant's integration alone, replaying the recorded run: a CvodeIntegrator with the
/// plant's settings (BDF, rtol 1e-8, atol 1e-10, the model's analytic Jacobian) restarted at
/// each sample's x(k), t_k and advanced over T with its applied τ(k) held, as Plant::step
/// does (without the sensors, the noise draws and the saturation). Counters: CVODE's steps, right-hand sides
/// and Jacobians per sample.
template <class M>
void BM_cvode_sample(benchmark::State& st) {
  const DynamicsModel& model = shared_model<M>();
  const Recording& rec = recording<M>();
  if (rec.x.size() < 100) return st.SkipWithError("the recorded run has fewer than 100 samples");
  const int nx = model.num_states();
  VectorXd u(model.num_inputs());
  std::vector<double> A(static_cast<std::size_t>(nx * nx)), B(static_cast<std::size_t>(nx)),
      f(static_cast<std::size_t>(nx));
  CvodeIntegrator ode(
      nx, [&](double, const double* x, double* xdot) { model.dynamics(x, u.data(), xdot); },
      [&](double, const double* x, double* J) {
        model.dynamics_jacobians(x, u.data(), f.data(), A.data(), B.data());
        for (int i = 0; i < nx; ++i)
          for (int j = 0; j < nx; ++j) J[i + nx * j] = A[static_cast<std::size_t>(i * nx + j)];
      },
      PlantConfig().cvode);
  VectorXd x(nx);
  // The replay must give the run's next state.
  u = rec.u_applied[0];
  ode.reset(rec.t[0], rec.x[0].data());
  ode.advance_to(rec.t[0] + kSamplePeriod, x.data());
  if (!(relative_difference(x, rec.x[1]) <= 1e-12))
    return st.SkipWithError("the replayed integration differs from the run's");
  const CvodeStats before = ode.stats();
  const std::size_t n = rec.x.size();
  std::size_t k = 0;
  for (auto _ : st) {
    u = rec.u_applied[k];
    ode.reset(rec.t[k], rec.x[k].data());
    ode.advance_to(rec.t[k] + kSamplePeriod, x.data());
    benchmark::DoNotOptimize(x.data());
    if (++k == n) k = 0;
  }
  const CvodeStats after = ode.stats();
  const double samples = static_cast<double>(st.iterations());
  st.counters["cvode_steps"] = static_cast<double>(after.steps - before.steps) / samples;
  st.counters["rhs_evals"] = static_cast<double>(after.rhs_evals - before.rhs_evals) / samples;
  st.counters["jac_evals"] = static_cast<double>(after.jac_evals - before.jac_evals) / samples;
  st.counters["realtime_factor"] =
      benchmark::Counter(samples * kSamplePeriod, benchmark::Counter::kIsRate);
}

/// One sample of the closed loop: measure, EstimatorFeedbackController::update (EKF correct,
/// LQR, EKF predict), Plant::step. Every run's length (1000 samples) the plant restarts at
/// x0 with a fresh controller, as in run_10s (the restart is timed, about 1/1000 of it).
/// Counters plant_us and controller_us split the sample by steady_clock readings.
template <class M>
void BM_closed_loop_sample(benchmark::State& st) {
  using Clock = std::chrono::steady_clock;
  const DynamicsModel& model = shared_model<M>();
  const Design& d = design<M>();
  const long samples_per_run = std::lround(d.run.duration / kSamplePeriod);
  Plant plant(model, d.spec, plant_config(d, 1));
  plant.reset(d.run.x0);
  std::unique_ptr<Controller> controller = make_controller(model, d, plant);
  double worst = 0, plant_s = 0, controller_s = 0;
  long k = 0;
  for (auto _ : st) {
    const Clock::time_point t0 = Clock::now();
    const VectorXd& y = plant.measure();
    ControlOutput out = controller->update(plant.time(), y);
    const Clock::time_point t1 = Clock::now();
    plant.step(out.u);
    const Clock::time_point t2 = Clock::now();
    controller_s += std::chrono::duration<double>(t1 - t0).count();
    plant_s += std::chrono::duration<double>(t2 - t1).count();
    benchmark::DoNotOptimize(out.x_hat.data());
    for (Eigen::Index j = 2; j < plant.state().size(); j += 2)
      worst = std::max(worst, std::abs(plant.state()[j]));
    if (++k == samples_per_run) {
      k = 0;
      plant.reset(d.run.x0);
      controller = make_controller(model, d, plant);
    }
  }
  if (!(worst <= 0.5)) return st.SkipWithError("the pendulum fell during the benchmark");
  const double n = static_cast<double>(st.iterations());
  st.counters["plant_us"] = 1e6 * plant_s / n;
  st.counters["controller_us"] = 1e6 * controller_s / n;
  st.counters["realtime_factor"] =
      benchmark::Counter(n * kSamplePeriod, benchmark::Counter::kIsRate);
}

// --- realtime/single/… --------------------------------------------------------------------

/// Empty when simulate_once reproduces run_scenario's run of the same settings and seed.
template <class M>
std::string check_against_scenario() {
  static const std::string result = [] {
    const DynamicsModel& model = shared_model<M>();
    const Design& d = design<M>();
    ScenarioOptions o;
    o.dt = kSamplePeriod;
    o.seed = 1;
    const ScenarioResult r = run_scenario("sensor-noise", model, d.spec, o);
    if (r.runs.size() != 3 || r.runs[1].sensor_noise != d.run.sensor_sigma ||
        r.runs[1].counts_per_rev != d.run.counts)
      return std::string("sensor-noise no longer has its σ_v = 0.01 rad run second");
    const SimulationLog mine = simulate_once(model, d, 1);
    const SimulationLog& theirs = r.runs[1].log;
    if (mine.size() != theirs.size() ||
        !(relative_difference(mine.final_state(), theirs.final_state()) <= 1e-12))
      return std::string("the bench's run differs from run_scenario's");
    return std::string();
  }();
  return result;
}

template <class M>
void BM_run_10s(benchmark::State& st) {
  const DynamicsModel& model = shared_model<M>();
  const Design& d = design<M>();
  const std::string err = check_against_scenario<M>();
  if (!err.empty()) return st.SkipWithError(err.c_str());
  double simulated = 0, worst = 0;
  for (auto _ : st) {
    const SimulationLog log = simulate_once(model, d, 1);
    simulated += simulated_seconds(log);
    worst = std::max(worst, max_pendulum_angle(log));
  }
  if (!(worst <= 0.5)) return st.SkipWithError("the pendulum fell");
  st.counters["realtime_factor"] = benchmark::Counter(simulated, benchmark::Counter::kIsRate);
}

/// Largest difference, over the samples of a run, between one sample of a CVODE plant and
/// one of an explicit Runge–Kutta plant from the run's state with its applied torque
/// (noise-free; each sample from the same state, since the open loop about upright is
/// unstable), relative to max(1, |x|).
double integrator_difference(const DynamicsModel& model, const Design& d, const SimulationLog& log) {
  PlantConfig c = plant_config(d, 1);
  c.sensor_sigma = c.actuator_sigma = 0;
  c.counts_per_rev = 0;
  c.torque_limit = 0;
  Plant a(model, d.spec, c);
  c.integrator = PlantIntegrator::kExplicitRk;
  Plant b(model, d.spec, c);
  double worst = 0;
  for (const LogRow& r : log.rows()) {
    a.reset(r.x, r.t);
    b.reset(r.x, r.t);
    a.step(r.u_applied);
    b.step(r.u_applied);
    const VectorXd diff = a.state() - b.state();
    for (Eigen::Index i = 0; i < diff.size(); ++i)
      worst = std::max(worst, std::fabs(diff[i]) / std::max(1.0, std::fabs(a.state()[i])));
  }
  return worst;
}

/// run_10s with the plant integrated by ARKODE's explicit 5(4) pair instead of CVODE. The
/// two integrators must agree along the run's torques to 1e-6.
template <class M>
void BM_run_10s_erk(benchmark::State& st) {
  const DynamicsModel& model = shared_model<M>();
  const Design& d = design<M>();
  const double agreement = integrator_difference(model, d, simulate_once(model, d, 1));
  if (!(agreement <= 1e-6))
    return st.SkipWithError(("the explicit Runge-Kutta plant differs from the CVODE plant by " +
                             std::to_string(agreement)).c_str());
  double simulated = 0, worst = 0;
  for (auto _ : st) {
    const SimulationLog log = simulate_once(model, d, 1, PlantIntegrator::kExplicitRk);
    simulated += simulated_seconds(log);
    worst = std::max(worst, max_pendulum_angle(log));
  }
  if (!(worst <= 0.5)) return st.SkipWithError("the pendulum fell");
  st.counters["realtime_factor"] = benchmark::Counter(simulated, benchmark::Counter::kIsRate);
  st.counters["max_state_diff_vs_cvode"] = agreement;
}

void run_scenario_benchmark(benchmark::State& st, const DynamicsModel& model, const Design& d) {
  ScenarioOptions o;
  o.dt = kSamplePeriod;
  o.seed = 1;
  double simulated = 0;
  std::size_t runs = 0;
  for (auto _ : st) {
    const ScenarioResult r = run_scenario("sensor-noise", model, d.spec, o);
    for (const ScenarioRun& run : r.runs) simulated += simulated_seconds(run.log);
    runs = r.runs.size();
  }
  st.counters["realtime_factor"] = benchmark::Counter(simulated, benchmark::Counter::kIsRate);
  st.counters["runs"] = static_cast<double>(runs);
}

template <class M>
void BM_scenario(benchmark::State& st) {
  run_scenario_benchmark(st, shared_model<M>(), design<M>());
}

template <class M>
void BM_scenario_interpreted(benchmark::State& st) {
  static const ProgramModel model = make_program_model(load_spec(example_path(M::kSpec)));
  run_scenario_benchmark(st, model, design<M>());
}

// --- batch/single/… -----------------------------------------------------------------------

/// Per run of a batch: the final pendulum angle (to compare batches run for run) and the
/// largest pendulum angle.
struct BatchResult {
  std::vector<double> final_angle, max_angle;
  double simulated = 0;
};

template <class M>
BatchResult run_batch(int workers) {
  const Design& d = design<M>();
  BatchResult r;
  r.final_angle.assign(kBatchRuns, 0.0);
  r.max_angle.assign(kBatchRuns, 0.0);
  std::vector<double> simulated(static_cast<std::size_t>(workers), 0.0);
  std::atomic<int> next{0};
  auto work = [&](int w) {
    const GeneratedModel<typename M::Generated> model;  // this worker's own
    for (int i; (i = next.fetch_add(1)) < kBatchRuns;) {
      const SimulationLog log = simulate_once(model, d, static_cast<std::uint64_t>(i) + 1);
      r.final_angle[static_cast<std::size_t>(i)] = log.final_state()[2];
      r.max_angle[static_cast<std::size_t>(i)] = max_pendulum_angle(log);
      simulated[static_cast<std::size_t>(w)] += simulated_seconds(log);
    }
  };
  std::vector<std::thread> threads;
  for (int w = 0; w < workers; ++w) threads.emplace_back(work, w);
  for (std::thread& t : threads) t.join();
  for (double s : simulated) r.simulated += s;
  return r;
}

// The last one-thread batch, for the two-thread batch's check and speed-up.
BatchResult g_one_thread;
double g_one_thread_seconds = 0;

template <class M>
void BM_batch(benchmark::State& st, int workers) {
  const std::string err = check_against_scenario<M>();
  if (!err.empty()) return st.SkipWithError(err.c_str());
  BatchResult r;
  double seconds = 0, simulated = 0;
  for (auto _ : st) {
    const auto start = std::chrono::steady_clock::now();
    r = run_batch<M>(workers);
    seconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    simulated += r.simulated;
  }
  seconds /= static_cast<double>(st.iterations());
  if (workers == 1) {
    g_one_thread = r;
    g_one_thread_seconds = seconds;
  } else if (!g_one_thread.final_angle.empty()) {
    if (g_one_thread.final_angle != r.final_angle)
      return st.SkipWithError("the batch's runs differ from the one-thread batch's");
    st.counters["speedup_vs_1_thread"] = g_one_thread_seconds / seconds;
  }
  int upright = 0;
  for (double m : r.max_angle) upright += m <= 0.5 ? 1 : 0;
  st.counters["runs_per_second"] = benchmark::Counter(
      static_cast<double>(kBatchRuns) * static_cast<double>(st.iterations()),
      benchmark::Counter::kIsRate);
  st.counters["realtime_factor"] = benchmark::Counter(simulated, benchmark::Counter::kIsRate);
  st.counters["runs_stayed_up"] = upright;
  st.counters["workers"] = workers;
}

// --- Registration -------------------------------------------------------------------------

template <class M>
void register_design_and_filter() {
  const std::string m = M::kName;
  benchmark::RegisterBenchmark(("dare/" + m + "/fixed_point").c_str(), BM_dare_fixed_point<M>)
      ->Unit(benchmark::kMicrosecond);
  benchmark::RegisterBenchmark(("dare/" + m + "/solve_dare").c_str(), BM_dare_solve<M>)
      ->Unit(benchmark::kMicrosecond);
  benchmark::RegisterBenchmark(("dare/" + m + "/dlqr").c_str(), BM_dlqr<M>)
      ->Unit(benchmark::kMicrosecond);
  benchmark::RegisterBenchmark(("ekf/" + m + "/kalman").c_str(), BM_kalman<M>)
      ->Unit(benchmark::kMicrosecond);
  benchmark::RegisterBenchmark(("ekf/" + m + "/ekf").c_str(), BM_ekf<M>)
      ->Unit(benchmark::kMicrosecond);
}

bool register_runtime_benchmarks() {
  register_design_and_filter<Single>();
  register_design_and_filter<Double>();
  benchmark::RegisterBenchmark("loop/single/cvode_sample", BM_cvode_sample<Single>)
      ->Unit(benchmark::kMicrosecond);
  benchmark::RegisterBenchmark("loop/single/closed_loop_sample", BM_closed_loop_sample<Single>)
      ->Unit(benchmark::kMicrosecond);
  benchmark::RegisterBenchmark("realtime/single/run_10s", BM_run_10s<Single>)
      ->Unit(benchmark::kMillisecond)
      ->UseRealTime();
  benchmark::RegisterBenchmark("realtime/single/run_10s_erk", BM_run_10s_erk<Single>)
      ->Unit(benchmark::kMillisecond)
      ->UseRealTime();
  benchmark::RegisterBenchmark("realtime/single/scenario_sensor_noise", BM_scenario<Single>)
      ->Unit(benchmark::kMillisecond)
      ->UseRealTime();
  benchmark::RegisterBenchmark("realtime/single/scenario_sensor_noise_tape",
                               BM_scenario_interpreted<Single>)
      ->Unit(benchmark::kMillisecond)
      ->UseRealTime();
  // One batch per repetition; process CPU time, so that cpu_time / real_time shows the cores
  // in use.
  benchmark::RegisterBenchmark("batch/single/threads1",
                               [](benchmark::State& st) { BM_batch<Single>(st, 1); })
      ->Unit(benchmark::kMillisecond)
      ->Iterations(1)
      ->UseRealTime()
      ->MeasureProcessCPUTime();
  benchmark::RegisterBenchmark("batch/single/threads2",
                               [](benchmark::State& st) { BM_batch<Single>(st, 2); })
      ->Unit(benchmark::kMillisecond)
      ->Iterations(1)
      ->UseRealTime()
      ->MeasureProcessCPUTime();
  return true;
}

[[maybe_unused]] const bool kRegistered = register_runtime_benchmarks();

}  // namespace
}  // namespace furuta::bench
