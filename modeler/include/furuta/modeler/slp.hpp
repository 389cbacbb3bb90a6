// A straight-line program: the directed acyclic graph of scalar operations that generated
// kernels are emitted from, with common subexpressions shared.
//
// Nodes are created through the builder methods only, which fold constants (x+0, x·1, x·0,
// −(−x), numeric operands) and share equal subexpressions (CommonSubexpressions, cse.hpp):
// every subexpression is computed once across all kernels built on one Slp. Operands of
// commutative operations are put in a canonical order. Node ids grow in dependency order.
//
// The program is both what emit_cpp prints as C++ and what furuta::ProgramModel
// interprets at run time: one operation per node, no other representation.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "furuta/modeler/cse.hpp"

namespace furuta {

/// The operation of a node. Unary operations read a, binary ones a and b.
enum class Op : std::uint8_t {
  kConst,  ///< the number `value`
  kInput,  ///< Slp::inputs()[input]
  kAdd,    ///< a + b
  kSub,    ///< a − b
  kMul,    ///< a · b
  kDiv,    ///< a / b
  kNeg,    ///< −a
  kSin,    ///< sin a of an angle (folded for constants; generated code may pair it with kCos
           ///< of the same angle into one sin_cos call)
  kCos,    ///< cos a of an angle, as kSin
  // <cmath> functions of parameter expressions, called as they are (never folded, never
  // paired, counted among "other calls"):
  kCallSin,  ///< std::sin(a)
  kCallCos,  ///< std::cos(a)
  kTan,      ///< std::tan(a)
  kExp,      ///< std::exp(a)
  kLog,      ///< std::log(a), natural logarithm
  kSqrt,     ///< std::sqrt(a)
  kAbs,      ///< std::abs(a)
  kPow,      ///< std::pow(a, value): a real power, the exponent in `value`
  kTanh,     ///< std::tanh(a): also of velocities, the smooth sign of Coulomb friction
};

/// The <cmath> name of a call operation (kCallSin … kTanh), e.g. "tan" or "pow".
const char* call_name(Op op);
/// The call operation of a function name as GiNaC spells it ("sin", "tan", "exp", "log",
/// "abs", "sqrt", "pow", "tanh"); throws std::invalid_argument for any other name.
Op call_op(const std::string& function);

struct SlpNode {
  Op op = Op::kConst;
  int a = -1, b = -1;  ///< operands (node ids)
  int input = -1;      ///< kInput: index into Slp::inputs()
  double value = 0.0;  ///< kConst: the number; kPow: the exponent; otherwise 0
};

/// An input of the program: a joint angle, velocity, input torque or parameter.
struct SlpInput {
  enum class Kind { kQ, kQd, kU, kParameter } kind;
  int index;
  std::string name;  ///< parameter name (kParameter)
};

class Slp {
 public:
  int constant(double v);
  int input(const SlpInput& in);
  int add(int a, int b);
  int sub(int a, int b);
  int mul(int a, int b);
  int div(int a, int b);
  int neg(int a);
  int sin(int a);
  int cos(int a);
  /// A call operation (kCallSin … kTanh) of a; `exponent` for kPow only.
  int call(Op op, int a, double exponent = 0.0);

  const SlpNode& node(int id) const { return nodes_[id]; }
  int size() const { return static_cast<int>(nodes_.size()); }
  const std::vector<SlpInput>& inputs() const { return inputs_; }
  bool is_constant(int id, double v) const {
    return nodes_[id].op == Op::kConst && nodes_[id].value == v;
  }

 private:
  int intern(const SlpNode& n) { return cse_.intern(n, nodes_); }
  std::vector<SlpNode> nodes_;
  std::vector<SlpInput> inputs_;
  CommonSubexpressions cse_;
};

/// Operation counts of a set of nodes (those a kernel needs).
struct OpCounts {
  int multiplications = 0;  ///< includes negations
  int additions = 0;        ///< additions and subtractions
  int divisions = 0;
  int trigonometric = 0;    ///< sin and cos calls
  int other_calls = 0;      ///< kCallSin … kTanh: sqrt, pow with a non-integer exponent, …
};

/// The nodes needed to compute `outputs`, in dependency (id) order.
std::vector<int> needed_nodes(const Slp& slp, const std::vector<int>& outputs);
OpCounts count_ops(const Slp& slp, const std::vector<int>& nodes);

}  // namespace furuta
