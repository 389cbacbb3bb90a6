// furuta verify: passes on the shipped model, and fails (exit 1) when the compiled code is
// deliberately built with a different parameter than the symbolic model.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "cli_test_util.hpp"

namespace furuta::test {
namespace {

TEST(Verify, SinglePendulumPasses) {
  const CliRun r = furuta("verify '" + example("furuta_single") + "' --samples 200");
  EXPECT_EQ(r.exit_code, 0) << r.out << r.err;
  EXPECT_NE(r.out.find("All checks passed."), std::string::npos) << r.out;
}

TEST(Verify, JsonReportAndADeliberateMismatchFails) {
  const CliRun r = furuta("verify '" + example("furuta_double") +
                       "' --samples 50 --json --compiled-set m3=0.1001");
  EXPECT_EQ(r.exit_code, 1) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_FALSE(j["passed"].get<bool>());
  ASSERT_GE(j["checks"].size(), 10u);
  bool generated_failed = false, symbolic_passed = false;
  for (const auto& c : j["checks"]) {
    const std::string name = c["name"];
    if (name.rfind("generated code = symbolic", 0) == 0) generated_failed = !c["passed"].get<bool>();
    if (name.rfind("symbolic model = Newton-Euler", 0) == 0) symbolic_passed = c["passed"].get<bool>();
  }
  EXPECT_TRUE(generated_failed);
  EXPECT_TRUE(symbolic_passed);
}

}  // namespace
}  // namespace furuta::test
