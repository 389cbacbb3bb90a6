// furuta_benchmarks: time per call of every implementation of each example model's dynamics.
//
// Benchmarks are named <family>/<model>/<variant>; variants of one family compute the same
// thing and are compared with the family's baseline by scripts/bench_report.py:
//   forward/<model>/…    q̈ (or f(x, u), which adds copying q̇):
//     sympy_numbers, sympy_params      SymPy's q̈, parameters as numbers / as an argument
//                                      (baselines)
//     generated_dynamics               generated dynamics(x, u, p, xdot)
//     generated_forward_dynamics       generated forward_dynamics(q, qd, u, p, qdd)
//     baked_dynamics, baked_forward_dynamics   the same, generated with --bake-parameters
//     rbc_crba, rbc_aba                RigidBodyModel::forward_dynamics (CRBA + RNEA +
//                                      Cholesky) and forward_dynamics_aba
//     trig_floor                       only sin and cos of the pendulum angles q1 … q_{n−1},
//                                      which every variant above computes: a lower bound
//   jacobians/<model>/…  f(x, u) with A = ∂f/∂x and B = ∂f/∂u:
//     generated_dynamics_jacobians, baked_dynamics_jacobians (analytic)
//     rbc_crba_fd (baseline), rbc_aba_fd   RigidBodyModel + forward differences
// Every benchmark cycles through the same table of kNumStates random states
// (bench_states.hpp) and passes its outputs to benchmark::DoNotOptimize.
//
// Before timing, the program checks that all variants agree on every state of the table
// (q̈ to 1e-9 relative; analytic Jacobians to 1e-9, finite differences to 1e-5) and exits
// with status 1 if not, so that a timing never belongs to a wrong result. Timings are not
// checked: this is a measurement, not a test.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <memory>
#include <string>
#include <vector>

#include "bench_models.hpp"
#include "bench_states.hpp"
#include "finite_difference.hpp"
#include "furuta/modeler/spec.hpp"
#include "furuta/tools/dh_table_from_spec.hpp"
#include "furuta/runtime/dynamics/rigid_body_model.hpp"

namespace furuta::bench {
namespace {

template <class M>
const std::vector<BenchState>& states() {
  static const std::vector<BenchState> table = make_states(M::kJoints);
  return table;
}

template <class M>
const RigidBodyModel& chain() {
  static const RigidBodyModel c(to_dh_table(load_spec(example_path(M::kSpec))));
  return c;
}

template <class M>
FiniteDifferenceJacobians& fd(FiniteDifferenceJacobians::Method method) {
  static FiniteDifferenceJacobians crba(chain<M>(), FiniteDifferenceJacobians::Method::kCrba);
  static FiniteDifferenceJacobians aba(chain<M>(), FiniteDifferenceJacobians::Method::kAba);
  return method == FiniteDifferenceJacobians::Method::kCrba ? crba : aba;
}

// --- forward/<model>/… -------------------------------------------------------------------

template <class M, void (*Qdd)(const double*, const double*, const double*, double*)>
void BM_sympy(benchmark::State& st) {
  const std::vector<BenchState>& table = states<M>();
  double qdd[M::kJoints];
  std::size_t i = 0;
  for (auto _ : st) {
    const BenchState& s = table[i++ & kStateMask];
    Qdd(s.q.data(), s.qd.data(), s.u.data(), qdd);
    benchmark::DoNotOptimize(qdd);
  }
}

template <class M>
void BM_trig_floor(benchmark::State& st) {
  const std::vector<BenchState>& table = states<M>();
  double sc[2 * M::kJoints];
  std::size_t i = 0;
  for (auto _ : st) {
    const BenchState& s = table[i++ & kStateMask];
    for (int k = 1; k < M::kJoints; ++k) {
      const double angle = s.q[k];  // one load, so that the compiler fuses sin and cos
      sc[2 * k] = std::sin(angle);
      sc[2 * k + 1] = std::cos(angle);
    }
    benchmark::DoNotOptimize(sc);
  }
}

template <class M, class G>
void BM_dynamics(benchmark::State& st) {
  const std::vector<BenchState>& table = states<M>();
  const typename G::Parameters p{};
  double xdot[G::kNumStates];
  std::size_t i = 0;
  for (auto _ : st) {
    const BenchState& s = table[i++ & kStateMask];
    G::dynamics(s.x.data(), s.u.data(), p, xdot);
    benchmark::DoNotOptimize(xdot);
  }
}

template <class M, class G>
void BM_forward_dynamics(benchmark::State& st) {
  const std::vector<BenchState>& table = states<M>();
  const typename G::Parameters p{};
  double qdd[G::kNumJoints];
  std::size_t i = 0;
  for (auto _ : st) {
    const BenchState& s = table[i++ & kStateMask];
    G::forward_dynamics(s.q.data(), s.qd.data(), s.u.data(), p, qdd);
    benchmark::DoNotOptimize(qdd);
  }
}

template <class M, bool kAba>
void BM_rbc(benchmark::State& st) {
  const std::vector<BenchState>& table = states<M>();
  const RigidBodyModel& c = chain<M>();
  RigidBodyData d(c);
  Eigen::VectorXd qdd(M::kJoints);
  std::size_t i = 0;
  for (auto _ : st) {
    const BenchState& s = table[i++ & kStateMask];
    if (kAba)
      c.forward_dynamics_aba(d, s.q, s.qd, s.u, qdd);
    else
      c.forward_dynamics(d, s.q, s.qd, s.u, qdd);
    benchmark::DoNotOptimize(qdd.data());
    benchmark::ClobberMemory();
  }
}

// --- jacobians/<model>/… -----------------------------------------------------------------

template <class M, class G>
void BM_dynamics_jacobians(benchmark::State& st) {
  const std::vector<BenchState>& table = states<M>();
  const typename G::Parameters p{};
  double xdot[G::kNumStates], A[G::kNumStates * G::kNumStates],
      B[G::kNumStates * G::kNumInputs];
  std::size_t i = 0;
  for (auto _ : st) {
    const BenchState& s = table[i++ & kStateMask];
    G::dynamics_jacobians(s.x.data(), s.u.data(), p, xdot, A, B);
    benchmark::DoNotOptimize(xdot);
    benchmark::DoNotOptimize(A);
    benchmark::DoNotOptimize(B);
  }
}

template <class M, FiniteDifferenceJacobians::Method kMethod>
void BM_fd_jacobians(benchmark::State& st) {
  const std::vector<BenchState>& table = states<M>();
  FiniteDifferenceJacobians& j = fd<M>(kMethod);
  constexpr int nx = 2 * M::kJoints;
  double xdot[nx], A[nx * nx], B[nx];
  std::size_t i = 0;
  for (auto _ : st) {
    const BenchState& s = table[i++ & kStateMask];
    j.evaluate(s.x.data(), s.u.data(), xdot, A, B);
    benchmark::DoNotOptimize(xdot);
    benchmark::DoNotOptimize(A);
    benchmark::DoNotOptimize(B);
  }
}

template <class M>
void register_model() {
  using G = typename M::Generated;
  using K = typename M::Baked;
  using Method = FiniteDifferenceJacobians::Method;
  const std::string f = std::string("forward/") + M::kName + "/";
  benchmark::RegisterBenchmark((f + "sympy_numbers").c_str(), BM_sympy<M, M::sympy_numbers>);
  benchmark::RegisterBenchmark((f + "sympy_params").c_str(), BM_sympy<M, M::sympy_params>);
  benchmark::RegisterBenchmark((f + "generated_dynamics").c_str(), BM_dynamics<M, G>);
  benchmark::RegisterBenchmark((f + "generated_forward_dynamics").c_str(),
                               BM_forward_dynamics<M, G>);
  benchmark::RegisterBenchmark((f + "baked_dynamics").c_str(), BM_dynamics<M, K>);
  benchmark::RegisterBenchmark((f + "baked_forward_dynamics").c_str(), BM_forward_dynamics<M, K>);
  benchmark::RegisterBenchmark((f + "rbc_crba").c_str(), BM_rbc<M, false>);
  benchmark::RegisterBenchmark((f + "rbc_aba").c_str(), BM_rbc<M, true>);
  benchmark::RegisterBenchmark((f + "trig_floor").c_str(), BM_trig_floor<M>);
  const std::string j = std::string("jacobians/") + M::kName + "/";
  benchmark::RegisterBenchmark((j + "generated_dynamics_jacobians").c_str(),
                               BM_dynamics_jacobians<M, G>);
  benchmark::RegisterBenchmark((j + "baked_dynamics_jacobians").c_str(),
                               BM_dynamics_jacobians<M, K>);
  benchmark::RegisterBenchmark((j + "rbc_crba_fd").c_str(), BM_fd_jacobians<M, Method::kCrba>);
  benchmark::RegisterBenchmark((j + "rbc_aba_fd").c_str(), BM_fd_jacobians<M, Method::kAba>);
}

// --- Agreement of the variants ------------------------------------------------------------

double relative_difference(const double* got, const double* want, int size) {
  double diff = 0.0, scale = 0.0;
  for (int i = 0; i < size; ++i) {
    diff = std::max(diff, std::abs(got[i] - want[i]));
    scale = std::max(scale, std::abs(want[i]));
  }
  return diff / std::max(scale, 1e-300);
}

template <class M>
bool check_model() {
  using G = typename M::Generated;
  using K = typename M::Baked;
  constexpr int n = M::kJoints, nx = 2 * n;
  const typename G::Parameters p{};
  const typename K::Parameters pk{};
  bool ok = true;
  double worst_qdd = 0.0, worst_jac = 0.0, worst_fd = 0.0;
  auto expect = [&](const char* what, const double* got, const double* want, int size,
                    double tol, double& worst, std::size_t state) {
    const double e = relative_difference(got, want, size);
    worst = std::max(worst, e);
    if (!(e <= tol)) {
      std::fprintf(stderr, "%s, state %zu: %s differs from the generated code by %.3g (relative)\n",
                   M::kName, state, what, e);
      ok = false;
    }
  };
  const std::vector<BenchState>& table = states<M>();
  for (std::size_t i = 0; i < table.size(); ++i) {
    const BenchState& s = table[i];
    double ref[n], got[n], xdot[nx];
    G::forward_dynamics(s.q.data(), s.qd.data(), s.u.data(), p, ref);
    G::dynamics(s.x.data(), s.u.data(), p, xdot);
    for (int k = 0; k < n; ++k) got[k] = xdot[2 * k + 1];
    expect("generated dynamics", got, ref, n, 1e-12, worst_qdd, i);
    K::forward_dynamics(s.q.data(), s.qd.data(), s.u.data(), pk, got);
    expect("baked forward_dynamics", got, ref, n, 1e-9, worst_qdd, i);
    M::sympy_numbers(s.q.data(), s.qd.data(), s.u.data(), got);
    expect("SymPy q'' (parameters as numbers)", got, ref, n, 1e-9, worst_qdd, i);
    M::sympy_params(s.q.data(), s.qd.data(), s.u.data(), got);
    expect("SymPy q'' (parameters as arguments)", got, ref, n, 1e-9, worst_qdd, i);
    Eigen::VectorXd qdd(n);
    qdd = chain<M>().forward_dynamics(s.q, s.qd, s.u);
    expect("RigidBodyModel CRBA", qdd.data(), ref, n, 1e-9, worst_qdd, i);
    qdd = chain<M>().forward_dynamics_aba(s.q, s.qd, s.u);
    expect("RigidBodyModel ABA", qdd.data(), ref, n, 1e-9, worst_qdd, i);

    double f0[nx], A0[nx * nx], B0[nx], f1[nx], A1[nx * nx], B1[nx];
    G::dynamics_jacobians(s.x.data(), s.u.data(), p, f0, A0, B0);
    expect("generated dynamics_jacobians f", f0, xdot, nx, 1e-12, worst_jac, i);
    K::dynamics_jacobians(s.x.data(), s.u.data(), pk, f1, A1, B1);
    expect("baked dynamics_jacobians A", A1, A0, nx * nx, 1e-9, worst_jac, i);
    expect("baked dynamics_jacobians B", B1, B0, nx, 1e-9, worst_jac, i);
    for (auto method : {FiniteDifferenceJacobians::Method::kCrba,
                        FiniteDifferenceJacobians::Method::kAba}) {
      fd<M>(method).evaluate(s.x.data(), s.u.data(), f1, A1, B1);
      expect("finite-difference f", f1, f0, nx, 1e-9, worst_jac, i);
      expect("finite-difference A", A1, A0, nx * nx, 1e-5, worst_fd, i);
      expect("finite-difference B", B1, B0, nx, 1e-5, worst_fd, i);
    }
  }
  std::fprintf(stderr,
               "check %-6s: all variants agree on %zu states (max relative difference: q'' "
               "%.1e, analytic Jacobians %.1e, finite differences %.1e)\n",
               M::kName, table.size(), worst_qdd, worst_jac, worst_fd);
  return ok;
}

}  // namespace
}  // namespace furuta::bench

int main(int argc, char** argv) {
  using namespace furuta::bench;
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  const bool ok = check_model<Single>() & check_model<Double>() & check_model<Triple>();
  if (!ok) {
    std::fprintf(stderr, "furuta_benchmarks: the variants disagree; nothing timed\n");
    return 1;
  }
  register_model<Single>();
  register_model<Double>();
  register_model<Triple>();
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
