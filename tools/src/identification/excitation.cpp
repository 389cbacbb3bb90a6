#include "furuta/tools/identification/excitation.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <limits>
#include <stdexcept>

#include "furuta/runtime/control/linearize.hpp"
#include "furuta/runtime/numerics/random.hpp"
#include "furuta/tools/identification/nelder_mead.hpp"

namespace furuta {
namespace {

constexpr double kInfeasible = 100.0;
constexpr double kStopFactor = 4.0;
constexpr std::uint64_t kInitialStream = 0x4558;

// v to `digits` significant digits (finite v; others unchanged).
double round_significant(double v, int digits) {
  if (!std::isfinite(v) || v == 0) return v;
  char b[40];
  std::snprintf(b, sizeof b, "%.*e", digits - 1, v);
  return std::strtod(b, nullptr);
}

std::string num(double v) {
  char b[32];
  std::snprintf(b, sizeof b, "%g", v);
  return b;
}

}  // namespace

double FourierTorque::operator()(double t) const {
  const double w = 2.0 * M_PI / period;
  double u = 0.0;
  for (Eigen::Index k = 0; k < a.size(); ++k) {
    const double arg = static_cast<double>(k + 1) * w * t;
    u += a[k] * std::sin(arg) + b[k] * std::cos(arg);
  }
  return u;
}

Eigen::VectorXd FourierTorque::coefficients() const {
  Eigen::VectorXd c(a.size() + b.size());
  c << a, b;
  return c;
}

FourierTorque FourierTorque::from_coefficients(double period, const Eigen::VectorXd& c) {
  if (c.size() < 2 || c.size() % 2 != 0)
    throw std::invalid_argument("FourierTorque: expected 2N >= 2 coefficients, found " + std::to_string(c.size()));
  FourierTorque f;
  f.period = period;
  f.a = c.head(c.size() / 2);
  f.b = c.tail(c.size() / 2);
  return f;
}

double condition_number(const Eigen::MatrixXd& W, int* rank) {
  if (rank) *rank = 0;
  if (W.size() == 0) return std::numeric_limits<double>::infinity();
  const Eigen::VectorXd s = Eigen::BDCSVD<Eigen::MatrixXd>(W).singularValues();
  const double smax = s[0], threshold = 1e-12 * smax;
  int r = 0;
  for (Eigen::Index i = 0; i < s.size(); ++i) r += s[i] > threshold ? 1 : 0;
  if (rank) *rank = r;
  if (!(smax > 0) || r < std::min(W.rows(), W.cols())) return std::numeric_limits<double>::infinity();
  return smax / s[s.size() - 1];
}

ExcitationOptions validated(const ExcitationOptions& options) {
  ExcitationOptions o = options;
  auto finite_positive = [](double v) { return std::isfinite(v) && v > 0; };
  if (!finite_positive(o.duration)) throw std::invalid_argument("duration: expected a number > 0 s, found " + num(o.duration));
  if (!finite_positive(o.sample_period) || o.sample_period > o.duration)
    throw std::invalid_argument("sample period: expected a number in (0, duration] s, found " + num(o.sample_period));
  if (o.harmonics < 1) throw std::invalid_argument("harmonics: expected at least 1, found " + std::to_string(o.harmonics));
  if (o.period == 0.0) o.period = o.duration / 2.0;
  if (!finite_positive(o.period)) throw std::invalid_argument("period: expected a number > 0 s, found " + num(o.period));
  const double nyquist = 0.5 / o.sample_period;
  if (o.harmonics / o.period >= nyquist)
    throw std::invalid_argument("harmonics: the highest, " + num(o.harmonics / o.period) +
                                " Hz (N / P), must be below the Nyquist frequency " + num(nyquist) + " Hz");
  if (!finite_positive(o.limits.torque))
    throw std::invalid_argument("torque limit: expected a number > 0 N*m, found " + num(o.limits.torque));
  if (!finite_positive(o.limits.max_speed))
    throw std::invalid_argument("max speed: expected a number > 0 rad/s, found " + num(o.limits.max_speed));
  if (!finite_positive(o.limits.arm_travel))
    throw std::invalid_argument("arm travel: expected a number > 0 rad, found " + num(o.limits.arm_travel));
  if (o.evaluations < 1) throw std::invalid_argument("evaluations: expected at least 1, found " + std::to_string(o.evaluations));
  if (o.stride < 1) throw std::invalid_argument("stride: expected at least 1, found " + std::to_string(o.stride));
  return o;
}

ExcitationDesign::ExcitationDesign(const ModelSpec& spec, const DynamicsModel& model, const PlantSpec& plant)
    : model_(model), plant_(plant) {
  if (model.num_inputs() != 1)
    throw std::invalid_argument("excitation: expected one actuated joint (the arm), found " +
                                std::to_string(model.num_inputs()));
  if (model.num_joints() < 2)
    throw std::invalid_argument("excitation: expected a pendulum link to hang (two joints or more), found " +
                                std::to_string(model.num_joints()) + " joint");
  if (static_cast<int>(spec.joint_rows().size()) != model.num_joints())
    throw std::invalid_argument("excitation: the spec and the model differ in their joints");
  regressor_ = std::make_unique<Regressor>(derive_regressor(spec));
  evaluator_ = std::make_unique<RegressorEvaluator>(*regressor_);
  base_ = find_base_parameters(*regressor_);
  for (int j : spec.joint_rows()) smoothing_.push_back(spec.evaluate(spec.rows[static_cast<std::size_t>(j)].smoothing));
  x0_ = equilibrium(model, "downward");
}

Eigen::MatrixXd ExcitationDesign::stacked_base_regressor(const SimulationLog& log, int stride) const {
  if (stride < 1) throw std::invalid_argument("stacked_base_regressor: expected stride >= 1");
  const int n = model_.num_joints();
  const std::size_t rows = (log.size() + static_cast<std::size_t>(stride) - 1) / static_cast<std::size_t>(stride);
  Eigen::MatrixXd W(static_cast<Eigen::Index>(rows) * n, static_cast<Eigen::Index>(base_.base.size()));
  Eigen::VectorXd q(n), qd(n), qdd(n), sigma(n), xdot(2 * n);
  Eigen::Index r = 0;
  for (std::size_t k = 0; k < log.size(); k += static_cast<std::size_t>(stride)) {
    const LogRow& row = log.rows()[k];
    model_.dynamics(row.x.data(), row.u_applied.data(), xdot.data());
    for (int i = 0; i < n; ++i) {
      q[i] = row.x[2 * i];
      qd[i] = row.x[2 * i + 1];
      qdd[i] = xdot[2 * i + 1];
      sigma[i] = std::tanh(qd[i] / smoothing_[static_cast<std::size_t>(i)]);
    }
    W.middleRows(r, n) = base_regressor(evaluator_->evaluate(q, qd, qdd, sigma), base_);
    r += n;
  }
  return W;
}

ExcitationRun ExcitationDesign::simulate(const FourierTorque& torque_in, const ExcitationOptions& options,
                                         int stride) const {
  const ExcitationOptions o = validated(options);
  const ExcitationLimits& lim = o.limits;
  const long samples = std::max(1L, std::lround(o.duration / o.sample_period));
  const int n = model_.num_joints();

  ExcitationRun run{torque_in, SimulationLog(model_.state_names(), {}, 1), 0.0, 0, 0.0, Eigen::VectorXd::Zero(n),
                    0.0, false, false, 0.0};
  double peak = 0.0;
  for (long k = 0; k < samples; ++k) peak = std::max(peak, std::abs(torque_in(static_cast<double>(k) * o.sample_period)));
  if (peak > lim.torque) {
    const double s = lim.torque / peak;
    run.torque.a *= s;
    run.torque.b *= s;
  }

  PlantConfig config;
  config.sample_period = o.sample_period;
  config.integrator = o.integrator;
  config.counts_per_rev = 0;
  config.torque_limit = lim.torque;
  Plant plant(model_, plant_, config);
  std::vector<std::string> outputs;
  const std::vector<std::string> joints = model_.joint_names();
  for (int j : plant.measured_joints()) outputs.push_back("y_" + joints[static_cast<std::size_t>(j)]);
  run.log = SimulationLog(model_.state_names(), outputs, 1);
  plant.reset(x0_, 0.0);

  Eigen::VectorXd u(1);
  run.completed = true;
  for (long k = 0; k < samples; ++k) {
    const Eigen::VectorXd& x = plant.state();
    LogRow row;
    row.t = plant.time();
    row.x = x;
    row.y = plant.measure();
    u[0] = run.torque(row.t);
    row.u = u;
    run.peak_torque = std::max(run.peak_torque, std::abs(u[0]));
    for (int i = 0; i < n; ++i) run.peak_speed[i] = std::max(run.peak_speed[i], std::abs(x[2 * i + 1]));
    run.peak_travel = std::max(run.peak_travel, std::abs(x[0]));
    row.energy = model_.energy(x);
    row.potential = model_.potential(x);
    if (run.peak_speed.maxCoeff() > kStopFactor * lim.max_speed || run.peak_travel > kStopFactor * lim.arm_travel) {
      run.log.set_stop_reason("a limit exceeded " + num(kStopFactor) + " times at t = " + num(row.t) + " s");
      run.completed = false;
      break;
    }
    try {
      plant.step(u);
    } catch (const std::runtime_error& e) {
      run.log.set_stop_reason(std::string("integration failed at t = ") + num(row.t) + " s: " + e.what());
      run.completed = false;
      break;
    }
    row.u_applied = plant.applied_input();
    run.log.append(std::move(row));
  }
  if (run.completed) run.log.set_final(plant.time(), plant.state());

  const double excess = std::max(0.0, run.peak_speed.maxCoeff() / lim.max_speed - 1.0) +
                        std::max(0.0, run.peak_travel / lim.arm_travel - 1.0) +
                        std::max(0.0, run.peak_torque / lim.torque - 1.0);
  run.feasible = run.completed && excess == 0.0;
  // Rounded: W's entries differ between processes in their last bits (the regressor's
  // evaluation), so that the score and the output are the same on every run.
  run.condition = run.completed ? round_significant(condition_number(stacked_base_regressor(run.log, stride), &run.rank), 10)
                                : std::numeric_limits<double>::infinity();
  if (!run.feasible)
    run.score = kInfeasible + excess + (run.completed ? 0.0 : kStopFactor);
  else
    run.score = std::isfinite(run.condition) ? std::log10(run.condition) : kInfeasible;
  return run;
}

ExcitationResult ExcitationDesign::optimise(const ExcitationOptions& options) const {
  const ExcitationOptions o = validated(options);
  const int N = o.harmonics;
  int evaluations = 0;

  // Initial guess: a_k, b_k ~ N(0, 1) / k, into the torque limit, halved until feasible.
  NoiseStream random(o.seed, kInitialStream);
  Eigen::VectorXd c(2 * N), step(2 * N);
  for (int k = 0; k < N; ++k) {
    c[k] = random.standard_normal() / (k + 1);
    c[N + k] = random.standard_normal() / (k + 1);
    step[k] = step[N + k] = 0.2 * o.limits.torque / (k + 1);
  }
  ExcitationRun guess = simulate(FourierTorque::from_coefficients(o.period, c), o, o.stride);
  ++evaluations;
  for (int h = 0; h < 30 && !guess.feasible; ++h) {
    c = 0.5 * guess.torque.coefficients();
    guess = simulate(FourierTorque::from_coefficients(o.period, c), o, o.stride);
    ++evaluations;
  }
  c = guess.torque.coefficients();

  NelderMeadOptions nm;
  nm.max_evaluations = std::max(1, o.evaluations - evaluations);
  nm.restarts = 3;
  nm.seed = o.seed;
  nm.f_tolerance = 1e-4;
  nm.x_tolerance = 1e-4 * o.limits.torque;
  const NelderMeadResult best = nelder_mead(
      [&](const Eigen::VectorXd& x) { return simulate(FourierTorque::from_coefficients(o.period, x), o, o.stride).score; },
      c, step, nm);
  evaluations += best.evaluations;

  ExcitationResult result{simulate(guess.torque, o, 1),
                          simulate(FourierTorque::from_coefficients(o.period, best.x), o, 1), evaluations,
                          best.runs};
  // The optimiser saw every stride-th sample: keep the initial guess if it is better at all.
  if (!(result.optimised.score < result.initial.score)) result.optimised = result.initial;
  return result;
}

}  // namespace furuta
