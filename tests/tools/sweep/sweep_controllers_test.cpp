// The study's controllers in the loop: the single pendulum's energy swing-up and the switch to
// LQR, the exported firmware controller itself (its float code compiled and loaded), and the
// planned swing-up of the double; each from hanging through real sensors.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>

#include "furuta/tools/sweep/sweep_files.hpp"

namespace furuta::sweep {
namespace {
namespace fs = std::filesystem;

SweepReport run_study(const std::string& name, const std::string& body) {
  const fs::path dir = fs::temp_directory_path() / ("furuta_sweep_ctl_" + name + "_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  const fs::path file = dir / "study.yaml";
  std::ofstream(file) << "name: " << name << "\n" << body;
  SweepOptions o;
  o.dir = (dir / "out").string();
  o.threads = 2;
  o.plots = false;
  return run_sweep(load_study(file.string()), o);
}

std::string spec(const std::string& n) { return std::string(FURUTA_SOURCE_DIR) + "/examples/" + n + ".yaml"; }

TEST(SweepControllers, TheSinglePendulumSwingsUpAndTheExportedControllerToo) {
  const std::string common =
      "duration: 8\nseed: 2\nseeds: 4\nsensors: {noise: 0.001, counts: 512}\nactuator: {noise: 0.01}\n"
      "success: {band: 0.05, hold: 2, catch_before: 5}\n";
  const SweepReport runtime = run_study("swing", "spec: " + spec("furuta_single") + "\ncontroller: swingup\n" + common);
  const SweepReport exported = run_study("exported", "spec: " + spec("furuta_single") + "\ncontroller: exported\n" + common);
  ASSERT_TRUE(runtime.complete);
  ASSERT_TRUE(exported.complete);
  ASSERT_EQ(runtime.rows.size(), 4u);
  ASSERT_EQ(exported.rows.size(), 4u);
  for (std::size_t i = 0; i < 4; ++i) {
    const RunRow& a = runtime.rows[i];
    const RunRow& b = exported.rows[i];
    EXPECT_TRUE(a.success) << a.text;
    EXPECT_TRUE(b.success) << b.text;
    // The same law (Åström–Furuta, the thesis's switch), in double precision and in the
    // firmware's float: caught after the swings the thesis describes ("about 3 s, two swings";
    // 2.39 s in docs/runtime.md), or on the next pass when noise spoils the first (a swing is
    // about 1.6 s), and held.
    for (const RunRow* r : {&a, &b}) {
      EXPECT_GT(r->catch_time, 1.5) << r->text;
      EXPECT_LT(r->catch_time, 5.0) << r->text;
    }
  }
}

TEST(SweepControllers, TheDoubleSwingsUpAlongItsPlan) {
  const SweepReport r = run_study("double_swing", "spec: " + spec("furuta_double") +
                                                      "\nset: {b2: 0.001, b3: 0.001}\ncontroller: swingup\nduration: 7\nseed: 4\nseeds: 2\n"
                                                      "sensors: {noise: 0.001, counts: 1024}\nactuator: {noise: 0.01}\n"
                                                      "success: {band: 0.05, hold: 2, catch_before: 4}\n");
  ASSERT_TRUE(r.complete);
  ASSERT_EQ(r.rows.size(), 2u);
  for (const RunRow& row : r.rows) {
    EXPECT_TRUE(row.success) << row.text;
    EXPECT_TRUE(row.caught);
  }
}

}  // namespace
}  // namespace furuta::sweep
