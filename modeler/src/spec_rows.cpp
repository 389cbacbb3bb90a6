// The `dh:` table: rows (revolute joints and fixed transforms) and the bodies attached to
// their frames.
#include "spec_builder.hpp"

namespace furuta::detail {
namespace {

const std::vector<std::string> kRowKeys = {"name",  "type",     "a",        "d",   "alpha",
                                           "theta", "actuated", "friction", "link"};
const std::vector<std::string> kFrictionKeys = {"viscous", "coulomb", "smoothing", "offset"};
const std::vector<std::string> kLinkKeys = {"mass", "com", "inertia"};
const std::vector<std::string> kInertiaKeys = {"xx", "yy", "zz", "xy", "xz", "yz"};

std::string indexed(const std::string& path, std::size_t i) {
  return path + "[" + std::to_string(i) + "]";
}

}  // namespace

void SpecBuilder::read_rows(const YamlMap& root) {
  const YamlEntry& table = root.require("dh", "the DH table, a list of rows");
  dh_key_at = table.key_at;
  require_list(ctx, table.value, "dh", "DH rows ({name: ..., type: ..., a: ..., ...})",
               table.value_at, false);
  if (table.value.size() > kMaxDhRows) {
    ctx.fail(table.key_at, "dh",
             "at most " + std::to_string(kMaxDhRows) + " DH rows (the limit on the chain's length)",
             std::to_string(table.value.size()) + " rows");
  }

  for (std::size_t i = 0; i < table.value.size(); ++i) {
    const YAML::Node node = table.value[i];
    const std::string path = indexed("dh", i);
    const YamlMap map(ctx, node, path, kRowKeys, "a DH row", table.value_at);
    DhRow row;
    row.where = map.where();

    const YamlEntry& name = map.require("name", "the joint or row name");
    if (!name.value.IsScalar() || !is_identifier(name.value.Scalar()) ||
        is_reserved_name(name.value.Scalar())) {
      ctx.fail(name.value_at, map.path("name"), "an identifier that is not a reserved name",
               describe(name.value));
    }
    row.name = name.value.Scalar();
    check_parameter_name(row.name, i);
    if (const int other = find_row(row.name); other >= 0) {
      ctx.fail(name.value_at, map.path("name"), "a unique row name",
               "'" + row.name + "', already the name of dh[" + std::to_string(other) + "] (line " +
                   std::to_string(spec.rows[static_cast<std::size_t>(other)].where.line) + ")");
    }

    if (const YamlEntry* type = map.find("type")) {
      const std::string value = map.text("type");
      if (value == "fixed") {
        row.type = JointType::kFixed;
      } else if (value != "revolute") {
        std::string expected = "revolute or fixed";
        const std::string hint = closest_match(value, {"revolute", "fixed"});
        if (!hint.empty()) expected += " (did you mean '" + hint + "'?)";
        ctx.fail(type->value_at, map.path("type"), expected, describe(type->value));
      }
    }
    row.a = optional_expression(map, "a");
    row.d = optional_expression(map, "d");
    row.alpha = optional_expression(map, "alpha");
    row.theta = optional_expression(map, "theta");

    if (row.type == JointType::kFixed) {
      for (const char* key : {"actuated", "friction"}) {
        if (const YamlEntry* e = map.find(key)) {
          ctx.fail(e->key_at, map.path(key),
                   std::string("no '") + key + "' on a fixed row (only revolute joints have it)",
                   std::string("'") + key + "' on the fixed row '" + row.name + "'");
        }
      }
    } else {
      row.actuated = map.boolean("actuated", false);
    }
    read_friction(map, row);  // a fixed row: the defaults, which keep their keys

    if (const YamlEntry* link = map.find("link")) row.body = read_body(*link, map.path("link"));
    spec.rows.push_back(std::move(row));
  }
}

void SpecBuilder::read_friction(const YamlMap& map, DhRow& row) const {
  const std::string path = map.path("friction");
  const auto defaulted = [&](const std::string& key, const GiNaC::ex& value) {
    SpecExpr e;
    e.value = value;
    e.where = SourceLocation{ctx.file(), 0, 0};
    e.key = path + "." + key;
    return e;
  };
  row.coulomb = defaulted("coulomb", 0);
  row.smoothing = defaulted("smoothing", GiNaC::numeric(1, 100));
  row.offset = defaulted("offset", 0);
  const YamlEntry* entry = map.find("friction");
  if (entry == nullptr || entry->value.IsScalar()) {
    row.friction = optional_expression(map, "friction");  // the viscous coefficient, or 0
    return;
  }
  if (!entry->value.IsMap()) {
    ctx.fail(entry->value_at, path,
             "a viscous coefficient or a mapping {viscous, coulomb, smoothing, offset}",
             describe(entry->value));
  }
  const YamlMap f(ctx, *entry, path, kFrictionKeys,
                  "a friction mapping {viscous, coulomb, smoothing, offset}");
  row.friction = optional_expression(f, "viscous");
  if (f.find("coulomb") != nullptr) row.coulomb = optional_expression(f, "coulomb");
  if (f.find("smoothing") != nullptr) row.smoothing = optional_expression(f, "smoothing");
  if (f.find("offset") != nullptr) row.offset = optional_expression(f, "offset");
}

Body SpecBuilder::read_body(const YamlEntry& entry, const std::string& path) const {
  const YamlMap map(ctx, entry, path, kLinkKeys, "a link ({mass, com, inertia})");
  Body body;
  body.where = entry.key_at;
  body.mass = required_expression(map, "mass", "the link's mass in kg");

  const std::string com_path = map.path("com");
  for (std::size_t k = 0; k < 3; ++k) {
    body.com[k].key = indexed(com_path, k);
    body.com[k].where = SourceLocation{ctx.file(), 0, 0};
  }
  if (const YamlEntry* com = map.find("com")) {
    require_list(ctx, com->value, com_path, "3 expressions [x, y, z]", com->value_at, false);
    if (com->value.size() != 3) {
      ctx.fail(com->value_at, com_path, "3 coordinates [x, y, z]",
               std::to_string(com->value.size()) + " items");
    }
    for (std::size_t k = 0; k < 3; ++k)
      body.com[k] = expression(com->value[k], indexed(com_path, k), com->value_at);
  }

  const std::string inertia_path = map.path("inertia");
  for (std::size_t r = 0; r < 3; ++r) {
    for (std::size_t c = 0; c < 3; ++c) {
      body.inertia[r][c].key = indexed(indexed(inertia_path, r), c);
      body.inertia[r][c].where = SourceLocation{ctx.file(), 0, 0};
    }
  }
  body.inertia_where = SourceLocation{ctx.file(), 0, 0};
  if (const YamlEntry* inertia = map.find("inertia")) {
    body.inertia_where = inertia->value_at;
    read_inertia(*inertia, inertia_path, body);
  }
  return body;
}

void SpecBuilder::read_inertia(const YamlEntry& entry, const std::string& path, Body& body) const {
  const YAML::Node& node = entry.value;
  if (node.IsMap()) {
    const YamlMap map(ctx, entry, path, kInertiaKeys, "an inertia tensor {xx, yy, zz, xy, xz, yz}");
    const std::size_t rows[] = {0, 1, 2, 0, 0, 1};
    const std::size_t cols[] = {0, 1, 2, 1, 2, 2};
    for (std::size_t k = 0; k < 6; ++k) {
      if (map.find(kInertiaKeys[k]) == nullptr) {
        body.inertia[rows[k]][cols[k]].key = map.path(kInertiaKeys[k]);
        body.inertia[cols[k]][rows[k]].key = map.path(kInertiaKeys[k]);
        continue;
      }
      const SpecExpr e = optional_expression(map, kInertiaKeys[k]);
      body.inertia[rows[k]][cols[k]] = e;
      body.inertia[cols[k]][rows[k]] = e;
    }
    return;
  }
  const std::string what = "an inertia tensor: a 3x3 list of lists or {xx, yy, zz, xy, xz, yz}";
  if (!node.IsSequence()) ctx.fail(entry.value_at, path, what, describe(node));
  if (node.size() != 3) ctx.fail(entry.value_at, path, what, std::to_string(node.size()) + " rows");
  for (std::size_t r = 0; r < 3; ++r) {
    const std::string row_path = indexed(path, r);
    const YAML::Node row = node[r];
    SourceLocation row_at = ctx.at(row);
    if (row_at.line == 0) row_at = entry.value_at;
    if (!row.IsSequence() || row.size() != 3) {
      ctx.fail(row_at, row_path, "a row of 3 expressions",
               row.IsSequence() ? std::to_string(row.size()) + " items" : describe(row));
    }
    for (std::size_t c = 0; c < 3; ++c)
      body.inertia[r][c] = expression(row[c], indexed(row_path, c), row_at);
  }
}

}  // namespace furuta::detail
