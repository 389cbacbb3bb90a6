#include "furuta/modeler/template_engine.hpp"

#include <stdexcept>
#include <vector>

namespace furuta {
namespace {

struct Tag {
  size_t begin, end;  // the tag's extent in the source (whole line for standalone sections)
  char kind;          // '#', '^', '/', or 0 for a value
  std::string key;
};

// Finds the next tag at or after pos; a section tag alone on its line swallows the line.
bool next_tag(const std::string& s, size_t pos, Tag& tag) {
  const size_t open = s.find("{{", pos);
  if (open == std::string::npos) return false;
  const size_t close = s.find("}}", open);
  if (close == std::string::npos) throw std::runtime_error("template: unterminated {{");
  std::string body = s.substr(open + 2, close - open - 2);
  tag.kind = 0;
  if (!body.empty() && (body[0] == '#' || body[0] == '^' || body[0] == '/')) {
    tag.kind = body[0];
    body = body.substr(1);
  }
  tag.key = body;
  tag.begin = open;
  tag.end = close + 2;
  if (tag.kind != 0) {
    const size_t line_start = s.rfind('\n', open == 0 ? 0 : open - 1);
    const size_t ls = (line_start == std::string::npos || open == 0) ? 0 : line_start + 1;
    const size_t le = s.find('\n', tag.end);
    bool blank_before = s.find_first_not_of(" \t", ls) == open;
    bool blank_after = s.find_first_not_of(" \t", tag.end) == (le == std::string::npos ? s.size() : le);
    if (blank_before && blank_after) {
      tag.begin = ls;
      tag.end = le == std::string::npos ? s.size() : le + 1;
    }
  }
  return true;
}

std::string render(const std::string& name, const std::string& s, const TemplateValues& v) {
  std::string out;
  size_t pos = 0;
  Tag tag;
  while (next_tag(s, pos, tag)) {
    out.append(s, pos, tag.begin - pos);
    if (tag.kind == 0) {
      auto it = v.text.find(tag.key);
      if (it == v.text.end())
        throw std::runtime_error("template " + name + ": no value for {{" + tag.key + "}}");
      out += it->second;
      pos = tag.end;
      continue;
    }
    if (tag.kind == '/')
      throw std::runtime_error("template " + name + ": unmatched {{/" + tag.key + "}}");
    auto flag = v.flags.find(tag.key);
    if (flag == v.flags.end())
      throw std::runtime_error("template " + name + ": no flag for {{" + tag.kind + tag.key + "}}");
    // Find the matching close tag, allowing nesting of the same key.
    size_t depth = 1, scan = tag.end;
    Tag inner;
    size_t body_end = std::string::npos, after = std::string::npos;
    while (next_tag(s, scan, inner)) {
      if (inner.key == tag.key && (inner.kind == '#' || inner.kind == '^')) ++depth;
      if (inner.key == tag.key && inner.kind == '/' && --depth == 0) {
        body_end = inner.begin;
        after = inner.end;
        break;
      }
      scan = inner.end;
    }
    if (body_end == std::string::npos)
      throw std::runtime_error("template " + name + ": {{" + tag.kind + tag.key + "}} not closed");
    const bool keep = tag.kind == '#' ? flag->second : !flag->second;
    if (keep) out += render(name, s.substr(tag.end, body_end - tag.end), v);
    pos = after;
  }
  out.append(s, pos, std::string::npos);
  return out;
}

}  // namespace

std::string render_template(const std::string& name, const std::string& source,
                            const TemplateValues& values) {
  return render(name, source, values);
}

}  // namespace furuta
