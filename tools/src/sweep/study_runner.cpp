// Running a study's runs; see study_runner.hpp.
#include "furuta/tools/sweep/study_runner.hpp"

#include <algorithm>
#include <cmath>
#include <exception>
#include <map>
#include <mutex>
#include <optional>
#include <stdexcept>
#include <thread>
#include <tuple>

#include "furuta/firmware/conventions.hpp"
#include "furuta/runtime/control/supervisor.hpp"
#include "furuta/runtime/planning/collocation.hpp"
#include "furuta/tools/exported_controller.hpp"
#include "furuta/tools/plant_from_spec.hpp"
#include "furuta/tools/program_model.hpp"
#include "furuta/tools/studies/thesis_defaults.hpp"
#include "studies/scenario_setup.hpp"
#include "sweep/model_backend.hpp"

namespace furuta::sweep {

using Eigen::MatrixXd;
using Eigen::VectorXd;

namespace {

// The controller designed for one (T, torque limit): the scenario set-up on the nominal model,
// the LQR about upright, and (two or more links, swing-up) the screened plan.
struct Design {
  Design(const DynamicsModel& model, const PlantSpec& spec, const ScenarioOptions& options)
      : setup(model, spec, options) {}
  scenario::Setup setup;
  MatrixXd K;
  std::optional<scenario::PlannedSwingUp> planned;
  std::shared_ptr<const ExportedControllerLibrary> exported;
};

}  // namespace

struct StudyRunner::Impl {
  Study study;
  std::unique_ptr<ParametricModel> nominal;  // the controller's model (and the plants' template)
  PlantSpec plant_spec;
  std::vector<std::string> parameters;  // every parameter an axis sets
  std::vector<double> nominal_values;   // their spec values
  mutable std::mutex mutex;
  mutable std::map<std::tuple<double, double, long>, std::shared_ptr<const Design>> designs;

  double default_torque_limit() const {
    if (study.torque_limit) return *study.torque_limit;
    return plant_spec.actuator ? plant_spec.actuator->torque_limit : 0.0;
  }

  // The design for (T, torque limit, counts), made once (the planned swing-up plans and
  // screens, the exported controller is generated and compiled: seconds). Only the exported
  // controller depends on the counts (its constants hold them); counts < 0 = the spec's.
  std::shared_ptr<const Design> design(double dt, double torque_limit, long counts) const {
    std::lock_guard<std::mutex> lock(mutex);
    if (study.controller != ControllerKind::kExported) counts = -1;
    auto& slot = designs[{dt, torque_limit, counts}];
    if (slot) return slot;
    PlantSpec spec = plant_spec;
    if (spec.actuator) spec.actuator->torque_limit = torque_limit;
    ScenarioOptions o;
    o.dt = dt;
    auto d = std::make_shared<Design>(nominal->model(), spec, o);
    const int nq = d->setup.nq;
    if (study.controller == ControllerKind::kExported) {
      // The spec and config as exported for this run's rig: its sample period, torque limit
      // and encoders (GiNaC is used here only, under the lock).
      ModelSpec s = study.spec;
      if (s.actuator) {
        s.actuator->torque_limit.value = GiNaC::numeric(torque_limit);
        s.actuator->torque_limit.text = std::to_string(torque_limit);
      }
      if (counts >= 0)
        for (Sensor& sensor : s.sensors) sensor.counts_per_rev = counts;
      ControllerConfig c = study.config;
      c.sample_period = dt;
      d->exported = ExportedControllerLibrary::compile(s, c);
    } else if (study.controller == ControllerKind::kSwingUp && nq > 2) {
      d->planned = scenario::plan_swing_up(d->setup, "hanging", "upright");
    } else {
      const MatrixXd Q = study.q_diag.empty() ? thesis_state_weights(nq, false)
                                              : MatrixXd(VectorXd::Map(study.q_diag.data(), 2 * nq).asDiagonal());
      d->K = scenario::design_lqr(d->setup, Q, scenario::input_weight(d->setup.nu, study.r)).K;
    }
    slot = d;
    return slot;
  }
};

namespace {

constexpr double kSettleAngle = 0.02, kSettleRate = 0.2;  // rad, rad/s

bool links_within(const VectorXd& x, double band) {
  for (Eigen::Index k = 2; k < x.size(); k += 2)
    if (!(std::fabs(wrap_angle(x[k])) <= band)) return false;
  return true;
}

bool settled(const VectorXd& x) {
  for (Eigen::Index k = 2; k < x.size(); k += 2)
    if (!(std::fabs(wrap_angle(x[k])) <= kSettleAngle && std::fabs(x[k + 1]) <= kSettleRate)) return false;
  return true;
}

void evaluate(const Study& s, const SimulationLog& log, bool balance_from_start, RunOutcome& o) {
  const std::vector<LogRow>& rows = log.rows();
  o.completed = log.stop_reason().empty();
  o.final_state = log.final_state();
  const double t_end = log.final_time();
  o.held = o.completed && o.final_state.size() > 0 && links_within(o.final_state, s.success.band);
  o.caught = balance_from_start;
  o.catch_time = balance_from_start ? 0.0 : NAN;
  double se_a = 0, se_r = 0;
  long n_a = 0;
  for (const LogRow& r : rows) {
    if (o.held && r.t >= t_end - s.success.hold - 1e-9 && !links_within(r.x, s.success.band)) o.held = false;
    if (!o.caught && (r.mode == kModeCatch || r.mode == kModeBalance)) o.caught = true, o.catch_time = r.t;
    o.max_abs_u = std::max(o.max_abs_u, r.u.cwiseAbs().maxCoeff());
    o.max_abs_u_applied = std::max(o.max_abs_u_applied, r.u_applied.cwiseAbs().maxCoeff());
    if (r.x_hat.size() == r.x.size() && !std::isnan(r.x_hat[0])) {
      for (Eigen::Index k = 0; k < r.x.size(); k += 2) {
        se_a += (r.x_hat[k] - r.x[k]) * (r.x_hat[k] - r.x[k]);
        se_r += (r.x_hat[k + 1] - r.x[k + 1]) * (r.x_hat[k + 1] - r.x[k + 1]);
      }
      n_a += r.x.size() / 2;
    }
  }
  o.rms_est_angles = n_a ? std::sqrt(se_a / double(n_a)) : NAN;
  o.rms_est_rates = n_a ? std::sqrt(se_r / double(n_a)) : NAN;
  o.settling_time = NAN;
  if (o.completed && o.final_state.size() > 0 && settled(o.final_state))
    for (std::size_t k = rows.size(); k-- > 0 && settled(rows[k].x);) o.settling_time = rows[k].t;
  o.success = o.held && (!s.success.max_torque || o.max_abs_u <= *s.success.max_torque) &&
              (!s.success.catch_before || (o.caught && o.catch_time <= *s.success.catch_before));
}

class WorkerImpl final : public StudyRunner::Worker {
 public:
  explicit WorkerImpl(const StudyRunner::Impl& r) : r_(r), plant_model_(r.nominal->clone()) {}

  RunOutcome run(const RunPoint& p) override {
    const Study& s = r_.study;
    RunOutcome o;
    o.run = p;
    double sv = s.sensor_noise, sw = s.actuator_noise, dt = s.sample_period, torque = r_.default_torque_limit();
    std::optional<long> counts = s.counts;
    std::vector<std::pair<int, double>> states;
    for (std::size_t i = 0; i < r_.parameters.size(); ++i) plant_model_->set(r_.parameters[i], r_.nominal_values[i]);
    for (std::size_t j = 0; j < s.axes.size(); ++j) {
      const Axis& a = s.axes[j];
      const double v = p.values[j];
      switch (a.target) {
        case AxisTarget::kSensorNoise: sv = v; break;
        case AxisTarget::kActuatorNoise: sw = v; break;
        case AxisTarget::kCounts: counts = std::lround(v); break;
        case AxisTarget::kSamplePeriod: dt = v; break;
        case AxisTarget::kTorqueLimit: torque = v; break;
        case AxisTarget::kInitialState: states.emplace_back(a.state_index, v); break;
        case AxisTarget::kParameter:
          for (const std::string& name : a.parameters) {
            const std::size_t k = static_cast<std::size_t>(
                std::find(r_.parameters.begin(), r_.parameters.end(), name) - r_.parameters.begin());
            plant_model_->set(name, a.relative ? r_.nominal_values[k] * (1 + v) : v);
          }
          break;
      }
    }
    const std::shared_ptr<const Design> d = r_.design(dt, torque, counts.value_or(-1));
    const scenario::Setup& setup = d->setup;
    const bool swing = s.controller != ControllerKind::kBalance;
    VectorXd start;
    if (s.initial_state) {
      start = *s.initial_state;
    } else {
      if (d->planned) start = d->planned->from;
      else if (swing) start = planning_equilibrium(setup.model, "hanging");
      else start = scenario::linear_region_state(setup.nq);
    }
    for (const auto& [i, v] : states) start[i] = v;

    PlantConfig c;
    c.integrator = s.explicit_rk ? PlantIntegrator::kExplicitRk : PlantIntegrator::kCvode;
    c.sample_period = dt;
    c.sensor_sigma = sv;
    c.actuator_sigma = sw;
    c.counts_per_rev = counts;
    c.torque_limit = torque;
    c.seed = p.seed;
    Plant plant(plant_model_->model(), setup.spec, c);
    std::function<std::unique_ptr<Controller>(const Plant&)> make;
    if (d->exported) make = [&d](const Plant&) -> std::unique_ptr<Controller> { return d->exported->make_controller(); };
    else if (d->planned) make = scenario::planned_controller(setup, *d->planned, sv, sw);
    else if (swing) make = scenario::swing_up_controller(setup, SwingUpConfig::astrom(torque), d->K, sv, sw, start);
    else make = scenario::lqr_ekf(setup, d->K, sv, sw);
    std::unique_ptr<Controller> controller = make(plant);
    try {
      const SimulationLog log = run_closed_loop(plant, *controller, start, s.duration);
      evaluate(s, log, !swing, o);
    } catch (const std::invalid_argument&) {
      // The controller refused its own numbers (an estimate gone non-finite, e.g. an EKF fed
      // readings far noisier than it was told): the run failed where it stood.
      o = RunOutcome{};
      o.run = p;
      o.catch_time = o.settling_time = o.max_abs_u = o.max_abs_u_applied = NAN;
      o.rms_est_angles = o.rms_est_rates = NAN;
      o.final_state = plant.state();
    }
    return o;
  }

 private:
  const StudyRunner::Impl& r_;
  std::unique_ptr<ParametricModel> plant_model_;
};

}  // namespace

StudyRunner::StudyRunner(const Study& study, ModelBackend backend) : impl_(std::make_unique<Impl>()) {
  Impl& r = *impl_;
  r.study = study;
  r.nominal = make_parametric_model(study.spec, backend);
  r.plant_spec = to_plant_spec(study.spec);
  const int nq = r.nominal->model().num_joints();
  if (nq < 2) throw SpecError(SourceLocation{study.spec_path, 1, 1}, "dh", "an arm and a pendulum link", "one joint");
  if (r.nominal->model().num_inputs() != 1)
    throw SpecError(SourceLocation{study.source_path, 1, 1}, "controller", "a spec with one actuated joint",
                    std::to_string(r.nominal->model().num_inputs()) + " inputs");
  if (study.controller == ControllerKind::kSwingUp && !(r.default_torque_limit() > 0))
    throw SpecError(SourceLocation{study.source_path, 1, 1}, "controller",
                    "a torque limit for the swing-up (the spec's actuator or actuator.torque_limit)", "none");
  // A parameter an axis sets must enter the dynamics: the interpreted program knows which do.
  std::unique_ptr<ParametricModel> check;
  for (const Axis& a : study.axes) {
    if (study.controller == ControllerKind::kExported && a.target == AxisTarget::kCounts)
      for (double c : a.values)
        if (c == 0) throw SpecError(a.where, "values", "encoder counts > 0 (the exported controller reads counts)", "0");
    for (const std::string& name : a.parameters) {
      const double v = study.spec.evaluate(study.spec.find_parameter(name)->value);
      if (!check) check = r.nominal->backend() == "interpreted" ? r.nominal->clone()
                                                                 : make_parametric_model(study.spec, ModelBackend::kInterpreted);
      try {
        check->set(name, v);
      } catch (const std::invalid_argument&) {
        throw SpecError(a.where, "set", "a parameter of the dynamics (" + name +
                        " does not enter them; the sensors' and actuator's have axes of their own: counts, torque_limit)",
                        "'" + name + "'");
      }
      r.parameters.push_back(name);
      r.nominal_values.push_back(v);
    }
  }
  // The nominal design, made now so that a failure (no plan, a compile error) is reported
  // before any run.
  r.design(study.sample_period, r.default_torque_limit(), study.counts.value_or(-1));
}

StudyRunner::~StudyRunner() = default;

const Study& StudyRunner::study() const { return impl_->study; }
std::string StudyRunner::backend() const { return impl_->nominal->backend(); }

std::unique_ptr<StudyRunner::Worker> StudyRunner::make_worker() const { return std::make_unique<WorkerImpl>(*impl_); }

long run_parallel(const StudyRunner& runner, const std::vector<RunPoint>& runs, int threads,
                  const std::atomic<bool>& stop, const std::function<void(const RunOutcome&)>& done) {
  std::atomic<std::size_t> next{0};
  std::atomic<bool> failed{false};
  std::mutex report;
  std::exception_ptr error;
  long reported = 0;
  auto work = [&] {
    try {
      std::unique_ptr<StudyRunner::Worker> w = runner.make_worker();
      while (!stop.load() && !failed.load()) {
        const std::size_t i = next.fetch_add(1);
        if (i >= runs.size()) break;
        const RunOutcome o = w->run(runs[i]);
        std::lock_guard<std::mutex> lock(report);
        done(o);
        ++reported;
      }
    } catch (...) {
      std::lock_guard<std::mutex> lock(report);
      if (!error) error = std::current_exception();
      failed = true;
    }
  };
  const int n = std::max(1, std::min<int>(threads, static_cast<int>(std::max<std::size_t>(1, runs.size()))));
  std::vector<std::thread> pool;
  for (int t = 1; t < n; ++t) pool.emplace_back(work);
  work();
  for (std::thread& t : pool) t.join();
  if (error) std::rethrow_exception(error);
  return reported;
}

}  // namespace furuta::sweep
