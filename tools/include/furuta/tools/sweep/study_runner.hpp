// Running the runs of a study: one closed-loop simulation per RunPoint, its outcome, and a
// pool of threads that runs many.
//
// A run: the plant (the study's spec with the run's parameters, PlantConfig with the run's
// sample period T, σ_v, σ_w, counts, torque limit and seed; ARKODE's explicit RK or CVODE)
// from the run's initial state for the study's duration, in closed loop with the study's
// controller designed on the nominal spec at the run's T and torque limit (study.hpp). The
// outcome (pendulum links = joints 1 … nq−1, angles wrapped to (−π, π]):
//   held           the run completed and every pendulum link was within `band` of upright in
//                  every sample with t ≥ duration − hold, and at the end
//   caught, catch_time   the first sample in the catch or balance mode (balance: t = 0)
//   settling_time  the first t_k from which every pendulum link stays within 0.02 rad of
//                  upright and 0.2 rad/s (NaN if never)
//   max_abs_u, max_abs_u_applied   max_k |u(k)|, |τ(k)| (commanded, applied)
//   rms_est_angles, rms_est_rates  √(mean over samples and joints of (x̂ − x)²), angles and rates
//   success        held, and |u| ≤ max_torque and caught before catch_before where given
//   final_state    x at the end
// A run whose plant or controller fails (the state ran away, an integrator failure, an
// estimate gone non-finite) ends early: completed = false, not a success (a controller that
// refused its numbers leaves only the state where it stopped; the other figures are NaN).
#pragma once

#include <Eigen/Dense>

#include <atomic>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "furuta/tools/sweep/run_plan.hpp"
#include "furuta/tools/sweep/study.hpp"

namespace furuta::sweep {

struct RunOutcome {
  RunPoint run;
  bool success = false, held = false, caught = false, completed = false;
  double catch_time = 0, settling_time = 0, max_abs_u = 0, max_abs_u_applied = 0;
  double rms_est_angles = 0, rms_est_rates = 0;
  Eigen::VectorXd final_state;
};

/// How the plant's and the controller's dynamics are evaluated: the generated C++ compiled
/// by the host compiler and loaded (kCompiled), the same kernels interpreted (kInterpreted),
/// or compiled when a compiler works and interpreted otherwise (kAuto).
enum class ModelBackend { kAuto, kCompiled, kInterpreted };

class StudyRunner {
 public:
  /// Derives the model, checks the axes against it (a parameter the dynamics do not use is a
  /// SpecError at the axis), and prepares the controller's design for the study's nominal
  /// settings. @throws SpecError, std::runtime_error (a compile failure with kCompiled).
  StudyRunner(const Study& study, ModelBackend backend = ModelBackend::kAuto);
  ~StudyRunner();
  StudyRunner(const StudyRunner&) = delete;
  StudyRunner& operator=(const StudyRunner&) = delete;

  const Study& study() const;
  /// "compiled" or "interpreted".
  std::string backend() const;

  /// A worker owns a copy of the plant's model (its parameters are the run's); one per
  /// thread. Runs are independent: the same RunPoint gives the same outcome bit for bit.
  class Worker {
   public:
    virtual ~Worker() = default;
    virtual RunOutcome run(const RunPoint& point) = 0;
  };
  std::unique_ptr<Worker> make_worker() const;

  struct Impl;

 private:
  std::unique_ptr<Impl> impl_;
};

/// Runs `runs` on `threads` worker threads (each its own Worker), handing them out in order;
/// `done` is called once per finished run, serialised (never two at once), in the order runs
/// finish. Once `stop` is set no further run starts; runs in progress finish and are
/// reported. Returns the number of runs reported. The first exception a run throws (other
/// than the plant's or controller's failures, which end a run early) stops the pool and is
/// rethrown.
long run_parallel(const StudyRunner& runner, const std::vector<RunPoint>& runs, int threads,
                  const std::atomic<bool>& stop, const std::function<void(const RunOutcome&)>& done);

}  // namespace furuta::sweep
