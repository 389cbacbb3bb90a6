// SpecError, the ModelSpec queries, --set overrides and load_spec.
#include "furuta/modeler/spec.hpp"

#include "furuta/modeler/expression_parser.hpp"
#include "spec_builder.hpp"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace furuta {
namespace {

std::string format_error(const SourceLocation& where, const std::string& key,
                         const std::string& expected, const std::string& found) {
  std::string out = where.file;
  if (where.line > 0) {
    out += ":" + std::to_string(where.line);
    if (where.column > 0) out += ":" + std::to_string(where.column);
  }
  out += ": error: ";
  if (!key.empty()) out += key + ": ";
  return out + "expected " + expected + ", found " + found;
}

bool has_symbols(const GiNaC::ex& e) {
  for (auto it = e.preorder_begin(); it != e.preorder_end(); ++it)
    if (GiNaC::is_a<GiNaC::symbol>(*it)) return true;
  return false;
}

std::string trim(const std::string& s) {
  const auto first = s.find_first_not_of(" \t");
  if (first == std::string::npos) return "";
  return s.substr(first, s.find_last_not_of(" \t") - first + 1);
}

}  // namespace

SpecError::SpecError(SourceLocation where, std::string key, std::string expected, std::string found)
    : std::runtime_error(format_error(where, key, expected, found)),
      where_(std::move(where)),
      key_(std::move(key)),
      expected_(std::move(expected)),
      found_(std::move(found)) {}

std::vector<int> ModelSpec::joint_rows() const {
  std::vector<int> out;
  for (std::size_t i = 0; i < rows.size(); ++i)
    if (rows[i].type == JointType::kRevolute) out.push_back(static_cast<int>(i));
  return out;
}

std::vector<int> ModelSpec::actuated_joints() const {
  std::vector<int> out;
  const std::vector<int> joints = joint_rows();
  for (std::size_t k = 0; k < joints.size(); ++k)
    if (rows[static_cast<std::size_t>(joints[k])].actuated) out.push_back(static_cast<int>(k));
  return out;
}

const Parameter* ModelSpec::find_parameter(const std::string& name) const {
  for (const Parameter& p : parameters)
    if (p.name == name) return &p;
  return nullptr;
}

// Independent values first, then derived ones as their inputs become known. Rational values
// stay exact (I1 = 3/200); anything else (Pi/2, sqrt(2)) is evaluated to a float.
GiNaC::exmap ModelSpec::parameter_values() const {
  GiNaC::exmap values;
  std::vector<bool> done(parameters.size(), false);
  for (std::size_t remaining = parameters.size(); remaining > 0;) {
    bool progress = false;
    for (std::size_t i = 0; i < parameters.size(); ++i) {
      if (done[i]) continue;
      const Parameter& p = parameters[i];
      GiNaC::ex v;
      try {
        v = p.value.value.subs(values, GiNaC::subs_options::no_pattern);
        if (has_symbols(v)) continue;
        if (!(GiNaC::is_a<GiNaC::numeric>(v) && GiNaC::ex_to<GiNaC::numeric>(v).is_rational()))
          v = v.evalf();
      } catch (const std::exception& e) {
        throw SpecError(p.value.where, p.value.key, "an expression with a defined value",
                        std::string("an undefined operation (") + e.what() + ")");
      }
      values[p.symbol] = v;
      done[i] = true;
      --remaining;
      progress = true;
    }
    if (!progress) {
      const auto i = static_cast<std::size_t>(std::find(done.begin(), done.end(), false) - done.begin());
      throw SpecError(parameters[i].value.where, parameters[i].value.key,
                      "a value that does not depend on itself", "a dependency cycle");
    }
  }
  return values;
}

double ModelSpec::evaluate(const SpecExpr& e) const {
  return evaluate_with(e, parameter_values());
}

double evaluate_with(const SpecExpr& e, const GiNaC::exmap& values) {
  const std::string text = e.text.empty() ? "the default" : "'" + e.text + "'";
  GiNaC::ex v;
  try {
    v = e.value.subs(values, GiNaC::subs_options::no_pattern).evalf();
  } catch (const std::exception& ex) {
    throw SpecError(e.where, e.key, "an expression with a defined value",
                    std::string("an undefined operation in ") + text + " (" + ex.what() + ")");
  }
  if (!GiNaC::is_a<GiNaC::numeric>(v) || !GiNaC::ex_to<GiNaC::numeric>(v).is_real()) {
    std::ostringstream value;
    value << v;
    throw SpecError(e.where, e.key, "an expression with a real value", text + " = " + value.str());
  }
  const double x = GiNaC::ex_to<GiNaC::numeric>(v).to_double();
  if (!std::isfinite(x)) throw SpecError(e.where, e.key, "a finite value", text + " overflows");
  return x;
}

Override parse_override(const std::string& text) {
  const std::size_t eq = text.find('=');
  const SourceLocation where{"--set", 0, eq == std::string::npos ? 0 : static_cast<int>(eq) + 1};
  if (eq == std::string::npos) {
    throw SpecError(where, "--set", "NAME=VALUE (e.g. m2=0.2)", "'" + text + "' without '='");
  }
  Override o{trim(text.substr(0, eq)), trim(text.substr(eq + 1))};
  if (!detail::is_identifier(o.name)) {
    throw SpecError(SourceLocation{"--set", 0, 1}, "--set",
                    "NAME=VALUE with NAME a parameter name", "'" + text + "'");
  }
  if (o.value.empty()) {
    throw SpecError(where, "--set", "NAME=VALUE with an expression as VALUE",
                    "'" + text + "' without a value");
  }
  return o;
}

ModelSpec load_spec(const std::string& path, const std::vector<Override>& overrides) {
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec))
    throw std::runtime_error("cannot read spec file '" + path + "': it is a directory");
  errno = 0;
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error("cannot read spec file '" + path + "': " + std::strerror(errno));
  // Read at most one byte past the limit (a device such as /dev/zero never ends).
  std::string text(kMaxSpecBytes + 1, '\0');
  in.read(text.data(), static_cast<std::streamsize>(text.size()));
  if (in.bad()) throw std::runtime_error("cannot read spec file '" + path + "'");
  text.resize(static_cast<std::size_t>(in.gcount()));
  if (text.size() > kMaxSpecBytes)
    throw std::runtime_error("cannot read spec file '" + path + "': larger than " +
                             std::to_string(kMaxSpecBytes) + " bytes, the most a spec may have");
  return parse_spec(text, path, overrides);
}

}  // namespace furuta
