// furuta excite end to end on the single pendulum: the CSV read back and checked here — its
// columns, the limits at every row, u against the JSON's coefficients, and the rank of the
// stacked full regressor of the log, computed here from the log's states (q̈ from the
// model's f(x, u)) and a rank-revealing QR, against the 14 base parameters of
// furuta inspect --base-parameters (worked out by hand there); the same bytes from the same
// seed; bad input (exit 2, nothing written) and --help.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <cmath>
#include <sstream>

#include "../cli/cli_test_util.hpp"
#include "furuta/modeler/regressor.hpp"
#include "furuta/tools/program_model.hpp"

namespace furuta::test {
namespace {

struct Csv {
  std::vector<std::string> header;
  std::vector<std::vector<double>> rows;
  int column(const std::string& name) const {
    for (size_t i = 0; i < header.size(); ++i)
      if (header[i] == name) return static_cast<int>(i);
    ADD_FAILURE() << "no column " << name;
    return 0;
  }
};

Csv parse_csv(const std::string& text) {
  Csv c;
  std::istringstream in(text);
  std::string line;
  std::getline(in, line);
  std::stringstream h(line);
  for (std::string cell; std::getline(h, cell, ',');) c.header.push_back(cell);
  while (std::getline(in, line)) {
    std::stringstream l(line);
    std::vector<double> row;
    for (std::string cell; std::getline(l, cell, ',');) row.push_back(cell == "nan" ? NAN : std::stod(cell));
    c.rows.push_back(row);
  }
  return c;
}

const std::string kArgs = " --duration 3 --harmonics 3 --evaluations 60 --seed 4";

TEST(CliExcite, SinglePendulum) {
  const auto dir = fresh_dir("excite");
  const std::string csv = (dir / "traj.csv").string();
  const CliRun r = furuta("excite '" + example("furuta_single") + "'" + kArgs + " -o '" + csv + "'");
  ASSERT_EQ(r.exit_code, 0) << r.err << r.out;
  EXPECT_NE(r.out.find("Condition number: initial guess "), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("Limits' use"), std::string::npos) << r.out;
  const auto files = snapshot(dir);
  ASSERT_EQ(files.size(), 2u);
  const Csv log = parse_csv(files.at(csv));
  const std::vector<std::string> header{"t", "theta1", "theta1_dot", "theta2", "theta2_dot", "theta1_hat",
                                        "theta1_dot_hat", "theta2_hat", "theta2_dot_hat", "y_theta1", "y_theta2",
                                        "u", "u_applied", "mode", "energy", "potential"};
  EXPECT_EQ(log.header, header);
  ASSERT_EQ(log.rows.size(), 3000u);
  const nlohmann::json j = nlohmann::json::parse(files.at((dir / "traj.json").string()));
  const std::vector<double> a = j["optimised"]["a"], b = j["optimised"]["b"];
  ASSERT_EQ(a.size(), 3u);
  const double period = j["period"], limit = j["limits"]["torque"];
  EXPECT_EQ(period, 1.5);
  EXPECT_EQ(limit, 5.0);  // the spec's tau_max

  // Limits at every row, u from the coefficients, ideal sensors (y = q), from hanging at rest.
  const int t = log.column("t"), u = log.column("u"), ua = log.column("u_applied"), th1 = log.column("theta1"),
            th2 = log.column("theta2"), y1 = log.column("y_theta1"), y2 = log.column("y_theta2");
  const int w1 = log.column("theta1_dot"), w2 = log.column("theta2_dot");
  EXPECT_EQ(log.rows[0][th2], std::stod("3.14159265359"));
  EXPECT_EQ(log.rows[0][th1], 0.0);
  double peak_u = 0, peak_w = 0, peak_arm = 0;
  for (const auto& row : log.rows) {
    double expected = 0;
    for (int k = 0; k < 3; ++k)
      expected += a[k] * std::sin((k + 1) * 2 * M_PI / period * row[t]) + b[k] * std::cos((k + 1) * 2 * M_PI / period * row[t]);
    EXPECT_NEAR(row[u], expected, 1e-10 * std::max(1.0, std::abs(expected)));
    EXPECT_EQ(row[ua], row[u]);
    EXPECT_EQ(row[y1], row[th1]);
    EXPECT_EQ(row[y2], row[th2]);
    peak_u = std::max(peak_u, std::abs(row[u]));
    peak_w = std::max({peak_w, std::abs(row[w1]), std::abs(row[w2])});
    peak_arm = std::max(peak_arm, std::abs(row[th1]));
  }
  EXPECT_LE(peak_u, 5.0);
  EXPECT_LE(peak_w, 20.0);
  EXPECT_LE(peak_arm, M_PI);
  EXPECT_GT(peak_u, 0.1);  // it does use the motor (the arm's travel is what binds)
  EXPECT_LT(j["optimised"]["condition_number"].get<double>(), j["initial"]["condition_number"].get<double>());
  EXPECT_NEAR(j["optimised"]["peak_abs_u"].get<double>(), peak_u, 1e-9);

  // The full regressor Y (all 26 columns) stacked over the log: numerical rank 14.
  const ModelSpec spec = load_spec(example("furuta_single"));
  const Regressor reg = derive_regressor(spec);
  const RegressorEvaluator E(reg);
  const ProgramModel model = make_program_model(spec);
  const double v1 = spec.evaluate(spec.rows[0].smoothing), v2 = spec.evaluate(spec.rows[2].smoothing);
  Eigen::MatrixXd Y(2 * 300, reg.p);
  for (int k = 0; k < 300; ++k) {
    const auto& row = log.rows[10 * k];
    double x[4] = {row[th1], row[w1], row[th2], row[w2]}, uu = row[ua], xdot[4];
    model.dynamics(x, &uu, xdot);
    Y.middleRows(2 * k, 2) = E.evaluate(Eigen::Vector2d(x[0], x[2]), Eigen::Vector2d(x[1], x[3]),
                                        Eigen::Vector2d(xdot[1], xdot[3]),
                                        Eigen::Vector2d(std::tanh(x[1] / v1), std::tanh(x[3] / v2)));
  }
  for (Eigen::Index c = 0; c < Y.cols(); ++c)
    if (Y.col(c).norm() > 0) Y.col(c).normalize();
  Eigen::ColPivHouseholderQR<Eigen::MatrixXd> qr(Y);
  qr.setThreshold(1e-9);
  EXPECT_EQ(qr.rank(), 14);

  // The same seed: the same bytes.
  const auto again = fresh_dir("excite_again");
  ASSERT_EQ(furuta("excite '" + example("furuta_single") + "'" + kArgs + " -o '" + (again / "traj.csv").string() + "'")
                .exit_code,
            0);
  EXPECT_EQ(slurp(again / "traj.csv"), files.at(csv));
  EXPECT_EQ(slurp(again / "traj.json"), files.at((dir / "traj.json").string()));
  std::filesystem::remove_all(dir);
  std::filesystem::remove_all(again);
}

TEST(CliExcite, BadInput) {
  const auto dir = fresh_dir("excite_bad");
  const std::string spec = "'" + example("furuta_single") + "'", out = " -o '" + (dir / "traj.csv").string() + "'";
  for (const std::string& args :
       {spec + " --duration 0", spec + " --duration -2", spec, spec + " --duration 3 --harmonics 0",
        spec + " --duration 3 --period 0", spec + " --duration 3 --harmonics 5 --period 0.01",
        spec + " --duration 3 --torque-limit -1", spec + " --duration 3 --max-speed 0",
        spec + " --duration 3 --arm-travel nan", spec + " --duration 3 --evaluations 0",
        spec + " --duration abc", std::string("'/nonexistent/spec.yaml' --duration 3"),
        spec + " --duration 3 --set nosuch=1"}) {
    const CliRun r = furuta("excite " + args + out);
    EXPECT_EQ(r.exit_code, 2) << args << "\n" << r.err;
    EXPECT_FALSE(r.err.empty()) << args;
    EXPECT_TRUE(snapshot(dir).empty()) << args;
  }
  const CliRun nyquist = furuta("excite " + spec + " --duration 3 --harmonics 5 --period 0.01" + out);
  EXPECT_NE(nyquist.err.find("Nyquist"), std::string::npos) << nyquist.err;
  const CliRun json_out = furuta("excite " + spec + " --duration 1 -o '" + (dir / "traj.json").string() + "'");
  EXPECT_EQ(json_out.exit_code, 2);
  EXPECT_TRUE(snapshot(dir).empty());
  const CliRun help = furuta("excite --help");
  EXPECT_EQ(help.exit_code, 0);
  EXPECT_NE(help.out.find("--harmonics"), std::string::npos);
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace furuta::test
