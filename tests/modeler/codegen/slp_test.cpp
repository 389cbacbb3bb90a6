// The straight-line program builder: constant folding, canonical operand order and
// hash-consing (the common-subexpression elimination, cse.hpp), the call operations, and the
// needed-node closure.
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

TEST(Slp, CallsAreOperationsOfTheirOwn) {
  Slp s;
  const int p = s.input({SlpInput::Kind::kParameter, 0, "m"});
  EXPECT_EQ(call_op("tan"), Op::kTan);
  EXPECT_EQ(call_op("sin"), Op::kCallSin);
  EXPECT_EQ(call_op("pow"), Op::kPow);
  EXPECT_STREQ(call_name(Op::kAbs), "abs");
  EXPECT_EQ(call_op("tanh"), Op::kTanh);
  EXPECT_STREQ(call_name(Op::kTanh), "tanh");
  EXPECT_THROW(call_op("atan2"), std::invalid_argument);
  EXPECT_THROW(s.call(Op::kAdd, p), std::invalid_argument);
  // Equal calls are shared; a different function or exponent is a different node.
  EXPECT_EQ(s.call(Op::kExp, p), s.call(Op::kExp, p));
  EXPECT_NE(s.call(Op::kExp, p), s.call(Op::kLog, p));
  EXPECT_EQ(s.call(Op::kPow, p, 0.5), s.call(Op::kPow, p, 0.5));
  EXPECT_NE(s.call(Op::kPow, p, 0.5), s.call(Op::kPow, p, 1.5));
  EXPECT_EQ(s.node(s.call(Op::kPow, p, 1.5)).value, 1.5);
  // A call of sin is not the angle operation kSin: not folded, not shared with it.
  EXPECT_NE(s.call(Op::kCallSin, p), s.sin(p));
  const int c = s.constant(0.25);
  EXPECT_EQ(s.node(s.call(Op::kCallSin, c)).op, Op::kCallSin);
  EXPECT_EQ(s.node(s.sin(c)).op, Op::kConst);
  const OpCounts n = count_ops(s, needed_nodes(s, {s.call(Op::kSqrt, p), s.sin(p)}));
  EXPECT_EQ(n.other_calls, 1);
  EXPECT_EQ(n.trigonometric, 1);
}

TEST(CommonSubexpressions, OneNodePerKey) {
  std::vector<SlpNode> nodes;
  CommonSubexpressions cse;
  SlpNode zero;
  zero.value = 0.0;
  SlpNode minus_zero;
  minus_zero.value = -0.0;
  SlpNode one;
  one.value = 1.0;
  EXPECT_EQ(cse.intern(zero, nodes), 0);
  EXPECT_EQ(cse.intern(minus_zero, nodes), 0);  // −0 and +0: one constant
  EXPECT_EQ(cse.intern(one, nodes), 1);
  SlpNode sum;
  sum.op = Op::kAdd;
  sum.a = 0, sum.b = 1;
  EXPECT_EQ(cse.intern(sum, nodes), 2);
  EXPECT_EQ(cse.intern(sum, nodes), 2);
  sum.op = Op::kSub;
  EXPECT_EQ(cse.intern(sum, nodes), 3);
  EXPECT_EQ(nodes.size(), 4u);
}

}  // namespace
}  // namespace furuta
