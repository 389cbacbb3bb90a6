// Reading yaml-cpp nodes with precise source locations and checked keys.
#pragma once

#include "furuta/modeler/spec.hpp"

#include <yaml-cpp/yaml.h>

#include <string>
#include <unordered_map>
#include <utility>
#include <vector>

namespace furuta::detail {

/// The file being parsed: turns yaml-cpp marks (0-based) into 1-based SourceLocations.
class YamlContext {
 public:
  YamlContext(std::string file, const std::string& text) : file_(std::move(file)), text_(text) {}

  const std::string& file() const { return file_; }
  /// Where the node starts (line 0 when yaml-cpp has no mark for it).
  SourceLocation at(const YAML::Node& node) const;
  /// Where a scalar's content starts: after the opening quote of a quoted scalar.
  SourceLocation content_at(const YAML::Node& node) const;
  /// `where` moved right by `offset` characters (within one line).
  static SourceLocation shifted(SourceLocation where, std::size_t offset);

  [[noreturn]] void fail(const SourceLocation& where, const std::string& key,
                         const std::string& expected, const std::string& found) const {
    throw SpecError(where, key, expected, found);
  }

 private:
  std::string file_;
  const std::string& text_;
};

/// A short description of a node for "found ..." ("a mapping", "a list", "'abc'", "nothing").
std::string describe(const YAML::Node& node);

/// "a, b, c" from a list of words.
std::string join(const std::vector<std::string>& words, const std::string& separator = ", ");

/// One key: value pair of a mapping.
struct YamlEntry {
  std::string name;
  YAML::Node key;
  YAML::Node value;
  SourceLocation key_at;    ///< the key
  SourceLocation value_at;  ///< the value, or the key when the value is empty
};

/// A mapping node whose keys have been checked: it must be a mapping, keys are scalars,
/// unique and (unless `allowed` is empty) among `allowed`, with a "did you mean" for typos.
/// Reading is linear in the number of keys (a hash index finds duplicates and keys).
class YamlMap {
 public:
  /// The value of `entry` (a `key: {...}` pair). `path` is the mapping's key path
  /// ("dh[1].link"), `what` describes it for messages ("a link"). Type errors point at the
  /// value, missing keys at the entry's key.
  YamlMap(const YamlContext& ctx, const YamlEntry& entry, std::string path,
          const std::vector<std::string>& allowed, const std::string& what);
  /// A mapping without a key of its own (the document, a list item); `fallback` locates
  /// it when the node has no mark (an empty list item).
  YamlMap(const YamlContext& ctx, const YAML::Node& node, std::string path,
          const std::vector<std::string>& allowed, const std::string& what,
          const SourceLocation& fallback);

  const std::string& path() const { return path_; }
  /// Path of a key in this mapping ("dh[1].link.mass").
  std::string path(const std::string& key) const { return path_.empty() ? key : path_ + "." + key; }
  /// Where the mapping is: its key, or its first token when it has no key.
  const SourceLocation& where() const { return where_; }
  const std::vector<YamlEntry>& entries() const { return entries_; }

  /// The entry, or nullptr when absent (expected constant time).
  const YamlEntry* find(const std::string& key) const;
  /// The entry; a SpecError "missing key" when absent. `what` describes the value.
  const YamlEntry& require(const std::string& key, const std::string& what) const;

  /// Scalar text of an optional key (`fallback` when absent); a SpecError if not a scalar.
  std::string text(const std::string& key, const std::string& fallback = "") const;
  /// Optional boolean key: true/True/TRUE or false/False/FALSE.
  bool boolean(const std::string& key, bool fallback) const;

 private:
  void read(const YAML::Node& node, const SourceLocation& value_at,
            const std::vector<std::string>& allowed, const std::string& what);

  const YamlContext& ctx_;
  std::string path_;
  SourceLocation where_;
  std::vector<YamlEntry> entries_;
  std::unordered_map<std::string, std::size_t> index_;  ///< name -> position in entries_
};

/// The node must be a non-empty list; `what` describes the items ("DH rows").
void require_list(const YamlContext& ctx, const YAML::Node& node, const std::string& path,
                  const std::string& what, const SourceLocation& where, bool allow_empty);

}  // namespace furuta::detail
