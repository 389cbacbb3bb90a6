// Reading a study file (docs/sweeps.md); see study.hpp.
#include "furuta/tools/sweep/study.hpp"

#include <yaml-cpp/yaml.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>
#include <stdexcept>

#include "furuta/modeler/expression_parser.hpp"
#include "furuta/modeler/spec_yaml.hpp"
#include "yaml_number.hpp"

namespace furuta::sweep {
namespace {

using detail::YamlContext;
using detail::YamlEntry;
using detail::YamlMap;

const std::vector<std::string> kSettingAxes = {"sensor_noise", "actuator_noise", "counts",
                                               "sample_period", "torque_limit"};

std::string read_text(const std::string& path, const std::string& what) {
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec)) throw std::runtime_error(path + ": is a directory, expected " + what);
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error("cannot read " + what + " " + path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

std::string resolve(const std::string& study_path, const std::string& p) {
  const std::filesystem::path f(p);
  if (f.is_absolute()) return p;
  return (std::filesystem::path(study_path).parent_path() / f).lexically_normal().string();
}

class Reader {
 public:
  Reader(const std::string& text, const std::string& file) : text_(text), ctx_(file, text_) {}

  Study read() {
    Study s;
    s.source_path = ctx_.file();
    s.source_text = text_;
    YAML::Node doc;
    try {
      doc = YAML::Load(text_);
    } catch (const YAML::Exception& e) {
      throw SpecError(SourceLocation{ctx_.file(), e.mark.line + 1, e.mark.column + 1}, "yaml", "valid YAML",
                      "a syntax error (" + e.msg + ")");
    }
    const SourceLocation top{ctx_.file(), 1, 1};
    if (!doc.IsDefined() || doc.IsNull()) ctx_.fail(top, "study", "a study (a mapping with spec and axes)", "an empty file");
    const YamlMap root(ctx_, doc, "",
                       {"name", "description", "spec", "set", "controller", "duration", "sample_period", "integrator",
                        "seed", "seeds", "sampling", "sensors", "actuator", "initial_state", "axes", "success",
                        "plot"},
                       "a study", top);
    const YamlEntry& name = root.require("name", "the study's name (an identifier)");
    s.name = root.text("name");
    if (!detail::is_identifier(s.name))
      ctx_.fail(name.value_at, "name", "an identifier ([A-Za-z_][A-Za-z0-9_]*)", detail::describe(name.value));
    s.description = root.text("description");
    const YamlEntry& spec = root.require("spec", "the path of the spec file");
    s.spec_path = resolve(ctx_.file(), root.text("spec"));
    {
      std::error_code ec;
      if (!std::filesystem::is_regular_file(s.spec_path, ec))
        ctx_.fail(spec.value_at, "spec", "a spec file (relative paths start at the study's folder)",
                  "'" + root.text("spec") + "', which is not a file (" + s.spec_path + ")");
    }
    // The spec's overrides (as `--set NAME=VALUE`): the nominal model the controller is
    // designed on and the plant starts from.
    std::vector<Override> overrides;
    if (const YamlEntry* e = root.find("set")) {
      const YamlMap m(ctx_, *e, "set", {}, "the spec's parameters to override (NAME: VALUE)");
      for (const YamlEntry& o : m.entries()) {
        if (!o.value.IsScalar()) ctx_.fail(o.value_at, m.path(o.name), "a value (a number or an expression)", detail::describe(o.value));
        overrides.push_back(Override{o.name, o.value.Scalar()});
      }
    }
    s.spec = load_spec(s.spec_path, overrides);
    nq_ = static_cast<int>(s.spec.joint_rows().size());
    for (int j : s.spec.joint_rows()) joint_names_.push_back(s.spec.rows[static_cast<std::size_t>(j)].name);

    read_controller(root, s);
    if (const YamlEntry* e = root.find("duration")) s.duration = positive(e->value, "duration", 1e5);
    if (const YamlEntry* e = root.find("sample_period")) s.sample_period = positive(e->value, "sample_period", 1.0);
    if (const YamlEntry* e = root.find("integrator")) {
      const std::string t = root.text("integrator");
      if (t != "erk" && t != "cvode") ctx_.fail(e->value_at, "integrator", "erk or cvode", detail::describe(e->value));
      s.explicit_rk = t == "erk";
    }
    if (const YamlEntry* e = root.find("seed")) s.seed = static_cast<std::uint64_t>(whole(e->value, "seed", 0, 1e15));
    if (const YamlEntry* e = root.find("seeds")) s.seeds = static_cast<int>(whole(e->value, "seeds", 1, 1e6));
    read_sampling(root, s);
    if (const YamlEntry* e = root.find("sensors")) {
      const YamlMap m(ctx_, *e, "sensors", {"noise", "counts"}, "the sensors' settings");
      if (const YamlEntry* n = m.find("noise")) s.sensor_noise = non_negative(n->value, m.path("noise"));
      if (const YamlEntry* n = m.find("counts")) s.counts = static_cast<long>(whole(n->value, m.path("counts"), 0, 1e9));
    }
    if (const YamlEntry* e = root.find("actuator")) {
      const YamlMap m(ctx_, *e, "actuator", {"noise", "torque_limit"}, "the actuator's settings");
      if (const YamlEntry* n = m.find("noise")) s.actuator_noise = non_negative(n->value, m.path("noise"));
      if (const YamlEntry* n = m.find("torque_limit")) s.torque_limit = positive(n->value, m.path("torque_limit"), 1e6);
    }
    if (const YamlEntry* e = root.find("initial_state")) {
      if (!e->value.IsSequence() || e->value.size() != static_cast<std::size_t>(2 * nq_))
        ctx_.fail(e->value_at, "initial_state",
                  "a list of " + std::to_string(2 * nq_) + " numbers (x = [q0, q0_dot, q1, q1_dot, ...])",
                  detail::describe(e->value));
      Eigen::VectorXd x(2 * nq_);
      for (int i = 0; i < 2 * nq_; ++i)
        x[i] = detail::yaml_number(ctx_, e->value[static_cast<std::size_t>(i)], "initial_state[" + std::to_string(i) + "]");
      s.initial_state = x;
    }
    read_axes(root, s);
    read_success(root, s);
    read_plot(root, s);
    return s;
  }

 private:
  double positive(const YAML::Node& n, const std::string& key, double max) {
    const double v = detail::yaml_number(ctx_, n, key);
    if (!(v > 0 && v <= max))
      ctx_.fail(ctx_.content_at(n), key, "a number in (0, " + fmt(max) + "]", detail::describe(n));
    return v;
  }
  double non_negative(const YAML::Node& n, const std::string& key) {
    const double v = detail::yaml_number(ctx_, n, key);
    if (!(v >= 0)) ctx_.fail(ctx_.content_at(n), key, "a number >= 0", detail::describe(n));
    return v;
  }
  double whole(const YAML::Node& n, const std::string& key, double lo, double hi) {
    const double v = detail::yaml_number(ctx_, n, key);
    if (!(v >= lo && v <= hi && v == std::floor(v)))
      ctx_.fail(ctx_.content_at(n), key, "a whole number in [" + fmt(lo) + ", " + fmt(hi) + "]", detail::describe(n));
    return v;
  }
  static std::string fmt(double v) {
    char b[32];
    std::snprintf(b, sizeof b, "%g", v);
    return b;
  }

  void read_controller(const YamlMap& root, Study& s) {
    const YamlEntry* e = root.find("controller");
    if (!e) return;
    auto kind = [&](const YAML::Node& n, const SourceLocation& at, const std::string& key) {
      const std::string t = n.IsScalar() ? n.Scalar() : "";
      if (t == "balance") return ControllerKind::kBalance;
      if (t == "swingup") return ControllerKind::kSwingUp;
      if (t == "exported") return ControllerKind::kExported;
      ctx_.fail(at, key, "balance, swingup or exported", detail::describe(n));
    };
    if (e->value.IsScalar()) {
      s.controller = kind(e->value, e->value_at, "controller");
      if (s.controller == ControllerKind::kExported) s.config = default_controller_config();
      return;
    }
    const YamlMap m(ctx_, *e, "controller", {"kind", "q_diag", "r", "config"}, "the controller");
    const YamlEntry& k = m.require("kind", "balance, swingup or exported");
    s.controller = kind(k.value, k.value_at, m.path("kind"));
    const bool exported = s.controller == ControllerKind::kExported;
    if (const YamlEntry* q = m.find("q_diag")) {
      if (exported) ctx_.fail(q->key_at, m.path("q_diag"), "no LQR weights here (the exported controller's are in its config)", "q_diag");
      if (!q->value.IsSequence() || q->value.size() != static_cast<std::size_t>(2 * nq_))
        ctx_.fail(q->value_at, m.path("q_diag"), "a list of " + std::to_string(2 * nq_) + " weights >= 0",
                  detail::describe(q->value));
      for (std::size_t i = 0; i < q->value.size(); ++i)
        s.q_diag.push_back(non_negative(q->value[i], m.path("q_diag") + "[" + std::to_string(i) + "]"));
    }
    if (const YamlEntry* r = m.find("r")) {
      if (exported) ctx_.fail(r->key_at, m.path("r"), "no LQR weight here (the exported controller's is in its config)", "r");
      s.r = positive(r->value, m.path("r"), 1e12);
    }
    if (const YamlEntry* c = m.find("config")) {
      if (!exported) ctx_.fail(c->key_at, m.path("config"), "a config only with kind: exported", "config");
      s.config_path = resolve(ctx_.file(), m.text("config"));
      std::error_code ec;
      if (!std::filesystem::is_regular_file(s.config_path, ec))
        ctx_.fail(c->value_at, m.path("config"), "a controller config file", "'" + m.text("config") + "', which is not a file");
      s.config = load_controller_config(s.config_path);
    } else if (exported) {
      s.config = default_controller_config();
    }
  }

  void read_sampling(const YamlMap& root, Study& s) {
    const YamlEntry* e = root.find("sampling");
    if (!e) return;
    if (e->value.IsScalar()) {
      if (e->value.Scalar() != "grid")
        ctx_.fail(e->value_at, "sampling", "grid, or {method: latin-hypercube | monte-carlo, samples: N}",
                  detail::describe(e->value));
      return;
    }
    const YamlMap m(ctx_, *e, "sampling", {"method", "samples"}, "the sampling");
    const YamlEntry& method = m.require("method", "grid, latin-hypercube or monte-carlo");
    const std::string t = m.text("method");
    if (t == "grid") s.sampling = Sampling::kGrid;
    else if (t == "latin-hypercube") s.sampling = Sampling::kLatinHypercube;
    else if (t == "monte-carlo") s.sampling = Sampling::kMonteCarlo;
    else ctx_.fail(method.value_at, m.path("method"), "grid, latin-hypercube or monte-carlo", detail::describe(method.value));
    const YamlEntry* n = m.find("samples");
    if (s.sampling == Sampling::kGrid) {
      if (n) ctx_.fail(n->key_at, m.path("samples"), "no samples for a grid (it has every combination)", "samples");
      return;
    }
    if (!n) ctx_.fail(m.where(), m.path("samples"), "the number of random points", "nothing");
    s.samples = static_cast<int>(whole(n->value, m.path("samples"), 1, 1e8));
    samples_at_ = n->value_at;
  }

  // The axis's target from its `set`: a setting, initial_state.<state>, or spec parameters.
  void read_target(const YamlEntry& set, const std::string& key, Axis& a, const Study& s) {
    std::vector<std::pair<std::string, SourceLocation>> names;
    if (set.value.IsSequence()) {
      if (set.value.size() == 0) ctx_.fail(set.value_at, key, "a setting or spec parameter names", "an empty list");
      for (std::size_t i = 0; i < set.value.size(); ++i) {
        if (!set.value[i].IsScalar()) ctx_.fail(ctx_.at(set.value[i]), key + "[" + std::to_string(i) + "]", "a spec parameter's name", detail::describe(set.value[i]));
        names.emplace_back(set.value[i].Scalar(), ctx_.content_at(set.value[i]));
      }
    } else if (set.value.IsScalar()) {
      names.emplace_back(set.value.Scalar(), set.value_at);
    } else {
      ctx_.fail(set.value_at, key, "a setting or spec parameter names", detail::describe(set.value));
    }
    const std::string& first = names.front().first;
    static const std::vector<AxisTarget> settings = {AxisTarget::kSensorNoise, AxisTarget::kActuatorNoise,
                                                     AxisTarget::kCounts, AxisTarget::kSamplePeriod,
                                                     AxisTarget::kTorqueLimit};
    for (std::size_t i = 0; i < kSettingAxes.size(); ++i)
      if (first == kSettingAxes[i]) {
        if (names.size() > 1) ctx_.fail(set.value_at, key, "one setting per axis", "a list");
        a.target = settings[i];
        a.integer = a.target == AxisTarget::kCounts;
        a.name = first;
        return;
      }
    const std::string prefix = "initial_state.";
    if (first.rfind(prefix, 0) == 0) {
      if (names.size() > 1) ctx_.fail(set.value_at, key, "one state per axis", "a list");
      const std::string state = first.substr(prefix.size());
      std::vector<std::string> states;
      for (const std::string& j : joint_names_) states.push_back(j), states.push_back(j + "_dot");
      for (std::size_t i = 0; i < states.size(); ++i)
        if (states[i] == state) {
          a.target = AxisTarget::kInitialState;
          a.state_index = static_cast<int>(i);
          a.name = first;
          return;
        }
      ctx_.fail(set.value_at, key, "initial_state.<state>, a state of " + s.spec.name + " (" + detail::join(states) + ")",
                "'" + first + "'");
    }
    a.target = AxisTarget::kParameter;
    for (const auto& [n, at] : names) {
      const Parameter* p = s.spec.find_parameter(n);
      if (!p) {
        std::vector<std::string> known = kSettingAxes;
        known.push_back("initial_state.<state>");
        for (const Parameter& q : s.spec.parameters)
          if (!q.derived) known.push_back(q.name);
        ctx_.fail(at, key, "a setting or an independent parameter of " + s.spec_path + " (" + detail::join(known) + ")",
                  "'" + n + "'");
      }
      if (p->derived)
        ctx_.fail(at, key, "an independent parameter (" + n + " is derived: " + p->value.text + "; set what it is made of)",
                  "'" + n + "'");
      for (const std::string& q : a.parameters)
        if (q == n) ctx_.fail(at, key, "each parameter once", "'" + n + "' twice");
      a.parameters.push_back(n);
    }
    a.name = a.parameters.size() == 1 ? a.parameters.front() : "";
  }

  void read_axes(const YamlMap& root, Study& s) {
    const YamlEntry* e = root.find("axes");
    if (!e) return;
    detail::require_list(ctx_, e->value, "axes", "axes", e->value_at, /*allow_empty=*/true);
    std::set<std::string> names, targets;
    for (std::size_t i = 0; i < e->value.size(); ++i) {
      const std::string path = "axes[" + std::to_string(i) + "]";
      const YamlMap m(ctx_, e->value[i], path, {"set", "name", "values", "range", "as"}, "an axis",
                      ctx_.at(e->value[i]));
      Axis a;
      a.where = m.where();
      read_target(m.require("set", "what the axis sets"), m.path("set"), a, s);
      if (const YamlEntry* n = m.find("name")) {
        a.name = m.text("name");
        if (!detail::is_identifier(a.name) && a.name.find('.') == std::string::npos)
          ctx_.fail(n->value_at, m.path("name"), "an identifier", detail::describe(n->value));
      } else if (a.name.empty()) {
        ctx_.fail(m.where(), m.path("name"), "a name for an axis that sets several parameters", "nothing");
      }
      if (const YamlEntry* as = m.find("as")) {
        const std::string t = m.text("as");
        if (a.target != AxisTarget::kParameter)
          ctx_.fail(as->key_at, m.path("as"), "'as' only on an axis of spec parameters", "as");
        if (t != "relative" && t != "absolute") ctx_.fail(as->value_at, m.path("as"), "relative or absolute", detail::describe(as->value));
        a.relative = t == "relative";
      }
      const YamlEntry* values = m.find("values");
      const YamlEntry* range = m.find("range");
      if (!values == !range)
        ctx_.fail(values && range ? range->key_at : m.where(), m.path(values ? "range" : "values"),
                  "either values (a list) or range ({from, to, count, scale})", values ? "both" : "neither");
      if (values) {
        if (!values->value.IsSequence() || values->value.size() == 0)
          ctx_.fail(values->value_at, m.path("values"), "a list of numbers", detail::describe(values->value));
        for (std::size_t k = 0; k < values->value.size(); ++k)
          a.values.push_back(check_value(a, values->value[k], m.path("values") + "[" + std::to_string(k) + "]"));
      } else {
        const YamlMap r(ctx_, *range, m.path("range"), {"from", "to", "count", "scale"}, "a range");
        const YamlEntry& from = r.require("from", "the range's first value");
        const YamlEntry& to = r.require("to", "the range's last value");
        a.from = check_value(a, from.value, r.path("from"));
        a.to = check_value(a, to.value, r.path("to"));
        if (!(a.to > a.from)) ctx_.fail(to.value_at, r.path("to"), "a number above from (" + fmt(a.from) + ")", detail::describe(to.value));
        if (const YamlEntry* sc = r.find("scale")) {
          const std::string t = r.text("scale");
          if (t != "linear" && t != "log") ctx_.fail(sc->value_at, r.path("scale"), "linear or log", detail::describe(sc->value));
          a.log_scale = t == "log";
          if (a.log_scale && !(a.from > 0))
            ctx_.fail(from.value_at, r.path("from"), "a number > 0 (log scale)", detail::describe(from.value));
        }
        a.has_range = true;
        const YamlEntry* count = r.find("count");
        if (s.sampling == Sampling::kGrid && !count)
          ctx_.fail(r.where(), r.path("count"), "the number of grid values (a grid needs count)", "nothing");
        if (count) {
          const int n = static_cast<int>(whole(count->value, r.path("count"), 2, 1e6));
          for (int k = 0; k < n; ++k) {
            const double t = double(k) / double(n - 1);
            double v = a.log_scale ? std::exp(std::log(a.from) + t * (std::log(a.to) - std::log(a.from)))
                                   : a.from + t * (a.to - a.from);
            if (k == n - 1) v = a.to;
            if (a.integer) v = std::round(v);
            a.values.push_back(v);
          }
        }
      }
      if (!names.insert(a.name).second) ctx_.fail(m.where(), m.path("name"), "a name of its own", "'" + a.name + "', used by another axis");
      std::vector<std::string> t = a.parameters;
      if (t.empty()) t.push_back(a.target == AxisTarget::kInitialState ? "x" + std::to_string(a.state_index) : a.name);
      for (const std::string& x : t)
        if (!targets.insert(x).second)
          ctx_.fail(m.where(), m.path("set"), "a setting or parameter no other axis sets", "'" + x + "', set twice");
      s.axes.push_back(std::move(a));
    }
    long runs = s.sampling == Sampling::kGrid ? 1 : s.samples;
    if (s.sampling == Sampling::kGrid)
      for (const Axis& a : s.axes) runs = std::min<long>(kMaxRuns + 1, runs * static_cast<long>(a.values.size()));
    if (runs * s.seeds > kMaxRuns)
      ctx_.fail(e->value_at, "axes", "at most " + std::to_string(kMaxRuns) + " runs (points x seeds)",
                "more than that");
  }

  double check_value(const Axis& a, const YAML::Node& n, const std::string& key) {
    const double v = detail::yaml_number(ctx_, n, key);
    auto need = [&](bool ok, const std::string& what) {
      if (!ok) ctx_.fail(ctx_.content_at(n), key, what, detail::describe(n));
    };
    switch (a.target) {
      case AxisTarget::kSensorNoise: need(v >= 0, "a sensor noise sigma_v >= 0 (rad)"); break;
      case AxisTarget::kActuatorNoise: need(v >= 0, "an actuator noise sigma_w >= 0 (N m)"); break;
      case AxisTarget::kCounts: need(v >= 0 && v <= 1e9 && v == std::floor(v), "whole counts per revolution (0 = ideal)"); break;
      case AxisTarget::kSamplePeriod: need(v > 0 && v <= 1, "a sample period in (0, 1] s"); break;
      case AxisTarget::kTorqueLimit: need(v > 0, "a torque limit > 0 (N m)"); break;
      case AxisTarget::kParameter:
        if (a.relative) need(v > -1, "a relative error > -1 (p = p_spec (1 + e))");
        break;
      case AxisTarget::kInitialState: break;
    }
    return v;
  }

  void read_success(const YamlMap& root, Study& s) {
    const YamlEntry* e = root.find("success");
    if (!e) return;
    const YamlMap m(ctx_, *e, "success", {"band", "hold", "max_torque", "catch_before"}, "the success criteria");
    if (const YamlEntry* b = m.find("band")) s.success.band = positive(b->value, m.path("band"), M_PI);
    if (const YamlEntry* h = m.find("hold")) {
      s.success.hold = non_negative(h->value, m.path("hold"));
      if (s.success.hold > s.duration)
        ctx_.fail(h->value_at, m.path("hold"), "at most the duration (" + fmt(s.duration) + " s)", detail::describe(h->value));
    }
    if (const YamlEntry* t = m.find("max_torque")) s.success.max_torque = positive(t->value, m.path("max_torque"), 1e6);
    if (const YamlEntry* c = m.find("catch_before")) s.success.catch_before = positive(c->value, m.path("catch_before"), 1e5);
  }

  void read_plot(const YamlMap& root, Study& s) {
    const YamlEntry* e = root.find("plot");
    if (!e) {
      if (s.axes.size() >= 1) s.plot.x = s.axes[0].name;
      if (s.axes.size() >= 2) s.plot.y = s.axes[1].name;
      return;
    }
    const YamlMap m(ctx_, *e, "plot", {"x", "y", "facet"}, "the heat map's axes");
    s.plot.where = m.where();
    std::vector<std::string> names;
    for (const Axis& a : s.axes) names.push_back(a.name);
    for (const char* k : {"x", "y", "facet"}) {
      const YamlEntry* v = m.find(k);
      if (!v) continue;
      const std::string t = m.text(k);
      bool known = false;
      for (const std::string& n : names) known = known || n == t;
      if (!known) ctx_.fail(v->value_at, m.path(k), "an axis's name (" + detail::join(names) + ")", detail::describe(v->value));
      (k[0] == 'x' ? s.plot.x : k[0] == 'y' ? s.plot.y : s.plot.facet) = t;
    }
    if (s.plot.x.empty()) ctx_.fail(m.where(), m.path("x"), "the heat map's x axis", "nothing");
    if (s.plot.x == s.plot.y || (!s.plot.facet.empty() && (s.plot.facet == s.plot.x || s.plot.facet == s.plot.y)))
      ctx_.fail(m.where(), "plot", "three different axes for x, y and facet", "an axis used twice");
  }

  std::string text_;
  YamlContext ctx_;
  int nq_ = 0;
  std::vector<std::string> joint_names_;
  SourceLocation samples_at_;
};

}  // namespace

Study parse_study(const std::string& text, const std::string& path) {
  Study s = Reader(text, path).read();
  if (s.sampling != Sampling::kGrid && s.axes.empty())
    throw SpecError(SourceLocation{path, 1, 1}, "axes", "axes to sample", "none");
  return s;
}

Study load_study(const std::string& path) { return parse_study(read_text(path, "study file"), path); }

std::string study_hash(const Study& s) {
  std::uint64_t h = 1469598103934665603ULL;
  auto add = [&h](const std::string& t) {
    for (unsigned char c : t) h = (h ^ c) * 1099511628211ULL;
    h = (h ^ 0xff) * 1099511628211ULL;  // separator
  };
  add(s.source_text);
  add(s.spec.source_text);
  if (s.controller == ControllerKind::kExported && !s.config_path.empty()) add(read_text(s.config_path, "controller config"));
  char b[17];
  std::snprintf(b, sizeof b, "%016llx", static_cast<unsigned long long>(h));
  return b;
}

}  // namespace furuta::sweep
