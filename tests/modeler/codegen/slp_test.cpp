// The straight-line program builder: constant folding, canonical operand order and
// hash-consing (the common-subexpression elimination), and the needed-node closure.
#include "furuta/modeler/slp.hpp"

#include <gtest/gtest.h>

namespace furuta {
namespace {

TEST(Slp, FoldsConstantsAndIdentities) {
  Slp s;
  const int x = s.input({SlpInput::Kind::kQ, 0, ""});
  EXPECT_EQ(s.add(x, s.constant(0)), x);
  EXPECT_EQ(s.mul(s.constant(1), x), x);
  EXPECT_TRUE(s.is_constant(s.mul(x, s.constant(0)), 0));
  EXPECT_EQ(s.neg(s.neg(x)), x);
  EXPECT_TRUE(s.is_constant(s.add(s.constant(2), s.constant(3)), 5));
  EXPECT_TRUE(s.is_constant(s.sub(x, x), 0));
  EXPECT_EQ(s.node(s.mul(s.constant(-1), x)).op, Op::kNeg);
  const int y = s.input({SlpInput::Kind::kQd, 0, ""});
  EXPECT_EQ(s.node(s.add(x, s.neg(y))).op, Op::kSub);  // a + (−b) → a − b
  EXPECT_EQ(s.node(s.div(x, s.constant(4))).op, Op::kMul);  // exact reciprocal
  EXPECT_EQ(s.node(s.div(x, s.constant(3))).op, Op::kDiv);
}

TEST(Slp, SharesEqualSubexpressions) {
  Slp s;
  const int x = s.input({SlpInput::Kind::kQ, 0, ""}), y = s.input({SlpInput::Kind::kQd, 1, ""});
  EXPECT_EQ(s.input({SlpInput::Kind::kQ, 0, ""}), x);
  EXPECT_EQ(s.add(x, y), s.add(y, x));
  EXPECT_EQ(s.mul(x, y), s.mul(y, x));
  EXPECT_EQ(s.sin(x), s.sin(x));
  EXPECT_NE(s.sin(x), s.cos(x));
  EXPECT_NE(s.sub(x, y), s.sub(y, x));
  const int before = s.size();
  s.mul(s.add(x, y), s.sin(x));
  const int after = s.size();
  s.mul(s.sin(x), s.add(y, x));
  EXPECT_EQ(s.size(), after);
  EXPECT_GT(after, before);
}

TEST(Slp, NeededNodesAndCounts) {
  Slp s;
  const int x = s.input({SlpInput::Kind::kQ, 0, ""});
  const int sx = s.sin(x), cx = s.cos(x);
  const int a = s.mul(sx, cx), b = s.add(a, sx);
  s.mul(cx, cx);  // not needed by b
  const std::vector<int> ids = needed_nodes(s, {b});
  EXPECT_EQ(ids, (std::vector<int>{x, sx, cx, a, b}));
  const OpCounts c = count_ops(s, ids);
  EXPECT_EQ(c.trigonometric, 2);
  EXPECT_EQ(c.multiplications, 1);
  EXPECT_EQ(c.additions, 1);
}

}  // namespace
}  // namespace furuta
