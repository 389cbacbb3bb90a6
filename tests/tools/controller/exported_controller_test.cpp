// The exported controller compiled and loaded at run time (ExportedControllerLibrary): the
// loaded float controller of examples/furuta_single.yaml with the default config runs the
// closed loop bit for bit as FirmwareController<M, C> on the same export compiled into this
// test by the build (furuta_add_model, as controller_sil_test.cpp has it), against the CVODE
// plant with 512-count encoders, σ_v = 0.001 rad, σ_w = 0.01 N·m, seed 3, from hanging for
// 10 s; a double-precision export swings up and holds, with a float one loaded beside it; the multi-link planned controller of
// the low-friction double pendulum swings up and holds; a compiler that fails or cannot be
// run throws, and nothing is left on disk.
#include "furuta/tools/exported_controller.hpp"

#include <gtest/gtest.h>

#include <stdlib.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <iostream>
#include <stdexcept>
#include <string>

#include "furuta/modeler/spec.hpp"
#include "furuta/runtime/control/supervisor.hpp"
#include "furuta/runtime/model/generated_model.hpp"
#include "furuta/runtime/simulation/firmware_controller.hpp"
#include "furuta/runtime/simulation/plant.hpp"
#include "furuta/runtime/simulation/simulation_log.hpp"
#include "furuta/tools/plant_from_spec.hpp"
#include "furuta/tools/program_model.hpp"
#include "furuta_single.hpp"
#include "furuta_single_fw.hpp"
#include "furuta_single_fw_controller.hpp"

namespace {

namespace fs = std::filesystem;
using Compiled = furuta::FirmwareController<furuta_single_fw::Model, furuta_single_fw_controller::Constants>;

std::string example(const std::string& name) { return std::string(FURUTA_SOURCE_DIR) + "/examples/" + name; }

furuta::SimulationLog single_run(furuta::Controller& controller, double duration) {
  const furuta::PlantSpec spec = furuta::to_plant_spec(furuta::load_spec(example("furuta_single.yaml")));
  const furuta::GeneratedModel<furuta_single::Model> model;
  furuta::PlantConfig config;
  config.sensor_sigma = 0.001;
  config.actuator_sigma = 0.01;
  config.seed = 3;
  furuta::Plant plant(model, spec, config);
  Eigen::VectorXd x0(4);
  x0 << 0, 0, M_PI, 0;
  return furuta::run_closed_loop(plant, controller, x0, duration);
}

// Largest |wrap θ_j| over the pendulum links of x.
double pendulum_angle(const Eigen::VectorXd& x) {
  double worst = 0;
  for (int i = 2; i < x.size(); i += 2) worst = std::max(worst, std::fabs(furuta::wrap_angle(x[i])));
  return worst;
}

// Caught (first catch or balance) before `latest` s, within 0.3 rad of upright from then on,
// balancing at the end within 0.05 rad, |u| within the limit throughout.
void expect_swung_up_and_held(const furuta::SimulationLog& log, double latest, double torque_limit) {
  ASSERT_TRUE(log.stop_reason().empty()) << log.stop_reason();
  ASSERT_FALSE(log.rows().empty());
  double caught = -1;
  for (const furuta::LogRow& r : log.rows()) {
    EXPECT_LE(std::fabs(r.u[0]), torque_limit) << "t = " << r.t;
    if (caught < 0 && (r.mode == furuta::kModeCatch || r.mode == furuta::kModeBalance)) caught = r.t;
    if (caught >= 0) {
      EXPECT_LT(pendulum_angle(r.x), 0.3) << "t = " << r.t;
    }
  }
  ASSERT_GE(caught, 0) << "never caught";
  std::cout << "caught at " << caught << " s, final max |wrap theta_j| " << pendulum_angle(log.final_state())
            << " rad\n";
  EXPECT_LT(caught, latest);
  EXPECT_EQ(log.rows().back().mode, furuta::kModeBalance);
  EXPECT_LT(pendulum_angle(log.final_state()), 0.05);
  // The logged estimate is the loaded controller's, close to the plant's state.
  for (int i = 0; i < log.final_state().size(); i += 2)
    EXPECT_NEAR(log.rows().back().x_hat[i], log.rows().back().x[i], 0.05) << i;
}

// TMPDIR set to a fresh empty directory while it lives (restored after), so that what the
// compilation leaves there can be seen.
class PrivateTmp {
 public:
  PrivateTmp() {
    std::string tmpl = (fs::temp_directory_path() / "furuta-exported-test-XXXXXX").string();
    if (!mkdtemp(tmpl.data())) throw std::runtime_error("mkdtemp");
    dir_ = tmpl;
    const char* old = std::getenv("TMPDIR");
    had_ = old != nullptr;
    if (had_) old_ = old;
    setenv("TMPDIR", dir_.c_str(), 1);
  }
  ~PrivateTmp() {
    if (had_) setenv("TMPDIR", old_.c_str(), 1);
    else unsetenv("TMPDIR");
    std::error_code ec;
    fs::remove_all(dir_, ec);
  }
  bool empty() const { return fs::is_empty(dir_); }

 private:
  fs::path dir_;
  std::string old_;
  bool had_ = false;
};

TEST(ExportedController, FloatReproducesTheCompiledInControllerBitForBit) {
  const furuta::ModelSpec spec = furuta::load_spec(example("furuta_single.yaml"));
  std::shared_ptr<const furuta::ExportedControllerLibrary> lib;
  {
    const PrivateTmp tmp;
    lib = furuta::ExportedControllerLibrary::compile(spec, furuta::default_controller_config());
    EXPECT_TRUE(tmp.empty()) << "the compilation left files behind";
  }
  // The constants as the compiled-in export has them.
  namespace ctl = furuta_single_fw_controller;
  EXPECT_FALSE(lib->double_precision());
  EXPECT_FALSE(lib->planned());
  ASSERT_EQ(lib->num_sensors(), ctl::kNumSensors);
  EXPECT_EQ(lib->num_states(), ctl::kNumStates);
  for (int j = 0; j < ctl::kNumSensors; ++j) {
    EXPECT_EQ(lib->counts_per_rev()[j], ctl::kCountsPerRev[j]);
    EXPECT_EQ(lib->zero_angles()[j], static_cast<double>(ctl::Constants::kZeroAngle[j]));
  }
  EXPECT_EQ(lib->sample_period(), static_cast<double>(ctl::kSamplePeriod));
  EXPECT_EQ(lib->torque_limit(), static_cast<double>(ctl::kTorqueLimit));
  EXPECT_EQ(lib->torque_limit(), 5.0);
  EXPECT_NE(lib->summary().find("sample period T = 0.01 s"), std::string::npos) << lib->summary();

  // The same closed loop with each: every row equal, tolerance 0.
  Compiled compiled;
  const std::unique_ptr<furuta::Controller> loaded = lib->make_controller();
  const furuta::SimulationLog a = single_run(compiled, 10.0), b = single_run(*loaded, 10.0);
  ASSERT_EQ(a.rows().size(), b.rows().size());
  ASSERT_EQ(a.rows().size(), 1000u);
  for (size_t k = 0; k < a.rows().size(); ++k) {
    const furuta::LogRow &ra = a.rows()[k], &rb = b.rows()[k];
    ASSERT_EQ(ra.t, rb.t) << k;
    ASSERT_EQ(ra.mode, rb.mode) << "t = " << ra.t;
    ASSERT_EQ(ra.u[0], rb.u[0]) << "t = " << ra.t;
    for (int i = 0; i < 4; ++i) {
      ASSERT_EQ(ra.x_hat[i], rb.x_hat[i]) << "t = " << ra.t << ", i = " << i;
      ASSERT_EQ(ra.x[i], rb.x[i]) << "t = " << ra.t << ", i = " << i;
    }
  }
  for (int i = 0; i < 4; ++i) EXPECT_EQ(a.final_state()[i], b.final_state()[i]) << i;
  // What was compared is a swing-up, not a pendulum left hanging.
  expect_swung_up_and_held(b, 10.0, 5.0);
  // The compiled-in controller's last command is the one logged (float torque as double).
  EXPECT_EQ(static_cast<double>(compiled.last_command().torque), b.rows().back().u[0]);

  // A second controller from the same library starts afresh (its own state).
  const std::unique_ptr<furuta::Controller> again = lib->make_controller();
  const furuta::SimulationLog c = single_run(*again, 2.0);
  for (size_t k = 0; k < c.rows().size(); ++k) ASSERT_EQ(c.rows()[k].u[0], a.rows()[k].u[0]) << k;
}

TEST(ExportedController, DoublePrecisionSwingsUpBesideAFloatOne) {
  // Two libraries of one spec loaded at once, the float one first: each runs its own code
  // (the generated names are the same but for a per-library prefix).
  const furuta::ModelSpec spec = furuta::load_spec(example("furuta_single.yaml"));
  const auto float_lib = furuta::ExportedControllerLibrary::compile(spec, furuta::default_controller_config());
  furuta::ControllerConfig config = furuta::default_controller_config();
  config.single_precision = false;
  const auto lib = furuta::ExportedControllerLibrary::compile(spec, config);
  EXPECT_FALSE(float_lib->double_precision());
  EXPECT_TRUE(lib->double_precision());
  EXPECT_EQ(lib->sample_period(), 0.01);
  const std::unique_ptr<furuta::Controller> controller = lib->make_controller();
  const furuta::SimulationLog log = single_run(*controller, 12.0);
  expect_swung_up_and_held(log, 10.0, 5.0);
  // Not the float controller: the two logs part; and the float library, loaded beside it,
  // still runs the float code bit for bit.
  Compiled single;
  const furuta::SimulationLog f = single_run(single, 12.0);
  bool differ = false;
  for (size_t k = 0; k < f.rows().size() && !differ; ++k) differ = f.rows()[k].u[0] != log.rows()[k].u[0];
  EXPECT_TRUE(differ);
  const std::unique_ptr<furuta::Controller> loaded_float = float_lib->make_controller();
  const furuta::SimulationLog g = single_run(*loaded_float, 12.0);
  ASSERT_EQ(g.rows().size(), f.rows().size());
  for (size_t k = 0; k < f.rows().size(); ++k) ASSERT_EQ(g.rows()[k].u[0], f.rows()[k].u[0]) << k;
}

TEST(ExportedController, PlannedDoublePendulumSwingsUp) {
  // The low-friction double pendulum (b2 = b3 = 0.001) of the firmware's planned-controller
  // test, on the CVODE plant of the spec as the runtime reads it (ProgramModel), 1024-count
  // encoders; the export plans at generation time.
  const furuta::ModelSpec spec =
      furuta::load_spec(example("furuta_double.yaml"), {{"b2", "0.001"}, {"b3", "0.001"}});
  const auto start = std::chrono::steady_clock::now();
  const auto lib = furuta::ExportedControllerLibrary::compile(spec, furuta::default_controller_config());
  std::cout << "planned export compiled in "
            << std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count() << " s\n";
  EXPECT_TRUE(lib->planned());
  EXPECT_FALSE(lib->double_precision());
  ASSERT_EQ(lib->num_sensors(), 3);
  ASSERT_EQ(lib->num_states(), 6);
  EXPECT_EQ(lib->counts_per_rev()[1], 1024);
  EXPECT_EQ(lib->zero_angles()[0], 0.0);
  EXPECT_EQ(lib->zero_angles()[1], static_cast<double>(static_cast<float>(M_PI)));
  const furuta::ProgramModel model = furuta::make_program_model(spec);
  furuta::PlantConfig config;
  config.sensor_sigma = 0.001;
  config.actuator_sigma = 0.01;
  config.seed = 1;
  furuta::Plant plant(model, furuta::to_plant_spec(spec), config);
  Eigen::VectorXd x0 = Eigen::VectorXd::Zero(6);
  x0[2] = M_PI;
  const std::unique_ptr<furuta::Controller> controller = lib->make_controller();
  const furuta::SimulationLog log = furuta::run_closed_loop(plant, *controller, x0, 12.0);
  expect_swung_up_and_held(log, 6.0, lib->torque_limit());
}

TEST(ExportedController, BadCompilerThrowsAndLeavesNothing) {
  const furuta::ModelSpec spec = furuta::load_spec(example("furuta_single.yaml"));
  const furuta::ControllerConfig config = furuta::default_controller_config();
  const PrivateTmp tmp;
  // Not there at all.
  EXPECT_THROW(furuta::ExportedControllerLibrary::compile(spec, config, "/nonexistent/c++"), std::runtime_error);
  EXPECT_TRUE(tmp.empty());
  // There, but failing with a message: the error carries the command and the output.
  try {
    furuta::ExportedControllerLibrary::compile(spec, config, "sh");
    ADD_FAILURE() << "no error";
  } catch (const std::runtime_error& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("compiling the exported controller failed"), std::string::npos) << what;
    EXPECT_NE(what.find("-std=c++17"), std::string::npos) << what;
    EXPECT_NE(what.find("-fPIC"), std::string::npos) << what;
  }
  EXPECT_TRUE(tmp.empty());
}

}  // namespace
