// furuta identify end to end: a simulated log of the single pendulum identified, the spec
// written loads (its base parameters those printed) and passes `furuta verify`; bad logs,
// each with its message, exit 2 and nothing written.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <functional>

#include "../cli/cli_test_util.hpp"
#include "furuta/modeler/base_parameters.hpp"
#include "simulated_log.hpp"

namespace furuta::test {
namespace {

const std::string kSpec =
    std::string(FURUTA_SOURCE_DIR) + "/tests/tools/identification/furuta_single_friction.yaml";

std::vector<std::string> lines_of(const std::string& text) {
  std::vector<std::string> out;
  std::istringstream in(text);
  for (std::string l; std::getline(in, l);) out.push_back(l);
  return out;
}

std::vector<std::string> fields(const std::string& line) {
  std::vector<std::string> out;
  std::istringstream in(line);
  for (std::string f; std::getline(in, f, ',');) out.push_back(f);
  return out;
}

std::string joined(const std::vector<std::string>& v, char sep) {
  std::string s;
  for (size_t i = 0; i < v.size(); ++i) s += (i ? std::string(1, sep) : "") + v[i];
  return s;
}

class CliIdentify : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = new std::filesystem::path(fresh_dir("identify_logs"));
    const ModelSpec spec = load_spec(kSpec);
    write_simulated_log(spec, ideal_config(), default_sines(), 10, *dir_ / "run.csv");
  }
  static void TearDownTestSuite() {
    std::filesystem::remove_all(*dir_);
    delete dir_;
  }
  static std::filesystem::path* dir_;

  // A copy of run.csv changed by `edit` (on its lines), written as name.
  std::string variant(const std::string& name,
                      const std::function<void(std::vector<std::string>&)>& edit) {
    std::vector<std::string> l = lines_of(slurp(*dir_ / "run.csv"));
    edit(l);
    const auto p = *dir_ / name;
    std::ofstream(p) << joined(l, '\n') << "\n";
    return p.string();
  }
  // Runs identify on `log`; expects exit 2, `message` in stderr, nothing written.
  void expect_bad(const std::string& log, const std::string& message, const std::string& extra = "") {
    const auto out = fresh_dir("identify_bad_out");
    const CliRun r = furuta("identify '" + kSpec + "' --log '" + log + "' -o '" +
                            (out / "identified.yaml").string() + "' " + extra);
    EXPECT_EQ(r.exit_code, 2) << r.err;
    EXPECT_NE(r.err.find(message), std::string::npos) << r.err;
    EXPECT_TRUE(snapshot(out).empty());
    std::filesystem::remove_all(out);
  }
};
std::filesystem::path* CliIdentify::dir_ = nullptr;

TEST_F(CliIdentify, WritesASpecThatLoadsAndVerifies) {
  const auto out = fresh_dir("identify_out");
  const auto yaml = out / "identified.yaml";
  const CliRun r = furuta("identify '" + kSpec + "' --log '" + (*dir_ / "run.csv").string() +
                          "' -o '" + yaml.string() + "' --json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const nlohmann::json j = nlohmann::json::parse(r.out);
  ASSERT_EQ(j["parameters"].size(), 14u);
  EXPECT_TRUE(j["consistent"].get<bool>());
  // The written spec's own base parameters are the identified ones, each close to the
  // spec's value (noise-free log).
  const ModelSpec spec = load_spec(yaml.string());
  const Regressor reg = derive_regressor(spec);
  const BaseParameters b = find_base_parameters(reg);
  ASSERT_EQ(b.base.size(), 14u);
  for (size_t k = 0; k < b.base.size(); ++k) {
    const nlohmann::json& p = j["parameters"][k];
    EXPECT_EQ(b.combination(reg, static_cast<int>(k)), p["name"].get<std::string>());
    const double value = p["value"].get<double>(), truth = p["spec_value"].get<double>();
    EXPECT_NEAR(b.base[k].value, value, 1e-10 * std::abs(value));
    EXPECT_NEAR(value, truth, 1e-4 * std::abs(truth)) << p["name"];
  }
  const CliRun v = furuta("verify '" + yaml.string() + "' --samples 200");
  EXPECT_EQ(v.exit_code, 0) << v.out << v.err;
  EXPECT_NE(v.out.find("All checks passed."), std::string::npos) << v.out;
  // Text report.
  const CliRun t = furuta("identify '" + kSpec + "' --log '" + (*dir_ / "run.csv").string() +
                          "' -o '" + yaml.string() + "'");
  ASSERT_EQ(t.exit_code, 0) << t.err;
  EXPECT_NE(t.out.find("residual RMS: theta1"), std::string::npos) << t.out;
  EXPECT_NE(t.out.find("wrote " + yaml.string()), std::string::npos) << t.out;
  std::filesystem::remove_all(out);
}

// A log of another rig: examples/furuta_single.yaml (slender bars, no Coulomb friction)
// identified from the friction spec's run. The minimum-norm change cannot make the arm a
// physical body: exit 1, the reason, nothing written.
TEST_F(CliIdentify, RefusesAnInconsistentResult) {
  const auto out = fresh_dir("identify_inconsistent");
  const CliRun r = furuta("identify '" + example("furuta_single") + "' --log '" +
                          (*dir_ / "run.csv").string() + "' -o '" + (out / "x.yaml").string() + "'");
  EXPECT_EQ(r.exit_code, 1) << r.err;
  EXPECT_NE(r.err.find("not physically consistent"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("body theta1: principal moments"), std::string::npos) << r.err;
  EXPECT_TRUE(snapshot(out).empty());
  std::filesystem::remove_all(out);
}

TEST_F(CliIdentify, BadLogs) {
  const std::string run = (*dir_ / "run.csv").string();
  expect_bad((*dir_ / "absent.csv").string(), "absent.csv: error: cannot read the log file");
  expect_bad(variant("missing.csv", [](auto& l) {
               auto h = fields(l[0]);
               for (auto& f : h) if (f == "y_theta2") f = "y_other";
               l[0] = joined(h, ',');
             }),
             "missing.csv:1: error: missing column 'y_theta2'");
  expect_bad(variant("no_u.csv", [](auto& l) {
               auto h = fields(l[0]);
               for (auto& f : h) if (f == "u" || f == "u_applied") f = "torque";
               l[0] = joined(h, ',');
             }),
             "no_u.csv:1: error: missing column 'u' (or 'u_applied')");
  expect_bad(variant("backwards.csv", [](auto& l) { std::swap(l[100], l[101]); }),
             "backwards.csv:102: error: column 't': expected a time after");
  expect_bad(variant("uneven.csv", [](auto& l) {
               auto f = fields(l[200]);
               f[0] = std::to_string(std::stod(f[0]) + 4e-4);
               l[200] = joined(f, ',');
             }),
             "uneven.csv:201: error: column 't': expected a uniform step");
  expect_bad(variant("nan.csv", [](auto& l) {
               const auto h = fields(l[0]);
               auto f = fields(l[300]);
               for (size_t i = 0; i < h.size(); ++i) if (h[i] == "y_theta1") f[i] = "nan";
               l[300] = joined(f, ',');
             }),
             "nan.csv:301: error: column 'y_theta1': expected a finite number, found 'nan'");
  expect_bad(variant("inf.csv", [](auto& l) {
               const auto h = fields(l[0]);
               auto f = fields(l[400]);
               for (size_t i = 0; i < h.size(); ++i) if (h[i] == "u") f[i] = "inf";
               l[400] = joined(f, ',');
             }),
             "inf.csv:401: error: column 'u': expected a finite number, found 'inf'");
  expect_bad(variant("ragged.csv", [](auto& l) { l[50] = l[50].substr(0, l[50].find(',')); }),
             "ragged.csv:51: error: expected");
  expect_bad(variant("short.csv", [](auto& l) { l.resize(120); }), "short.csv: error: too short: 119 samples");
  // A rig at rest: the angles constant, no torque. The inertias and the rate-dependent
  // friction are unseen, and the message names them.
  const std::string rest = variant("rest.csv", [](auto& l) {
    const auto h = fields(l[0]);
    for (size_t k = 1; k < l.size(); ++k) {
      auto f = fields(l[k]);
      for (size_t i = 0; i < h.size(); ++i) {
        if (h[i] == "y_theta1") f[i] = "0.5";
        if (h[i] == "y_theta2") f[i] = "3.1";
        if (h[i] == "u" || h[i] == "u_applied") f[i] = "0";
      }
      l[k] = joined(f, ',');
    }
  });
  expect_bad(rest, "rest.csv: error: too little excitation");
  {
    const auto out = fresh_dir("identify_rest");
    const CliRun r = furuta("identify '" + kSpec + "' --log '" + rest + "' -o '" +
                            (out / "x.yaml").string() + "'");
    EXPECT_NE(r.err.find("b_theta1"), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("fc_theta2"), std::string::npos) << r.err;
    std::filesystem::remove_all(out);
  }
  expect_bad(run, "--log-rates", "--use-logged-rates --log-rates");
  expect_bad(run, "--cutoff", "--cutoff -3");
  expect_bad(variant("no_rates.csv", [](auto& l) {
               auto h = fields(l[0]);
               for (auto& f : h) if (f == "theta2_dot") f = "w2";
               l[0] = joined(h, ',');
             }),
             "no_rates.csv:1: error: missing column 'theta2_dot'", "--use-logged-rates");
  expect_bad(run, "below the Nyquist frequency 500 Hz, found 600 Hz", "--cutoff 600");
}

}  // namespace
}  // namespace furuta::test
