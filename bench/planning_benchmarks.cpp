// Trajectory optimisation (furuta::planning), linked into furuta_benchmarks and registered at
// start-up:
//   plan/<model>   plan_trajectory from hanging to upright with the default options (101
//                  knots, the default initial guesses, exact-Hessian IPOPT to tol 1e-10) at
//                  the motor's 5 N·m, T = 2 s (double) and 2.5 s (triple) — what
//                  `furuta plan examples/furuta_<model>.yaml` solves, on the compiled model.
// Counters: IPOPT iterations, the relative collocation defect. A solve that does not converge
// stops the benchmark with SkipWithError.
#include <benchmark/benchmark.h>

#include "furuta/runtime/model/generated_model.hpp"
#include "furuta/runtime/planning/collocation.hpp"
#include "furuta_double.hpp"
#include "furuta_triple.hpp"

namespace {

template <class M>
void BM_plan(benchmark::State& st, double duration) {
  const furuta::GeneratedModel<M> model;
  const Eigen::VectorXd from = furuta::planning_equilibrium(model, "hanging");
  const Eigen::VectorXd to = furuta::planning_equilibrium(model, "upright");
  furuta::PlanOptions o;
  o.torque_limit = 5.0;
  o.duration = duration;
  furuta::PlanResult r;
  for (auto _ : st) {
    r = furuta::plan_trajectory(model, from, to, o);
    if (!r.converged) {
      st.SkipWithError(("did not converge: " + r.status).c_str());
      return;
    }
    benchmark::DoNotOptimize(r.objective);
  }
  st.counters["iterations"] = r.iterations;
  st.counters["defect_rel"] = r.max_defect_relative;
}

bool register_planning_benchmarks() {
  benchmark::RegisterBenchmark("plan/double", BM_plan<furuta_double::Model>, 2.0)
      ->Unit(benchmark::kMillisecond)->Iterations(3);
  benchmark::RegisterBenchmark("plan/triple", BM_plan<furuta_triple::Model>, 2.5)
      ->Unit(benchmark::kMillisecond)->Iterations(3);
  return true;
}

[[maybe_unused]] const bool kRegistered = register_planning_benchmarks();

}  // namespace
