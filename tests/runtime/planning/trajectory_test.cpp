// The trajectory type: interpolation (quadratic input, cubic Hermite state) against
// independently computed polynomials, and the JSON/CSV round trips and their errors.
#include "furuta/runtime/planning/trajectory.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

namespace furuta {
namespace {

// x(t) = [t³ − t, 3t² − 1] sampled with exact slopes; u(t) = 1 + 2t − t² at knots and midpoints.
Trajectory cubic(int N, double dt) {
  Trajectory tr;
  tr.dt = dt;
  const auto u = [](double t) { return 1 + 2 * t - t * t; };
  for (int k = 0; k <= N; ++k) {
    const double t = k * dt;
    tr.x.push_back(Eigen::Vector2d(t * t * t - t, 3 * t * t - 1));
    tr.xdot.push_back(Eigen::Vector2d(3 * t * t - 1, 6 * t));
    tr.u.push_back(Eigen::VectorXd::Constant(1, u(t)));
    if (k < N) tr.u_mid.push_back(Eigen::VectorXd::Constant(1, u(t + dt / 2)));
  }
  return tr;
}

TEST(Trajectory, InterpolationReproducesPolynomialsOfTheAssumedDegree) {
  const Trajectory tr = cubic(5, 0.3);
  EXPECT_DOUBLE_EQ(tr.duration(), 1.5);
  for (double t : {0.0, 0.05, 0.31, 0.7, 1.234, 1.5}) {
    EXPECT_NEAR(tr.input_at(t)[0], 1 + 2 * t - t * t, 1e-13) << t;
    EXPECT_NEAR(tr.state_at(t)[0], t * t * t - t, 1e-13) << t;  // cubic: exact
  }
  // Outside [0, T]: clamped.
  EXPECT_NEAR(tr.input_at(-1)[0], 1, 1e-14);
  EXPECT_NEAR(tr.input_at(9)[0], 1 + 3 - 2.25, 1e-13);
  // Without midpoints and slopes: linear.
  Trajectory lin = tr;
  lin.u_mid.clear();
  lin.xdot.clear();
  const double t = 0.45, a = 0.3, b = 0.6;
  const auto u = [](double s) { return 1 + 2 * s - s * s; };
  EXPECT_NEAR(lin.input_at(t)[0], 0.5 * (u(a) + u(b)), 1e-13);
  EXPECT_NEAR(lin.state_at(t)[0], 0.5 * ((a * a * a - a) + (b * b * b - b)), 1e-13);
}

TEST(Trajectory, JsonAndCsvRoundTripExactly) {
  const Trajectory tr = cubic(4, 0.25);
  const TrajectoryNames names{{"q", "q_dot"}, {"tau"}};
  for (const std::string& text : {trajectory_to_json(tr, names), trajectory_to_csv(tr, names)}) {
    TrajectoryNames back_names;
    const Trajectory back = trajectory_from_text(text, &back_names);
    EXPECT_EQ(back_names.states, names.states);
    EXPECT_EQ(back_names.inputs, names.inputs);
    EXPECT_DOUBLE_EQ(back.dt, tr.dt);
    ASSERT_EQ(back.x.size(), tr.x.size());
    ASSERT_EQ(back.u_mid.size(), tr.u_mid.size());
    ASSERT_EQ(back.xdot.size(), tr.xdot.size());
    for (std::size_t k = 0; k < tr.x.size(); ++k) {
      EXPECT_EQ(back.x[k], tr.x[k]);
      EXPECT_EQ(back.u[k], tr.u[k]);
      EXPECT_EQ(back.xdot[k], tr.xdot[k]);
    }
    for (std::size_t k = 0; k < tr.u_mid.size(); ++k) EXPECT_EQ(back.u_mid[k], tr.u_mid[k]);
  }
  EXPECT_EQ(trajectory_to_csv(tr, names).substr(0, 35), "t,q,q_dot,tau,tau_mid,d_q,d_q_dot\n0");
}

TEST(Trajectory, BadFilesAreRejectedWithTheReason) {
  const auto message = [](const std::string& text) {
    try {
      trajectory_from_text(text);
    } catch (const std::invalid_argument& e) {
      return std::string(e.what());
    }
    return std::string("(accepted)");
  };
  EXPECT_NE(message("t,q,q_dot,tau,tau_mid\n0,1,2,3,4\n0.1,1,2\n").find("row 3"), std::string::npos);
  EXPECT_NE(message("t,q,q_dot,tau,tau_mid\n0,1,2,3,4\n0.1,1,2,3,4\n0.3,1,2,3,\n").find("not uniform"),
            std::string::npos);
  EXPECT_NE(message("t,q,q_dot,tau\n0,1,2,3\n").find("cannot tell"), std::string::npos);
  EXPECT_NE(message("{\"dt\": 0.1, \"x\": [[0, 0]]}").find("\"u\""), std::string::npos);
  EXPECT_NE(message("{\"dt\": 0.1, \"x\": [[0, 0], [1]], \"u\": [[0], [0]]}").find("x[1]"), std::string::npos);
  EXPECT_NE(message("{\"dt\": 0.1, \"x\": [[0, 0]], \"u\": [[0], [1]]}").find("inputs"), std::string::npos);
}

}  // namespace
}  // namespace furuta
