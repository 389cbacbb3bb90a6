// furuta/firmware/swingup.hpp on the shipped generated models (double) and a float model:
// energies, the laws' arithmetic against the formulas of thesis §2.4 evaluated here from the
// model's kernels, and the runtime's SwingUpLaw (through its DynamicsModel adapter) giving
// the same command.
#include "furuta/firmware/swingup.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>

#include "furuta/runtime/control/swingup.hpp"
#include "furuta/runtime/model/generated_model.hpp"
#include "furuta_double.hpp"
#include "furuta_single.hpp"
#include "fw_float_model.hpp"

namespace {

namespace fw = furuta::firmware;
using Single = furuta_single::Model;

fw::SwingUpTerms<double> terms_of(const fw::SwingUpConfig& c, double umax) {
  return fw::swing_up_terms(c, umax, fw::swing_up_energies<double>(fw::GeneratedPlant<Single>{}));
}

// p = (E − E_d)/E_d sgn(κ cos θ2 θ̇2) from the kernels directly.
double pump(const double* x, bool arm_at_rest) {
  const furuta_single::Parameters p{};
  const double q[2] = {x[0], x[2]}, qd[2] = {arm_at_rest ? 0.0 : x[1], x[3]}, up[2] = {0, 0},
               horizontal[2] = {0, M_PI / 2};
  const double U_h = furuta_single::potential_energy(horizontal, p);
  const double E_d = furuta_single::potential_energy(up, p) - U_h;
  const double E = furuta_single::total_energy(q, qd, p) - U_h;
  double H[4];
  furuta_single::mass_matrix(up, p, H);
  return (E - E_d) / E_d * ((H[2] * std::cos(x[2]) * x[3] >= 0) ? 1 : -1);
}

TEST(FirmwareSwingUp, EnergiesOfTheSinglePendulum) {
  const fw::SwingUpEnergies<double> e = fw::swing_up_energies<double>(fw::GeneratedPlant<Single>{});
  EXPECT_GT(e.target, 0);
  // Hanging at rest the energy is −E_d (U is linear in cos θ2 for one link); upright E_d.
  const fw::SwingUpTerms<double> t = terms_of(fw::SwingUpConfig{}, 5.0);
  const double hanging[4] = {0.3, 0, M_PI, 0}, upright[4] = {-1, 0, 0, 0};
  EXPECT_NEAR(fw::swing_up_energy(t, fw::GeneratedPlant<Single>{}, hanging, false), -e.target, 1e-12);
  EXPECT_NEAR(fw::swing_up_energy(t, fw::GeneratedPlant<Single>{}, upright, false), e.target, 1e-12);
  double H[4];
  const double q0[2] = {0, 0};
  furuta_single::mass_matrix(q0, furuta_single::Parameters{}, H);
  EXPECT_EQ(e.coupling, H[2]);
  EXPECT_EQ(t.pump_sign, H[2] >= 0 ? 1.0 : -1.0);
  // Double pendulum: E_d is the whole chain's lift from horizontal (positive).
  EXPECT_GT(fw::swing_up_energies<double>(fw::GeneratedPlant<furuta_double::Model>{}).target, 0);
}

TEST(FirmwareSwingUp, AstromLawCommandsTheArmAcceleration) {
  const fw::SwingUpConfig c;  // k = 100 rad/s², a_max = 15, ω = 2, ζ = 0.7
  const fw::SwingUpTerms<double> t = terms_of(c, 5.0);
  const fw::GeneratedPlant<Single> plant;
  for (const auto& x : {std::array<double, 4>{0.1, 0.2, 3.0, 1.0}, std::array<double, 4>{-0.5, -1, 2.0, -3},
                        std::array<double, 4>{0, 0, M_PI - 0.01, 0.05}}) {
    const double a = std::clamp(100 * pump(x.data(), true), -15.0, 15.0) - 4 * x[0] - 2 * 0.7 * 2 * x[1];
    const double tau = fw::swing_up_command(t, plant, x.data());
    double f[4];
    furuta_single::dynamics(x.data(), &tau, furuta_single::Parameters{}, f);
    EXPECT_NEAR(f[1], a, 1e-9 * std::max(1.0, std::fabs(a)));
  }
}

TEST(FirmwareSwingUp, ThesisLawAndItsEndOfTravelTerm) {
  fw::SwingUpConfig c;
  c.law = fw::SwingUpConfig::Law::kThesis;
  c.gain = fw::default_swing_up_gain(c.law);
  EXPECT_EQ(c.gain, 0.8);
  const fw::SwingUpTerms<double> t = terms_of(c, 5.0);
  const fw::GeneratedPlant<Single> plant;
  const double inside[4] = {1.0, 0.5, 2.5, -1}, beyond[4] = {2.0, 0.5, 2.5, -1};
  EXPECT_NEAR(fw::swing_up_command(t, plant, inside), 0.8 * pump(inside, false), 1e-14);
  EXPECT_NEAR(fw::swing_up_command(t, plant, beyond), 0.8 * pump(beyond, false) - 2 * 5.0 * 2.0 / M_PI, 1e-14);
}

TEST(FirmwareSwingUp, TheRuntimeLawIsTheSameCode) {
  const furuta::GeneratedModel<Single> model;
  for (const furuta::SwingUpConfig& config : {furuta::SwingUpConfig::astrom(), furuta::SwingUpConfig::thesis()}) {
    const furuta::SwingUpLaw law(model, config);
    const fw::SwingUpTerms<double> t = terms_of(config, config.torque_limit);
    EXPECT_EQ(law.target_energy(), t.target_energy);
    EXPECT_EQ(law.horizontal_energy(), t.horizontal_energy);
    const Eigen::Vector4d x(0.4, -0.3, 2.2, 1.7);
    const double u = fw::swing_up_command(t, fw::GeneratedPlant<Single>{}, x.data());
    EXPECT_NEAR(law(x), std::clamp(u, -5.0, 5.0), 1e-12);
  }
}

TEST(FirmwareSwingUp, FloatModelAgreesWithDouble) {
  const fw::SwingUpTerms<double> t = terms_of(fw::SwingUpConfig{}, 5.0);
  const fw::SwingUpEnergies<float> ef = fw::swing_up_energies<float>(fw::GeneratedPlant<fw_float_model::Model>{});
  EXPECT_NEAR(ef.target, t.target_energy, 1e-6 * t.target_energy);
  const fw::SwingUpTerms<float> tf{true, 100.f, 15.f, 4.f, 2.8f, 5.f, ef.horizontal, ef.target, float(t.pump_sign)};
  const double x[4] = {0.1, 0.2, 3.0, 1.0};
  const float xf[4] = {0.1f, 0.2f, 3.0f, 1.0f};
  const double u = fw::swing_up_command(t, fw::GeneratedPlant<Single>{}, x);
  EXPECT_NEAR(fw::swing_up_command(tf, fw::GeneratedPlant<fw_float_model::Model>{}, xf), u, 1e-4 * std::fabs(u));
}

}  // namespace
