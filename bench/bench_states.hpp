// The table of random states that every benchmark cycles through: the same states, in the
// same order, for every variant of a model, so that all variants see the same branches,
// angles and memory traffic.
#pragma once

#include <Eigen/Core>

#include <cstddef>
#include <random>
#include <vector>

namespace furuta::bench {

/// One state of an n-joint model in the layouts the variants take: x = [q0, qd0, q1, qd1, …]
/// (2n) for the generated `dynamics` kernels, q, qd (n) for forward dynamics and the SymPy
/// baseline, u (1, the torque on joint 1). Eigen vectors so that RigidBodyModel's
/// Eigen::Ref arguments bind without a temporary.
struct BenchState {
  Eigen::VectorXd x, q, qd, u;
};

/// Number of states in a table; a power of two so that cycling is a mask.
inline constexpr std::size_t kNumStates = 64;
inline constexpr std::size_t kStateMask = kNumStates - 1;

/// kNumStates states with q uniform in [−π, π], q̇ in [−3, 3] rad/s and u in [−2, 2] N·m,
/// from a fixed seed (the table depends only on n).
inline std::vector<BenchState> make_states(int n) {
  std::mt19937_64 rng(0x5eed0000u + static_cast<unsigned>(n));
  std::uniform_real_distribution<double> angle(-3.141592653589793, 3.141592653589793);
  std::uniform_real_distribution<double> rate(-3.0, 3.0), torque(-2.0, 2.0);
  std::vector<BenchState> table(kNumStates);
  for (BenchState& s : table) {
    s.x.resize(2 * n);
    s.q.resize(n);
    s.qd.resize(n);
    s.u.resize(1);
    for (int k = 0; k < n; ++k) {
      s.q[k] = angle(rng);
      s.qd[k] = rate(rng);
      s.x[2 * k] = s.q[k];
      s.x[2 * k + 1] = s.qd[k];
    }
    s.u[0] = torque(rng);
  }
  return table;
}

}  // namespace furuta::bench
