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
#include <functional>
#include <limits>
#include <queue>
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

// Substitution by a map of symbols only: GiNaC looks each node up (O(log n)) instead of first
// scanning the whole map for product patterns.
constexpr unsigned kSubsOptions =
    GiNaC::subs_options::no_pattern | GiNaC::subs_options::pattern_is_not_product;

// An upper bound on the decimal digits of the exact numbers GiNaC produces when it evaluates
// `e` with `values` substituted (the rules of the expression parser's bound: + - * add, a
// power multiplies by its exponent's magnitude rounded up; a symbol without a value counts 0,
// a float 20). One pass over the tree (GiNaC's post-order iterator, no recursion).
constexpr std::size_t kHuge = std::numeric_limits<std::size_t>::max() / 4;

std::size_t digits_bound(const GiNaC::ex& e, const GiNaC::exmap& values) {
  const auto add = [](std::size_t a, std::size_t b) { return std::min(kHuge, a + b); };
  std::vector<std::size_t> stack;
  for (auto it = e.postorder_begin(); it != e.postorder_end(); ++it) {
    const GiNaC::ex& node = *it;
    const std::size_t n = node.nops();
    std::size_t bound = 0;
    if (GiNaC::is_a<GiNaC::numeric>(node)) {
      bound = detail::number_digits(GiNaC::ex_to<GiNaC::numeric>(node));
    } else if (GiNaC::is_a<GiNaC::symbol>(node)) {
      const auto v = values.find(node);
      if (v != values.end() && GiNaC::is_a<GiNaC::numeric>(v->second))
        bound = detail::number_digits(GiNaC::ex_to<GiNaC::numeric>(v->second));
    } else if (GiNaC::is_a<GiNaC::power>(node) && GiNaC::is_a<GiNaC::numeric>(node.op(1))) {
      const double k = std::ceil(std::abs(GiNaC::ex_to<GiNaC::numeric>(node.op(1)).to_double()));
      const std::size_t base = stack[stack.size() - 2];
      bound = base == 0 ? 0 : k >= static_cast<double>(kHuge / base) ? kHuge
                                                                   : base * static_cast<std::size_t>(k);
    } else {
      for (std::size_t k = 0; k < n; ++k) bound = add(bound, stack[stack.size() - n + k]);
      bound = add(bound, n + (GiNaC::is_a<GiNaC::constant>(node) ? 20 : 0));
    }
    stack.resize(stack.size() - n);
    stack.push_back(bound);
  }
  return stack.empty() ? 0 : stack.back();
}

void check_digits(const SpecExpr& e, const GiNaC::exmap& values) {
  const std::size_t bound = digits_bound(e.value, values);
  if (bound > detail::kMaxNumberDigits) {
    throw SpecError(e.where, e.key,
                    "a value whose exact numbers have at most " +
                        std::to_string(detail::kMaxNumberDigits) +
                        " digits (the limit on exact numbers)",
                    "'" + e.text + "' with the parameter values, up to " + std::to_string(bound) +
                        " digits");
  }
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

// Kahn's algorithm: a parameter is evaluated once every parameter it uses has its value; among
// those ready, the earliest in the file first. Rational values stay exact (I1 = 3/200);
// anything else (Pi/2, sqrt(2)) is evaluated to a float.
GiNaC::exmap ModelSpec::parameter_values() const {
  const std::size_t n = parameters.size();
  std::map<GiNaC::ex, std::size_t, GiNaC::ex_is_less> index;
  for (std::size_t i = 0; i < n; ++i) index.emplace(parameters[i].symbol, i);

  // users[j]: the parameters whose value uses parameter j; missing[i]: how many of i's
  // inputs have no value yet.
  std::vector<std::vector<std::size_t>> users(n);
  std::vector<std::size_t> missing(n, 0);
  for (std::size_t i = 0; i < n; ++i) {
    std::vector<std::size_t> inputs;
    const GiNaC::ex& e = parameters[i].value.value;
    for (auto it = e.preorder_begin(); it != e.preorder_end(); ++it) {
      if (!GiNaC::is_a<GiNaC::symbol>(*it)) continue;
      const auto j = index.find(*it);
      if (j != index.end()) inputs.push_back(j->second);
    }
    std::sort(inputs.begin(), inputs.end());
    inputs.erase(std::unique(inputs.begin(), inputs.end()), inputs.end());
    for (std::size_t j : inputs) users[j].push_back(i);
    missing[i] = inputs.size();
  }

  GiNaC::exmap values;
  std::priority_queue<std::size_t, std::vector<std::size_t>, std::greater<>> ready;
  for (std::size_t i = 0; i < n; ++i)
    if (missing[i] == 0) ready.push(i);
  std::size_t evaluated = 0;
  while (!ready.empty()) {
    const std::size_t i = ready.top();
    ready.pop();
    const Parameter& p = parameters[i];
    check_digits(p.value, values);
    GiNaC::ex v;
    try {
      v = p.value.value.subs(values, kSubsOptions);
      if (!(GiNaC::is_a<GiNaC::numeric>(v) && GiNaC::ex_to<GiNaC::numeric>(v).is_rational()))
        v = v.evalf();
    } catch (const std::exception& e) {
      throw SpecError(p.value.where, p.value.key, "an expression with a defined value",
                      std::string("an undefined operation (") + e.what() + ")");
    }
    values[p.symbol] = v;
    ++evaluated;
    for (std::size_t u : users[i])
      if (--missing[u] == 0) ready.push(u);
  }
  if (evaluated < n) {
    // Left without a value: on a dependency cycle or downstream of one (parse_spec reports
    // cycles before this, with the cycle's path).
    std::size_t i = 0;
    while (missing[i] == 0) ++i;
    throw SpecError(parameters[i].value.where, parameters[i].value.key,
                    "a value that does not depend on itself", "a dependency cycle");
  }
  return values;
}

double ModelSpec::evaluate(const SpecExpr& e) const {
  return evaluate_with(e, parameter_values());
}

double evaluate_with(const SpecExpr& e, const GiNaC::exmap& values) {
  const std::string text = e.text.empty() ? "the default" : "'" + e.text + "'";
  check_digits(e, values);
  GiNaC::ex v;
  try {
    v = e.value.subs(values, kSubsOptions).evalf();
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
