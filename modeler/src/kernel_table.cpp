#include "furuta/modeler/kernel_table.hpp"

#include <stdexcept>

namespace furuta {

int array_length(ArrayLength length, const ModelSizes& s) {
  const int nx = 2 * s.nq;
  switch (length) {
    case ArrayLength::kNq: return s.nq;
    case ArrayLength::kNx: return nx;
    case ArrayLength::kNu: return s.nu;
    case ArrayLength::kNqNq: return s.nq * s.nq;
    case ArrayLength::kNxNx: return nx * nx;
    case ArrayLength::kNxNu: return nx * s.nu;
    case ArrayLength::kFrames3: return 3 * s.frames;
    case ArrayLength::kBodies3: return 3 * s.bodies;
  }
  return 0;
}

const char* array_length_text(ArrayLength length) {
  switch (length) {
    case ArrayLength::kNq: return "kNumJoints";
    case ArrayLength::kNx: return "kNumStates";
    case ArrayLength::kNu: return "kNumInputs";
    case ArrayLength::kNqNq: return "kNumJoints * kNumJoints";
    case ArrayLength::kNxNx: return "kNumStates * kNumStates";
    case ArrayLength::kNxNu: return "kNumStates * kNumInputs";
    case ArrayLength::kFrames3: return "kNumFrames * 3";
    case ArrayLength::kBodies3: return "kNumBodies * 3";
  }
  return "";
}

const std::vector<KernelInfo>& kernel_table() {
  using K = KernelId;
  using A = KernelArgs;
  using L = ArrayLength;
  static const std::vector<KernelInfo> table = {
      {K::kMassMatrix, "mass_matrix", A::kQ, {{"H", L::kNqNq}}, false,
       "Mass matrix H(q), kNumJoints x kNumJoints."},
      {K::kBiasForces, "bias_forces", A::kQQd, {{"h", L::kNq}}, false,
       "Coriolis and centrifugal vector h(q, qd) = C(q, qd) qd."},
      {K::kGravityForces, "gravity_forces", A::kQ, {{"g", L::kNq}}, false,
       "Gravity vector g(q) = dU/dq."},
      {K::kGeneralizedForces, "generalized_forces", A::kQdU, {{"Q", L::kNq}}, false,
       "Generalised forces Q = B u - b .* qd (input torques, viscous friction)."},
      {K::kCoriolisMatrix, "coriolis_matrix", A::kQQd, {{"C", L::kNqNq}}, false,
       "Coriolis matrix from the Christoffel symbols c_ijk = (dH_ij/dq_k + dH_ik/dq_j -\n"
       "dH_jk/dq_i)/2, C_ij = sum_k c_ijk qd_k; dH/dt - 2C is skew-symmetric."},
      {K::kForwardDynamics, "forward_dynamics", A::kQQdU, {{"qdd", L::kNq}}, false,
       "Joint accelerations: solves H qdd = Q - h - g (unrolled LDL^T)."},
      {K::kDynamics, "dynamics", A::kXU, {{"xdot", L::kNx}}, false,
       "f(x, u) = [qd0, qdd0, qd1, qdd1, ...]."},
      {K::kDynamicsJacobians, "dynamics_jacobians", A::kXU,
       {{"xdot", L::kNx}, {"A", L::kNxNx}, {"B", L::kNxNu}}, false,
       "f(x, u), A = df/dx (kNumStates x kNumStates) and B = df/du (kNumStates x kNumInputs),\n"
       "analytic: dqdd/dq_k = H^-1 (d(Q - h - g)/dq_k - dH/dq_k qdd), dqdd/dqd_k =\n"
       "H^-1 d(Q - h)/dqd_k, dqdd/du = H^-1 dQ/du."},
      {K::kKineticEnergy, "kinetic_energy", A::kQQd, {}, true, "Kinetic energy T = qd' H qd / 2."},
      {K::kPotentialEnergy, "potential_energy", A::kQ, {}, true,
       "Potential energy U = sum_b m_b g z_b (zero at the base frame's height)."},
      {K::kTotalEnergy, "total_energy", A::kQQd, {}, true, "Total energy T + U."},
      {K::kFrameOrigins, "frame_origins", A::kQ, {{"P", L::kFrames3}}, false,
       "Origins of frames 0..kNumFrames-1 in the base frame (x, y, z per frame), for drawing."},
      {K::kComPositions, "com_positions", A::kQ, {{"P", L::kBodies3}}, false,
       "Centres of mass of the bodies in the base frame (x, y, z per body)."},
  };
  return table;
}

const KernelInfo& kernel_info(const std::string& name) {
  for (const KernelInfo& k : kernel_table())
    if (name == k.name) return k;
  throw std::out_of_range("no kernel named " + name);
}

std::vector<KernelArray> kernel_inputs(KernelArgs args) {
  const KernelArray q{"q", ArrayLength::kNq}, qd{"qd", ArrayLength::kNq},
      u{"u", ArrayLength::kNu}, x{"x", ArrayLength::kNx};
  switch (args) {
    case KernelArgs::kQ: return {q};
    case KernelArgs::kQQd: return {q, qd};
    case KernelArgs::kQdU: return {qd, u};
    case KernelArgs::kQQdU: return {q, qd, u};
    case KernelArgs::kXU: return {x, u};
  }
  return {};
}

}  // namespace furuta
