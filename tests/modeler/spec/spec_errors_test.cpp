// Every class of spec error: the exact line and column, the key, and the gist of what was
// expected and found. Each case edits one or two lines of a small valid spec.
#include "furuta/modeler/spec.hpp"

#include <gtest/gtest.h>

#include <map>

namespace furuta {
namespace {

// A valid single pendulum; comments give the line numbers the tests refer to.
const std::vector<std::string> kBase = {
    "name: test",                                                              // 1
    "gravity: g",                                                              // 2
    "parameters:",                                                             // 3
    "  g: 9.81",                                                               // 4
    "  m1: {value: 0.5, unit: kg}",                                            // 5
    "  m2: 0.1",                                                               // 6
    "  a0: 0.3",                                                               // 7
    "  a1: 0.6",                                                               // 8
    "  I2: \"m2*a1^2/12\"",                                                    // 9
    "dh:",                                                                     // 10
    "  - name: theta1",                                                        // 11
    "    actuated: true",                                                      // 12
    "    a: a0",                                                               // 13
    "    alpha: -90deg",                                                       // 14
    "    link: {mass: m1, com: [-a0, 0, 0], inertia: {yy: 0.015, zz: 0.015}}", // 15
    "  - name: pivot",                                                         // 16
    "    type: fixed",                                                         // 17
    "    alpha: -90deg",                                                       // 18
    "    theta: -90deg",                                                       // 19
    "  - name: theta2",                                                        // 20
    "    a: a1",                                                               // 21
    "    friction: 1e-6",                                                      // 22
    "    link:",                                                               // 23
    "      mass: m2",                                                          // 24
    "      com: [-0.3, 0, 0]",                                                 // 25
    "      inertia: {yy: I2, zz: I2}",                                         // 26
    "sensors:",                                                                // 27
    "  - {joint: theta1, counts_per_rev: 512}",                                // 28
    "  - {joint: theta2}",                                                     // 29
    "actuator:",                                                               // 30
    "  joint: theta1",                                                         // 31
    "  torque_limit: 5",                                                       // 32
    "  motor: {kt: 0.03757, resistance: 0.064, kv: 254, supply_voltage: 24}",  // 33
};

/// The base spec with some lines replaced (1-based; "" comments a line out, keeping the
/// numbering) and lines appended after line 33.
std::string spec(const std::map<int, std::string>& replace = {},
                 const std::vector<std::string>& append = {}) {
  std::string text;
  for (std::size_t i = 0; i < kBase.size(); ++i) {
    auto it = replace.find(static_cast<int>(i) + 1);
    const std::string line = it == replace.end() ? kBase[i] : it->second.empty() ? "#" : it->second;
    text += line + "\n";
  }
  for (const std::string& line : append) text += line + "\n";
  return text;
}

/// Lines from..to commented out.
std::map<int, std::string> without(int from, int to, std::map<int, std::string> more = {}) {
  for (int line = from; line <= to; ++line) more[line] = "";
  return more;
}

SpecError error_of(const std::string& text, const std::vector<Override>& overrides = {}) {
  try {
    parse_spec(text, "test.yaml", overrides);
  } catch (const SpecError& e) {
    return e;
  }
  ADD_FAILURE() << "no error for:\n" << text;
  return SpecError(SourceLocation{}, "", "", "");
}

bool contains(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

// Checks location, key and (substrings of) expected and found.
#define EXPECT_SPEC_ERROR(error, line_, column_, key_, expected_part, found_part)              \
  do {                                                                                        \
    const SpecError& e_ = (error);                                                            \
    EXPECT_EQ(e_.where().line, line_) << e_.what();                                           \
    EXPECT_EQ(e_.where().column, column_) << e_.what();                                       \
    EXPECT_EQ(e_.key(), key_) << e_.what();                                                   \
    EXPECT_TRUE(contains(e_.expected(), expected_part)) << e_.what();                         \
    EXPECT_TRUE(contains(e_.found(), found_part)) << e_.what();                               \
  } while (false)

TEST(SpecErrors, BaseSpecIsValid) { EXPECT_NO_THROW(parse_spec(spec(), "test.yaml")); }

TEST(SpecErrors, YamlSyntax) {
  const SpecError e = error_of(spec({{15, "    link: {mass: m1, com: [-a0, 0, 0]"}}));
  EXPECT_EQ(e.where().file, "test.yaml");
  EXPECT_EQ(e.key(), "yaml");
  EXPECT_EQ(e.where().line, 16);  // the unterminated flow mapping is noticed on the next line
  EXPECT_EQ(e.where().column, 3);
  EXPECT_TRUE(contains(e.found(), "syntax error")) << e.what();
  const SpecError indent = error_of(spec({{7, "   a0: 0.3"}}));
  EXPECT_EQ(indent.key(), "yaml");
  EXPECT_EQ(indent.where().line, 7) << indent.what();
}

TEST(SpecErrors, EmptyOrNonMappingDocument) {
  EXPECT_SPEC_ERROR(error_of(""), 1, 1, "", "a spec", "an empty document");
  EXPECT_SPEC_ERROR(error_of("- a\n- b\n"), 1, 1, "", "the spec", "a list");
}

TEST(SpecErrors, UnknownKeysAtEveryLevel) {
  EXPECT_SPEC_ERROR(error_of(spec({{2, "gravty: g"}})), 2, 1, "gravty",
                    "did you mean 'gravity'?", "unknown key 'gravty'");
  EXPECT_SPEC_ERROR(error_of(spec({{5, "  m1: {value: 0.5, units: kg}"}})), 5, 20,
                    "parameters.m1.units", "did you mean 'unit'?", "unknown key 'units'");
  EXPECT_SPEC_ERROR(error_of(spec({{22, "    frction: 1e-6"}})), 22, 5, "dh[2].frction",
                    "did you mean 'friction'?", "unknown key 'frction'");
  EXPECT_SPEC_ERROR(error_of(spec({{24, "      mas: m2"}})), 24, 7, "dh[2].link.mas",
                    "did you mean 'mass'?", "unknown key 'mas'");
  EXPECT_SPEC_ERROR(error_of(spec({{26, "      inertia: {yy: I2, zz: I2, xz: 0, zx: 0}"}})), 26,
                    40, "dh[2].link.inertia.zx", "one of xx, yy, zz, xy, xz, yz", "'zx'");
  EXPECT_SPEC_ERROR(error_of(spec({{29, "  - {joint: theta2, count_per_rev: 5}"}})), 29, 21,
                    "sensors[1].count_per_rev", "did you mean 'counts_per_rev'?",
                    "unknown key 'count_per_rev'");
  EXPECT_SPEC_ERROR(error_of(spec({{32, "  torque_lmit: 5"}})), 32, 3, "actuator.torque_lmit",
                    "did you mean 'torque_limit'?", "unknown key");
  EXPECT_SPEC_ERROR(
      error_of(spec({{33, "  motor: {kt: 0.03757, resistance: 0.064, kv: 254, supply_volt: 24}"}})),
      33, 52, "actuator.motor.supply_volt", "supply_voltage", "unknown key 'supply_volt'");
}

TEST(SpecErrors, DuplicateKey) {
  EXPECT_SPEC_ERROR(error_of(spec({{22, "    a: 0.5"}})), 22, 5, "dh[2].a", "each key once",
                    "a second 'a' (first at line 21)");
}

TEST(SpecErrors, MissingRequiredKeys) {
  EXPECT_SPEC_ERROR(error_of(spec({{1, ""}})), 2, 1, "name", "a 'name' key", "none");
  EXPECT_SPEC_ERROR(error_of(spec({{2, ""}})), 1, 1, "gravity", "a 'gravity' key", "none");
  EXPECT_SPEC_ERROR(error_of(spec(without(10, 26))), 1, 1, "dh", "a 'dh' key", "none");
  EXPECT_SPEC_ERROR(error_of(spec({{5, "  m1: {unit: kg}"}})), 5, 3, "parameters.m1.value",
                    "a 'value' key", "none");
  EXPECT_SPEC_ERROR(error_of(spec({{20, "  - type: revolute"}})), 20, 5, "dh[2].name",
                    "a 'name' key", "none");
  EXPECT_SPEC_ERROR(error_of(spec({{24, ""}})), 23, 5, "dh[2].link.mass", "a 'mass' key", "none");
  EXPECT_SPEC_ERROR(error_of(spec({{32, ""}})), 30, 1, "actuator.torque_limit",
                    "a 'torque_limit' key", "none");
  EXPECT_SPEC_ERROR(
      error_of(spec({{33, "  motor: {resistance: 0.064, kv: 254, supply_voltage: 24}"}})), 33, 3,
      "actuator.motor.kt", "a 'kt' key", "none");
  EXPECT_SPEC_ERROR(error_of(spec({{29, "  - {counts_per_rev: 5}"}})), 29, 5, "sensors[1].joint",
                    "a 'joint' key", "none");
}

TEST(SpecErrors, WrongTypes) {
  EXPECT_SPEC_ERROR(error_of(spec(without(11, 26, {{10, "dh: {name: theta1}"}}))), 10, 5, "dh",
                    "a list of DH rows", "a mapping");
  EXPECT_SPEC_ERROR(error_of(spec(without(11, 26, {{10, "dh: []"}}))), 10, 5, "dh",
                    "a non-empty list", "an empty list");
  EXPECT_SPEC_ERROR(error_of(spec(without(4, 9, {{3, "parameters: [g, m1]"}}))), 3, 13,
                    "parameters", "the parameters mapping", "a list");
  EXPECT_SPEC_ERROR(error_of(spec({{6, "  m2: [0.1]"}})), 6, 7, "parameters.m2",
                    "an expression or {value", "a list");
  EXPECT_SPEC_ERROR(error_of(spec({{15, "    link: [m1]"}})), 15, 11, "dh[0].link", "a link",
                    "a list");
  EXPECT_SPEC_ERROR(error_of(spec({{25, "      com: 0"}})), 25, 12, "dh[2].link.com",
                    "a list of 3 expressions", "'0'");
  EXPECT_SPEC_ERROR(error_of(spec({{25, "      com: [-0.3, 0]"}})), 25, 12, "dh[2].link.com",
                    "3 coordinates", "2 items");
  EXPECT_SPEC_ERROR(error_of(spec({{26, "      inertia: [[1, 0, 0], [0, 1], [0, 0, 1]]"}})), 26,
                    28, "dh[2].link.inertia[1]", "a row of 3 expressions", "2 items");
  EXPECT_SPEC_ERROR(error_of(spec({{26, "      inertia: 0.003"}})), 26, 16, "dh[2].link.inertia",
                    "a 3x3 list of lists", "'0.003'");
  EXPECT_SPEC_ERROR(error_of(spec({{12, "    actuated: yes"}})), 12, 15, "dh[0].actuated",
                    "true or false", "'yes'");
  EXPECT_SPEC_ERROR(error_of(spec({{1, "name: [a]"}})), 1, 7, "name", "an identifier", "a list");
  EXPECT_SPEC_ERROR(error_of(spec({{13, "    a:"}})), 13, 5, "dh[0].a", "an expression",
                    "nothing");
  EXPECT_SPEC_ERROR(error_of(spec({{17, "    type: fix"}})), 17, 11, "dh[1].type",
                    "did you mean 'fixed'?", "'fix'");
  EXPECT_SPEC_ERROR(error_of(spec({}, {"convention: standrd"})), 34, 13, "convention",
                    "did you mean 'standard'?", "'standrd'");
}

TEST(SpecErrors, UnparsableExpressions) {
  EXPECT_SPEC_ERROR(error_of(spec({{13, "    a: a0 +* 2"}})), 13, 12, "dh[0].a",
                    "a number, a parameter or '('", "'*'");
  // Quoted scalar: the column counts the opening quote.
  EXPECT_SPEC_ERROR(error_of(spec({{21, "    a: \"a1 + (2\""}})), 21, 16, "dh[2].a", "')'",
                    "the end of the expression");
  EXPECT_SPEC_ERROR(error_of(spec({{7, "  a0: 0.3)"}})), 7, 10, "parameters.a0",
                    "the end of the expression", "')'");
}

// Names that become C++ in generated code: the model's namespace and the parameters' fields.
TEST(SpecErrors, NamesThatCannotBeCppInGeneratedCode) {
  EXPECT_SPEC_ERROR(error_of(spec({{1, "name: int"}})), 1, 7, "name",
                    "namespace of generated code", "'int', a C++ keyword");
  EXPECT_SPEC_ERROR(error_of(spec({{1, "name: Scalar"}})), 1, 7, "name",
                    "namespace of generated code", "a name the generated code declares");
  EXPECT_SPEC_ERROR(error_of(spec({{8, "  double: 0.6"}, {21, "    a: double"}})), 8, 3,
                    "parameters.double", "C++ field", "'double', a C++ keyword");
  EXPECT_SPEC_ERROR(error_of(spec({{8, "  M_PI: 0.6"}, {21, "    a: M_PI"}})), 8, 3,
                    "parameters.M_PI", "C++ field", "a macro of <cmath>");
  EXPECT_SPEC_ERROR(error_of(spec({{8, "  Scalar: 0.6"}, {21, "    a: Scalar"}})), 8, 3,
                    "parameters.Scalar", "C++ field", "a name the generated code declares");
  EXPECT_SPEC_ERROR(error_of(spec({{8, "  a__1: 0.6"}, {21, "    a: a__1"}})), 8, 3,
                    "parameters.a__1", "C++ field", "reserved for the C++ implementation");
}

TEST(SpecErrors, UnknownSymbol) {
  const SpecError e = error_of(spec({{21, "    a: m3 * 2"}}));
  EXPECT_SPEC_ERROR(e, 21, 8, "dh[2].a", "a parameter (g, m1, m2, a0, a1, I2)",
                    "unknown symbol 'm3'");
  EXPECT_TRUE(contains(e.expected(), "did you mean 'm1'?")) << e.what();
  // Inside a quoted item of a flow list.
  EXPECT_SPEC_ERROR(error_of(spec({{25, "      com: [\"a1 - l9\", 0, 0]"}})), 25, 19,
                    "dh[2].link.com[0]", "a parameter", "unknown symbol 'l9'");
}

TEST(SpecErrors, UnknownUnit) {
  const SpecError e = error_of(spec({{14, "    alpha: -90dgr"}}));
  EXPECT_STREQ(e.what(),
               "test.yaml:14:15: error: dh[0].alpha: expected an angle unit (deg or rad), found 'dgr'");
  EXPECT_SPEC_ERROR(error_of(spec({{24, "      mass: 3kg"}})), 24, 14, "dh[2].link.mass",
                    "an angle unit (deg or rad)", "'kg'");
  EXPECT_SPEC_ERROR(error_of(spec({{19, "    theta: 90grad"}})), 19, 14, "dh[1].theta",
                    "an angle unit (deg or rad)", "'grad'");
}

TEST(SpecErrors, UndefinedAndComplexValues) {
  EXPECT_SPEC_ERROR(error_of(spec({{21, "    a: a1/(a0 - 0.3)"}})), 21, 8, "dh[2].a",
                    "a defined value", "undefined");
  EXPECT_SPEC_ERROR(error_of(spec({{21, "    a: sqrt(-a1)"}})), 21, 8, "dh[2].a", "a real value",
                    "'sqrt(-a1)'");
}

TEST(SpecErrors, NegativeMass) {
  EXPECT_SPEC_ERROR(error_of(spec({{24, "      mass: -m2"}})), 24, 13, "dh[2].link.mass",
                    "a mass >= 0", "'-m2' = -0.1");
  // Numeric checks use the values after --set overrides.
  EXPECT_SPEC_ERROR(error_of(spec(), {Override{"m2", "-0.2"}}), 24, 13, "dh[2].link.mass",
                    "a mass >= 0", "'m2' = -0.2");
}

TEST(SpecErrors, InertiaNotSymmetric) {
  EXPECT_SPEC_ERROR(error_of(spec({{26, "      inertia: [[0, 0, 0], [0, I2, 0.001], [0, 0, I2]]"}})),
                    26, 36, "dh[2].link.inertia", "a symmetric inertia tensor",
                    "[1][2] = 0.001 but [2][1] = 0");
}

TEST(SpecErrors, InertiaNotPositiveSemiDefinite) {
  EXPECT_SPEC_ERROR(error_of(spec({{26, "      inertia: {xx: 0, yy: I2, zz: I2, yz: 0.01}"}})), 26,
                    16, "dh[2].link.inertia", "positive semi-definite", "-0.007");
}

TEST(SpecErrors, InertiaTriangleInequality) {
  EXPECT_SPEC_ERROR(error_of(spec({{26, "      inertia: {xx: 0.001, yy: 0.001, zz: 0.003}"}})), 26,
                    16, "dh[2].link.inertia", "triangle inequality", "0.001 + 0.001 < 0.003");
  // The shortfall is stated, however small next to the moments.
  EXPECT_SPEC_ERROR(error_of(spec({{26, "      inertia: {xx: 1.0199e-05, yy: 0.0038499, zz: 0.0038601}"}})),
                    26, 16, "dh[2].link.inertia", "triangle inequality", "short by 1e-09");
  // A slender bar, diag(0, I, I), is on the boundary and accepted.
  EXPECT_NO_THROW(parse_spec(spec({{26, "      inertia: {xx: 0, yy: I2, zz: I2}"}}), "t.yaml"));
}

TEST(SpecErrors, NoActuatedJoint) {
  EXPECT_SPEC_ERROR(error_of(spec({{12, "    actuated: false"}})), 10, 1, "dh",
                    "at least one actuated revolute joint", "theta1, theta2");
  EXPECT_SPEC_ERROR(error_of("name: t\ngravity: 1\ndh:\n  - {name: r, type: fixed}\n"), 3, 1, "dh",
                    "at least one revolute row", "only fixed rows");
}

TEST(SpecErrors, NoMovingLink) {
  EXPECT_SPEC_ERROR(error_of(spec(), {Override{"m1", "0"}, Override{"m2", "0"}}), 10, 1, "dh",
                    "a link with positive mass at or after the first revolute row (theta1)",
                    "no moving link");
  // A body before the first joint does not move.
  EXPECT_SPEC_ERROR(
      error_of("name: t\ngravity: 1\ndh:\n  - {name: base, type: fixed, link: {mass: 1}}\n"
               "  - {name: q, actuated: true}\n"),
      3, 1, "dh", "positive mass", "no moving link");
}

TEST(SpecErrors, DuplicateNames) {
  EXPECT_SPEC_ERROR(error_of(spec({{20, "  - name: theta1"}})), 20, 11, "dh[2].name",
                    "a unique row name", "already the name of dh[0] (line 11)");
  EXPECT_SPEC_ERROR(error_of(spec({{8, "  m2: 0.6"}})), 8, 3, "parameters.m2", "each key once",
                    "a second 'm2' (first at line 6)");
  EXPECT_SPEC_ERROR(error_of(spec({{29, "  - {joint: theta1}"}})), 29, 13, "sensors[1].joint",
                    "one sensor per joint", "a second sensor on 'theta1' (first at line 28)");
}

TEST(SpecErrors, BadAndReservedNames) {
  EXPECT_SPEC_ERROR(error_of(spec({{1, "name: 3d-model"}})), 1, 7, "name", "an identifier",
                    "'3d-model'");
  EXPECT_SPEC_ERROR(error_of(spec({{6, "  m-2: 0.1"}})), 6, 3, "parameters.m-2", "an identifier",
                    "'m-2'");
  EXPECT_SPEC_ERROR(error_of(spec({{7, "  pi: 0.3"}})), 7, 3, "parameters.pi", "not reserved",
                    "'pi'");
  EXPECT_SPEC_ERROR(error_of(spec({{7, "  theta1: 0.3"}})), 7, 3, "parameters.theta1",
                    "different from every DH row name", "also the name of dh[0]");
  EXPECT_SPEC_ERROR(error_of(spec({{11, "  - name: sin"}})), 11, 11, "dh[0].name",
                    "not a reserved name", "'sin'");
}

TEST(SpecErrors, FixedRowWithJointKeys) {
  EXPECT_SPEC_ERROR(error_of(spec({{18, "    friction: 0.1"}})), 18, 5, "dh[1].friction",
                    "no 'friction' on a fixed row", "the fixed row 'pivot'");
  EXPECT_SPEC_ERROR(error_of(spec({{18, "    actuated: false"}})), 18, 5, "dh[1].actuated",
                    "no 'actuated' on a fixed row", "'actuated'");
}

TEST(SpecErrors, SensorAndActuatorJoints) {
  const SpecError unknown = error_of(spec({{29, "  - {joint: theta9}"}}));
  EXPECT_SPEC_ERROR(unknown, 29, 13, "sensors[1].joint", "a revolute joint (theta1, theta2)",
                    "unknown joint 'theta9'");
  EXPECT_TRUE(contains(unknown.expected(), "did you mean")) << unknown.what();
  EXPECT_SPEC_ERROR(error_of(spec({{29, "  - {joint: pivot}"}})), 29, 13, "sensors[1].joint",
                    "a revolute joint", "'pivot', a fixed row");
  EXPECT_SPEC_ERROR(error_of(spec({{31, "  joint: theta2"}})), 31, 10, "actuator.joint",
                    "an actuated revolute joint (theta1)", "'theta2', a joint that is not actuated");
  EXPECT_SPEC_ERROR(error_of(spec({{31, "  joint: pivot"}})), 31, 10, "actuator.joint",
                    "an actuated revolute joint", "'pivot', a fixed row");
  EXPECT_SPEC_ERROR(error_of(spec({{31, "  joint: motor"}})), 31, 10, "actuator.joint",
                    "an actuated revolute joint", "unknown joint 'motor'");
}

TEST(SpecErrors, CountsPerRevolution) {
  EXPECT_SPEC_ERROR(error_of(spec({{28, "  - {joint: theta1, counts_per_rev: -512}"}})), 28, 37,
                    "sensors[0].counts_per_rev", "a non-negative integer", "'-512', a negative number");
  EXPECT_SPEC_ERROR(error_of(spec({{28, "  - {joint: theta1, counts_per_rev: 512.5}"}})), 28, 37,
                    "sensors[0].counts_per_rev", "a non-negative integer", "'512.5'");
  EXPECT_SPEC_ERROR(error_of(spec({{28, "  - {joint: theta1, counts_per_rev: many}"}})), 28, 37,
                    "sensors[0].counts_per_rev", "a non-negative integer", "'many'");
}

TEST(SpecErrors, CountsPerRevolutionWithinThirtyTwoBitCounters) {
  // At most 2^30: an encoder is read as a 32-bit counter (docs/firmware.md); 0 is the ideal
  // sensor of the spec format.
  EXPECT_EQ(parse_spec(spec({{28, "  - {joint: theta1, counts_per_rev: 0}"}}), "test.yaml")
                .sensors[0].counts_per_rev, 0);
  EXPECT_SPEC_ERROR(error_of(spec({{28, "  - {joint: theta1, counts_per_rev: 1073741825}"}})), 28, 37,
                    "sensors[0].counts_per_rev", "at most 2^30", "1073741825");
  EXPECT_SPEC_ERROR(error_of(spec({{28, "  - {joint: theta1, counts_per_rev: 4294967296}"}})), 28, 37,
                    "sensors[0].counts_per_rev", "at most 2^30", "4294967296");
  EXPECT_SPEC_ERROR(error_of(spec({{28, "  - {joint: theta1, counts_per_rev: 99999999999999}"}})), 28,
                    37, "sensors[0].counts_per_rev", "at most 2^30", "99999999999999");
  const std::string line = "  - {joint: theta1, counts_per_rev: 1073741824}";
  EXPECT_EQ(parse_spec(spec({{28, line}}), "test.yaml").sensors[0].counts_per_rev, 1L << 30);
  EXPECT_EQ(parse_spec(spec({{28, "  - {joint: theta1, counts_per_rev: 1}"}}), "test.yaml")
                .sensors[0].counts_per_rev, 1);
}

TEST(SpecErrors, NonPositiveTorqueLimitAndMotorData) {
  EXPECT_SPEC_ERROR(error_of(spec({{32, "  torque_limit: 0"}})), 32, 17, "actuator.torque_limit",
                    "a torque limit > 0", "0");
  EXPECT_SPEC_ERROR(error_of(spec({{32, "  torque_limit: -g"}})), 32, 17, "actuator.torque_limit",
                    "a torque limit > 0", "'-g' = -9.81");
  EXPECT_SPEC_ERROR(
      error_of(spec({{33, "  motor: {kt: 0.03757, resistance: 0, kv: 254, supply_voltage: 24}"}})),
      33, 36, "actuator.motor.resistance", "a resistance > 0", "0");
}

TEST(SpecErrors, OtherNegativeValues) {
  EXPECT_SPEC_ERROR(error_of(spec({{22, "    friction: -0.1"}})), 22, 15, "dh[2].friction",
                    "a viscous friction coefficient >= 0", "-0.1");
  EXPECT_SPEC_ERROR(error_of(spec({{2, "gravity: -g"}})), 2, 10, "gravity", "a magnitude >= 0",
                    "'-g' = -9.81");
}

// The friction mapping {viscous, coulomb, smoothing, offset} (docs/spec-format.md, "Friction").
TEST(SpecErrors, FrictionMapping) {
  // Column of a flow-mapping key or value on line 22: "    friction: {" is 15 characters.
  EXPECT_SPEC_ERROR(error_of(spec({{22, "    friction: {viscous: 1e-6, colomb: 0.01}"}})), 22, 31,
                    "dh[2].friction.colomb", "did you mean 'coulomb'?", "unknown key 'colomb'");
  EXPECT_SPEC_ERROR(error_of(spec({{22, "    friction: {viscus: 1e-6}"}})), 22, 16,
                    "dh[2].friction.viscus", "did you mean 'viscous'?", "unknown key 'viscus'");
  EXPECT_SPEC_ERROR(error_of(spec({{22, "    friction: {coulomb: 0.01, smoothng: 0.1}"}})), 22, 31,
                    "dh[2].friction.smoothng", "did you mean 'smoothing'?", "unknown key 'smoothng'");
  EXPECT_SPEC_ERROR(error_of(spec({{22, "    friction: {stiction: 0.1}"}})), 22, 16,
                    "dh[2].friction.stiction", "viscous, coulomb, smoothing, offset",
                    "unknown key 'stiction'");
  EXPECT_SPEC_ERROR(error_of(spec({{22, "    friction: [1e-6, 0.01]"}})), 22, 15, "dh[2].friction",
                    "a viscous coefficient or a mapping {viscous, coulomb, smoothing, offset}",
                    "a list");
  // Values, at the offending expression (block mapping on lines 22–24, link moved down).
  const auto block = [](const std::string& line23) {
    std::map<int, std::string> r = {{22, "    friction:"}, {23, line23},
                                    {24, "    link: {mass: m2, com: [-0.3, 0, 0], inertia: {yy: I2, zz: I2}}"},
                                    {25, ""}, {26, ""}};
    return spec(r);
  };
  EXPECT_SPEC_ERROR(error_of(block("      coulomb: -m2/10")), 23, 16, "dh[2].friction.coulomb",
                    "a Coulomb friction torque >= 0", "'-m2/10' = -0.01");
  EXPECT_SPEC_ERROR(error_of(spec({{22, "    friction: {coulomb: 0.01, smoothing: 0}"}})), 22, 42,
                    "dh[2].friction.smoothing", "a smoothing velocity > 0", "0");
  EXPECT_SPEC_ERROR(error_of(spec({{22, "    friction: {coulomb: 0.01, smoothing: -a0}"}})), 22,
                    42, "dh[2].friction.smoothing", "a smoothing velocity > 0", "'-a0' = -0.3");
  EXPECT_SPEC_ERROR(error_of(spec({{22, "    friction: {viscous: -0.1, offset: 0.2}"}})), 22, 25,
                    "dh[2].friction.viscous", "a viscous friction coefficient >= 0", "-0.1");
  EXPECT_SPEC_ERROR(error_of(spec({{22, "    friction: {offset: 1/0}"}})), 22, 25,
                    "dh[2].friction.offset", "a defined value", "division by zero");
  // An override that makes the Coulomb torque negative is named in the message.
  EXPECT_SPEC_ERROR(error_of(spec({{22, "    friction: {coulomb: m2}"}}), {{"m2", "-1"}}), 22, 25,
                    "dh[2].friction.coulomb", "a Coulomb friction torque >= 0",
                    "'m2' = -1 (with --set m2=-1)");
  // The mapping on a fixed row is an error like any friction there.
  EXPECT_SPEC_ERROR(error_of(spec({{18, "    friction: {coulomb: 0.1}"}})), 18, 5, "dh[1].friction",
                    "no 'friction' on a fixed row", "the fixed row 'pivot'");
}

TEST(SpecErrors, DerivedParameterCycle) {
  EXPECT_SPEC_ERROR(error_of(spec({{8, "  a1: 2*I2"}})), 8, 7, "parameters.a1",
                    "a value that does not depend on itself", "the dependency cycle a1 -> I2 -> a1");
  EXPECT_SPEC_ERROR(error_of(spec({{7, "  a0: a0 + 1"}})), 7, 7, "parameters.a0",
                    "does not depend on itself", "a0 -> a0");
}

TEST(SpecErrors, Overrides) {
  const SpecError unknown = error_of(spec(), {Override{"m9", "1"}});
  EXPECT_SPEC_ERROR(unknown, 0, 1, "parameters.m9", "a parameter of test (g, m1, m2, a0, a1, I2)",
                    "unknown parameter 'm9'");
  EXPECT_EQ(unknown.where().file, "--set");
  EXPECT_TRUE(contains(unknown.expected(), "did you mean 'm1'?")) << unknown.what();
  EXPECT_EQ(std::string(unknown.what()).rfind("--set: error: parameters.m9: expected", 0), 0u)
      << unknown.what();

  // Columns count in the NAME=VALUE text.
  const SpecError syntax = error_of(spec(), {Override{"m2", "0.1 +"}});
  EXPECT_SPEC_ERROR(syntax, 0, 9, "parameters.m2", "a number, a parameter or '('",
                    "the end of the expression");
  EXPECT_EQ(syntax.where().file, "--set");
  EXPECT_SPEC_ERROR(error_of(spec(), {Override{"m2", "2*m9"}}), 0, 6, "parameters.m2",
                    "a parameter", "unknown symbol 'm9'");
  // An override can close a dependency cycle (I2 depends on m2).
  EXPECT_SPEC_ERROR(error_of(spec(), {Override{"m2", "I2"}}), 0, 4, "parameters.m2",
                    "does not depend on itself", "m2 -> I2 -> m2");

  for (const char* text : {"m2", "=3", "m2=", "2m=1", " = "}) {
    try {
      parse_override(text);
      ADD_FAILURE() << "no error for '" << text << "'";
    } catch (const SpecError& e) {
      EXPECT_EQ(e.where().file, "--set");
      EXPECT_EQ(e.where().line, 0);
      EXPECT_TRUE(contains(e.expected(), "NAME=VALUE")) << e.what();
    }
  }
}

}  // namespace
}  // namespace furuta
