// furuta inspect SPEC --base-parameters [--regressor-out DIR] end to end: the listing of the
// single pendulum (values worked out by hand from examples/furuta_single.yaml), the same
// bytes on every run, the files written, and bad input (exit 2, nothing written).
#include <gtest/gtest.h>

#include "../cli/cli_test_util.hpp"

namespace furuta::test {
namespace {

TEST(CliBaseParameters, SinglePendulum) {
  const CliRun r = furuta("inspect '" + example("furuta_single") + "' --base-parameters");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("14 of 26 standard parameters (numerical rank 14"), std::string::npos)
      << r.out;
  // m2 l1 = 0.1 * 0.3: the pendulum's first moment about its pivot.
  EXPECT_NE(r.out.find("mcx_theta2 + a1*m_theta2\n     = m2*l1\n     = 0.03\n"), std::string::npos)
      << r.out;
  EXPECT_NE(r.out.find("  9. b_theta1\n     = b1\n     = 0.1\n"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("Never in the dynamics (7): mcy_theta1 mcz_theta1 Ixx_theta1"),
            std::string::npos)
      << r.out;
  EXPECT_EQ(r.out.find("not reconstructed"), std::string::npos) << r.out;
  EXPECT_EQ(furuta("inspect '" + example("furuta_single") + "' --base-parameters").out, r.out);
}

TEST(CliBaseParameters, WritesTheRegressor) {
  const auto dir = fresh_dir("base_regressor");
  const CliRun r = furuta("inspect '" + example("furuta_double") + "' --base-parameters --regressor-out '" +
                          dir.string() + "'");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto files = snapshot(dir);
  ASSERT_EQ(files.size(), 2u);
  EXPECT_NE(files.at((dir / "furuta_double_regressor.hpp").string()).find("#include \"furuta_double.hpp\""),
            std::string::npos);
  EXPECT_NE(files.at((dir / "furuta_double_regressor.cpp").string()).find("void base_regressor("), std::string::npos);
  // The same bytes from another run.
  const auto again = fresh_dir("base_regressor_again");
  ASSERT_EQ(furuta("inspect '" + example("furuta_double") + "' --base-parameters --regressor-out '" +
                   again.string() + "'").exit_code, 0);
  for (const char* name : {"furuta_double_regressor.hpp", "furuta_double_regressor.cpp"})
    EXPECT_EQ(slurp(again / name), files.at((dir / name).string())) << name;
  std::filesystem::remove_all(dir);
  std::filesystem::remove_all(again);
}

TEST(CliBaseParameters, BadInput) {
  const auto dir = fresh_dir("base_regressor_bad");
  const CliRun bad = furuta("inspect '" + std::string(FURUTA_SOURCE_DIR) +
                            "/tests/tools/cli/bad/negative_mass.yaml' --base-parameters "
                            "--regressor-out '" + dir.string() + "'");
  EXPECT_EQ(bad.exit_code, 2);
  EXPECT_NE(bad.err.find("negative_mass.yaml:"), std::string::npos) << bad.err;
  EXPECT_TRUE(snapshot(dir).empty());
  EXPECT_EQ(furuta("inspect '" + example("furuta_single") + "' --base-parameters --latex").exit_code, 2);
  EXPECT_EQ(furuta("inspect '" + example("furuta_single") + "' --regressor-out '" + dir.string() + "'")
                .exit_code,
            2);
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace furuta::test
