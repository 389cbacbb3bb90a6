#include "furuta/modeler/cse.hpp"

#include <cstring>

#include "furuta/modeler/slp.hpp"

namespace furuta {
namespace {

std::uint64_t bits(double v) {
  if (v == 0.0) v = 0.0;  // one zero
  std::uint64_t b;
  std::memcpy(&b, &v, sizeof b);
  return b;
}

}  // namespace

int CommonSubexpressions::intern(const SlpNode& n, std::vector<SlpNode>& nodes) {
  const Key key{static_cast<int>(n.op), n.a, n.b, n.input, bits(n.value)};
  auto it = index_.find(key);
  if (it != index_.end()) return it->second;
  const int id = static_cast<int>(nodes.size());
  nodes.push_back(n);
  index_.emplace(key, id);
  return id;
}

}  // namespace furuta
