// Plant: the sampled trajectory against one continuous CVODE integration, quantisation,
// saturation, reproducibility and independence of the noise streams, torque pulses against
// the impulse response and against the same torque through the input, and @throws.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <stdexcept>
#include <vector>

#include "furuta/runtime/model/generated_model.hpp"
#include "furuta/runtime/numerics/integrator.hpp"
#include "furuta/runtime/simulation/plant.hpp"
#include "furuta_single.hpp"

namespace furuta {
namespace {

using Eigen::MatrixXd;
using Eigen::VectorXd;
using Model = GeneratedModel<furuta_single::Model>;

constexpr double kPi = 3.14159265358979323846;

Model frictionless() {
  furuta_single::Parameters p;
  p.b1 = 0;
  p.b2 = 0;
  return Model(p);
}

PlantSpec spec(long counts = 0, double limit = 5.0) {
  PlantSpec s;
  s.sensors = {{0, counts}, {1, counts}};
  s.actuator = ActuatorSpec{0, limit, {}};
  return s;
}

VectorXd vec(std::initializer_list<double> v) {
  VectorXd x(static_cast<Eigen::Index>(v.size()));
  Eigen::Index i = 0;
  for (double e : v) x[i++] = e;
  return x;
}

TEST(Plant, SampledTrajectoryMatchesOneContinuousIntegration) {
  // No noise, ideal sensors, no friction, zero input: restarting CVODE at every sample must
  // not change the trajectory of the free swing (between ±1.1 rad about hanging, away from
  // the upright equilibrium where small differences grow). Tight tolerances on both.
  const Model model = frictionless();
  PlantConfig cfg;
  cfg.cvode.rtol = 1e-11;
  cfg.cvode.atol = 1e-13;
  Plant plant(model, spec(), cfg);
  const VectorXd x0 = vec({0, 0.5, 2.0, 0});
  plant.reset(x0);
  const VectorXd u = VectorXd::Zero(1);
  CvodeIntegrator ode(
      4, [&](double, const double* x, double* xd) { model.dynamics(x, u.data(), xd); },
      plant.config().cvode);
  ode.reset(0.0, x0.data());
  VectorXd x(4);
  double worst = 0, worst_energy = 0;
  const double E0 = model.energy(x0);
  for (int k = 1; k <= 300; ++k) {
    plant.step(u);
    ode.advance_to(0.01 * k, x.data());
    worst = std::max(worst, (plant.state() - x).cwiseAbs().maxCoeff());
    worst_energy = std::max(worst_energy, std::abs(model.energy(plant.state()) - E0));
    // Ideal sensors read the angles exactly.
    ASSERT_EQ(plant.measure()[0], plant.state()[0]);
    ASSERT_EQ(plant.measure()[1], plant.state()[2]);
  }
  EXPECT_NEAR(plant.time(), 3.0, 1e-12);
  EXPECT_EQ(plant.sample_index(), 300);
  // Both runs meet rtol 1e-11; BDF's error on an undamped swing accumulates to a few 1e-8
  // over 3 s (measured 2.8e-8 in the states, 1e-9 J in the energy).
  EXPECT_LT(worst, 1e-7);
  EXPECT_LT(worst_energy, 1e-8);  // J
}

TEST(Plant, ExplicitRungeKuttaAgreesWithCvodeAndConservesEnergy) {
  // The same frictionless free swing with the ARKODE explicit 5(4) plant at its default
  // tolerances (rtol 1e-8), against one continuous CVODE integration at rtol 1e-12: the
  // error stays that of the tolerance over 3 s of 300 restarts, and the energy is kept.
  const Model model = frictionless();
  PlantConfig cfg;
  Plant bdf(model, spec(), cfg);
  cfg.integrator = PlantIntegrator::kExplicitRk;
  Plant erk(model, spec(), cfg);
  const VectorXd x0 = vec({0, 0.5, 2.0, 0});
  bdf.reset(x0);
  erk.reset(x0);
  const VectorXd u = VectorXd::Zero(1);
  CvodeIntegrator ode(
      4, [&](double, const double* x, double* xd) { model.dynamics(x, u.data(), xd); },
      CvodeOptions{1e-12, 1e-14, CvodeMethod::BDF, 1000000, 0.0});
  ode.reset(0.0, x0.data());
  VectorXd x(4);
  const double E0 = model.energy(x0);
  double worst_erk = 0, worst_bdf = 0, worst_energy = 0;
  for (int k = 1; k <= 300; ++k) {
    bdf.step(u);
    erk.step(u);
    ode.advance_to(0.01 * k, x.data());
    worst_erk = std::max(worst_erk, (erk.state() - x).cwiseAbs().maxCoeff());
    worst_bdf = std::max(worst_bdf, (bdf.state() - x).cwiseAbs().maxCoeff());
    worst_energy = std::max(worst_energy, std::abs(model.energy(erk.state()) - E0) / std::abs(E0));
  }
  EXPECT_NEAR(erk.time(), 3.0, 1e-12);
  std::printf("max error over 3 s: explicit RK %.3g, CVODE BDF %.3g; energy drift %.3g\n", worst_erk,
              worst_bdf, worst_energy);
  EXPECT_LT(worst_erk, 1e-7);
  EXPECT_LT(worst_energy, 1e-7);
  // With a torque that changes every sample, the two plants still agree sample by sample.
  bdf.reset(x0);
  erk.reset(x0);
  for (int k = 0; k < 100; ++k) {
    const VectorXd v = vec({0.5 * std::sin(0.3 * k)});
    bdf.step(v);
    erk.step(v);
  }
  EXPECT_LT((bdf.state() - erk.state()).cwiseAbs().maxCoeff(), 1e-4);
}

// A swinging trajectory and its readings, for the quantisation tests.
template <class Check>
void swing(const PlantConfig& cfg, long counts, Check check) {
  const Model model;
  Plant plant(model, spec(counts), cfg);
  plant.reset(vec({0.3, 2.0, 2.5, -1.0}));
  for (int k = 0; k < 400; ++k) {
    for (int j = 0; j < 2; ++j) check(plant.measure()[j], plant.state()[2 * j]);
    plant.step(vec({0.5 * std::sin(0.05 * k)}));
  }
}

TEST(Plant, QuantisedReadingsAreWholeCountsWithinHalfACount) {
  const long counts = 512;
  const double delta = 2 * kPi / counts;
  PlantConfig cfg;
  swing(cfg, counts, [&](double y, double theta) {
    EXPECT_NEAR(y / delta, std::round(y / delta), 1e-9);
    EXPECT_LE(std::abs(y - theta), delta / 2 + 1e-12);
  });
  cfg.encoder_rounding = EncoderRounding::Floor;  // incremental count of edges passed
  swing(cfg, counts, [&](double y, double theta) {
    EXPECT_NEAR(y / delta, std::round(y / delta), 1e-9);
    EXPECT_GE(theta - y, -1e-12);
    EXPECT_LT(theta - y, delta + 1e-12);
  });
  cfg.counts_per_rev = 1024;  // the override replaces the spec's 512
  swing(cfg, counts, [&](double y, double theta) {
    EXPECT_NEAR(y / (delta / 2), std::round(y / (delta / 2)), 1e-9);
    EXPECT_LT(theta - y, delta / 2 + 1e-12);
  });
}

TEST(Plant, NoiseOrderDecidesWhetherReadingsStayOnTheGrid) {
  const long counts = 512;
  const double delta = 2 * kPi / counts;
  PlantConfig cfg;
  cfg.sensor_sigma = 0.01;
  int off_grid = 0, total = 0;
  swing(cfg, counts, [&](double y, double) {  // noise, then count: on the grid
    EXPECT_NEAR(y / delta, std::round(y / delta), 1e-9);
  });
  cfg.encoder_noise = EncoderNoise::CountThenNoise;
  swing(cfg, counts, [&](double y, double theta) {  // count, then noise: y − Q(θ) = v
    const double v = y - delta * std::round(theta / delta);
    EXPECT_LT(std::abs(v), 6 * 0.01);
    off_grid += std::abs(y / delta - std::round(y / delta)) > 1e-6;
    ++total;
  });
  EXPECT_GT(off_grid, total * 9 / 10);
}

TEST(Plant, AppliedTorqueNeverExceedsTheLimit) {
  const Model model;
  PlantConfig cfg;
  cfg.actuator_sigma = 2.0;
  Plant plant(model, spec(0, 5.0), cfg);
  EXPECT_EQ(plant.torque_limit(), 5.0);
  plant.reset(vec({0, 0, kPi, 0}));
  int saturated = 0;
  for (int k = 0; k < 500; ++k) {
    const VectorXd u = vec({8.0 * std::sin(0.03 * k)});
    plant.step(u);
    const double tau = plant.applied_input()[0];
    ASSERT_LE(std::abs(tau), 5.0);
    EXPECT_EQ(tau, std::clamp(u[0] + plant.actuator_disturbance()[0], -5.0, 5.0));
    saturated += std::abs(tau) == 5.0;
  }
  EXPECT_GT(saturated, 50);
  cfg.torque_limit = 1.0;  // the override
  Plant tight(model, spec(0, 5.0), cfg);
  tight.reset(VectorXd::Zero(4));
  tight.step(vec({3.0}));
  EXPECT_LE(std::abs(tight.applied_input()[0]), 1.0);
}

// The log of a noisy open-loop run: states and readings.
std::vector<VectorXd> noisy_run(std::uint64_t seed, double sigma_w, double sigma_v,
                                std::vector<VectorXd>* readings = nullptr) {
  const Model model;
  PlantConfig cfg;
  cfg.seed = seed;
  cfg.actuator_sigma = sigma_w;
  cfg.sensor_sigma = sigma_v;
  Plant plant(model, spec(0), cfg);
  plant.reset(vec({0, 0, kPi - 0.2, 0}));
  std::vector<VectorXd> log;
  for (int k = 0; k < 200; ++k) {
    if (readings) readings->push_back(plant.measure() - plant.output_matrix() * plant.state());
    log.push_back(plant.state());
    log.push_back(plant.measure());
    plant.step(vec({0.1}));
  }
  return log;
}

TEST(Plant, SameSeedIsBitIdenticalDifferentSeedDiffers) {
  const std::vector<VectorXd> a = noisy_run(5, 0.1, 0.01), b = noisy_run(5, 0.1, 0.01);
  ASSERT_EQ(a.size(), b.size());
  for (size_t i = 0; i < a.size(); ++i) ASSERT_EQ(a[i], b[i]) << i;
  const std::vector<VectorXd> c = noisy_run(6, 0.1, 0.01);
  int differ = 0;
  for (size_t i = 0; i < a.size(); ++i) differ += a[i] != c[i];
  EXPECT_GT(differ, static_cast<int>(a.size()) * 9 / 10);
  // reset() restarts the streams: a second run on the same plant repeats the first.
  const Model model;
  PlantConfig cfg;
  cfg.actuator_sigma = 0.1;
  cfg.sensor_sigma = 0.01;
  Plant plant(model, spec(0), cfg);
  std::vector<VectorXd> first, second;
  for (std::vector<VectorXd>* out : {&first, &second}) {
    plant.reset(vec({0, 0, 3.0, 0}));
    for (int k = 0; k < 50; ++k) {
      out->push_back(plant.measure());
      plant.step(vec({0.0}));
    }
    out->push_back(plant.state());
  }
  EXPECT_EQ(first, second);
}

TEST(Plant, ChangingOneSigmaLeavesTheOtherNoiseSequence) {
  // The sensor noise v(k) = y(k) − θ(k) does not depend on σ_w (which changes the states).
  std::vector<VectorXd> v1, v2;
  const std::vector<VectorXd> a = noisy_run(5, 0.1, 0.01, &v1);
  const std::vector<VectorXd> b = noisy_run(5, 0.3, 0.01, &v2);
  EXPECT_NE(a.back(), b.back());
  ASSERT_EQ(v1.size(), v2.size());
  for (size_t k = 0; k < v1.size(); ++k) ASSERT_LT((v1[k] - v2[k]).norm(), 1e-12) << k;
}

TEST(Plant, TorquePulseOnThePendulumGivesTheImpulseResponse) {
  // At rest hanging down, a short pulse a over δ on joint j changes the velocities by
  // Δq̇ ≈ H(q)⁻¹ e_j a δ (gravity does not act at the equilibrium; the drift within the
  // sample is of order δ·T relative).
  const Model model = frictionless();
  const double a = 0.2, delta = 0.002;
  for (int joint : {0, 1}) {
    PlantConfig cfg;
    cfg.pulses = {{0.0123, delta, a, joint}};  // inside the second sample
    Plant plant(model, spec(), cfg);
    const VectorXd x0 = vec({0, 0, kPi, 0});
    plant.reset(x0);
    plant.step(vec({0}));
    EXPECT_LT((plant.state() - x0).norm(), 1e-12);  // nothing before the pulse
    plant.step(vec({0}));
    const VectorXd qd = vec({plant.state()[1], plant.state()[3]});
    MatrixXd H(2, 2);
    const double q[2] = {0, kPi};
    Eigen::Matrix<double, 2, 2, Eigen::RowMajor> Hr;
    model.mass_matrix(q, Hr.data());
    H = Hr;
    const VectorXd expected = H.ldlt().solve(vec({joint == 0 ? a * delta : 0.0,
                                                  joint == 1 ? a * delta : 0.0}));
    EXPECT_GT(qd.normalized().dot(expected.normalized()), 0.999) << "joint " << joint;
    EXPECT_NEAR(qd.norm(), expected.norm(), 0.02 * expected.norm()) << "joint " << joint;
    EXPECT_GT(qd[joint], 0.0);  // a positive torque speeds its own joint up
  }
}

TEST(Plant, PulseOnTheArmEqualsTheSameTorqueThroughTheInput) {
  // A pulse covering exactly sample 1 on the actuated joint is the input u(1) = a.
  const Model model;
  PlantConfig cfg;
  cfg.pulses = {{0.01, 0.01, 0.7, 0}};
  Plant pulsed(model, spec(), cfg);
  Plant driven(model, spec());
  const VectorXd x0 = vec({0, 0, 0.1, 0});
  pulsed.reset(x0);
  driven.reset(x0);
  for (int k = 0; k < 20; ++k) {
    pulsed.step(vec({0}));
    driven.step(vec({k == 1 ? 0.7 : 0.0}));
    ASSERT_LT((pulsed.state() - driven.state()).norm(), 1e-7) << k;
  }
}

TEST(Plant, ThrowsForBadArguments) {
  const Model model;
  PlantConfig cfg;
  cfg.sample_period = 0;
  EXPECT_THROW(Plant(model, spec(), cfg), std::invalid_argument);
  cfg = {};
  cfg.actuator_sigma = -1;
  EXPECT_THROW(Plant(model, spec(), cfg), std::invalid_argument);
  cfg = {};
  cfg.sensor_sigma = std::nan("");
  EXPECT_THROW(Plant(model, spec(), cfg), std::invalid_argument);
  cfg = {};
  cfg.counts_per_rev = -2;
  EXPECT_THROW(Plant(model, spec(), cfg), std::invalid_argument);
  cfg = {};
  cfg.torque_limit = -1;
  EXPECT_THROW(Plant(model, spec(), cfg), std::invalid_argument);
  cfg = {};
  cfg.pulses = {{0, -1, 1, 0}};
  EXPECT_THROW(Plant(model, spec(), cfg), std::invalid_argument);
  cfg.pulses = {{0, 1, 1, 2}};
  EXPECT_THROW(Plant(model, spec(), cfg), std::invalid_argument);
  PlantSpec bad = spec();
  bad.sensors[1].joint = 2;
  EXPECT_THROW(Plant(model, bad), std::invalid_argument);
  bad = spec();
  bad.sensors[0].counts_per_rev = -1;
  EXPECT_THROW(Plant(model, bad), std::invalid_argument);
  bad = spec();
  bad.actuator->joint = 3;
  EXPECT_THROW(Plant(model, bad), std::invalid_argument);
  Plant plant(model, spec());
  EXPECT_THROW(plant.reset(VectorXd::Zero(3)), std::invalid_argument);
  EXPECT_THROW(plant.reset(vec({0, 0, std::nan(""), 0})), std::invalid_argument);
  EXPECT_THROW(plant.step(VectorXd::Zero(2)), std::invalid_argument);
}

TEST(Plant, WithoutSensorsEveryJointIsMeasured) {
  const Model model;
  PlantSpec s;
  Plant plant(model, s);
  EXPECT_EQ(plant.num_outputs(), 2);
  EXPECT_EQ(plant.output_matrix(), s.measurement_matrix(2));
  EXPECT_EQ(plant.torque_limit(), 0.0);
}

}  // namespace
}  // namespace furuta
