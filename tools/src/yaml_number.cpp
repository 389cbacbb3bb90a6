#include "yaml_number.hpp"

#include <cmath>

#include "furuta/modeler/expression_parser.hpp"

namespace furuta::detail {

double yaml_number(const YamlContext& ctx, const YAML::Node& node, const std::string& key) {
  const SourceLocation at = ctx.content_at(node);
  if (!node.IsScalar()) ctx.fail(ctx.at(node), key, "a number", describe(node));
  try {
    const ParsedExpr p = parse_expression(node.Scalar(), ExprSymbols{});
    const GiNaC::ex v = p.value.evalf();
    if (GiNaC::is_a<GiNaC::numeric>(v) && GiNaC::ex_to<GiNaC::numeric>(v).is_real()) {
      const double d = GiNaC::ex_to<GiNaC::numeric>(v).to_double();
      if (!std::isfinite(d)) ctx.fail(at, key, "a finite number", describe(node));
      return d;
    }
  } catch (const ExprError& e) {
    ctx.fail(YamlContext::shifted(at, e.offset), key, e.expected, e.found);
  }
  ctx.fail(at, key, "a real number", describe(node));
}

}  // namespace furuta::detail
