// The generated code compiled at run time with run-time parameters (CompiledDynamicsModel)
// against the interpreted program (ProgramModel) of the same spec: the same operations in
// the same order, so they agree to rounding; again after parameters change, and against a
// spec in which the changed derived parameter is written out as a number; libraries of one
// spec name with different baked values, loaded at once beside exported controllers of the
// same spec, each run their own code.
#include "furuta/tools/compiled_dynamics_model.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <map>
#include <random>
#include <sstream>
#include <stdexcept>

#include "furuta/modeler/spec.hpp"
#include "furuta/tools/controller_config.hpp"
#include "furuta/tools/exported_controller.hpp"
#include "furuta/tools/program_model.hpp"

namespace furuta {
namespace {

std::string example_path(const std::string& name) {
  return std::string(FURUTA_SOURCE_DIR) + "/examples/" + name + ".yaml";
}

// Whether `compiler` names an executable file: as a path, or found in PATH.
bool executable(const std::string& compiler) {
  if (compiler.find('/') != std::string::npos) return access(compiler.c_str(), X_OK) == 0;
  const char* path = std::getenv("PATH");
  std::stringstream dirs(path ? path : "");
  std::string dir;
  while (std::getline(dirs, dir, ':'))
    if (!dir.empty() && access((dir + "/" + compiler).c_str(), X_OK) == 0) return true;
  return false;
}

#define SKIP_WITHOUT_COMPILER()                                                 \
  if (!executable(default_compiler()))                                          \
  GTEST_SKIP() << "no C++ compiler (" << default_compiler() << ") on this machine"

// One compile per example for the whole test program.
std::shared_ptr<const CompiledModelLibrary> library(const std::string& example) {
  static std::map<std::string, std::shared_ptr<const CompiledModelLibrary>> cache;
  auto& lib = cache[example];
  if (!lib) lib = CompiledModelLibrary::compile(load_spec(example_path(example)));
  return lib;
}

// max |a − b| / max |b| over n elements (0 when both are zero).
double rel(const double* a, const double* b, int n) {
  double d = 0, s = 0;
  for (int i = 0; i < n; ++i) d = std::max(d, std::fabs(a[i] - b[i])), s = std::max(s, std::fabs(b[i]));
  return s > 0 ? d / s : d;
}
// |a − b| scaled by |b|, or by 0.01 J for energies below it (a potential energy passes
// through zero).
double rel_energy(double a, double b) { return std::fabs(a - b) / std::max(std::fabs(b), 1e-2); }

// The worst relative difference of dynamics, Jacobians, mass matrix and both energies of
// `a` against `b` at 200 random states and inputs (angles, rates, torques in [−3, 3]).
double worst_difference(const DynamicsModel& a, const DynamicsModel& b, unsigned seed) {
  const int nq = b.num_joints(), nx = b.num_states(), nu = b.num_inputs();
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> U(-3, 3);
  std::vector<double> x(nx), u(nu), q(nq), qd(nq);
  std::vector<double> fa(nx), fb(nx), ga(nx), gb(nx), Aa(nx * nx), Ab(nx * nx), Ba(nx * nu),
      Bb(nx * nu), Ha(nq * nq), Hb(nq * nq);
  double worst = 0;
  for (int s = 0; s < 200; ++s) {
    for (double& v : x) v = U(rng);
    for (double& v : u) v = U(rng);
    for (int k = 0; k < nq; ++k) q[k] = x[2 * k], qd[k] = x[2 * k + 1];
    a.dynamics(x.data(), u.data(), fa.data());
    b.dynamics(x.data(), u.data(), fb.data());
    a.dynamics_jacobians(x.data(), u.data(), ga.data(), Aa.data(), Ba.data());
    b.dynamics_jacobians(x.data(), u.data(), gb.data(), Ab.data(), Bb.data());
    a.mass_matrix(q.data(), Ha.data());
    b.mass_matrix(q.data(), Hb.data());
    worst = std::max({worst, rel(fa.data(), fb.data(), nx), rel(ga.data(), gb.data(), nx),
                      rel(Aa.data(), Ab.data(), nx * nx), rel(Ba.data(), Bb.data(), nx * nu),
                      rel(Ha.data(), Hb.data(), nq * nq),
                      rel_energy(a.kinetic_energy(q.data(), qd.data()),
                                 b.kinetic_energy(q.data(), qd.data())),
                      rel_energy(a.potential_energy(q.data()), b.potential_energy(q.data()))});
  }
  return worst;
}

// The spec's text with m2 and a1 set to new numbers and the derived I2 = m2*a1^2/12 written
// as the number it then has, computed here: a spec in which nothing is derived from them.
ModelSpec with_numbers(const std::string& example, double m2, double a1) {
  const ModelSpec spec = load_spec(example_path(example));
  std::string text = spec.source_text;
  auto replace_value = [&](const std::string& name, const std::string& old_value, double v) {
    const std::string key = "\n  " + name + ": {value: " + old_value;
    const size_t at = text.find(key);
    if (at == std::string::npos) throw std::logic_error(example + ": no " + key.substr(3));
    char buf[64];
    std::snprintf(buf, sizeof buf, "%.17g", v);
    text.replace(at, key.size(), "\n  " + name + ": {value: " + buf);
  };
  replace_value("I2", "\"m2*a1^2/12\"", m2 * a1 * a1 / 12);
  auto old_value = [&](const std::string& name) {
    for (const Parameter& p : spec.parameters)
      if (p.name == name) {
        char buf[32];
        std::snprintf(buf, sizeof buf, "%g", spec.evaluate(p.value));
        return std::string(buf);
      }
    throw std::logic_error(example + ": no parameter " + name);
  };
  replace_value("m2", old_value("m2"), m2);
  replace_value("a1", old_value("a1"), a1);
  return parse_spec(text, spec.source_path);
}

void compare(const std::string& example) {
  const ModelSpec spec = load_spec(example_path(example));
  ProgramModel interpreted = make_program_model(spec);
  CompiledDynamicsModel compiled(library(example));
  EXPECT_EQ(compiled.name(), interpreted.name());
  EXPECT_EQ(compiled.joint_names(), interpreted.joint_names());
  ASSERT_EQ(compiled.num_joints(), interpreted.num_joints());
  ASSERT_EQ(compiled.num_inputs(), interpreted.num_inputs());
  EXPECT_LT(worst_difference(compiled, interpreted, 7), 1e-12) << example;

  // m2 enters directly and through I2; a1 through the DH table and I2.
  const double m2_spec = compiled.parameter("m2");
  const double m2 = m2_spec * 1.1, a1 = compiled.parameter("a1") * 1.2;
  const CompiledDynamicsModel before = compiled;
  for (const char* name : {"m2", "a1"}) {
    const double v = std::string(name) == "m2" ? m2 : a1;
    compiled.set_parameter(name, v);
    interpreted.set_parameter(name, v);
  }
  EXPECT_EQ(compiled.parameter("m2"), m2);
  EXPECT_EQ(before.parameter("m2"), m2_spec);  // the copy kept its own values
  EXPECT_GT(worst_difference(compiled, before, 8), 1e-3) << "the change has no effect";
  EXPECT_LT(worst_difference(compiled, interpreted, 8), 1e-12) << example << " after set_parameter";

  // The derived I2 followed: the same numbers as a spec with I2 written out.
  const ModelSpec literal = with_numbers(example, m2, a1);
  const CompiledDynamicsModel reference(CompiledModelLibrary::compile(literal));
  EXPECT_LT(worst_difference(compiled, reference, 9), 1e-12) << example << " derived I2";
  EXPECT_LT(worst_difference(make_program_model(literal), interpreted, 9), 1e-12) << example;
}

TEST(CompiledDynamicsModel, MatchesProgramModelSingle) {
  SKIP_WITHOUT_COMPILER();
  compare("furuta_single");
}
TEST(CompiledDynamicsModel, MatchesProgramModelDouble) {
  SKIP_WITHOUT_COMPILER();
  compare("furuta_double");
}
TEST(CompiledDynamicsModel, MatchesProgramModelTriple) {
  SKIP_WITHOUT_COMPILER();
  compare("furuta_triple");
}

TEST(CompiledDynamicsModel, KnowsTheIndependentParametersAndTheirValues) {
  SKIP_WITHOUT_COMPILER();
  const auto lib = library("furuta_single");
  const std::vector<std::string> names = {"g",  "tau_max", "m1", "m2", "a0",
                                          "d0", "a1",      "l1", "b1", "b2"};
  EXPECT_EQ(lib->parameter_names(), names);
  const std::vector<double> values = {9.81, 5, 0.5, 0.1, 0.3, 0.1, 0.6, 0.3, 0.1, 1e-6};
  EXPECT_EQ(lib->parameter_values(), values);
  EXPECT_EQ(lib->parameter_index("a1"), 6);
  EXPECT_EQ(lib->parameter_index("I2"), -1);
}

TEST(CompiledDynamicsModel, CopiesShareTheLibraryNotTheParameters) {
  SKIP_WITHOUT_COMPILER();
  const CompiledDynamicsModel a(library("furuta_single"));
  CompiledDynamicsModel b = a;
  EXPECT_EQ(&a.library(), &b.library());
  b.set_parameter("g", 0);
  const double q[2] = {0.3, 0.4};
  EXPECT_EQ(b.potential_energy(q), 0.0);
  EXPECT_NE(a.potential_energy(q), 0.0);
  EXPECT_EQ(a.parameter("g"), 9.81);
}

TEST(CompiledDynamicsModel, ABadParameterNameThrows) {
  SKIP_WITHOUT_COMPILER();
  CompiledDynamicsModel model(library("furuta_double"));
  EXPECT_THROW(model.set_parameter("nope", 1), std::invalid_argument);
  EXPECT_THROW(model.set_parameter("", 1), std::invalid_argument);
  // A derived parameter follows its inputs and cannot be set, as with ProgramModel.
  EXPECT_THROW(model.set_parameter("I2", 1), std::invalid_argument);
  EXPECT_THROW(make_program_model(load_spec(example_path("furuta_double"))).set_parameter("I2", 1),
               std::invalid_argument);
  EXPECT_THROW(model.parameter("nope"), std::invalid_argument);
  try {
    model.set_parameter("nope", 1);
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("nope"), std::string::npos) << e.what();
  }
}

// Two libraries of furuta_single with different values of m2, g and tau_max (--set overrides
// before compiling), and one of furuta_double renamed furuta_single (another structure under
// the same name), all loaded at once: each agrees with ProgramModel of its own spec, and the
// values are the ones set. Then exported controllers of both overridden specs are loaded
// beside them (generated from the same spec name): each has its own torque limit, and the
// models still give their own results.
TEST(CompiledDynamicsModel, LibrariesOfOneSpecNameEachRunTheirOwnCode) {
  SKIP_WITHOUT_COMPILER();
  const ModelSpec a = load_spec(example_path("furuta_single"),
                                {{"m2", "0.2"}, {"g", "3.7"}, {"tau_max", "4"}});
  const ModelSpec b = load_spec(example_path("furuta_single"),
                                {{"m2", "0.35"}, {"g", "9.81"}, {"tau_max", "2.5"}});
  const ModelSpec double_text = load_spec(example_path("furuta_double"));
  std::string text = double_text.source_text;
  const std::string key = "\nname: furuta_double\n";
  const size_t at = text.find(key);
  ASSERT_NE(at, std::string::npos);
  text.replace(at, key.size(), "\nname: furuta_single\n");
  const ModelSpec c = parse_spec(text, double_text.source_path);
  ASSERT_EQ(c.name, "furuta_single");

  const auto la = CompiledModelLibrary::compile(a), lb = CompiledModelLibrary::compile(b),
             lc = CompiledModelLibrary::compile(c);
  EXPECT_EQ(la->name(), "furuta_single");
  EXPECT_EQ(lb->name(), "furuta_single");
  EXPECT_EQ(lc->name(), "furuta_single");
  EXPECT_EQ(la->num_joints(), 2);
  EXPECT_EQ(lc->num_joints(), 3);
  const CompiledDynamicsModel ma(la), mb(lb), mc(lc);
  EXPECT_EQ(ma.parameter("m2"), 0.2);
  EXPECT_EQ(ma.parameter("g"), 3.7);
  EXPECT_EQ(mb.parameter("m2"), 0.35);
  EXPECT_EQ(mb.parameter("g"), 9.81);
  const ProgramModel pa = make_program_model(a), pb = make_program_model(b),
                     pc = make_program_model(c);
  auto expect_own_results = [&](const char* when) {
    EXPECT_LT(worst_difference(ma, pa, 11), 1e-12) << when;
    EXPECT_LT(worst_difference(mb, pb, 11), 1e-12) << when;
    EXPECT_LT(worst_difference(mc, pc, 11), 1e-12) << when;
    EXPECT_GT(worst_difference(ma, mb, 11), 1e-3) << when << ": the two specs give the same numbers";
  };
  expect_own_results("three libraries loaded");

  const auto ea = ExportedControllerLibrary::compile(a, default_controller_config());
  const auto eb = ExportedControllerLibrary::compile(b, default_controller_config());
  EXPECT_EQ(ea->torque_limit(), 4.0);
  EXPECT_EQ(eb->torque_limit(), 2.5);
  EXPECT_EQ(ea->num_states(), 4);
  expect_own_results("exported controllers loaded beside");
}

void expect_compile_failure_names(const std::string& compiler) {
  const ModelSpec spec = load_spec(example_path("furuta_single"));
  try {
    CompiledModelLibrary::compile(spec, compiler);
    ADD_FAILURE() << "compiling with " << compiler << " did not fail";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find(compiler), std::string::npos) << e.what();
  }
}

TEST(CompiledDynamicsModel, ACompilerThatFailsThrowsNamingIt) {
  expect_compile_failure_names("false");
}
TEST(CompiledDynamicsModel, ACompilerThatDoesNotExistThrowsNamingIt) {
  expect_compile_failure_names("/nonexistent/c++");
}

}  // namespace
}  // namespace furuta
