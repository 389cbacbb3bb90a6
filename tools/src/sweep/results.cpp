// Results files of a study; see results.hpp.
#include "furuta/tools/sweep/results.hpp"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <map>
#include <sstream>
#include <stdexcept>

#include "furuta/tools/sweep/run_plan.hpp"

namespace furuta::sweep {
namespace {

// The shortest of %.15g, %.16g, %.17g that reads back as v: exact, and 0.1 rather than
// 0.10000000000000001.
std::string num(double v) {
  if (std::isnan(v)) return "nan";
  char b[32];
  for (int digits = 15; digits <= 17; ++digits) {
    std::snprintf(b, sizeof b, "%.*g", digits, v);
    if (std::strtod(b, nullptr) == v) break;
  }
  return b;
}

std::vector<std::string> state_names(const Study& s) {
  std::vector<std::string> n;
  for (int j : s.spec.joint_rows()) {
    const std::string& name = s.spec.rows[static_cast<std::size_t>(j)].name;
    n.push_back(name);
    n.push_back(name + "_dot");
  }
  return n;
}

const char* const kOutcomeColumns[] = {"success",       "held",      "caught",           "completed",
                                       "catch_time",    "settling_time", "max_abs_u", "max_abs_u_applied",
                                       "rms_est_angles", "rms_est_rates"};

std::vector<std::string> split(const std::string& line) {
  std::vector<std::string> f;
  std::size_t start = 0;
  for (;;) {
    const std::size_t comma = line.find(',', start);
    f.push_back(line.substr(start, comma - start));
    if (comma == std::string::npos) break;
    start = comma + 1;
  }
  return f;
}

double parse_double(const std::string& t, const std::string& what) {
  if (t == "nan") return NAN;
  char* end = nullptr;
  const double v = std::strtod(t.c_str(), &end);
  if (t.empty() || *end != '\0') throw std::invalid_argument(what + ": expected a number, found '" + t + "'");
  return v;
}

double median(std::vector<double> v) {
  v.erase(std::remove_if(v.begin(), v.end(), [](double x) { return std::isnan(x); }), v.end());
  if (v.empty()) return NAN;
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

std::string target_text(const Axis& a) {
  switch (a.target) {
    case AxisTarget::kSensorNoise: return "sensor_noise";
    case AxisTarget::kActuatorNoise: return "actuator_noise";
    case AxisTarget::kCounts: return "counts";
    case AxisTarget::kSamplePeriod: return "sample_period";
    case AxisTarget::kTorqueLimit: return "torque_limit";
    case AxisTarget::kInitialState: return "initial_state";
    case AxisTarget::kParameter: return "parameters";
  }
  return "";
}

std::string axis_unit(const Axis& a, const Study& s) {
  switch (a.target) {
    case AxisTarget::kSensorNoise: return "rad";
    case AxisTarget::kActuatorNoise: return "N m";
    case AxisTarget::kCounts: return "counts/rev";
    case AxisTarget::kSamplePeriod: return "s";
    case AxisTarget::kTorqueLimit: return "N m";
    case AxisTarget::kInitialState: return a.state_index % 2 ? "rad/s" : "rad";
    case AxisTarget::kParameter:
      if (a.relative) return "relative error";
      if (const Parameter* p = s.spec.find_parameter(a.parameters.front())) return p->unit;
      return "";
  }
  return "";
}

}  // namespace

std::string csv_header(const Study& s) {
  std::string h = "run,point,replicate,seed";
  for (const Axis& a : s.axes) h += "," + a.name;
  for (const char* c : kOutcomeColumns) h += std::string(",") + c;
  for (const std::string& n : state_names(s)) h += ",final_" + n;
  return h;
}

std::string csv_row(const RunOutcome& o) {
  std::string r = std::to_string(o.run.index) + "," + std::to_string(o.run.point) + "," +
                  std::to_string(o.run.replicate) + "," + std::to_string(o.run.seed);
  for (double v : o.run.values) r += "," + num(v);
  for (bool b : {o.success, o.held, o.caught, o.completed}) r += b ? ",1" : ",0";
  for (double v : {o.catch_time, o.settling_time, o.max_abs_u, o.max_abs_u_applied, o.rms_est_angles, o.rms_est_rates})
    r += "," + num(v);
  for (Eigen::Index i = 0; i < o.final_state.size(); ++i) r += "," + num(o.final_state[i]);
  return r;
}

RunRow parse_row(const std::string& line, std::size_t num_axes) {
  const std::vector<std::string> f = split(line);
  constexpr std::size_t kOutcomes = sizeof kOutcomeColumns / sizeof kOutcomeColumns[0];
  if (f.size() < 4 + num_axes + kOutcomes)
    throw std::invalid_argument("expected at least " + std::to_string(4 + num_axes + kOutcomes) + " fields, found " +
                                std::to_string(f.size()));
  RunRow r;
  r.text = line;
  r.index = static_cast<long>(parse_double(f[0], "run"));
  r.point = static_cast<long>(parse_double(f[1], "point"));
  if (f[0] != std::to_string(r.index) || r.index < 0) throw std::invalid_argument("run: expected an index, found '" + f[0] + "'");
  for (std::size_t j = 0; j < num_axes; ++j) r.values.push_back(parse_double(f[4 + j], "axis value"));
  const std::size_t o = 4 + num_axes;
  r.success = f[o] == "1";
  r.caught = f[o + 2] == "1";
  r.catch_time = parse_double(f[o + 4], "catch_time");
  r.settling_time = parse_double(f[o + 5], "settling_time");
  r.max_abs_u = parse_double(f[o + 6], "max_abs_u");
  r.rms_est_angles = parse_double(f[o + 8], "rms_est_angles");
  return r;
}

std::pair<double, double> wilson_interval(long k, long n) {
  if (n <= 0) return {0.0, 1.0};
  const double z = 1.959964, p = double(k) / double(n), nn = double(n);
  const double denom = 1 + z * z / nn;
  const double centre = (p + z * z / (2 * nn)) / denom;
  const double half = z / denom * std::sqrt(p * (1 - p) / nn + z * z / (4 * nn * nn));
  return {std::max(0.0, centre - half), std::min(1.0, centre + half)};
}

std::string runs_csv(const Study& s, std::vector<RunRow> rows) {
  std::sort(rows.begin(), rows.end(), [](const RunRow& a, const RunRow& b) { return a.index < b.index; });
  std::string out = csv_header(s) + "\n";
  for (const RunRow& r : rows) out += r.text + "\n";
  return out;
}

std::string summary_csv(const Study& s, const std::vector<RunRow>& rows) {
  std::map<long, std::vector<const RunRow*>> points;
  for (const RunRow& r : rows) points[r.point].push_back(&r);
  std::string out = "point";
  for (const Axis& a : s.axes) out += "," + a.name;
  out += ",runs,successes,success_rate,wilson_low,wilson_high,median_catch_time,median_settling_time,"
         "median_max_abs_u,median_rms_est_angles\n";
  for (const auto& [p, runs] : points) {
    long k = 0;
    std::vector<double> c, st, u, e;
    for (const RunRow* r : runs) {
      k += r->success;
      if (r->caught) c.push_back(r->catch_time);
      st.push_back(r->settling_time);
      u.push_back(r->max_abs_u);
      e.push_back(r->rms_est_angles);
    }
    const long n = static_cast<long>(runs.size());
    const auto [lo, hi] = wilson_interval(k, n);
    out += std::to_string(p);
    for (double v : runs.front()->values) out += "," + num(v);
    out += "," + std::to_string(n) + "," + std::to_string(k) + "," + num(double(k) / double(n)) + "," + num(lo) + "," +
           num(hi) + "," + num(median(c)) + "," + num(median(st)) + "," + num(median(u)) + "," + num(median(e)) + "\n";
  }
  return out;
}

std::string sidecar_json(const Study& s, const std::string& backend) {
  using nlohmann::ordered_json;
  ordered_json j;
  j["format"] = "furuta-sweep-results";
  j["format_version"] = 1;
  std::error_code ec;
  const std::filesystem::path study_file = std::filesystem::weakly_canonical(s.source_path, ec);
  const std::filesystem::path spec_file = std::filesystem::weakly_canonical(s.spec_path, ec);
  j["study"] = {{"name", s.name}, {"description", s.description}, {"file", study_file.string()},
                {"hash", study_hash(s)}};
  j["spec"] = {{"name", s.spec.name}, {"file", spec_file.string()}};
  const char* kinds[] = {"balance", "swingup", "exported"};
  j["controller"] = kinds[static_cast<int>(s.controller)];
  j["model_backend"] = backend;
  j["integrator"] = s.explicit_rk ? "erk" : "cvode";
  j["duration_s"] = s.duration;
  j["sample_period_s"] = s.sample_period;
  j["seed"] = s.seed;
  j["seeds_per_point"] = s.seeds;
  const char* methods[] = {"grid", "latin-hypercube", "monte-carlo"};
  j["sampling"] = {{"method", methods[static_cast<int>(s.sampling)]}, {"points", num_points(s)}};
  j["runs"] = num_runs(s);
  ordered_json base;
  base["sensor_noise"] = s.sensor_noise;
  base["actuator_noise"] = s.actuator_noise;
  if (s.counts) base["counts"] = *s.counts;
  if (s.torque_limit) base["torque_limit"] = *s.torque_limit;
  j["base"] = base;
  ordered_json axes = ordered_json::array();
  for (const Axis& a : s.axes) {
    ordered_json x;
    x["name"] = a.name;
    x["sets"] = target_text(a);
    if (!a.parameters.empty()) x["parameters"] = a.parameters;
    if (a.target == AxisTarget::kInitialState) x["state_index"] = a.state_index;
    if (a.target == AxisTarget::kParameter) x["as"] = a.relative ? "relative" : "absolute";
    x["unit"] = axis_unit(a, s);
    if (!a.values.empty()) x["values"] = a.values;
    if (a.has_range) x["range"] = {{"from", a.from}, {"to", a.to}, {"scale", a.log_scale ? "log" : "linear"}};
    axes.push_back(x);
  }
  j["axes"] = axes;
  ordered_json success;
  success["band_rad"] = s.success.band;
  success["hold_s"] = s.success.hold;
  if (s.success.max_torque) success["max_torque"] = *s.success.max_torque;
  if (s.success.catch_before) success["catch_before_s"] = *s.success.catch_before;
  j["success"] = success;
  ordered_json cols = ordered_json::array();
  auto col = [&](const std::string& n, const std::string& unit, const std::string& what) {
    cols.push_back({{"name", n}, {"unit", unit}, {"description", what}});
  };
  col("run", "", "run index, 0 ... runs - 1");
  col("point", "", "grid or sample point");
  col("replicate", "", "seed replicate of the point, 0 ... seeds_per_point - 1");
  col("seed", "", "the plant's noise seed, derived from the study's seed and the run index");
  for (const Axis& a : s.axes) col(a.name, axis_unit(a, s), "axis value (" + target_text(a) + ")");
  col("success", "0/1", "held, within max_torque and caught before catch_before where given");
  col("held", "0/1", "every pendulum link within band of upright over the last hold seconds");
  col("caught", "0/1", "entered the catch or balance mode");
  col("completed", "0/1", "ran for the whole duration (not stopped by a runaway or a failure)");
  col("catch_time", "s", "first sample in the catch or balance mode (nan: never)");
  col("settling_time", "s", "from then on every pendulum link within 0.02 rad and 0.2 rad/s (nan: never)");
  col("max_abs_u", "N m", "largest commanded torque");
  col("max_abs_u_applied", "N m", "largest applied torque (saturated, with the actuator noise)");
  col("rms_est_angles", "rad", "RMS estimation error of the joint angles");
  col("rms_est_rates", "rad/s", "RMS estimation error of the joint rates");
  for (const std::string& n : state_names(s)) col("final_" + n, n.size() > 4 && n.substr(n.size() - 4) == "_dot" ? "rad/s" : "rad", "state at the end");
  j["columns"] = cols;
  j["files"] = {{"runs", "runs.csv"}, {"summary", "summary.csv"}};
  return j.dump(2) + "\n";
}

}  // namespace furuta::sweep
