// Common-subexpression elimination of the straight-line program (Slp) by hash-consing.
//
// Every node is looked up by its key — operation, operands, input slot and the bits of its
// number (kConst: the value, with −0 and +0 one key; kPow: the exponent) — before it is
// added: asking twice for the same operation on the same operands returns the first node,
// so a subexpression shared by several quantities or kernels is computed once. Together
// with the canonical operand order of commutative operations (Slp::add, Slp::mul) this is
// the model's single common-subexpression pass; it runs while the program is built, so no
// later pass over the graph is needed.
#pragma once

#include <cstdint>
#include <map>
#include <tuple>
#include <vector>

namespace furuta {

struct SlpNode;

class CommonSubexpressions {
 public:
  /// The id of a node of `nodes` equal to `n` (added through this object), or else the id
  /// of `n` appended to `nodes`.
  int intern(const SlpNode& n, std::vector<SlpNode>& nodes);

 private:
  using Key = std::tuple<int, int, int, int, std::uint64_t>;  // op, a, b, input, number bits
  std::map<Key, int> index_;
};

}  // namespace furuta
