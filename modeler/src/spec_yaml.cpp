// Reading yaml-cpp nodes with source locations, key checks and "did you mean" hints.
#include "furuta/modeler/spec_yaml.hpp"

#include "furuta/modeler/expression_parser.hpp"

#include <algorithm>

namespace furuta::detail {

SourceLocation YamlContext::at(const YAML::Node& node) const {
  if (!node.IsDefined()) return SourceLocation{file_, 0, 0};
  const YAML::Mark mark = node.Mark();
  if (mark.line < 0 || mark.column < 0) return SourceLocation{file_, 0, 0};
  return SourceLocation{file_, mark.line + 1, mark.column + 1};
}

SourceLocation YamlContext::content_at(const YAML::Node& node) const {
  SourceLocation where = at(node);
  if (where.line == 0 || !node.IsScalar()) return where;
  const int pos = node.Mark().pos;
  if (pos >= 0 && static_cast<std::size_t>(pos) < text_.size()) {
    const char c = text_[static_cast<std::size_t>(pos)];
    if (c == '"' || c == '\'') ++where.column;
  } else if (node.Tag() == "!") {
    ++where.column;  // a quoted scalar, but the text is not at hand
  }
  return where;
}

SourceLocation YamlContext::shifted(SourceLocation where, std::size_t offset) {
  if (where.line > 0 || where.column > 0) where.column += static_cast<int>(offset);
  return where;
}

std::string describe(const YAML::Node& node) {
  if (!node.IsDefined() || node.IsNull()) return "nothing";
  if (node.IsSequence()) return "a list";
  if (node.IsMap()) return "a mapping";
  std::string text = node.Scalar();
  if (text.size() > 40) text = text.substr(0, 37) + "...";
  return "'" + text + "'";
}

std::string join(const std::vector<std::string>& words, const std::string& separator) {
  std::string out;
  for (std::size_t i = 0; i < words.size(); ++i) out += (i ? separator : "") + words[i];
  return out;
}

YamlMap::YamlMap(const YamlContext& ctx, const YamlEntry& entry, std::string map_path,
                 const std::vector<std::string>& allowed, const std::string& what)
    : ctx_(ctx), path_(std::move(map_path)), where_(entry.key_at) {
  read(entry.value, entry.value_at, allowed, what);
}

YamlMap::YamlMap(const YamlContext& ctx, const YAML::Node& node, std::string map_path,
                 const std::vector<std::string>& allowed, const std::string& what,
                 const SourceLocation& fallback)
    : ctx_(ctx), path_(std::move(map_path)) {
  const SourceLocation here = ctx.at(node);
  where_ = here.line > 0 && node.IsDefined() && !node.IsNull() ? here : fallback;
  read(node, where_, allowed, what);
}

void YamlMap::read(const YAML::Node& node, const SourceLocation& value_at,
                   const std::vector<std::string>& allowed, const std::string& what) {
  const YamlContext& ctx = ctx_;
  if (!node.IsMap()) {
    const std::string keys = allowed.empty() ? "" : " (keys: " + join(allowed) + ")";
    ctx.fail(value_at, path_, what + keys, describe(node));
  }
  for (auto it = node.begin(); it != node.end(); ++it) {
    YamlEntry entry;
    entry.key = it->first;
    entry.value = it->second;
    entry.key_at = ctx.at(entry.key);
    if (!entry.key.IsScalar()) ctx.fail(entry.key_at, path_, "a plain key", describe(entry.key));
    entry.name = entry.key.Scalar();
    // yaml-cpp marks an empty value at the next token (often the next line): use the key.
    entry.value_at = ctx.at(entry.value);
    const bool empty = !entry.value.IsDefined() || entry.value.IsNull();
    if (entry.value_at.line == 0 || (empty && entry.value_at.line != entry.key_at.line))
      entry.value_at = entry.key_at;
    if (const YamlEntry* first = find(entry.name)) {
      ctx.fail(entry.key_at, path(entry.name), "each key once in " + what,
               "a second '" + entry.name + "' (first at line " +
                   std::to_string(first->key_at.line) + ")");
    }
    if (!allowed.empty() &&
        std::find(allowed.begin(), allowed.end(), entry.name) == allowed.end()) {
      std::string expected = "one of " + join(allowed);
      const std::string hint = closest_match(entry.name, allowed);
      if (!hint.empty()) expected += " (did you mean '" + hint + "'?)";
      ctx.fail(entry.key_at, path(entry.name), expected,
               "unknown key '" + entry.name + "' in " + what);
    }
    index_.emplace(entry.name, entries_.size());
    entries_.push_back(std::move(entry));
  }
}

const YamlEntry* YamlMap::find(const std::string& key) const {
  const auto it = index_.find(key);
  return it == index_.end() ? nullptr : &entries_[it->second];
}

const YamlEntry& YamlMap::require(const std::string& key, const std::string& what) const {
  const YamlEntry* e = find(key);
  if (e == nullptr) ctx_.fail(where_, path(key), "a '" + key + "' key (" + what + ")", "none");
  return *e;
}

std::string YamlMap::text(const std::string& key, const std::string& fallback) const {
  const YamlEntry* e = find(key);
  if (e == nullptr) return fallback;
  if (!e->value.IsScalar()) ctx_.fail(e->value_at, path(key), "a text", describe(e->value));
  return e->value.Scalar();
}

bool YamlMap::boolean(const std::string& key, bool fallback) const {
  const YamlEntry* e = find(key);
  if (e == nullptr) return fallback;
  if (e->value.IsScalar()) {
    const std::string& s = e->value.Scalar();
    if (s == "true" || s == "True" || s == "TRUE") return true;
    if (s == "false" || s == "False" || s == "FALSE") return false;
  }
  ctx_.fail(e->value_at, path(key), "true or false", describe(e->value));
}

void require_list(const YamlContext& ctx, const YAML::Node& node, const std::string& path,
                  const std::string& what, const SourceLocation& where, bool allow_empty) {
  SourceLocation here = ctx.at(node);
  if (here.line == 0 || node.IsNull()) here = where;
  if (!node.IsSequence()) ctx.fail(here, path, "a list of " + what, describe(node));
  if (!allow_empty && node.size() == 0) ctx.fail(here, path, "a non-empty list of " + what, "an empty list");
}

}  // namespace furuta::detail
