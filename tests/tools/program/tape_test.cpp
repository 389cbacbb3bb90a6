// The tape (kernels as data) against the compiled generated code of the same spec: the
// same operations in the same order, so the numbers agree to the last bit or nearly.
#include "furuta/tools/tape_export.hpp"

#include <gtest/gtest.h>

#include <random>

#include "furuta/modeler/spec.hpp"
#include "furuta/runtime/model/generated_model.hpp"
#include "furuta_double.hpp"
#include "furuta_single.hpp"
#include "furuta_triple.hpp"

namespace furuta {
namespace {

template <class M>
void compare(const std::string& example) {
  const ModelSpec spec = load_spec(std::string(FURUTA_SOURCE_DIR) + "/examples/" + example + ".yaml");
  const TapeModel tape(make_tape(spec));
  const GeneratedModel<M> gen;
  ASSERT_EQ(tape.num_joints(), gen.num_joints());
  ASSERT_EQ(tape.num_inputs(), gen.num_inputs());
  EXPECT_EQ(tape.joint_names(), gen.joint_names());
  EXPECT_EQ(tape.name(), gen.name());
  const int nx = gen.num_states(), nu = gen.num_inputs();
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> U(-3, 3);
  double worst = 0;
  for (int s = 0; s < 200; ++s) {
    Eigen::VectorXd x(nx), u(nu);
    for (int i = 0; i < nx; ++i) x[i] = U(rng);
    for (int i = 0; i < nu; ++i) u[i] = U(rng);
    Eigen::MatrixXd At, Bt, Ag, Bg;
    tape.jacobians(x, u, At, Bt);
    gen.jacobians(x, u, Ag, Bg);
    worst = std::max(worst, (At - Ag).cwiseAbs().maxCoeff() / Ag.cwiseAbs().maxCoeff());
    worst = std::max(worst, (Bt - Bg).cwiseAbs().maxCoeff() / Bg.cwiseAbs().maxCoeff());
    worst = std::max(worst, (tape.f(x, u) - gen.f(x, u)).cwiseAbs().maxCoeff() /
                                gen.f(x, u).cwiseAbs().maxCoeff());
    EXPECT_NEAR(tape.energy(x), gen.energy(x), 1e-14 * (1 + std::abs(gen.energy(x))));
  }
  EXPECT_LT(worst, 1e-14) << example;
}

TEST(Tape, MatchesGeneratedSingle) { compare<furuta_single::Model>("furuta_single"); }
TEST(Tape, MatchesGeneratedDouble) { compare<furuta_double::Model>("furuta_double"); }
TEST(Tape, MatchesGeneratedTriple) { compare<furuta_triple::Model>("furuta_triple"); }

TEST(Tape, ParametersCanBeChanged) {
  const ModelSpec spec = load_spec(std::string(FURUTA_SOURCE_DIR) + "/examples/furuta_single.yaml");
  TapeModel tape(make_tape(spec));
  furuta_single::Parameters p;
  p.m2 = 0.2;
  const GeneratedModel<furuta_single::Model> gen(p);
  tape.set_parameter("m2", 0.2);
  Eigen::VectorXd x(4), u(1);
  x << 0.1, 0.2, 0.3, 0.4;
  u << 0.5;
  EXPECT_LT((tape.f(x, u) - gen.f(x, u)).cwiseAbs().maxCoeff(), 1e-14);
  EXPECT_THROW(tape.set_parameter("nope", 1), std::invalid_argument);
}

TEST(PlantSpec, FromTheSingleExample) {
  const PlantSpec p = to_plant_spec(load_spec(std::string(FURUTA_SOURCE_DIR) + "/examples/furuta_single.yaml"));
  ASSERT_EQ(p.sensors.size(), 2u);
  EXPECT_EQ(p.sensors[1].joint, 1);
  EXPECT_EQ(p.sensors[1].counts_per_rev, 512);
  ASSERT_TRUE(p.actuator.has_value());
  EXPECT_EQ(p.actuator->torque_limit, 5.0);
  ASSERT_TRUE(p.actuator->motor.has_value());
  EXPECT_NEAR(p.actuator->motor->ke(), 60.0 / (2 * M_PI * 254), 1e-15);
}

}  // namespace
}  // namespace furuta
