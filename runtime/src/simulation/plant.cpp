#include "furuta/runtime/simulation/plant.hpp"

#include <optional>

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "furuta/runtime/numerics/random.hpp"

namespace furuta {
namespace {

constexpr double kTwoPi = 6.283185307179586476925286766559;
constexpr const char* kWhere = "Plant";

using RowMajor = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;

[[noreturn]] void fail(const std::string& what) {
  throw std::invalid_argument(std::string(kWhere) + ": " + what);
}

void check_nonnegative(double v, const char* what) {
  if (!(v >= 0.0) || !std::isfinite(v))
    fail(std::string(what) + " must be finite and >= 0, got " + std::to_string(v));
}

void check_vector(const Eigen::VectorXd& v, Eigen::Index n, const char* what) {
  if (v.size() != n)
    fail(std::string("wrong size of ") + what + ": expected " + std::to_string(n) + ", got " +
         std::to_string(v.size()));
  if (!v.allFinite()) fail(std::string(what) + " has non-finite entries");
}

}  // namespace

struct Plant::Impl {
  const DynamicsModel& model;
  PlantConfig cfg;
  int nq, nx, nu, ny;
  std::vector<int> joints;
  std::vector<long> counts;
  double limit = 0.0;
  Eigen::MatrixXd D;

  double t0 = 0.0, t = 0.0;
  long k = 0;
  Eigen::VectorXd x, y, tau, w, tau_ext;
  bool pulse_active = false;
  std::vector<NoiseStream> actuator_noise, sensor_noise;

  // right-hand-side workspace
  RowMajor A, B, H;
  Eigen::VectorXd xdot, q, a;
  Eigen::LDLT<Eigen::MatrixXd> ldlt;
  Eigen::MatrixXd Hc;
  std::vector<double> edges;

  // The integrator of the samples: CVODE (default) or ARKODE's explicit Runge–Kutta.
  std::optional<CvodeIntegrator> cvode;
  std::optional<ErkIntegrator> erk;

  Impl(const DynamicsModel& m, const PlantSpec& spec, const PlantConfig& c)
      : model(m),
        cfg(c),
        nq(m.num_joints()),
        nx(m.num_states()),
        nu(m.num_inputs()),
        ny(0) {
    if (c.integrator == PlantIntegrator::kCvode)
      cvode.emplace(m.num_states(), [this](double, const double* xs, double* xd) { rhs(xs, xd); },
                    [this](double, const double* xs, double* J) { jacobian(xs, J); }, c.cvode);
    else
      erk.emplace(m.num_states(), [this](double, const double* xs, double* xd) { rhs(xs, xd); }, c.erk);
    if (!(cfg.sample_period > 0.0) || !std::isfinite(cfg.sample_period))
      fail("sample_period must be positive and finite, got " + std::to_string(cfg.sample_period));
    check_nonnegative(cfg.actuator_sigma, "actuator_sigma");
    check_nonnegative(cfg.sensor_sigma, "sensor_sigma");
    if (cfg.counts_per_rev && *cfg.counts_per_rev < 0)
      fail("counts_per_rev must be >= 0, got " + std::to_string(*cfg.counts_per_rev));
    for (const SensorSpec& s : spec.sensors) {
      if (s.joint < 0 || s.joint >= nq)
        fail("sensor on joint " + std::to_string(s.joint) + ", but the model has " +
             std::to_string(nq) + " joints");
      if (s.counts_per_rev < 0)
        fail("sensor counts_per_rev must be >= 0, got " + std::to_string(s.counts_per_rev));
      joints.push_back(s.joint);
      counts.push_back(cfg.counts_per_rev.value_or(s.counts_per_rev));
    }
    if (joints.empty())
      for (int j = 0; j < nq; ++j) {
        joints.push_back(j);
        counts.push_back(cfg.counts_per_rev.value_or(0));
      }
    ny = static_cast<int>(joints.size());
    D = Eigen::MatrixXd::Zero(ny, nx);
    for (int j = 0; j < ny; ++j) D(j, 2 * joints[static_cast<size_t>(j)]) = 1.0;

    if (spec.actuator) {
      if (spec.actuator->joint < 0 || spec.actuator->joint >= nq)
        fail("actuator on joint " + std::to_string(spec.actuator->joint) +
             ", but the model has " + std::to_string(nq) + " joints");
      limit = spec.actuator->torque_limit;
    }
    if (cfg.torque_limit) limit = *cfg.torque_limit;
    check_nonnegative(limit, "torque_limit");

    for (const TorquePulse& p : cfg.pulses) {
      if (p.joint < 0 || p.joint >= nq)
        fail("torque pulse on joint " + std::to_string(p.joint) + ", but the model has " +
             std::to_string(nq) + " joints");
      if (!std::isfinite(p.start) || !std::isfinite(p.amplitude))
        fail("torque pulse start and amplitude must be finite");
      check_nonnegative(p.duration, "torque pulse duration");
    }

    A.resize(nx, nx);
    B.resize(nx, nu);
    H.resize(nq, nq);
    Hc.resize(nq, nq);
    // The factorisation's storage, sized once: a factorisation of the identity (an LDLT made
    // by its size constructor leaves its status m_info uninitialised, and assigning it reads it).
    ldlt.compute(Eigen::MatrixXd::Identity(nq, nq));
    xdot.resize(nx);
    q.resize(nq);
    a.resize(nq);
    x = Eigen::VectorXd::Zero(nx);
    tau = Eigen::VectorXd::Zero(nu);
    w = Eigen::VectorXd::Zero(nu);
    tau_ext = Eigen::VectorXd::Zero(nq);
    y = Eigen::VectorXd::Zero(ny);
  }

  // ẋ = f(x, τ) + [0, H⁻¹ τ_ext interleaved into the accelerations].
  void rhs(const double* xs, double* xd) {
    model.dynamics(xs, tau.data(), xd);
    if (!pulse_active) return;
    for (int j = 0; j < nq; ++j) q[j] = xs[2 * j];
    model.mass_matrix(q.data(), H.data());
    Hc = H;
    ldlt.compute(Hc);
    a = ldlt.solve(tau_ext);
    for (int j = 0; j < nq; ++j) xd[2 * j + 1] += a[j];
  }

  // J = ∂f/∂x, column-major for CVODE (J[i + n j] = A(i, j)).
  void jacobian(const double* xs, double* J) {
    model.dynamics_jacobians(xs, tau.data(), xdot.data(), A.data(), B.data());
    for (int j = 0; j < nx; ++j)
      for (int i = 0; i < nx; ++i) J[i + nx * j] = A(i, j);
  }

  double quantise(double theta, long n) const {
    if (n == 0) return theta;
    const double delta = kTwoPi / static_cast<double>(n);
    const double c = cfg.encoder_rounding == EncoderRounding::Nearest ? std::round(theta / delta)
                                                                      : std::floor(theta / delta);
    return c * delta;
  }

  // y(k): one draw per sensor per sample.
  void read_sensors() {
    for (int j = 0; j < ny; ++j) {
      const size_t s = static_cast<size_t>(j);
      const double theta = x[2 * joints[s]];
      const double v = sensor_noise[s].normal(cfg.sensor_sigma);
      y[j] = cfg.encoder_noise == EncoderNoise::NoiseThenCount ? quantise(theta + v, counts[s])
                                                               : quantise(theta, counts[s]) + v;
    }
  }

  void restart_noise() {
    actuator_noise.clear();
    sensor_noise.clear();
    for (int i = 0; i < nu; ++i)
      actuator_noise.emplace_back(cfg.seed, kActuatorStream + static_cast<std::uint64_t>(i));
    for (int j = 0; j < ny; ++j)
      sensor_noise.emplace_back(cfg.seed, kSensorStream + static_cast<std::uint64_t>(j));
  }

  // Sum of the pulses active at time tm, per joint.
  void set_pulses(double tm) {
    tau_ext.setZero();
    pulse_active = false;
    for (const TorquePulse& p : cfg.pulses)
      if (tm >= p.start && tm < p.start + p.duration) {
        tau_ext[p.joint] += p.amplitude;
        pulse_active = true;
      }
  }

  void step(const Eigen::VectorXd& u) {
    check_vector(u, nu, "u");
    // τ = sat(u + w), held over the sample.
    for (int i = 0; i < nu; ++i) {
      w[i] = actuator_noise[static_cast<size_t>(i)].normal(cfg.actuator_sigma);
      double v = u[i] + w[i];
      if (limit > 0.0) v = std::clamp(v, -limit, limit);
      tau[i] = v;
    }
    const double t_begin = t;
    const double t_end = t0 + static_cast<double>(k + 1) * cfg.sample_period;
    // Pieces between the pulse edges inside the sample; CVODE restarts at each.
    edges.clear();
    for (const TorquePulse& p : cfg.pulses)
      for (double e : {p.start, p.start + p.duration})
        if (e > t_begin && e < t_end) edges.push_back(e);
    std::sort(edges.begin(), edges.end());
    edges.push_back(t_end);
    double ta = t_begin;
    for (double tb : edges) {
      if (!(tb > ta)) continue;
      set_pulses(0.5 * (ta + tb));
      if (cvode) {
        cvode->reset(ta, x.data());
        cvode->advance_to(tb, x.data());
      } else {
        erk->reset(ta, x.data());
        erk->advance_to(tb, x.data());
      }
      ta = tb;
    }
    pulse_active = false;
    ++k;
    t = t_end;
    read_sensors();
  }
};

Plant::Plant(const DynamicsModel& model, const PlantSpec& spec, const PlantConfig& config)
    : impl_(std::make_unique<Impl>(model, spec, config)) {
  impl_->restart_noise();
  impl_->read_sensors();
}

Plant::~Plant() = default;
Plant::Plant(Plant&&) noexcept = default;
Plant& Plant::operator=(Plant&&) noexcept = default;

void Plant::reset(const Eigen::VectorXd& x0, double t0) {
  Impl& p = *impl_;
  check_vector(x0, p.nx, "x0");
  if (!std::isfinite(t0)) fail("t0 must be finite");
  p.x = x0;
  p.t0 = p.t = t0;
  p.k = 0;
  p.tau.setZero();
  p.w.setZero();
  p.restart_noise();
  p.read_sensors();
}

const Eigen::VectorXd& Plant::measure() const { return impl_->y; }
void Plant::step(const Eigen::VectorXd& u) { impl_->step(u); }
const Eigen::VectorXd& Plant::state() const { return impl_->x; }
double Plant::time() const { return impl_->t; }
long Plant::sample_index() const { return impl_->k; }
const Eigen::VectorXd& Plant::applied_input() const { return impl_->tau; }
const Eigen::VectorXd& Plant::actuator_disturbance() const { return impl_->w; }
const DynamicsModel& Plant::model() const { return impl_->model; }
const PlantConfig& Plant::config() const { return impl_->cfg; }
const Eigen::MatrixXd& Plant::output_matrix() const { return impl_->D; }
const std::vector<long>& Plant::counts_per_rev() const { return impl_->counts; }
const std::vector<int>& Plant::measured_joints() const { return impl_->joints; }
double Plant::torque_limit() const { return impl_->limit; }
double Plant::sample_period() const { return impl_->cfg.sample_period; }
int Plant::num_outputs() const { return impl_->ny; }

}  // namespace furuta
