// A robustness study (`furuta sweep STUDY`): a spec, a controller, the axes swept (sensor
// noise, encoder counts, sample period, actuator noise, torque limit, spec parameters as
// absolute values or relative errors, the initial state), seeds per point, a full grid or
// random sampling, the duration and what counts as success. The file format is YAML,
// documented in docs/sweeps.md; errors are SpecErrors with file, line, column, key, expected
// and found, and loading a study also loads and checks its spec (parameter and joint names,
// sizes).
//
// What each run varies, and what it does not:
//  - the plant gets the run's parameters, sensors, actuator and initial state;
//  - the controller is designed on the spec as written (the nominal model: a parameter error
//    is the model being wrong), with the run's sample period, torque limit and sensor
//    settings (a controller knows its own encoders and motor).
#pragma once

#include <Eigen/Dense>

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "furuta/modeler/spec.hpp"
#include "furuta/tools/controller_config.hpp"

namespace furuta::sweep {

/// What an axis sets.
enum class AxisTarget {
  kSensorNoise,    ///< σ_v, rad, every sensor
  kActuatorNoise,  ///< σ_w, N·m
  kCounts,         ///< encoder counts per revolution, every sensor (0 = ideal)
  kSamplePeriod,   ///< T, s (controller and plant)
  kTorqueLimit,    ///< N·m (plant saturation and the controller's limit)
  kParameter,      ///< spec parameters (one or several, set together)
  kInitialState,   ///< one entry of x(0)
};

struct Axis {
  std::string name;  ///< the results' column: the `name` key, else the `set` text
  AxisTarget target = AxisTarget::kSensorNoise;
  std::vector<std::string> parameters;  ///< kParameter: the independent spec parameters
  bool relative = false;                ///< kParameter: values are relative errors e, p = p_spec (1 + e)
  int state_index = -1;                 ///< kInitialState: index into x
  /// The grid's values (a list, or a range expanded to `count` points).
  std::vector<double> values;
  /// A range (from, to): random sampling draws from it (uniform, or log-uniform with `log`);
  /// without one it picks among `values`.
  bool has_range = false;
  double from = 0, to = 0;
  bool log_scale = false;
  bool integer = false;  ///< kCounts: values rounded to whole counts
  SourceLocation where;
};

enum class Sampling {
  kGrid,            ///< every combination of the axes' values
  kLatinHypercube,  ///< `samples` points, each axis stratified into `samples` equal bins
  kMonteCarlo,      ///< `samples` independent uniform points
};

enum class ControllerKind {
  kBalance,   ///< LQR about upright on an EKF (x̂(0) = 0), from the initial state
  kSwingUp,   ///< from hanging: single pendulum, energy swing-up (Åström–Furuta) and the switch
              ///< to LQR + EKF; two or more links, the planned swing-up (TVLQR, catch, LQR)
  kExported,  ///< the exported firmware controller of `config` (furuta generate --controller)
};

/// Success: every criterion given must hold (and the run must complete its duration).
struct SuccessCriteria {
  double band = 0.05;  ///< rad: every pendulum link within this of upright (wrapped) …
  double hold = 2.0;   ///< s: … over the last `hold` seconds, and at the end
  std::optional<double> max_torque;    ///< N·m: max |u| commanded ≤ it
  std::optional<double> catch_before;  ///< s: caught (catch or balance mode) before it
};

/// The pictures merge and the local run draw: a success-rate heat map over two axes (a panel
/// per value of `facet`, the other axes pooled) and the distribution of the catch time.
struct PlotRequest {
  std::string x, y, facet;  ///< axis names ("" = none)
  SourceLocation where;
};

struct Study {
  std::string name;         ///< identifier, the results' name
  std::string description;
  std::string source_path;  ///< as given to load_study
  std::string source_text;  ///< the study file's bytes (hashed with the spec's)
  std::string spec_path;    ///< resolved against the study file's folder
  ModelSpec spec;
  ControllerKind controller = ControllerKind::kBalance;
  std::vector<double> q_diag;  ///< LQR state weights (empty: the thesis's for the model)
  double r = 1.0;              ///< LQR input weight
  std::string config_path;     ///< kExported: the controller config (resolved), "" = defaults
  ControllerConfig config;     ///< kExported
  double duration = 10.0;      ///< s
  double sample_period = 0.01; ///< s, unless an axis sets it
  bool explicit_rk = true;     ///< plant integrator: ARKODE's explicit RK (erk) or CVODE (cvode)
  // The settings the axes do not set.
  double sensor_noise = 0.001, actuator_noise = 0.01;
  std::optional<long> counts;          ///< unset: the spec's sensors
  std::optional<double> torque_limit;  ///< unset: the spec's
  std::optional<Eigen::VectorXd> initial_state;  ///< unset: the controller's default
  std::vector<Axis> axes;
  Sampling sampling = Sampling::kGrid;
  int samples = 0;            ///< random sampling: points
  int seeds = 1;              ///< runs per point
  std::uint64_t seed = 1;     ///< the study's seed (runs' seeds and random points derive from it)
  SuccessCriteria success;
  PlotRequest plot;
};

/// The most runs a study may have (points × seeds).
inline constexpr long kMaxRuns = 100000000;

/// Reads and validates a study file and its spec. @throws SpecError (file, line, column, key,
/// expected, found; the spec's own errors are reported in the spec's file),
/// std::runtime_error when a file cannot be read.
Study load_study(const std::string& path);
/// Same, from text; `path` names the file in messages and resolves the spec's path.
Study parse_study(const std::string& text, const std::string& path);

/// A 64-bit FNV-1a hash of the study's and the spec's bytes, as 16 hex digits: results of
/// one study carry it, so that shards and journals of another are refused.
std::string study_hash(const Study& s);

}  // namespace furuta::sweep
