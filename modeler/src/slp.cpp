#include "furuta/modeler/slp.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace furuta {

const char* call_name(Op op) {
  switch (op) {
    case Op::kCallSin: return "sin";
    case Op::kCallCos: return "cos";
    case Op::kTan: return "tan";
    case Op::kExp: return "exp";
    case Op::kLog: return "log";
    case Op::kSqrt: return "sqrt";
    case Op::kAbs: return "abs";
    case Op::kPow: return "pow";
    case Op::kTanh: return "tanh";
    default: break;
  }
  throw std::invalid_argument("call_name: not a call operation");
}

Op call_op(const std::string& function) {
  for (Op op : {Op::kCallSin, Op::kCallCos, Op::kTan, Op::kExp, Op::kLog, Op::kSqrt, Op::kAbs,
                Op::kPow, Op::kTanh})
    if (function == call_name(op)) return op;
  throw std::invalid_argument("no operation for the function " + function +
                              " (supported: sin, cos, tan, exp, log, abs, sqrt, pow, tanh)");
}

int Slp::constant(double v) {
  SlpNode n;
  n.op = Op::kConst;
  n.value = v == 0.0 ? 0.0 : v;
  return intern(n);
}

int Slp::input(const SlpInput& in) {
  for (size_t i = 0; i < inputs_.size(); ++i)
    if (inputs_[i].kind == in.kind && inputs_[i].index == in.index) {
      SlpNode n;
      n.op = Op::kInput;
      n.input = static_cast<int>(i);
      return intern(n);
    }
  inputs_.push_back(in);
  SlpNode n;
  n.op = Op::kInput;
  n.input = static_cast<int>(inputs_.size() - 1);
  return intern(n);
}

int Slp::add(int a, int b) {
  const SlpNode &x = nodes_[a], &y = nodes_[b];
  if (x.op == Op::kConst && y.op == Op::kConst) return constant(x.value + y.value);
  if (is_constant(a, 0)) return b;
  if (is_constant(b, 0)) return a;
  if (y.op == Op::kNeg) return sub(a, y.a);
  if (x.op == Op::kNeg) return sub(b, x.a);
  if (a > b) std::swap(a, b);
  SlpNode n;
  n.op = Op::kAdd;
  n.a = a;
  n.b = b;
  return intern(n);
}

int Slp::sub(int a, int b) {
  const SlpNode &x = nodes_[a], &y = nodes_[b];
  if (x.op == Op::kConst && y.op == Op::kConst) return constant(x.value - y.value);
  if (is_constant(b, 0)) return a;
  if (is_constant(a, 0)) return neg(b);
  if (a == b) return constant(0);
  if (y.op == Op::kNeg) return add(a, y.a);
  SlpNode n;
  n.op = Op::kSub;
  n.a = a;
  n.b = b;
  return intern(n);
}

int Slp::mul(int a, int b) {
  const SlpNode &x = nodes_[a], &y = nodes_[b];
  if (x.op == Op::kConst && y.op == Op::kConst) return constant(x.value * y.value);
  if (is_constant(a, 0) || is_constant(b, 0)) return constant(0);
  if (is_constant(a, 1)) return b;
  if (is_constant(b, 1)) return a;
  if (is_constant(a, -1)) return neg(b);
  if (is_constant(b, -1)) return neg(a);
  if (x.op == Op::kNeg) return neg(mul(x.a, b));
  if (y.op == Op::kNeg) return neg(mul(a, y.a));
  // Constants first, then by id: one spelling per product.
  if (y.op == Op::kConst || (x.op != Op::kConst && a > b)) std::swap(a, b);
  SlpNode n;
  n.op = Op::kMul;
  n.a = a;
  n.b = b;
  return intern(n);
}

int Slp::div(int a, int b) {
  const SlpNode &x = nodes_[a], &y = nodes_[b];
  if (x.op == Op::kConst && y.op == Op::kConst && y.value != 0) return constant(x.value / y.value);
  if (is_constant(a, 0)) return constant(0);
  if (is_constant(b, 1)) return a;
  if (y.op == Op::kConst && y.value != 0) {
    // Exact reciprocals (powers of two) turn into multiplications.
    int e = 0;
    const double m = std::frexp(y.value, &e);
    if (std::fabs(m) == 0.5) return mul(a, constant(1.0 / y.value));
  }
  SlpNode n;
  n.op = Op::kDiv;
  n.a = a;
  n.b = b;
  return intern(n);
}

int Slp::neg(int a) {
  const SlpNode& x = nodes_[a];
  if (x.op == Op::kConst) return constant(-x.value);
  if (x.op == Op::kNeg) return x.a;
  SlpNode n;
  n.op = Op::kNeg;
  n.a = a;
  return intern(n);
}

int Slp::sin(int a) {
  if (nodes_[a].op == Op::kConst) return constant(std::sin(nodes_[a].value));
  SlpNode n;
  n.op = Op::kSin;
  n.a = a;
  return intern(n);
}

int Slp::cos(int a) {
  if (nodes_[a].op == Op::kConst) return constant(std::cos(nodes_[a].value));
  SlpNode n;
  n.op = Op::kCos;
  n.a = a;
  return intern(n);
}

int Slp::call(Op op, int a, double exponent) {
  call_name(op);  // throws for an operation that is not a call
  SlpNode n;
  n.op = op;
  n.a = a;
  n.value = op == Op::kPow ? exponent : 0.0;
  return intern(n);
}

std::vector<int> needed_nodes(const Slp& slp, const std::vector<int>& outputs) {
  std::vector<char> need(slp.size(), 0);
  std::vector<int> stack(outputs.begin(), outputs.end());
  while (!stack.empty()) {
    const int id = stack.back();
    stack.pop_back();
    if (id < 0 || need[id]) continue;
    need[id] = 1;
    const SlpNode& n = slp.node(id);
    if (n.a >= 0) stack.push_back(n.a);
    if (n.b >= 0) stack.push_back(n.b);
  }
  std::vector<int> ids;
  for (int i = 0; i < slp.size(); ++i)
    if (need[i]) ids.push_back(i);
  return ids;
}

OpCounts count_ops(const Slp& slp, const std::vector<int>& nodes) {
  OpCounts c;
  for (int id : nodes) {
    switch (slp.node(id).op) {
      case Op::kAdd:
      case Op::kSub: ++c.additions; break;
      case Op::kMul:
      case Op::kNeg: ++c.multiplications; break;
      case Op::kDiv: ++c.divisions; break;
      case Op::kSin:
      case Op::kCos: ++c.trigonometric; break;
      case Op::kCallSin:
      case Op::kCallCos:
      case Op::kTan:
      case Op::kExp:
      case Op::kLog:
      case Op::kSqrt:
      case Op::kAbs:
      case Op::kPow:
      case Op::kTanh: ++c.other_calls; break;
      case Op::kConst:
      case Op::kInput: break;
    }
  }
  return c;
}

}  // namespace furuta
