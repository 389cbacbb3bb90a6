// Bad input: every spec in tests/cli/bad/ (one per class of error) makes `furuta generate`
// exit with 2, name file:line:column and key (as its "# expect: LINE:COL KEY" comment,
// checked by hand against the file), and leave the output directory exactly as it was.
#include <gtest/gtest.h>
#include <unistd.h>

#include <regex>

#include "cli_test_util.hpp"

namespace furuta::test {
namespace {

struct Expectation {
  std::string location, key;
};

Expectation expectation(const std::filesystem::path& spec) {
  const std::string text = slurp(spec);
  std::smatch m;
  const std::regex re("# expect: ([0-9]+:[0-9]+) (\\S+)");
  if (!std::regex_search(text, m, re)) return {};
  return {m[1], m[2]};
}

std::vector<std::string> bad_specs() {
  std::vector<std::string> names;
  for (const auto& e : std::filesystem::directory_iterator(std::string(FURUTA_CLI_TEST_DIR) + "/bad"))
    if (e.path().extension() == ".yaml") names.push_back(e.path().stem().string());
  std::sort(names.begin(), names.end());
  return names;
}

class BadSpec : public ::testing::TestWithParam<std::string> {};

TEST_P(BadSpec, ExitsWithTwoNamesTheLocationAndWritesNothing) {
  const auto spec = std::filesystem::path(FURUTA_CLI_TEST_DIR) / "bad" / (GetParam() + ".yaml");
  const Expectation want = expectation(spec);
  ASSERT_FALSE(want.location.empty()) << spec << " lacks its # expect: comment";

  // An output directory holding earlier outputs of the same name, which must survive.
  const auto dir = fresh_dir("bad_" + GetParam());
  std::ofstream(dir / "furuta_single.hpp") << "// earlier header\n";
  std::ofstream(dir / "furuta_single.cpp") << "// earlier source\n";
  const auto before = snapshot(dir);

  const CliRun r = furuta("generate '" + spec.string() + "' -o '" + dir.string() + "'");
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_NE(r.err.find(GetParam() + ".yaml:" + want.location + ": error: " + want.key + ":"),
            std::string::npos)
      << r.err;
  EXPECT_NE(r.err.find("expected"), std::string::npos) << r.err;
  EXPECT_EQ(snapshot(dir), before) << "output directory changed";

  // A directory that does not exist is not even created.
  const auto absent = dir / "never";
  EXPECT_EQ(furuta("generate '" + spec.string() + "' -o '" + absent.string() + "'").exit_code, 2);
  EXPECT_FALSE(std::filesystem::exists(absent));
  std::filesystem::remove_all(dir);
}

INSTANTIATE_TEST_SUITE_P(EveryErrorClass, BadSpec, ::testing::ValuesIn(bad_specs()));

TEST(BadInput, UnknownOverrideIsRejected) {
  const auto dir = fresh_dir("override");
  const CliRun r = furuta("generate '" + example("furuta_single") + "' --set m9=1 -o '" + dir.string() + "'");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("--set"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("m9"), std::string::npos) << r.err;
  EXPECT_TRUE(snapshot(dir).empty());
  const CliRun bad_value = furuta("eval '" + example("furuta_single") + "' --set 'm2=0.1*' --q 0,0");
  EXPECT_EQ(bad_value.exit_code, 2) << bad_value.err;
  const CliRun malformed = furuta("eval '" + example("furuta_single") + "' --set m2 --q 0,0");
  EXPECT_EQ(malformed.exit_code, 2) << malformed.err;
  std::filesystem::remove_all(dir);
}

TEST(BadInput, BadControllerConfigNamesItsPlaceAndWritesNothing) {
  const auto dir = fresh_dir("controller_config");
  const auto config = dir / "ctl.yaml";
  std::ofstream(config) << "scalar: float\nswing_up: {law: bang}\n";
  const auto out = dir / "out";
  std::filesystem::create_directories(out);
  std::ofstream(out / "furuta_single_controller.hpp") << "// earlier controller\n";
  const auto before = snapshot(out);
  const CliRun r = furuta("generate '" + example("furuta_single") + "' --controller '" + config.string() +
                          "' -o '" + out.string() + "'");
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_NE(r.err.find("ctl.yaml:2:17: error: swing_up.law: expected thesis or astrom"), std::string::npos)
      << r.err;
  EXPECT_EQ(snapshot(out), before) << "output directory changed";
  // A controller config that does not fit the model (weights for 3 states, the model has 4).
  std::ofstream(config) << "lqr: {q_diag: [1, 0, 1]}\n";
  const CliRun q = furuta("generate '" + example("furuta_single") + "' --controller '" + config.string() +
                          "' -o '" + out.string() + "'");
  EXPECT_EQ(q.exit_code, 2) << q.err;
  EXPECT_NE(q.err.find("ctl.yaml:1:15: error: lqr.q_diag: expected 4 weights (one per state), found 3"),
            std::string::npos)
      << q.err;
  EXPECT_EQ(snapshot(out), before) << "output directory changed";
  // An unknown plant integrator.
  const CliRun i = furuta("simulate '" + example("furuta_single") + "' --scenario swingup --integrator rk4");
  EXPECT_EQ(i.exit_code, 2);
  EXPECT_NE(i.err.find("--integrator"), std::string::npos) << i.err;
  std::filesystem::remove_all(dir);
}

TEST(BadInput, MissingFileAndBadValues) {
  const CliRun missing = furuta("inspect /nonexistent/spec.yaml");
  EXPECT_EQ(missing.exit_code, 2);
  EXPECT_NE(missing.err.find("/nonexistent/spec.yaml"), std::string::npos) << missing.err;
  const CliRun wrong_count = furuta("eval '" + example("furuta_single") + "' --q 0.1");
  EXPECT_EQ(wrong_count.exit_code, 2);
  EXPECT_NE(wrong_count.err.find("expected 2"), std::string::npos) << wrong_count.err;
  const CliRun not_number = furuta("eval '" + example("furuta_single") + "' --q 0.1,abc");
  EXPECT_EQ(not_number.exit_code, 2);
  EXPECT_NE(not_number.err.find("abc"), std::string::npos) << not_number.err;
  EXPECT_EQ(furuta("generate").exit_code, 2);           // SPEC missing
  EXPECT_EQ(furuta("no-such-command").exit_code, 2);
}

// An output that cannot be written leaves every output as it was: here the .cpp is a
// directory, so the .hpp must not be replaced either; the message gives the reason.
TEST(BadInput, OutputsAreWrittenAsASet) {
  const auto dir = fresh_dir("output_set");
  std::ofstream(dir / "furuta_single.hpp") << "// earlier header\n";
  std::filesystem::create_directories(dir / "furuta_single.cpp");
  const auto before = snapshot(dir);
  const CliRun r = furuta("generate '" + example("furuta_single") + "' -o '" + dir.string() + "'");
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_NE(r.err.find("furuta_single.cpp: it exists and is not a file"), std::string::npos) << r.err;
  EXPECT_EQ(r.err.find("Success"), std::string::npos) << r.err;
  EXPECT_EQ(snapshot(dir), before) << "an output changed";
  EXPECT_TRUE(std::filesystem::is_directory(dir / "furuta_single.cpp"));
  std::filesystem::remove_all(dir);
}

// Values that are not finite, out of range or not decimal are bad input (exit 2, the option
// named), never a run with them (exit 0) or an internal error (exit 1).
TEST(BadInput, NonFiniteAndOutOfRangeValues) {
  const std::string single = "'" + example("furuta_single") + "'";
  const auto dir = fresh_dir("non_finite");
  const std::string out = "'" + (dir / "out").string() + "'";
  const std::pair<std::string, std::string> cases[] = {
      {"sweeps --help", "unknown command 'sweeps'"},
      {"eval " + single + " --q nan,0", "--q"},
      {"eval " + single + " --q 0,0 --tau inf", "--tau"},
      {"eval " + single + " --q 0x10,0", "--q"},
      {"linearize " + single + " --dt nan", "--dt"},
      {"lqr " + single + " --q-diag 1,0,1,0 --dt 1e308", "--dt"},
      {"lqr " + single + " --q-diag 1,0,1,0 --r 1e-300", "--r"},
      {"lqr " + single + " --q-diag 1,-1,1,0", "--q-diag"},
      {"place " + single + " --poles 1e400,0.9,0.9,0.9", "--poles"},
      {"simulate " + single + " --scenario free --duration -1", "--duration"},
      {"simulate " + single + " --scenario free --duration 0", "--duration"},
      {"simulate " + single + " --scenario free --duration nan", "--duration"},
      {"simulate " + single + " --scenario free --sensor-noise nan", "--sensor-noise"},
      {"simulate " + single + " --scenario free --counts-per-rev 1e10", "--counts-per-rev"},
      // Single-precision code cannot hold these: an uncompilable inff, or a silent 0.
      {"generate " + single + " --float --set m2=1e39 -o " + out, "parameters.m2"},
      {"generate " + single + " --float --set b2=1e-300 -o " + out, "parameters.b2"},
      {"generate " + single + " --controller --set tau_max=1e39 -o " + out, "parameters.tau_max"},
      {"generate " + single + " --name int -o " + out, "--name"},
      {"inspect /dev/zero", "larger than 1048576 bytes"},
      {"inspect '" + dir.string() + "'", "it is a directory"},
      {"generate " + single + " --name 'bad name' -o " + out, "--name"},
  };
  for (const auto& [args, named] : cases) {
    const CliRun r = furuta(args);
    EXPECT_EQ(r.exit_code, 2) << args << "\n" << r.out << r.err;
    EXPECT_NE(r.err.find(named), std::string::npos) << args << "\n" << r.err;
  }
  EXPECT_FALSE(std::filesystem::exists(dir / "out")) << "nothing is written";
  std::filesystem::remove_all(dir);
}

// Controller config numbers: finite, representable in the controller's float, whole where
// counted, weights >= 0; each error names the file, line, column and key.
TEST(BadInput, ControllerConfigNumbers) {
  const auto dir = fresh_dir("config_numbers");
  const std::string single = "'" + example("furuta_single") + "'";
  const std::pair<std::string, std::string> cases[] = {
      {"sample_period: 1e400", "ctl.yaml:1:16: error: sample_period: expected a finite number"},
      {"lqr: {r: 1e300}", "ctl.yaml:1:10: error: lqr.r: expected a number a float holds"},
      {"estimator: {initial_variance: 1e-300}", "ctl.yaml:1:31: error: estimator.initial_variance: expected a number a float holds"},
      {"switch: {smoothing_time: 1e-300}", "switch.smoothing_time: expected a number a float holds"},
      {"lqr: {q_diag: [1, -1, 1, 0]}", "ctl.yaml:1:19: error: lqr.q_diag[1]: expected a number >= 0"},
      {"lqr: {q_diag: [0, 0, 0, 0]}", "ctl.yaml:1:15: error: lqr.q_diag: expected weights for which the LQR Riccati"},
      {"safety: {dead_band_counts: 2.7}", "safety.dead_band_counts: expected a whole number of counts"},
      {"safety: {dead_band_counts: 1e10}", "safety.dead_band_counts: expected a whole number of counts"},
  };
  for (const auto& [text, message] : cases) {
    std::ofstream(dir / "ctl.yaml") << text << "\n";
    const CliRun r = furuta("generate " + single + " --controller '" + (dir / "ctl.yaml").string() + "' -o '" +
                            (dir / "out").string() + "'");
    EXPECT_EQ(r.exit_code, 2) << text << "\n" << r.err;
    EXPECT_NE(r.err.find(message), std::string::npos) << text << "\n" << r.err;
  }
  // In double precision, 1e-300 is a number like any other.
  std::ofstream(dir / "ctl.yaml") << "scalar: double\nestimator: {initial_variance: 1e-300}\n";
  EXPECT_EQ(furuta("generate " + single + " --controller '" + (dir / "ctl.yaml").string() + "' --quiet -o '" +
                   (dir / "double").string() + "'").exit_code, 0);
  EXPECT_FALSE(std::filesystem::exists(dir / "out"));
  std::filesystem::remove_all(dir);
}

// Errors caused by --set name the override; a spec the controller cannot take names the line;
// degenerate links are a spec error, not an internal one later.
TEST(BadInput, MessagesNameTheirCause) {
  const std::string single = "'" + example("furuta_single") + "'";
  const CliRun mass = furuta("inspect " + single + " --set m2=-1");
  EXPECT_EQ(mass.exit_code, 2);
  EXPECT_NE(mass.err.find("furuta_single.yaml:47:18: error: dh[2].link.mass: expected a mass >= 0, found 'm2' = -1 "
                          "(with --set m2=-1)"), std::string::npos) << mass.err;
  // An inertia tensor (yy: I2, zz: I2), and only the override that reaches it is named.
  const CliRun inertia = furuta("inspect " + single + " --set b1=0.2 --set I2=-1");
  EXPECT_EQ(inertia.exit_code, 2);
  EXPECT_NE(inertia.err.find("dh[2].link.inertia: expected a positive semi-definite inertia tensor"),
            std::string::npos) << inertia.err;
  EXPECT_NE(inertia.err.find("(with --set I2=-1)"), std::string::npos) << inertia.err;
  const CliRun degenerate = furuta("eval " + single + " --set a1=0 --set l1=0 --q 0,0.3");
  EXPECT_EQ(degenerate.exit_code, 2) << degenerate.out;
  EXPECT_NE(degenerate.err.find("joint theta2 moves no inertia"), std::string::npos) << degenerate.err;
  EXPECT_NE(degenerate.err.find("(with --set a1=0, --set l1=0)"), std::string::npos) << degenerate.err;
  EXPECT_EQ(furuta("verify " + single + " --set a1=0 --set l1=0 --samples 5").exit_code, 2);

  const auto dir = fresh_dir("messages");
  std::string text = slurp(example("furuta_single"));
  const std::string encoder = "- {joint: theta2, counts_per_rev: 512}";
  ASSERT_NE(text.find(encoder), std::string::npos);
  text.replace(text.find(encoder), encoder.size(), "- {joint: theta2}");
  std::ofstream(dir / "ideal.yaml") << text;
  const CliRun ideal = furuta("generate '" + (dir / "ideal.yaml").string() + "' --controller -o '" +
                              (dir / "out").string() + "'");
  EXPECT_EQ(ideal.exit_code, 2);
  EXPECT_NE(ideal.err.find("ideal.yaml:51:5: error: sensors[1].counts_per_rev: expected encoders with "
                           "counts_per_rev > 0"), std::string::npos) << ideal.err;
  const CliRun chain = furuta("chain --links 2 -o ''");
  EXPECT_EQ(chain.exit_code, 2);
  EXPECT_NE(chain.err.find("-o: expected a file name"), std::string::npos) << chain.err;
  const CliRun swing = furuta("simulate '" + example("furuta_double") + "' --scenario transition --from sideways");
  EXPECT_EQ(swing.exit_code, 2) << swing.err;
  EXPECT_NE(swing.err.find("--scenario transition"), std::string::npos) << swing.err;
  EXPECT_FALSE(std::filesystem::exists(dir / "out"));
  std::filesystem::remove_all(dir);
}

// The controller's outputs (model, controller, firmware headers) are one set: a firmware header
// that cannot be written leaves the model and controller files as they were.
TEST(BadInput, ControllerOutputsAreOneSet) {
  const auto dir = fresh_dir("controller_set");
  std::filesystem::create_directories(dir / "furuta" / "firmware" / "ekf.hpp");
  std::ofstream(dir / "furuta_single.hpp") << "// earlier header\n";
  const auto before = snapshot(dir);
  const CliRun r = furuta("generate '" + example("furuta_single") + "' --controller -o '" + dir.string() + "'");
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_NE(r.err.find("ekf.hpp: it exists and is not a file"), std::string::npos) << r.err;
  EXPECT_EQ(snapshot(dir), before);
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace furuta::test
