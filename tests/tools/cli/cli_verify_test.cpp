// furuta verify: passes on the shipped model, and fails (exit 1) when the compiled code is
// deliberately built with a different parameter than the symbolic model, or cannot be
// compiled at all; paths and the compiler's name reach the compiler without a shell.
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

TEST(Verify, ACompileCheckThatCannotRunFails) {
  const CliRun r = furuta("verify '" + example("furuta_single") +
                          "' --samples 20 --compiler /nonexistent/c++");
  EXPECT_EQ(r.exit_code, 1) << r.out << r.err;
  EXPECT_EQ(r.out.find("All checks passed."), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("/nonexistent/c++"), std::string::npos) << r.out;
}

TEST(Verify, NoShellInterpretsTheWorkDirectoryOrTheCompiler) {
  const auto base = fresh_dir("verify_no_shell");
  const std::string marker = (base / "PWNED").string();
  // A directory name with a quote and a command substitution: with a shell, the quote ends
  // the quoting and touch runs.
  const std::string dir = (base / "DIR").string() + "'$(touch " + marker + ")'";
  std::string quoted;  // the test's own shell quoting of that name, ' as '\''
  for (char c : dir) quoted += c == '\'' ? std::string("'\\''") : std::string(1, c);
  const CliRun r = furuta("verify '" + example("furuta_single") + "' --samples 20 --keep '" +
                          quoted + "'");
  EXPECT_EQ(r.exit_code, 0) << r.out << r.err;
  EXPECT_FALSE(std::filesystem::exists(marker)) << "a shell ran the command in the path";
  EXPECT_TRUE(std::filesystem::exists(std::filesystem::path(dir) / "libverify.so"));
  const CliRun c = furuta("verify '" + example("furuta_single") +
                          "' --samples 20 --compiler 'c++ $(touch " + marker + ")'");
  EXPECT_EQ(c.exit_code, 1) << c.out << c.err;
  EXPECT_FALSE(std::filesystem::exists(marker)) << "a shell ran the command in --compiler";
  std::filesystem::remove_all(base);
}

}  // namespace
}  // namespace furuta::test
