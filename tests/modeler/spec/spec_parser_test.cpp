// Parsing the shipped examples and the features of the format: values, rows, derived
// parameters, overrides, exact numbers, defaults, the numeric chain.
#include "furuta/modeler/spec.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace furuta {
namespace {

const std::string kExamples = std::string(FURUTA_SOURCE_DIR) + "/examples/";
const double kPi = std::acos(-1.0);

// 1-based number of the first line of `text` that starts with `start`.
int line_of(const std::string& text, const std::string& start) {
  int line = 1;
  for (std::size_t pos = 0; pos < text.size(); pos = text.find('\n', pos) + 1, ++line) {
    if (text.compare(pos, start.size(), start) == 0) return line;
    if (text.find('\n', pos) == std::string::npos) break;
  }
  return -1;
}

GiNaC::numeric exact_value(const ModelSpec& spec, const std::string& name) {
  const Parameter* p = spec.find_parameter(name);
  EXPECT_NE(p, nullptr) << name;
  if (p == nullptr) return 0;
  const GiNaC::ex v = spec.parameter_values().at(p->symbol);
  EXPECT_TRUE(GiNaC::is_a<GiNaC::numeric>(v)) << name << " = " << v;
  return GiNaC::ex_to<GiNaC::numeric>(v);
}

double value_of(const ModelSpec& spec, const std::string& name) {
  return spec.evaluate(spec.find_parameter(name)->value);
}

TEST(SpecParser, SinglePendulumExample) {
  const ModelSpec s = load_spec(kExamples + "furuta_single.yaml");
  EXPECT_EQ(s.name, "furuta_single");
  EXPECT_EQ(s.description, "Single rotary inverted pendulum (thesis parameters)");
  EXPECT_EQ(s.convention, DhConvention::kStandard);
  EXPECT_EQ(s.source_path, kExamples + "furuta_single.yaml");
  EXPECT_NE(s.source_text.find("name: furuta_single"), std::string::npos);
  EXPECT_TRUE(s.overrides.empty());

  // Parameters, in file order, with units and descriptions.
  const std::vector<std::string> names = {"g",  "tau_max", "m1", "m2", "a0", "d0", "a1",
                                          "l1", "b1", "b2", "I1", "I2"};
  ASSERT_EQ(s.parameters.size(), names.size());
  for (std::size_t i = 0; i < names.size(); ++i) EXPECT_EQ(s.parameters[i].name, names[i]);
  EXPECT_EQ(s.find_parameter("g")->unit, "m/s^2");
  EXPECT_EQ(s.find_parameter("b1")->unit, "N*m*s/rad");
  EXPECT_EQ(s.find_parameter("m1")->description, "arm mass");
  EXPECT_EQ(s.find_parameter("nope"), nullptr);

  // Derived flags and values: I1 = m1 (2 a0)^2 / 12, exactly.
  EXPECT_FALSE(s.find_parameter("m1")->derived);
  EXPECT_TRUE(s.find_parameter("I1")->derived);
  EXPECT_TRUE(s.find_parameter("I2")->derived);
  EXPECT_EQ(s.find_parameter("I1")->value.text, "m1*(2*a0)^2/12");
  EXPECT_DOUBLE_EQ(value_of(s, "I1"), 0.5 * 0.36 / 12);
  EXPECT_DOUBLE_EQ(value_of(s, "I2"), 0.1 * 0.36 / 12);
  EXPECT_EQ(exact_value(s, "I1"), GiNaC::numeric(3, 200));
  EXPECT_EQ(exact_value(s, "b2"), GiNaC::numeric(1, 1000000));
  EXPECT_EQ(exact_value(s, "g"), GiNaC::numeric(981, 100));
  EXPECT_TRUE(s.gravity.value.is_equal(s.find_parameter("g")->symbol));
  EXPECT_DOUBLE_EQ(s.evaluate(s.gravity), 9.81);

  // Rows and joints.
  ASSERT_EQ(s.rows.size(), 3u);
  EXPECT_EQ(s.joint_rows(), (std::vector<int>{0, 2}));
  EXPECT_EQ(s.actuated_joints(), (std::vector<int>{0}));
  const DhRow& arm = s.rows[0];
  const DhRow& pivot = s.rows[1];
  const DhRow& pendulum = s.rows[2];
  EXPECT_EQ(arm.name, "theta1");
  EXPECT_EQ(arm.type, JointType::kRevolute);
  EXPECT_TRUE(arm.actuated);
  EXPECT_EQ(pivot.name, "pivot");
  EXPECT_EQ(pivot.type, JointType::kFixed);
  EXPECT_FALSE(pendulum.actuated);
  EXPECT_TRUE(arm.a.value.is_equal(s.find_parameter("a0")->symbol));
  EXPECT_TRUE(arm.alpha.value.is_equal(-GiNaC::Pi / 2));  // -90deg, exactly
  EXPECT_TRUE(pivot.theta.value.is_equal(-GiNaC::Pi / 2));
  EXPECT_TRUE(pendulum.alpha.value.is_zero());
  EXPECT_EQ(pendulum.alpha.text, "");  // defaulted
  EXPECT_EQ(pendulum.alpha.where.line, 0);
  EXPECT_EQ(arm.alpha.text, "-90deg");
  EXPECT_EQ(arm.alpha.where.line, line_of(s.source_text, "    alpha: -90deg"));
  EXPECT_EQ(arm.alpha.where.column, 12);
  EXPECT_EQ(arm.alpha.key, "dh[0].alpha");
  EXPECT_DOUBLE_EQ(s.evaluate(pendulum.friction), 1e-6);

  // Bodies: centre of mass and inertia in the row's frame.
  ASSERT_TRUE(arm.body.has_value());
  EXPECT_FALSE(pivot.body.has_value());
  ASSERT_TRUE(pendulum.body.has_value());
  EXPECT_DOUBLE_EQ(s.evaluate(arm.body->mass), 0.5);
  EXPECT_DOUBLE_EQ(s.evaluate(arm.body->com[0]), -0.3);
  EXPECT_DOUBLE_EQ(s.evaluate(pendulum.body->com[0]), 0.3 - 0.6);
  EXPECT_EQ(pendulum.body->com[0].text, "l1 - a1");
  EXPECT_TRUE(arm.body->inertia[1][1].value.is_equal(s.find_parameter("I1")->symbol));
  EXPECT_TRUE(arm.body->inertia[0][0].value.is_zero());
  EXPECT_TRUE(arm.body->inertia[0][1].value.is_zero());
  EXPECT_EQ(arm.body->inertia[2][2].key, "dh[0].link.inertia.zz");

  // Sensors and actuator.
  ASSERT_EQ(s.sensors.size(), 2u);
  EXPECT_EQ(s.sensors[1].joint, "theta2");
  EXPECT_EQ(s.sensors[1].row, 2);
  EXPECT_EQ(s.sensors[1].counts_per_rev, 512);
  ASSERT_TRUE(s.actuator.has_value());
  EXPECT_EQ(s.actuator->joint, "theta1");
  EXPECT_EQ(s.actuator->row, 0);
  EXPECT_DOUBLE_EQ(s.evaluate(s.actuator->torque_limit), 5.0);
  ASSERT_TRUE(s.actuator->motor.has_value());
  EXPECT_TRUE(s.actuator->motor->kt.value.is_equal(GiNaC::numeric(3757, 100000)));
  EXPECT_DOUBLE_EQ(s.evaluate(s.actuator->motor->kv), 254.0);
  EXPECT_DOUBLE_EQ(s.evaluate(s.actuator->motor->no_load_current), 3.4);
}

TEST(SpecParser, DoubleAndTripleExamples) {
  const ModelSpec d = load_spec(kExamples + "furuta_double.yaml");
  EXPECT_EQ(d.name, "furuta_double");
  ASSERT_EQ(d.rows.size(), 4u);
  EXPECT_EQ(d.joint_rows(), (std::vector<int>{0, 2, 3}));
  EXPECT_EQ(d.rows[3].name, "theta3");
  EXPECT_DOUBLE_EQ(value_of(d, "m2"), 0.2);
  EXPECT_DOUBLE_EQ(value_of(d, "m3"), 0.1);
  EXPECT_DOUBLE_EQ(value_of(d, "b3"), 0.1);
  EXPECT_DOUBLE_EQ(value_of(d, "I3"), 0.1 * 0.36 / 12);
  EXPECT_DOUBLE_EQ(d.evaluate(d.rows[3].body->com[0]), -0.3);
  ASSERT_EQ(d.sensors.size(), 3u);
  for (const Sensor& sensor : d.sensors) EXPECT_EQ(sensor.counts_per_rev, 1024);

  const ModelSpec t = load_spec(kExamples + "furuta_triple.yaml");
  EXPECT_EQ(t.name, "furuta_triple");
  EXPECT_EQ(t.joint_rows(), (std::vector<int>{0, 2, 3, 4}));
  EXPECT_EQ(t.rows[4].name, "theta4");
  EXPECT_DOUBLE_EQ(value_of(t, "m4"), 0.05);
  EXPECT_DOUBLE_EQ(value_of(t, "I4"), 0.05 * 0.36 / 12);
  EXPECT_EQ(t.sensors.size(), 4u);
  EXPECT_EQ(t.actuated_joints(), (std::vector<int>{0}));
}

TEST(SpecParser, RigExamplesDeriveTheirValuesFromTheSources) {
  // The Quanser rig's derived parameters, recomputed here from the vendor's numbers
  // (examples/furuta_double_rig.yaml's comments): inches, oz*in, the SRV02's gears.
  const double in = 0.0254;
  const ModelSpec d = load_spec(kExamples + "furuta_double_rig.yaml");
  EXPECT_EQ(d.name, "furuta_double_rig");
  EXPECT_EQ(d.joint_rows(), (std::vector<int>{0, 2, 3}));
  const double mp1 = 0.097, mh = 0.141, a1 = 7.875 * in, lp1 = 6.4375 * in;
  const double c = (mp1 * lp1 + mh * a1) / (mp1 + mh);
  EXPECT_NEAR(value_of(d, "m2"), 0.238, 1e-15);
  EXPECT_NEAR(value_of(d, "l1"), c, 1e-15);
  EXPECT_NEAR(value_of(d, "I2"), mp1 * a1 * a1 / 12 + mp1 * (lp1 - c) * (lp1 - c) + mh * (a1 - c) * (a1 - c), 1e-15);
  EXPECT_NEAR(value_of(d, "a2"), 0.33655, 1e-15);
  const double Jm = 3.9e-7 + 7e-8;
  const double Jg = 0.005 * std::pow(0.25 * in, 2) / 2 + 2 * 0.030 * std::pow(0.75 * in, 2) / 2 +
                    0.083 * std::pow(1.25 * in, 2) / 2;  // 24-, 72- and 120-tooth gears: 0.5, 1.5, 2.5 in
  EXPECT_NEAR(value_of(d, "Jeq"), 70.0 * 70.0 * 0.9 * Jm + Jg, 1e-15);
  EXPECT_NEAR(value_of(d, "Jeq"), 2.0814e-3, 1e-7);
  EXPECT_NEAR(value_of(d, "tau_max"), 1.2845, 1e-4);
  // kv = 60/(2 pi Ke) with Ke = Kg km and km = 0.804 mV/rpm: kv = 1000/(70 * 0.804) rpm/V.
  EXPECT_NEAR(d.evaluate(d.actuator->motor->kv), 1000 / (70 * 0.804), 1e-12);
  EXPECT_DOUBLE_EQ(d.evaluate(d.rows[0].body->inertia[1][1]), value_of(d, "I1") + value_of(d, "Jeq"));
  for (const Sensor& sensor : d.sensors) EXPECT_EQ(sensor.counts_per_rev, 4096);

  const ModelSpec t = load_spec(kExamples + "furuta_triple_rig.yaml");
  EXPECT_EQ(t.joint_rows(), (std::vector<int>{0, 2, 3, 4}));
  // The second link repeats the first; the third is the double's top rod.
  EXPECT_DOUBLE_EQ(t.evaluate(t.rows[3].body->mass), value_of(d, "m2"));
  EXPECT_DOUBLE_EQ(t.evaluate(t.rows[4].body->mass), 0.127);
  EXPECT_EQ(t.sensors.size(), 4u);
}

TEST(SpecParser, OverridesReplaceValuesAndAreRecorded) {
  const ModelSpec s = load_spec(kExamples + "furuta_single.yaml",
                                {parse_override("m2=0.2"), parse_override(" a1 = 2*l1 ")});
  EXPECT_EQ(s.overrides, (std::vector<std::string>{"m2=0.2", "a1=2*l1"}));
  EXPECT_EQ(exact_value(s, "m2"), GiNaC::numeric(1, 5));
  EXPECT_FALSE(s.find_parameter("m2")->derived);
  EXPECT_TRUE(s.find_parameter("a1")->derived);  // now refers to l1
  EXPECT_EQ(s.find_parameter("a1")->value.where.file, "--set");
  EXPECT_DOUBLE_EQ(value_of(s, "I2"), 0.2 * 0.36 / 12);  // derived ones follow

  // Overriding a derived parameter with a number makes it independent.
  const ModelSpec t = load_spec(kExamples + "furuta_single.yaml", {parse_override("I2=0.004")});
  EXPECT_FALSE(t.find_parameter("I2")->derived);
  EXPECT_EQ(exact_value(t, "I2"), GiNaC::numeric(1, 250));

  const Override o = parse_override("b2 = 1e-5");
  EXPECT_EQ(o.name, "b2");
  EXPECT_EQ(o.value, "1e-5");
}

TEST(SpecParser, DefaultsForwardReferencesInertiaMatrixAndModifiedDh) {
  const ModelSpec s = parse_spec(R"(name: small
convention: modified
gravity: 2*half_g
parameters:
  half_g: g/2
  g: 9.81
  m: {value: 1}
dh:
  - name: q1
    actuated: True
    theta: 10deg
    link:
      mass: m
      inertia: [[2, 0.5, 0], [0.5, 2, 0], [0, 0, 3]]
)",
                                 "small.yaml");
  EXPECT_EQ(s.convention, DhConvention::kModified);
  EXPECT_TRUE(s.find_parameter("half_g")->derived);
  EXPECT_DOUBLE_EQ(s.evaluate(s.gravity), 9.81);
  ASSERT_EQ(s.rows.size(), 1u);
  const DhRow& r = s.rows[0];
  EXPECT_TRUE(r.actuated);
  EXPECT_TRUE(r.theta.value.is_equal(GiNaC::Pi / 18));
  EXPECT_TRUE(r.a.value.is_zero());
  EXPECT_TRUE(r.friction.value.is_zero());
  // Without a friction mapping: no Coulomb friction, no offset, the default smoothing.
  EXPECT_TRUE(r.coulomb.value.is_zero());
  EXPECT_TRUE(r.offset.value.is_zero());
  EXPECT_TRUE(r.smoothing.value.is_equal(GiNaC::numeric(1, 100)));
  EXPECT_EQ(r.coulomb.key, "dh[0].friction.coulomb");
  EXPECT_TRUE(r.body->com[2].value.is_zero());
  EXPECT_TRUE(r.body->inertia[0][1].value.is_equal(GiNaC::numeric(1, 2)));
  EXPECT_EQ(r.body->inertia[0][1].key, "dh[0].link.inertia[0][1]");
  EXPECT_TRUE(r.body->inertia[2][2].value.is_equal(3));
  EXPECT_EQ(r.body->inertia_where.line, 14);
  EXPECT_TRUE(s.sensors.empty());
  EXPECT_FALSE(s.actuator.has_value());  // one actuated joint, no limit given
}

TEST(SpecParser, ErrorFormatAndUnreadableFile) {
  const SpecError e(SourceLocation{"f.yaml", 3, 7}, "dh[0].a", "an expression", "nothing");
  EXPECT_STREQ(e.what(), "f.yaml:3:7: error: dh[0].a: expected an expression, found nothing");
  EXPECT_EQ(e.where().line, 3);
  EXPECT_EQ(e.key(), "dh[0].a");
  const SpecError set(SourceLocation{"--set", 0, 4}, "parameters.m9", "a parameter", "'m9'");
  EXPECT_STREQ(set.what(), "--set: error: parameters.m9: expected a parameter, found 'm9'");
  EXPECT_THROW(load_spec(kExamples + "does_not_exist.yaml"), std::runtime_error);
  try {
    load_spec(kExamples + "does_not_exist.yaml");
  } catch (const SpecError&) {
    ADD_FAILURE() << "an unreadable file is not a spec error";
  } catch (const std::runtime_error& error) {
    EXPECT_NE(std::string(error.what()).find("does_not_exist.yaml"), std::string::npos);
  }
}

}  // namespace
}  // namespace furuta
