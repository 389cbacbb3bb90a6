#include "furuta/tools/controller_config.hpp"

#include <yaml-cpp/yaml.h>

#include <cfloat>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "furuta/modeler/spec_yaml.hpp"
#include "yaml_number.hpp"

namespace furuta {
namespace {

using detail::YamlContext;
using detail::YamlEntry;
using detail::YamlMap;

class Reader {
 public:
  Reader(const std::string& text, const std::string& file) : text_(text), ctx_(file, text_) {}

  ControllerConfig read() {
    ControllerConfig c = default_controller_config();
    c.source = ctx_.file();
    YAML::Node doc;
    try {
      doc = YAML::Load(text_);
    } catch (const YAML::Exception& e) {
      throw SpecError(SourceLocation{ctx_.file(), e.mark.line + 1, e.mark.column + 1}, "yaml",
                      "valid YAML", "a syntax error (" + e.msg + ")");
    }
    if (!doc.IsDefined() || doc.IsNull()) return c;
    const YamlMap root(ctx_, doc, "",
                       {"scalar", "sample_period", "lqr", "estimator", "swing_up", "switch",
                        "safety", "encoders"},
                       "the controller config", SourceLocation{ctx_.file(), 1, 1});
    if (const YamlEntry* e = root.find("scalar")) {
      const std::string s = root.text("scalar");
      if (s != "float" && s != "double") ctx_.fail(e->value_at, "scalar", "float or double", detail::describe(e->value));
      c.single_precision = s == "float";
    }
    c.sample_period = positive(root, "sample_period", c.sample_period);
    if (const YamlEntry* e = root.find("lqr")) {
      const YamlMap m(ctx_, *e, "lqr", {"q_diag", "r"}, "the LQR weights");
      if (const YamlEntry* q = m.find("q_diag")) {
        c.q_diag = list(*q, m.path("q_diag"), /*non_negative=*/true);
        c.q_diag_at = q->value_at;
      }
      c.r = positive(m, "r", c.r);
    }
    if (const YamlEntry* e = root.find("estimator")) {
      const YamlMap m(ctx_, *e, "estimator", {"sensor_noise", "actuator_noise", "initial_variance"},
                      "the estimator's noise");
      c.sensor_noise = non_negative(m, "sensor_noise", c.sensor_noise);
      c.actuator_noise = positive(m, "actuator_noise", c.actuator_noise);
      c.initial_variance = positive(m, "initial_variance", c.initial_variance);
    }
    if (const YamlEntry* e = root.find("swing_up")) {
      const YamlMap m(ctx_, *e, "swing_up",
                      {"law", "gain", "acceleration_limit", "centering_frequency", "centering_damping"},
                      "the swing-up");
      if (const YamlEntry* l = m.find("law")) {
        const std::string s = m.text("law");
        if (s != "thesis" && s != "astrom") ctx_.fail(l->value_at, m.path("law"), "thesis or astrom", detail::describe(l->value));
        c.swing_up.law = s == "thesis" ? ControllerConfig::SwingUpLaw::kThesis : ControllerConfig::SwingUpLaw::kAstrom;
        c.swing_up.gain = default_swing_up_gain(c.swing_up.law);
      }
      firmware::SwingUpConfig& su = c.swing_up;
      su.gain = positive(m, "gain", su.gain);
      su.acceleration_limit = positive(m, "acceleration_limit", su.acceleration_limit);
      su.centering_frequency = non_negative(m, "centering_frequency", su.centering_frequency);
      su.centering_damping = non_negative(m, "centering_damping", su.centering_damping);
    }
    if (const YamlEntry* e = root.find("switch")) {
      const YamlMap m(ctx_, *e, "switch", {"catch_angle", "catch_speed", "release_angle", "smoothing_time"},
                      "the switching thresholds");
      firmware::SupervisorConfig& sw = c.supervisor;
      sw.catch_angle = positive(m, "catch_angle", sw.catch_angle);
      sw.catch_speed = positive(m, "catch_speed", sw.catch_speed);
      sw.release_angle = positive(m, "release_angle", sw.release_angle);
      sw.smoothing_time = non_negative(m, "smoothing_time", sw.smoothing_time);
      if (sw.release_angle <= sw.catch_angle)
        ctx_.fail(m.find("release_angle") ? m.find("release_angle")->value_at : m.where(), m.path("release_angle"), "a release angle larger than the catch angle (hysteresis)",
                  std::to_string(sw.release_angle) + " <= " + std::to_string(sw.catch_angle));
    }
    if (const YamlEntry* e = root.find("safety")) {
      const YamlMap m(ctx_, *e, "safety", {"on_leaving_window", "dead_band_counts", "max_speed"},
                      "the safety settings");
      if (const YamlEntry* w = m.find("on_leaving_window")) {
        const std::string s = m.text("on_leaving_window");
        if (s != "swing_up" && s != "off") ctx_.fail(w->value_at, m.path("on_leaving_window"), "swing_up or off", detail::describe(w->value));
        c.off_on_leaving_window = s == "off";
      }
      // Counts are 32-bit (firmware/safety.hpp): a band beyond 2^30 counts is no dead band, and
      // converting a larger number to int would be undefined.
      const double band = non_negative(m, "dead_band_counts", c.dead_band_counts);
      if (band > double(1L << 30) || band != std::floor(band))
        ctx_.fail(m.find("dead_band_counts")->value_at, m.path("dead_band_counts"),
                  "a whole number of counts in [0, 2^30]", detail::describe(m.find("dead_band_counts")->value));
      c.dead_band_counts = static_cast<int>(band);
      c.max_speed = positive(m, "max_speed", c.max_speed);
    }
    if (const YamlEntry* e = root.find("encoders")) {
      const YamlMap m(ctx_, *e, "encoders", {"zero_angles"}, "the encoder settings");
      if (const YamlEntry* z = m.find("zero_angles")) {
        c.zero_angles = list(*z, m.path("zero_angles"));
        c.zero_angles_at = z->value_at;
      }
    }
    if (c.single_precision) check_float_range();
    return c;
  }

 private:
  double number(const YAML::Node& node, const std::string& key) {
    const double d = detail::yaml_number(ctx_, node, key);
    numbers_.push_back({d, ctx_.content_at(node), key, detail::describe(node)});
    return d;
  }
  double value(const YamlMap& m, const std::string& key, double fallback, double min, bool strict) {
    const YamlEntry* e = m.find(key);
    if (!e) return fallback;
    const double v = number(e->value, m.path(key));
    if (!(strict ? v > min : v >= min))
      ctx_.fail(e->value_at, m.path(key), strict ? "a positive number" : "a number >= 0", detail::describe(e->value));
    return v;
  }
  double positive(const YamlMap& m, const std::string& key, double fallback) { return value(m, key, fallback, 0, true); }
  double non_negative(const YamlMap& m, const std::string& key, double fallback) { return value(m, key, fallback, 0, false); }
  std::vector<double> list(const YamlEntry& e, const std::string& key, bool non_negative = false) {
    if (!e.value.IsSequence() || e.value.size() == 0) ctx_.fail(e.value_at, key, "a list of numbers", detail::describe(e.value));
    std::vector<double> v;
    for (size_t i = 0; i < e.value.size(); ++i) {
      const std::string k = key + "[" + std::to_string(i) + "]";
      v.push_back(number(e.value[i], k));
      if (non_negative && v.back() < 0)
        ctx_.fail(ctx_.content_at(e.value[i]), k, "a number >= 0 (a weight)", detail::describe(e.value[i]));
    }
    return v;
  }
  /// A float controller writes every number as a float literal: one beyond FLT_MAX would be
  /// inf, a non-zero one below FLT_MIN (subnormal or 0) would lose what was asked for.
  void check_float_range() const {
    for (const Number& n : numbers_) {
      const double a = std::fabs(n.value);
      if (a > double(FLT_MAX) || (a != 0 && a < double(FLT_MIN)))
        ctx_.fail(n.at, n.key, "a number a float holds (0 or " + fmt_g(FLT_MIN) + " <= |x| <= " +
                  fmt_g(FLT_MAX) + "; scalar: float)", n.text);
    }
  }
  static std::string fmt_g(double v) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.6g", v);
    return buf;
  }

  struct Number {
    double value;
    SourceLocation at;
    std::string key, text;
  };
  std::vector<Number> numbers_;  ///< every number read, for the float check at the end

  std::string text_;
  YamlContext ctx_;
};

}  // namespace

ControllerConfig default_controller_config() { return ControllerConfig{}; }

ControllerConfig parse_controller_config(const std::string& text, const std::string& filename) {
  return Reader(text, filename).read();
}

ControllerConfig load_controller_config(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error("cannot read controller config " + path);
  std::stringstream s;
  s << in.rdbuf();
  return parse_controller_config(s.str(), path);
}

}  // namespace furuta
