// make_n_link_spec: n-link specs that parse, with the examples' structure.
#include "furuta/modeler/n_link_spec.hpp"
#include "furuta/modeler/spec.hpp"

#include <gtest/gtest.h>

#include <stdexcept>

namespace furuta {
namespace {

TEST(ChainSpec, ParsesWithOneJointPerLinkPlusTheArm) {
  for (int n = 1; n <= 6; ++n) {
    SCOPED_TRACE("n = " + std::to_string(n));
    const std::string text = make_n_link_spec(n);
    const ModelSpec s = parse_spec(text, "chain.yaml");
    EXPECT_EQ(s.name, "furuta_chain" + std::to_string(n));
    EXPECT_EQ(s.joint_rows().size(), static_cast<std::size_t>(n + 1));
    EXPECT_EQ(s.rows.size(), static_cast<std::size_t>(n + 2));  // plus the fixed pivot row
    EXPECT_EQ(s.actuated_joints(), (std::vector<int>{0}));
    EXPECT_EQ(s.sensors.size(), static_cast<std::size_t>(n + 1));
    ASSERT_TRUE(s.actuator.has_value());
    EXPECT_EQ(s.actuator->joint, "theta1");
    EXPECT_EQ(s.rows[1].type, JointType::kFixed);
    for (int k = 1; k <= n; ++k) {
      const DhRow& row = s.rows[static_cast<std::size_t>(k + 1)];
      EXPECT_EQ(row.name, "theta" + std::to_string(k + 1));
      ASSERT_TRUE(row.body.has_value());
      // Slender bar: inertia m a^2 / 12 about the centre of mass, centre at l - a.
      const double m = s.evaluate(row.body->mass);
      const double a = s.evaluate(row.a);
      EXPECT_DOUBLE_EQ(s.evaluate(row.body->inertia[1][1]), m * a * a / 12);
      EXPECT_DOUBLE_EQ(s.evaluate(row.body->inertia[2][2]), m * a * a / 12);
      EXPECT_LT(s.evaluate(row.body->com[0]), 0.0);
      if (k > 1) {
        const double below = s.evaluate(s.rows[static_cast<std::size_t>(k)].body->mass);
        EXPECT_LT(m, below) << "masses decrease towards the tip";
      }
    }
    EXPECT_EQ(make_n_link_spec(n), text) << "deterministic";
  }
}

TEST(ChainSpec, LargestAndInvalidSizes) {
  const ModelSpec s = parse_spec(make_n_link_spec(12), "chain12.yaml");
  EXPECT_EQ(s.joint_rows().size(), 13u);
  EXPECT_NE(make_n_link_spec(12).find("theta13"), std::string::npos);
  EXPECT_THROW(make_n_link_spec(0), std::invalid_argument);
  EXPECT_THROW(make_n_link_spec(13), std::invalid_argument);
}

}  // namespace
}  // namespace furuta
