// to_dh_table: a spec's DH table and inertial data with numbers, for the runtime's
// rigid-body reference.
#include "furuta/tools/dh_table_from_spec.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "furuta/modeler/n_link_spec.hpp"
#include "furuta/modeler/spec.hpp"

namespace furuta {
namespace {

const std::string kExamples = std::string(FURUTA_SOURCE_DIR) + "/examples/";
constexpr double kPi = 3.14159265358979323846;

TEST(DhTableFromSpec, SingleExampleWithAnOverride) {
  const ModelSpec s = load_spec(kExamples + "furuta_single.yaml", {parse_override("m2=0.25")});
  const DhTable c = to_dh_table(s);
  EXPECT_EQ(c.name, "furuta_single");
  EXPECT_FALSE(c.modified_dh);
  EXPECT_DOUBLE_EQ(c.gravity, 9.81);
  ASSERT_EQ(c.rows.size(), 3u);
  EXPECT_EQ(c.num_joints(), 2);
  EXPECT_EQ(c.num_inputs(), 1);
  EXPECT_EQ(c.rows[0].name, "theta1");
  EXPECT_TRUE(c.rows[0].revolute && c.rows[0].actuated);
  EXPECT_DOUBLE_EQ(c.rows[0].a, 0.3);
  EXPECT_DOUBLE_EQ(c.rows[0].alpha, -kPi / 2);
  EXPECT_DOUBLE_EQ(c.rows[0].theta, 0.0);
  EXPECT_DOUBLE_EQ(c.rows[0].friction, 0.1);
  EXPECT_FALSE(c.rows[1].revolute);
  EXPECT_DOUBLE_EQ(c.rows[1].a, 0.1);
  EXPECT_DOUBLE_EQ(c.rows[1].theta, -kPi / 2);
  EXPECT_FALSE(c.rows[1].has_body);
  const ChainRow& p = c.rows[2];
  ASSERT_TRUE(p.has_body);
  EXPECT_DOUBLE_EQ(p.body.mass, 0.25);
  EXPECT_DOUBLE_EQ(p.body.com[0], -0.3);
  EXPECT_DOUBLE_EQ(p.body.inertia[0], 0.0);
  EXPECT_DOUBLE_EQ(p.body.inertia[4], 0.25 * 0.36 / 12);  // yy, row-major
  EXPECT_DOUBLE_EQ(p.body.inertia[8], 0.25 * 0.36 / 12);  // zz
  EXPECT_DOUBLE_EQ(p.body.inertia[1], 0.0);
  EXPECT_DOUBLE_EQ(p.friction, 1e-6);
}


TEST(DhTableFromSpec, NLinkSpecHasTheSingleExamplesGeometry) {
  const ModelSpec example = load_spec(std::string(FURUTA_SOURCE_DIR) + "/examples/furuta_single.yaml");
  const ModelSpec chain = parse_spec(make_n_link_spec(1), "chain1.yaml");
  const DhTable a = to_dh_table(example);
  const DhTable b = to_dh_table(chain);
  ASSERT_EQ(a.rows.size(), b.rows.size());
  for (std::size_t i = 0; i < a.rows.size(); ++i) {
    EXPECT_EQ(a.rows[i].name, b.rows[i].name);
    EXPECT_EQ(a.rows[i].revolute, b.rows[i].revolute);
    EXPECT_DOUBLE_EQ(a.rows[i].a, b.rows[i].a);
    EXPECT_DOUBLE_EQ(a.rows[i].alpha, b.rows[i].alpha);
    EXPECT_DOUBLE_EQ(a.rows[i].theta, b.rows[i].theta);
    EXPECT_DOUBLE_EQ(a.rows[i].body.com[0], b.rows[i].body.com[0]);
  }
  EXPECT_DOUBLE_EQ(a.rows[0].body.mass, b.rows[0].body.mass);
}


}  // namespace
}  // namespace furuta
