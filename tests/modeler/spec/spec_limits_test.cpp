// The documented limits of the spec format (docs/spec-format.md, "Limits") and the cost of
// reading a spec: each hostile input is built in memory, must fail with the error naming the
// limit it passes (which shows the limit was met before the costly work), and inputs at the
// limit parse with the right values.
#include "furuta/modeler/expression_parser.hpp"
#include "furuta/modeler/n_link_spec.hpp"
#include "furuta/modeler/spec.hpp"

#include <gtest/gtest.h>
#include <pthread.h>

#include <algorithm>
#include <functional>
#include <random>
#include <string>
#include <vector>

namespace furuta {
namespace {

// Parameters on lines 4, 5, ... (line 3 is `parameters:`), then a valid two-joint table.
std::string spec_with(const std::vector<std::string>& parameter_lines,
                      const std::string& arm_length = "0.3") {
  std::string text = "name: t\ngravity: 9.81\nparameters:\n";
  for (const std::string& line : parameter_lines) text += "  " + line + "\n";
  text +=
      "dh:\n"
      "  - name: theta1\n"
      "    actuated: true\n"
      "    a: " + arm_length + "\n"
      "    alpha: -90deg\n"
      "    link: {mass: 0.5, com: [-0.3, 0, 0], inertia: {yy: 0.015, zz: 0.015}}\n"
      "  - name: theta2\n"
      "    a: 0.6\n"
      "    link: {mass: 0.1, com: [-0.3, 0, 0], inertia: {yy: 0.003, zz: 0.003}}\n"
      "actuator: {joint: theta1, torque_limit: 5}\n";
  return text;
}

SpecError error_of(const std::string& text, const std::vector<Override>& overrides = {}) {
  try {
    parse_spec(text, "test.yaml", overrides);
  } catch (const SpecError& e) {
    return e;
  }
  ADD_FAILURE() << "no error for:\n" << text.substr(0, 400);
  return SpecError(SourceLocation{}, "", "", "");
}

bool contains(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

#define EXPECT_SPEC_ERROR(error, line_, column_, key_, expected_part, found_part)              \
  do {                                                                                        \
    const SpecError& e_ = (error);                                                            \
    EXPECT_EQ(e_.where().line, line_) << e_.what();                                           \
    EXPECT_EQ(e_.where().column, column_) << e_.what();                                       \
    EXPECT_EQ(e_.key(), key_) << e_.what();                                                   \
    EXPECT_TRUE(contains(e_.expected(), expected_part)) << e_.what();                         \
    EXPECT_TRUE(contains(e_.found(), found_part)) << e_.what();                               \
  } while (false)

double value_of(const ModelSpec& s, const std::string& name) {
  const Parameter* p = s.find_parameter(name);
  if (p == nullptr) {
    ADD_FAILURE() << "no parameter " << name;
    return 0;
  }
  return s.evaluate(p->value);
}

// --- parameters ---------------------------------------------------------------------------

// p_k = p_{k-1} + 1 with p_0 = 1 has p_k = k + 1, whatever the order the file gives them in.
TEST(SpecLimits, ParameterChainsAtTheLimitInEitherOrder) {
  const std::size_t n = kMaxParameters;
  std::vector<std::string> forward{"p0: 1"}, backward;
  for (std::size_t k = 1; k < n; ++k)
    forward.push_back("p" + std::to_string(k) + ": p" + std::to_string(k - 1) + " + 1");
  backward.assign(forward.rbegin(), forward.rend());
  for (const auto& lines : {forward, backward}) {
    const ModelSpec s = parse_spec(spec_with(lines), "test.yaml");
    ASSERT_EQ(s.parameters.size(), n);
    EXPECT_EQ(value_of(s, "p0"), 1.0);
    EXPECT_EQ(value_of(s, "p" + std::to_string(n - 1)), static_cast<double>(n));
    const GiNaC::exmap values = s.parameter_values();
    EXPECT_TRUE(values.at(s.find_parameter("p500")->symbol).is_equal(GiNaC::numeric(501)));
  }
}

// A tree: p_k = p_{(k-1)/2} * 2, defined last-first (each parameter's inputs further down).
TEST(SpecLimits, ParameterTreeDefinedLastFirst) {
  std::vector<std::string> lines;
  for (std::size_t k = 511; k >= 1; --k)
    lines.push_back("p" + std::to_string(k) + ": 2*p" + std::to_string((k - 1) / 2));
  lines.push_back("p0: 1/3");
  const ModelSpec s = parse_spec(spec_with(lines), "test.yaml");
  // p_k = 2^depth(k) / 3 with depth(k) = floor(log2(k + 1)).
  const GiNaC::exmap values = s.parameter_values();
  for (std::size_t k : {0u, 1u, 2u, 6u, 7u, 300u, 511u}) {
    std::size_t depth = 0;
    while ((std::size_t{2} << depth) <= k + 1) ++depth;
    EXPECT_TRUE(values.at(s.find_parameter("p" + std::to_string(k))->symbol)
                    .is_equal(GiNaC::numeric(1 << depth, 3)))
        << "p" << k;
  }
}

TEST(SpecLimits, TooManyParameters) {
  std::vector<std::string> lines;
  for (std::size_t k = 0; k <= kMaxParameters; ++k) lines.push_back("p" + std::to_string(k) + ": 1");
  EXPECT_SPEC_ERROR(error_of(spec_with(lines)), 3, 1, "parameters",
                    "at most " + std::to_string(kMaxParameters) + " parameters",
                    std::to_string(kMaxParameters + 1) + " parameters");
  // 50,000 keys: read in linear time, then refused by the limit.
  for (std::size_t k = lines.size(); k < 50000; ++k) lines.push_back("p" + std::to_string(k) + ": 1");
  EXPECT_SPEC_ERROR(error_of(spec_with(lines)), 3, 1, "parameters", "the limit on the number",
                    "50000 parameters");
  // A duplicate at the end of them is found by the index, not by a scan per key.
  lines.push_back("p7: 2");
  EXPECT_SPEC_ERROR(error_of(spec_with(lines)), 50004, 3, "parameters.p7", "each key once",
                    "a second 'p7' (first at line 11)");
}

// The cycle p0 -> p1 -> ... -> p999 -> p0, as long as the parameters allow: found by the
// iterative search with the path from the earliest parameter.
TEST(SpecLimits, LongDependencyCycle) {
  const std::size_t n = kMaxParameters;
  std::vector<std::string> lines;
  std::string path;
  for (std::size_t k = 0; k < n; ++k) {
    lines.push_back("p" + std::to_string(k) + ": p" + std::to_string((k + 1) % n) + " + 1");
    path += "p" + std::to_string(k) + " -> ";
  }
  path += "p0";
  const SpecError e = error_of(spec_with(lines));
  EXPECT_SPEC_ERROR(e, 4, 7, "parameters.p0", "a value that does not depend on itself",
                    "the dependency cycle " + path);
  EXPECT_EQ(e.found(), "the dependency cycle " + path);
  // Entered from the middle of a chain leading into it, the cycle is still reported from its
  // earliest parameter: q0 -> q1 -> ... -> q499 -> c0 -> c1 -> c0.
  lines.clear();
  for (std::size_t k = 0; k < 500; ++k)
    lines.push_back("q" + std::to_string(k) + ": " + (k + 1 < 500 ? "q" + std::to_string(k + 1) : "c1"));
  lines.push_back("c0: c1 + 1");
  lines.push_back("c1: 2*c0");
  EXPECT_EQ(error_of(spec_with(lines)).found(), "the dependency cycle c0 -> c1 -> c0");
  EXPECT_EQ(error_of(spec_with(lines)).where().line, 504);
}

// --- numbers ---------------------------------------------------------------------------------

TEST(SpecLimits, NumbersCarriedAcrossParametersAreBounded) {
  // p1 = 1.5^1000 (3^1000 / 2^1000, 780 digits) is allowed; p2 = p1^1000 would have 780,000.
  const SpecError e = error_of(spec_with({"x: 1.5", "p1: x^1000", "p2: p1^1000"}));
  EXPECT_SPEC_ERROR(e, 6, 7, "parameters.p2",
                    "at most " + std::to_string(detail::kMaxNumberDigits) + " digits",
                    "'p1^1000' with the parameter values, up to 780000 digits");
  // The same through an expression of the DH table.
  EXPECT_SPEC_ERROR(error_of(spec_with({"x: 1.5", "p1: x^1000"}, "p1^1000")), 9, 8, "dh[0].a",
                    "the limit on exact numbers", "'p1^1000' with the parameter values");
  // Below the limit the values are exact: (3/2)^1024 / (3/2)^1023 = 3/2.
  const ModelSpec s = parse_spec(spec_with({"x: 1.5", "y: x^1024", "z: y/x^1023"}), "test.yaml");
  EXPECT_TRUE(s.parameter_values().at(s.find_parameter("z")->symbol).is_equal(GiNaC::numeric(3, 2)));
  // The number is checked, not the value: 10^1000 overflows a double and says so.
  EXPECT_SPEC_ERROR(error_of(spec_with({"p0: 10", "p1: p0^1000"})), 5, 7, "parameters.p1",
                    "a finite value", "overflows");
}

TEST(SpecLimits, LiteralsAndExpressionsInASpec) {
  // A million-digit literal is longer than any expression may be.
  EXPECT_SPEC_ERROR(error_of(spec_with({"x: " + std::string(1000000, '1')})), 4, 1006, "parameters.x",
                    "at most " + std::to_string(detail::kMaxExpressionLength) + " characters",
                    "1000000 characters");
  EXPECT_SPEC_ERROR(error_of(spec_with({"x: " + std::string(101, '1')})), 4, 6, "parameters.x",
                    "at most 100 digits", "101 digits");
  EXPECT_SPEC_ERROR(error_of(spec_with({"x: ((10^1000)^1000)^1000"})), 4, 16, "parameters.x",
                    "the limit on exact numbers", "digits");
  // --set overrides go through the same parser.
  EXPECT_SPEC_ERROR(error_of(spec_with({"x: 1"}), {Override{"x", "((10^1000)^1000)^1000"}}), 0, 13,
                    "parameters.x", "the limit on exact numbers", "digits");
}

// --- the chain -------------------------------------------------------------------------------

TEST(SpecLimits, DhRows) {
  // make_n_link_spec(n) has the arm, the pivot row and n links: n + 2 rows; its longest, 12
  // links, is at the limit. One fixed row more is past it.
  std::string text = make_n_link_spec(12);
  EXPECT_EQ(parse_spec(text, "chain.yaml").rows.size(), kMaxDhRows);
  text.insert(text.find("\nsensors:") + 1, "  - {name: extra, type: fixed}\n");
  const int dh_line = 1 + static_cast<int>(std::count(text.begin(), text.begin() + text.find("\ndh:") + 1, '\n'));
  EXPECT_SPEC_ERROR(error_of(text), dh_line, 1, "dh",
                    "at most " + std::to_string(kMaxDhRows) + " DH rows",
                    std::to_string(kMaxDhRows + 1) + " rows");
}

// --- reading cost of suggestions -------------------------------------------------------------

// The "did you mean" search computes only the band of the edit distance it can suggest from;
// its choice is the one of the full distance.
TEST(SpecLimits, SuggestionsAgreeWithTheFullEditDistance) {
  std::mt19937 rng(7);
  const auto word = [&](std::size_t length) {
    std::string w;
    for (std::size_t k = 0; k < length; ++k) w += static_cast<char>('a' + rng() % 3);
    return w;
  };
  for (int trial = 0; trial < 300; ++trial) {
    const std::string w = word(1 + rng() % 7);
    std::vector<std::string> candidates;
    for (int k = 0; k < 6; ++k) candidates.push_back(word(1 + rng() % 8));
    std::string best;
    std::size_t best_distance = 0;
    for (const auto& c : candidates) {
      const std::size_t d = detail::edit_distance(w, c);
      if (best.empty() || d < best_distance) {
        best = c;
        best_distance = d;
      }
    }
    const bool plausible = best_distance <= 2 && best_distance < std::min(w.size(), best.size());
    EXPECT_EQ(detail::closest_match(w, candidates), plausible ? best : "") << w;
  }
  // Long names: an unknown a…azz9 among a…a0 … a…a199 (900 a's) is 2 edits from a…a9, the
  // first such parameter.
  const std::string a(900, 'a');
  std::vector<std::string> lines;
  for (int k = 0; k < 200; ++k) lines.push_back(a + std::to_string(k) + ": 1");
  lines.push_back("x: " + a + "zz9");
  const SpecError e = error_of(spec_with(lines));
  EXPECT_TRUE(contains(e.found(), "unknown symbol")) << e.what();
  EXPECT_TRUE(contains(e.expected(), "did you mean '" + a + "9'?")) << e.what();
}

// --- recursion -------------------------------------------------------------------------------

// Runs `body` on a thread with a small stack (by default 256 KiB, a quarter of
// `ulimit -s 1024`).
void on_small_stack(const std::function<void()>& body, std::size_t bytes = 256 * 1024) {
  pthread_attr_t attr;
  ASSERT_EQ(pthread_attr_init(&attr), 0);
  ASSERT_EQ(pthread_attr_setstacksize(&attr, bytes), 0);
  pthread_t thread;
  auto run = [](void* arg) -> void* {
    try {
      (*static_cast<const std::function<void()>*>(arg))();
    } catch (const std::exception& e) {
      ADD_FAILURE() << "unexpected exception: " << e.what();
    }
    return nullptr;
  };
  ASSERT_EQ(pthread_create(&thread, &attr, run, const_cast<std::function<void()>*>(&body)), 0);
  pthread_join(thread, nullptr);
  pthread_attr_destroy(&attr);
}

TEST(SpecLimits, NestingStopsAtTheDepthLimitOnASmallStack) {
  const int depth = detail::kMaxExpressionDepth;
  const auto nested = [](int levels, const std::string& open, const std::string& inner,
                         const std::string& close) {
    std::string text;
    for (int k = 0; k < levels; ++k) text += open;
    text += inner;
    for (int k = 0; k < levels; ++k) text += close;
    return text;
  };
  on_small_stack([&] {
    // At the limit (one level is the expression itself): parses, with the right value.
    const ModelSpec s = parse_spec(
        spec_with({"x: \"" + nested(depth - 1, "(", "2", ")") + "\"",
                   "y: \"" + nested(depth - 1, "-", "2", "") + "\"",
                   "z: \"" + nested(depth - 1, "sqrt(", "16", ")") + "\"",
                   "w: \"" + nested(depth - 1, "1^", "2", "") + "\""}),
        "test.yaml");
    EXPECT_EQ(value_of(s, "x"), 2.0);
    EXPECT_EQ(value_of(s, "y"), depth % 2 == 0 ? -2.0 : 2.0);
    EXPECT_NEAR(value_of(s, "z"), 1.0, 1e-12);
    EXPECT_EQ(value_of(s, "w"), 1.0);
    // One level more: the depth limit, where the level opens (the content starts at column 7).
    const std::pair<std::string, int> deeper[] = {{nested(depth, "(", "2", ")"), depth},
                                                  {nested(depth, "-", "2", ""), depth},
                                                  {nested(depth, "sin(", "2", ")"), 4 * depth},
                                                  {nested(depth, "2^", "2", ""), 2 * depth}};
    for (const auto& [text, offset] : deeper) {
      EXPECT_SPEC_ERROR(error_of(spec_with({"x: \"" + text + "\""})), 4, 7 + offset, "parameters.x",
                        "nested at most " + std::to_string(depth) + " levels", "a deeper level");
    }
    // 100,000 levels: the length limit, before any of them is read.
    EXPECT_SPEC_ERROR(error_of(spec_with({"x: \"" + nested(100000, "(", "2", ")") + "\""})), 4, 1007,
                      "parameters.x", "the limit on expression length", "200001 characters");
  });
}

// The YAML reader recurses over nested collections up to a depth of its own (500 in
// yaml-cpp 0.7): deeper nesting is a spec error, also on a 1 MiB stack.
TEST(SpecLimits, DeepYamlNesting) {
  std::string maps;
  for (int k = 0; k < 100000; ++k) maps += "{a: ";
  maps += "1" + std::string(100000, '}');
  on_small_stack(
      [&] {
        for (const std::string& value : {std::string(600, '[') + std::string(600, ']'), maps}) {
          const SpecError e = error_of(spec_with({"x: " + value}));
          EXPECT_EQ(e.key(), "yaml") << e.what();
          EXPECT_TRUE(contains(e.expected(), "the YAML reader's limit")) << e.what();
        }
      },
      1024 * 1024);
}

}  // namespace
}  // namespace furuta
