// ModelSpec → DhTable: the same chain with numbers.
#include "furuta/tools/dh_table_from_spec.hpp"

#include "furuta/modeler/spec.hpp"

namespace furuta {

DhTable to_dh_table(const ModelSpec& spec) {
  const GiNaC::exmap values = spec.parameter_values();
  const auto eval = [&](const SpecExpr& e) { return evaluate_with(e, values); };

  DhTable chain;
  chain.name = spec.name;
  chain.modified_dh = spec.convention == DhConvention::kModified;
  chain.gravity = eval(spec.gravity);
  chain.rows.reserve(spec.rows.size());
  for (const DhRow& row : spec.rows) {
    ChainRow out;
    out.name = row.name;
    out.revolute = row.type == JointType::kRevolute;
    out.actuated = out.revolute && row.actuated;
    out.a = eval(row.a);
    out.d = eval(row.d);
    out.alpha = eval(row.alpha);
    out.theta = eval(row.theta);
    out.friction = out.revolute ? eval(row.friction) : 0.0;
    if (out.revolute) {
      out.coulomb = eval(row.coulomb);
      out.smoothing = eval(row.smoothing);
      out.offset = eval(row.offset);
    }
    if (row.body) {
      out.has_body = true;
      out.body.mass = eval(row.body->mass);
      for (std::size_t k = 0; k < 3; ++k) out.body.com[k] = eval(row.body->com[k]);
      for (std::size_t r = 0; r < 3; ++r)
        for (std::size_t c = 0; c < 3; ++c) out.body.inertia[3 * r + c] = eval(row.body->inertia[r][c]);
    }
    chain.rows.push_back(std::move(out));
  }
  return chain;
}

}  // namespace furuta
