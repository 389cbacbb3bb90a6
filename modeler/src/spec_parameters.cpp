// The `parameters:` mapping, --set overrides and the dependency check among derived
// parameters.
#include "spec_builder.hpp"

#include "furuta/modeler/cpp_names.hpp"

#include <algorithm>
#include <iterator>
#include <map>
#include <utility>

namespace furuta::detail {
namespace {

const SourceLocation kSetLocation{"--set", 0, 0};

std::string describe_parameters(const ExprSymbols& symbols) {
  std::vector<std::string> shown(symbols.names.begin(),
                                 symbols.names.begin() + std::min<std::size_t>(symbols.names.size(), 8));
  std::string list = join(shown);
  if (shown.size() < symbols.names.size()) list += ", …";
  return list.empty() ? "none declared" : list;
}

}  // namespace

void SpecBuilder::read_parameters(const YamlMap& root) {
  const YamlEntry* entry = root.find("parameters");
  if (entry == nullptr || entry->value.IsNull()) return;
  const YamlMap params(ctx, *entry, "parameters", {}, "the parameters mapping (NAME: value)");
  if (params.entries().size() > kMaxParameters) {
    ctx.fail(entry->key_at, "parameters",
             "at most " + std::to_string(kMaxParameters) +
                 " parameters (the limit on the number of parameters)",
             std::to_string(params.entries().size()) + " parameters");
  }

  // Declare every name first: values may refer to parameters defined further down.
  for (const YamlEntry& e : params.entries()) {
    const std::string key = params.path(e.name);
    if (!is_identifier(e.name)) {
      ctx.fail(e.key_at, key, "a parameter name that is an identifier ([A-Za-z_][A-Za-z0-9_]*)",
               "'" + e.name + "'");
    }
    if (is_reserved_name(e.name)) {
      ctx.fail(e.key_at, key,
               "a parameter name that is not reserved (pi, sin, cos, tan, sqrt, exp, log, deg, rad)",
               "'" + e.name + "'");
    }
    if (const std::string why = cpp_name_problem(e.name); !why.empty()) {
      ctx.fail(e.key_at, key, "a parameter name that can be a C++ field of generated code",
               "'" + e.name + "', " + why);
    }
    Parameter p;
    p.name = e.name;
    p.symbol = GiNaC::symbol(e.name);
    symbols.add(e.name, p.symbol);
    spec.parameters.push_back(std::move(p));
    parameter_key_at.push_back(e.key_at);
  }

  parameter_uses.resize(spec.parameters.size());
  for (std::size_t i = 0; i < params.entries().size(); ++i) {
    const YamlEntry& e = params.entries()[i];
    Parameter& p = spec.parameters[i];
    const std::string key = params.path(e.name);
    if (e.value.IsMap()) {
      const YamlMap m(ctx, e, key, {"value", "unit", "description"},
                      "a parameter ({value, unit, description})");
      const YamlEntry& v = m.require("value", "the parameter's value, an expression");
      p.value = expression(v.value, m.path("value"), v.value_at, &parameter_uses[i]);
      p.unit = m.text("unit");
      p.description = m.text("description");
    } else if (e.value.IsScalar()) {
      p.value = expression(e.value, key, e.value_at, &parameter_uses[i]);
    } else {
      ctx.fail(e.value_at, key, "a value: an expression or {value: ..., unit: ..., description: ...}",
               describe(e.value));
    }
    p.derived = !parameter_uses[i].empty();
  }
}

void SpecBuilder::apply_overrides(const std::vector<Override>& overrides) {
  for (const Override& o : overrides) {
    const std::string key = "parameters." + o.name;
    auto it = std::find_if(spec.parameters.begin(), spec.parameters.end(),
                           [&](const Parameter& p) { return p.name == o.name; });
    if (it == spec.parameters.end()) {
      std::string expected = "a parameter of " + spec.name + " (" + describe_parameters(symbols) + ")";
      const std::string hint = closest_match(o.name, symbols.names);
      if (!hint.empty()) expected += "; did you mean '" + hint + "'?";
      throw SpecError(SourceLocation{"--set", 0, 1}, key, expected, "unknown parameter '" + o.name + "'");
    }
    const std::size_t index = static_cast<std::size_t>(it - spec.parameters.begin());
    // Column: position in the NAME=VALUE text as recorded in ModelSpec::overrides.
    SourceLocation where = kSetLocation;
    where.column = static_cast<int>(o.name.size()) + 2;
    ParsedExpr parsed;
    try {
      parsed = parse_expression(o.value, symbols);
    } catch (const ExprError& e) {
      throw SpecError(YamlContext::shifted(where, e.offset), key, e.expected, e.found);
    }
    it->value = SpecExpr{parsed.value, o.value, where, key};
    parameter_uses[index] = std::move(parsed.used);
    it->derived = !parameter_uses[index].empty();
    spec.overrides.push_back(o.name + "=" + o.value);
  }
}

void SpecBuilder::check_parameter_cycles() const {
  const std::size_t n = spec.parameters.size();
  std::map<std::string, std::size_t> index;
  for (std::size_t i = 0; i < n; ++i) index[spec.parameters[i].name] = i;

  // Depth-first search from each parameter in file order, with an explicit stack (a chain of
  // n parameters is n levels deep): O(n + uses) steps. A grey node met again closes a cycle,
  // reported from the earliest parameter of the file on it.
  enum class Mark { kWhite, kGrey, kBlack };
  std::vector<Mark> mark(n, Mark::kWhite);
  std::vector<std::size_t> path;  // the grey nodes, root first
  using UseIterator = std::set<std::string>::const_iterator;
  std::vector<std::pair<std::size_t, UseIterator>> frames;  // node, its next use to follow
  for (std::size_t root = 0; root < n; ++root) {
    if (mark[root] != Mark::kWhite) continue;
    mark[root] = Mark::kGrey;
    path.push_back(root);
    frames.emplace_back(root, parameter_uses[root].begin());
    while (!frames.empty()) {
      auto& [i, next] = frames.back();
      if (next == parameter_uses[i].end()) {
        mark[i] = Mark::kBlack;
        path.pop_back();
        frames.pop_back();
        continue;
      }
      const std::size_t j = index.at(*next++);
      if (mark[j] == Mark::kGrey) {
        const auto from = std::find(path.begin(), path.end(), j);
        std::vector<std::size_t> cycle(from, path.end());
        const std::size_t first = *std::min_element(cycle.begin(), cycle.end());
        std::rotate(cycle.begin(), std::find(cycle.begin(), cycle.end(), first), cycle.end());
        std::string text;
        for (std::size_t k : cycle) text += spec.parameters[k].name + " -> ";
        text += spec.parameters[first].name;
        const Parameter& p = spec.parameters[first];
        throw SpecError(p.value.where, p.value.key,
                        "a value that does not depend on itself", "the dependency cycle " + text);
      }
      if (mark[j] == Mark::kWhite) {
        mark[j] = Mark::kGrey;
        path.push_back(j);
        frames.emplace_back(j, parameter_uses[j].begin());  // invalidates i, next
      }
    }
  }
}

void SpecBuilder::check_parameter_name(const std::string& row_name, std::size_t row) const {
  for (std::size_t i = 0; i < spec.parameters.size(); ++i) {
    if (spec.parameters[i].name == row_name) {
      ctx.fail(parameter_key_at[i], "parameters." + row_name,
               "a parameter name different from every DH row name",
               "'" + row_name + "', also the name of dh[" + std::to_string(row) + "]");
    }
  }
}

}  // namespace furuta::detail
