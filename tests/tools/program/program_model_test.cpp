// The interpreted program (ProgramModel) against the compiled generated code of the same
// spec: the same operations in the same order, so the numbers agree to the last bit or
// nearly.
#include "furuta/tools/program_model.hpp"

#include <gtest/gtest.h>

#include <random>

#include "furuta/modeler/spec.hpp"
#include "furuta/tools/plant_from_spec.hpp"
#include "furuta/runtime/model/generated_model.hpp"
#include "furuta_double.hpp"
#include "furuta_single.hpp"
#include "furuta_triple.hpp"

namespace furuta {
namespace {

template <class M>
void compare(const std::string& example) {
  const ModelSpec spec = load_spec(std::string(FURUTA_SOURCE_DIR) + "/examples/" + example + ".yaml");
  const ProgramModel interpreted = make_program_model(spec);
  const GeneratedModel<M> gen;
  ASSERT_EQ(interpreted.num_joints(), gen.num_joints());
  ASSERT_EQ(interpreted.num_inputs(), gen.num_inputs());
  EXPECT_EQ(interpreted.joint_names(), gen.joint_names());
  EXPECT_EQ(interpreted.name(), gen.name());
  const int nx = gen.num_states(), nu = gen.num_inputs();
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> U(-3, 3);
  double worst = 0;
  for (int s = 0; s < 200; ++s) {
    Eigen::VectorXd x(nx), u(nu);
    for (int i = 0; i < nx; ++i) x[i] = U(rng);
    for (int i = 0; i < nu; ++i) u[i] = U(rng);
    Eigen::MatrixXd At, Bt, Ag, Bg;
    interpreted.jacobians(x, u, At, Bt);
    gen.jacobians(x, u, Ag, Bg);
    worst = std::max(worst, (At - Ag).cwiseAbs().maxCoeff() / Ag.cwiseAbs().maxCoeff());
    worst = std::max(worst, (Bt - Bg).cwiseAbs().maxCoeff() / Bg.cwiseAbs().maxCoeff());
    worst = std::max(worst, (interpreted.f(x, u) - gen.f(x, u)).cwiseAbs().maxCoeff() /
                                gen.f(x, u).cwiseAbs().maxCoeff());
    EXPECT_NEAR(interpreted.energy(x), gen.energy(x), 1e-14 * (1 + std::abs(gen.energy(x))));
  }
  EXPECT_LT(worst, 1e-14) << example;
}

TEST(ProgramModel, MatchesGeneratedSingle) { compare<furuta_single::Model>("furuta_single"); }
TEST(ProgramModel, MatchesGeneratedDouble) { compare<furuta_double::Model>("furuta_double"); }
TEST(ProgramModel, MatchesGeneratedTriple) { compare<furuta_triple::Model>("furuta_triple"); }

TEST(ProgramModel, ParametersCanBeChanged) {
  const ModelSpec spec = load_spec(std::string(FURUTA_SOURCE_DIR) + "/examples/furuta_single.yaml");
  ProgramModel interpreted = make_program_model(spec);
  furuta_single::Parameters p;
  p.m2 = 0.2;
  const GeneratedModel<furuta_single::Model> gen(p);
  interpreted.set_parameter("m2", 0.2);
  Eigen::VectorXd x(4), u(1);
  x << 0.1, 0.2, 0.3, 0.4;
  u << 0.5;
  EXPECT_LT((interpreted.f(x, u) - gen.f(x, u)).cwiseAbs().maxCoeff(), 1e-14);
  EXPECT_THROW(interpreted.set_parameter("nope", 1), std::invalid_argument);
}

// Every kernel of the table through ProgramModel::run against the generated functions of
// the single pendulum, at random states.
TEST(ProgramModel, RunsEveryKernelLikeTheGeneratedCode) {
  const ModelSpec spec = load_spec(std::string(FURUTA_SOURCE_DIR) + "/examples/furuta_single.yaml");
  const ProgramModel model = make_program_model(spec);
  using M = furuta_single::Model;
  const int nq = M::kNumJoints, nx = M::kNumStates, nu = M::kNumInputs;
  const ModelSizes sizes{nq, nu, M::kNumFrames, M::kNumBodies};
  ASSERT_EQ(static_cast<int>(model.program().kernels.size()), kNumKernels);
  const M::Parameters p;
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> U(-3, 3);
  for (int s = 0; s < 20; ++s) {
    double q[nq], qd[nq], u[nu], x[nx];
    for (int k = 0; k < nq; ++k) q[k] = U(rng), qd[k] = U(rng), x[2 * k] = q[k], x[2 * k + 1] = qd[k];
    for (int j = 0; j < nu; ++j) u[j] = U(rng);
    for (const KernelInfo& k : kernel_table()) {
      // Outputs of the interpreter and of the generated code, one vector per array.
      std::vector<std::vector<double>> mine, theirs;
      std::vector<double*> pm, pt;
      for (const KernelArray& a : k.outputs) {
        mine.emplace_back(array_length(a.length, sizes), -1.0);
        theirs.emplace_back(array_length(a.length, sizes), -2.0);
      }
      for (size_t a = 0; a < mine.size(); ++a) pm.push_back(mine[a].data()), pt.push_back(theirs[a].data());
      const double r = model.run(k.id, q, qd, u, pm.data());
      double g = 0;
      switch (k.id) {
        case KernelId::kMassMatrix: M::mass_matrix(q, p, pt[0]); break;
        case KernelId::kBiasForces: M::bias_forces(q, qd, p, pt[0]); break;
        case KernelId::kGravityForces: M::gravity_forces(q, p, pt[0]); break;
        case KernelId::kGeneralizedForces: M::generalized_forces(qd, u, p, pt[0]); break;
        case KernelId::kCoriolisMatrix: M::coriolis_matrix(q, qd, p, pt[0]); break;
        case KernelId::kForwardDynamics: M::forward_dynamics(q, qd, u, p, pt[0]); break;
        case KernelId::kDynamics: M::dynamics(x, u, p, pt[0]); break;
        case KernelId::kDynamicsJacobians: M::dynamics_jacobians(x, u, p, pt[0], pt[1], pt[2]); break;
        case KernelId::kKineticEnergy: g = M::kinetic_energy(q, qd, p); break;
        case KernelId::kPotentialEnergy: g = M::potential_energy(q, p); break;
        case KernelId::kTotalEnergy: g = M::total_energy(q, qd, p); break;
        case KernelId::kFrameOrigins: M::frame_origins(q, p, pt[0]); break;
        case KernelId::kComPositions: M::com_positions(q, p, pt[0]); break;
        case KernelId::kCount: FAIL() << "kCount is not a kernel";
      }
      EXPECT_NEAR(r, g, 1e-13 * (1 + std::abs(g))) << k.name;
      for (size_t a = 0; a < mine.size(); ++a)
        for (size_t i = 0; i < mine[a].size(); ++i)
          EXPECT_NEAR(mine[a][i], theirs[a][i], 1e-13 * (1 + std::abs(theirs[a][i])))
              << k.name << " " << k.outputs[a].name << "[" << i << "]";
    }
  }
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
