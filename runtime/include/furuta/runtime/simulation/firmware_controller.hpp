// The exported controller's own code in the runtime's closed loop.
//
// CountsController is the per-sample glue between the runtime's Controller interface
// (closed_loop.hpp) and a firmware controller that reads encoder counts, whatever code runs
// behind it: FirmwareController<M, C> below (the header-only firmware controller on a model
// compiled into the program) or a controller compiled and loaded at run time
// (furuta/tools/exported_controller.hpp).
//
// Each sample: the plant's readings y (ny angles, rad, the spec's sensors in order) become
// encoder counts n_j = round((y_j − z_j) / Δ_j), Δ_j = 2π / N_j, with N_j the counts per
// revolution and z_j the zero angles (the joint angle at count 0) given at construction
// (exact for a plant that quantises with the same counts from 0); dt = t_k − t_{k−1} (the
// nominal sample period at the first sample); step_counts(counts, dt) runs the firmware code
// and returns its command: the torque is u, its estimate x̂ (as double) the logged estimate,
// and its mode the logged mode: kModeSwingUp, kModeCatch, kModeBalance (supervisor.hpp),
// kModeOpenLoop for off and fault (the planned controller's released phase is its fault
// mode). No operator stop.
//
// FirmwareController<M, C> runs firmware::ControllerFor<M, C> on the generated model struct
// M with the constants C (N_j = C::kCountsPerRev[j], z_j = C::kZeroAngle[j], the nominal
// period C::kSamplePeriod): the multi-link PlannedController
// (furuta/firmware/planned_controller.hpp) when C carries a plan's tables (C::kNumKnots), else
// the single pendulum's Controller (furuta/firmware/controller.hpp). Its dt is
// M::Scalar(t_k − t_{k−1}).
#pragma once

#include <Eigen/Dense>

#include <cmath>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "furuta/firmware/planned_controller.hpp"
#include "furuta/runtime/control/supervisor.hpp"
#include "furuta/runtime/simulation/closed_loop.hpp"

namespace furuta {

class CountsController : public Controller {
 public:
  /// What the firmware code commanded on one sample.
  struct Step {
    double torque = 0;                            ///< N·m
    firmware::Mode mode = firmware::Mode::kOff;
  };

  /// counts_per_rev N_j and zero_angles z_j (rad): one per sensor, N_j ≥ 1; num_states: the
  /// size of x̂; sample_period: the dt of the first sample, s.
  /// @throws std::invalid_argument when the sizes differ, there is no sensor or N_j < 1.
  CountsController(std::vector<std::int32_t> counts_per_rev, std::vector<double> zero_angles,
                   int num_states, double sample_period)
      : counts_per_rev_(std::move(counts_per_rev)),
        zero_angle_(std::move(zero_angles)),
        num_states_(num_states),
        sample_period_(sample_period) {
    if (counts_per_rev_.empty() || counts_per_rev_.size() != zero_angle_.size() || num_states_ < 1)
      throw std::invalid_argument("CountsController: one count and one zero angle per sensor, and a state");
    for (const std::int32_t n : counts_per_rev_)
      if (n < 1) throw std::invalid_argument("CountsController: counts per revolution must be >= 1");
    counts_.resize(counts_per_rev_.size());
  }

  ControlOutput update(double t, const Eigen::VectorXd& y) final {
    if (y.size() != num_sensors())
      throw std::invalid_argument("CountsController: " + std::to_string(num_sensors()) +
                                  " readings expected, got " + std::to_string(y.size()));
    for (int j = 0; j < num_sensors(); ++j) {
      const double delta = 2 * M_PI / static_cast<double>(counts_per_rev_[j]);
      counts_[j] = static_cast<std::int32_t>(std::lround((y[j] - zero_angle_[j]) / delta));
    }
    const double dt = started_ ? t - t_last_ : sample_period_;
    started_ = true;
    t_last_ = t;
    ControlOutput out;
    out.x_hat.resize(num_states_);
    const Step s = step_counts(counts_.data(), dt, out.x_hat.data());
    out.u = Eigen::VectorXd::Constant(1, s.torque);
    out.mode = mode(s.mode);
    return out;
  }

  int num_sensors() const { return static_cast<int>(counts_per_rev_.size()); }
  int num_states() const { return num_states_; }
  double sample_period() const { return sample_period_; }

  /// The runtime's mode of a firmware mode (see the top of this file).
  static int mode(firmware::Mode m) {
    switch (m) {
      case firmware::Mode::kSwingUp: return kModeSwingUp;
      case firmware::Mode::kCatch: return kModeCatch;
      case firmware::Mode::kBalance: return kModeBalance;
      default: return kModeOpenLoop;
    }
  }

 protected:
  /// One sample of the firmware code: counts (num_sensors()), dt (s); writes its estimate x̂
  /// after the sample to x_hat (num_states(), as double).
  virtual Step step_counts(const std::int32_t* counts, double dt, double* x_hat) = 0;

 private:
  std::vector<std::int32_t> counts_per_rev_;
  std::vector<double> zero_angle_;
  int num_states_;
  double sample_period_;
  std::vector<std::int32_t> counts_;
  double t_last_ = 0;
  bool started_ = false;
};

template <class M, class C>
class FirmwareController final : public CountsController {
 public:
  using Impl = firmware::ControllerFor<M, C>;
  using Scalar = typename M::Scalar;
  using State = typename Impl::State;
  static constexpr int kNumStates = Impl::NX;
  static constexpr int kNumSensors = Impl::NY;

  FirmwareController()
      : CountsController(std::vector<std::int32_t>(C::kCountsPerRev, C::kCountsPerRev + kNumSensors),
                         std::vector<double>(C::kZeroAngle, C::kZeroAngle + kNumSensors), kNumStates,
                         static_cast<double>(C::kSamplePeriod)) {
    Impl::reset(state_);
  }

  /// The firmware controller's state and its last command.
  const State& state() const { return state_; }
  const typename Impl::Command& last_command() const { return last_; }

 protected:
  Step step_counts(const std::int32_t* counts, double dt, double* x_hat) override {
    last_ = Impl::step(state_, counts, static_cast<Scalar>(dt), false);
    for (int i = 0; i < kNumStates; ++i) x_hat[i] = static_cast<double>(state_.x_hat[i]);
    return {static_cast<double>(last_.torque), last_.mode};
  }

 private:
  State state_{};
  typename Impl::Command last_{};
};

}  // namespace furuta
