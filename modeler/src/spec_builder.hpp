// Private: the state of one parse_spec call, shared by the spec_*.cpp parts.
//
//   spec_parser.cpp      YAML loading, top-level keys, expressions, the overall order
//   spec_parameters.cpp  parameters, --set overrides, dependency cycles
//   spec_rows.cpp        DH rows and their bodies
//   spec_devices.cpp     sensors and the actuator
//   spec_validate.cpp    structural and numeric checks on the assembled spec
#pragma once

#include "furuta/modeler/expression_parser.hpp"
#include "furuta/modeler/spec_yaml.hpp"

#include "furuta/modeler/spec.hpp"

#include <set>
#include <string>
#include <vector>

namespace furuta::detail {

class SpecBuilder {
 public:
  SpecBuilder(const std::string& text, const std::string& filename);

  /// Parses, applies the overrides and validates; throws SpecError.
  ModelSpec build(const std::vector<Override>& overrides);

  // --- expressions (spec_parser.cpp) ---
  /// The expression in a scalar node; `used` receives the parameter names it references.
  SpecExpr expression(const YAML::Node& node, const std::string& key, const SourceLocation& where,
                      std::set<std::string>* used = nullptr) const;
  /// An entry's expression (the entry must exist).
  SpecExpr expression(const YamlEntry& entry, const std::string& key) const {
    return expression(entry.value, key, entry.value_at);
  }
  /// An optional key's expression, or `fallback` (text "", line 0) when absent.
  SpecExpr optional_expression(const YamlMap& map, const std::string& key,
                               const GiNaC::ex& fallback = 0) const;
  /// A required key's expression; `what` describes it for the "missing key" message.
  SpecExpr required_expression(const YamlMap& map, const std::string& key,
                               const std::string& what) const;

  // --- parts ---
  void read_parameters(const YamlMap& root);                 // spec_parameters.cpp
  void apply_overrides(const std::vector<Override>& overrides);
  void check_parameter_cycles() const;
  /// A parameter may not share its name with a DH row (`row` = the row's index).
  void check_parameter_name(const std::string& row_name, std::size_t row) const;
  void read_rows(const YamlMap& root);                       // spec_rows.cpp
  /// The row's `friction`: an expression (the viscous coefficient) or a mapping {viscous,
  /// coulomb, smoothing, offset}; fills DhRow::friction, coulomb, smoothing, offset (defaults
  /// 0, 0, 0.01, 0, with their keys).
  void read_friction(const YamlMap& map, DhRow& row) const;
  Body read_body(const YamlEntry& link, const std::string& path) const;
  void read_inertia(const YamlEntry& entry, const std::string& path, Body& body) const;
  void read_sensors(const YamlMap& root);                    // spec_devices.cpp
  void read_actuator(const YamlMap& root);
  int joint_reference(const YamlMap& map, bool must_be_actuated) const;
  void check_structure() const;           // spec_validate.cpp
  void check_values() const;
  void check_positive(const SpecExpr& e, const GiNaC::exmap& values,
                      const std::string& expected) const;
  void check_inertia(const Body& body, const GiNaC::exmap& values) const;
  /// Every revolute joint moves inertia: the mass matrix H(q), evaluated at two generic
  /// configurations, is positive definite at one of them at least.
  void check_mass_matrix(const GiNaC::exmap& values) const;
  /// " (with --set NAME=VALUE, …)": the overrides the expressions' values depend on (directly
  /// or through derived parameters), for the message of an error they may have caused; "" if none.
  std::string override_note(const std::vector<const SpecExpr*>& exprs) const;

  /// Index of the row named `name`, or -1.
  int find_row(const std::string& name) const;
  /// "theta1, theta2" — the revolute rows' names, for messages.
  std::string revolute_names(bool actuated_only) const;

  YamlContext ctx;
  ExprSymbols symbols;
  ModelSpec spec;
  std::vector<std::set<std::string>> parameter_uses;  ///< per parameter, names referenced
  std::vector<SourceLocation> parameter_key_at;       ///< per parameter, its key
  SourceLocation dh_key_at;                           ///< the `dh:` key
};

}  // namespace furuta::detail
