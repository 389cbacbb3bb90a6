// parse_spec: YAML text → validated ModelSpec. Loads the document, reads the top-level keys
// and drives the parts in spec_parameters.cpp, spec_rows.cpp, spec_devices.cpp and
// spec_validate.cpp (order: parameters, overrides, rows, sensors, actuator, checks).
#include "spec_builder.hpp"

#include "furuta/modeler/cpp_names.hpp"

#include <yaml-cpp/depthguard.h>
#include <yaml-cpp/yaml.h>

namespace furuta {
namespace detail {
namespace {

const std::vector<std::string> kTopLevelKeys = {
    "name", "description", "convention", "gravity", "parameters", "dh", "sensors", "actuator"};

YAML::Node load_yaml(const std::string& text, const std::string& filename) {
  try {
    return YAML::Load(text);
  } catch (const YAML::DeepRecursion& e) {
    // yaml-cpp's own bound on the nesting of collections, which its parser recurses over.
    throw SpecError(SourceLocation{filename, e.mark.line + 1, e.mark.column + 1}, "yaml",
                    "YAML collections nested less than " + std::to_string(e.depth()) +
                        " levels deep (the YAML reader's limit)",
                    "a deeper nesting");
  } catch (const YAML::ParserException& e) {
    throw SpecError(SourceLocation{filename, e.mark.line + 1, e.mark.column + 1}, "yaml",
                    "valid YAML", "a syntax error (" + e.msg + ")");
  } catch (const YAML::Exception& e) {
    throw SpecError(SourceLocation{filename, e.mark.line + 1, e.mark.column + 1}, "yaml",
                    "valid YAML", "an error (" + e.msg + ")");
  }
}

}  // namespace

SpecBuilder::SpecBuilder(const std::string& text, const std::string& filename)
    : ctx(filename, text) {
  spec.source_path = filename;
  spec.source_text = text;
}

ModelSpec SpecBuilder::build(const std::vector<Override>& overrides) {
  const YAML::Node doc = load_yaml(spec.source_text, ctx.file());
  if (!doc.IsDefined() || doc.IsNull()) {
    ctx.fail(SourceLocation{ctx.file(), 1, 1}, "", "a spec (a mapping with name, gravity and dh)",
             "an empty document");
  }
  const YamlMap root(ctx, doc, "", kTopLevelKeys, "the spec", SourceLocation{ctx.file(), 1, 1});

  const YamlEntry& name = root.require("name", "the model's name, an identifier");
  if (!name.value.IsScalar() || !is_identifier(name.value.Scalar())) {
    ctx.fail(name.value_at, "name", "an identifier ([A-Za-z_][A-Za-z0-9_]*)", describe(name.value));
  }
  if (const std::string why = cpp_name_problem(name.value.Scalar()); !why.empty()) {
    ctx.fail(name.value_at, "name", "a model name that can be the namespace of generated code",
             "'" + name.value.Scalar() + "', " + why);
  }
  spec.name = name.value.Scalar();
  spec.description = root.text("description");

  if (const YamlEntry* c = root.find("convention")) {
    const std::string value = root.text("convention");
    if (value == "modified") {
      spec.convention = DhConvention::kModified;
    } else if (value != "standard") {
      std::string expected = "standard or modified";
      const std::string hint = closest_match(value, {"standard", "modified"});
      if (!hint.empty()) expected += " (did you mean '" + hint + "'?)";
      ctx.fail(c->value_at, "convention", expected, describe(c->value));
    }
  }

  read_parameters(root);
  apply_overrides(overrides);
  check_parameter_cycles();
  spec.gravity = required_expression(root, "gravity", "the gravitational acceleration along -z0");
  read_rows(root);
  check_structure();
  read_sensors(root);
  read_actuator(root);
  check_values();
  return spec;
}

SpecExpr SpecBuilder::expression(const YAML::Node& node, const std::string& key,
                                 const SourceLocation& where, std::set<std::string>* used) const {
  if (!node.IsScalar() || node.Scalar().empty()) {
    ctx.fail(where, key, "an expression", describe(node));
  }
  SpecExpr out;
  out.text = node.Scalar();
  out.where = ctx.content_at(node);
  if (out.where.line == 0) out.where = where;
  out.key = key;
  try {
    ParsedExpr parsed = parse_expression(out.text, symbols);
    out.value = parsed.value;
    if (used != nullptr) *used = std::move(parsed.used);
  } catch (const ExprError& e) {
    ctx.fail(YamlContext::shifted(out.where, e.offset), key, e.expected, e.found);
  }
  return out;
}

SpecExpr SpecBuilder::optional_expression(const YamlMap& map, const std::string& key,
                                          const GiNaC::ex& fallback) const {
  if (const YamlEntry* e = map.find(key)) return expression(*e, map.path(key));
  SpecExpr out;
  out.value = fallback;
  out.where = SourceLocation{ctx.file(), 0, 0};
  out.key = map.path(key);
  return out;
}

SpecExpr SpecBuilder::required_expression(const YamlMap& map, const std::string& key,
                                          const std::string& what) const {
  return expression(map.require(key, what), map.path(key));
}

int SpecBuilder::find_row(const std::string& name) const {
  for (std::size_t i = 0; i < spec.rows.size(); ++i)
    if (spec.rows[i].name == name) return static_cast<int>(i);
  return -1;
}

std::string SpecBuilder::revolute_names(bool actuated_only) const {
  std::vector<std::string> names;
  for (const DhRow& r : spec.rows)
    if (r.type == JointType::kRevolute && (r.actuated || !actuated_only)) names.push_back(r.name);
  return names.empty() ? "none in the spec" : join(names);
}

}  // namespace detail

ModelSpec parse_spec(const std::string& text, const std::string& filename,
                     const std::vector<Override>& overrides) {
  return detail::SpecBuilder(text, filename).build(overrides);
}

}  // namespace furuta
