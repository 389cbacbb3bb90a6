#include "furuta/tools/tape_export.hpp"

#include <algorithm>
#include <stdexcept>

namespace furuta {
namespace {

TapeOp call_op(const std::string& f) {
  if (f == "pow") return TapeOp::kPow;
  if (f == "sin") return TapeOp::kSin;
  if (f == "cos") return TapeOp::kCos;
  if (f == "tan") return TapeOp::kTan;
  if (f == "exp") return TapeOp::kExp;
  if (f == "log") return TapeOp::kLog;
  if (f == "sqrt") return TapeOp::kSqrt;
  if (f == "abs") return TapeOp::kAbs;
  throw std::invalid_argument("make_tape: no tape operation for function " + f);
}

TapeNode convert(const SlpNode& n) {
  TapeNode t;
  t.a = n.a;
  t.b = n.b;
  switch (n.op) {
    case Op::kConst: t.op = TapeOp::kConst, t.value = n.value; break;
    case Op::kInput: t.op = TapeOp::kInput, t.a = n.input; break;
    case Op::kAdd: t.op = TapeOp::kAdd; break;
    case Op::kSub: t.op = TapeOp::kSub; break;
    case Op::kMul: t.op = TapeOp::kMul; break;
    case Op::kDiv: t.op = TapeOp::kDiv; break;
    case Op::kNeg: t.op = TapeOp::kNeg; break;
    case Op::kSin: t.op = TapeOp::kSin; break;
    case Op::kCos: t.op = TapeOp::kCos; break;
    case Op::kCall: t.op = call_op(n.function), t.value = n.exponent; break;
  }
  return t;
}

}  // namespace

Tape make_tape(const SymbolicModel& model, const Program& program) {
  const ModelSpec& spec = model.spec;
  Tape tape;
  tape.model = spec.name;
  tape.num_joints = model.n;
  tape.num_inputs = model.m;
  for (int r : spec.joint_rows()) tape.joint_names.push_back(spec.rows[r].name);
  for (int i = 0; i < program.slp.size(); ++i) tape.nodes.push_back(convert(program.slp.node(i)));

  // Parameter inputs refer to spec parameters by index; the tape numbers them densely.
  std::vector<int> slot(spec.parameters.size(), -1);
  for (const SlpInput& in : program.slp.inputs()) {
    TapeInput t;
    t.index = in.index;
    switch (in.kind) {
      case SlpInput::Kind::kQ: t.kind = TapeInputKind::kQ; break;
      case SlpInput::Kind::kQd: t.kind = TapeInputKind::kQd; break;
      case SlpInput::Kind::kU: t.kind = TapeInputKind::kU; break;
      case SlpInput::Kind::kParameter: {
        t.kind = TapeInputKind::kParameter;
        if (slot[in.index] < 0) {
          slot[in.index] = static_cast<int>(tape.parameters.size());
          const Parameter& p = spec.parameters[in.index];
          tape.parameters.push_back({p.name, spec.evaluate(p.value)});
        }
        t.index = slot[in.index];
        break;
      }
    }
    tape.inputs.push_back(t);
  }
  for (const Kernel& k : program.kernels) {
    TapeKernel t;
    t.name = k.name;
    std::vector<int> roots;
    for (const KernelOutput& o : k.outputs) {
      auto it = std::find(t.arrays.begin(), t.arrays.end(), o.array);
      if (it == t.arrays.end()) it = t.arrays.insert(t.arrays.end(), o.array);
      t.outputs.push_back({static_cast<int>(it - t.arrays.begin()), o.index, o.node});
      roots.push_back(o.node);
    }
    if (k.result >= 0) roots.push_back(k.result);
    t.result = k.result;
    t.program = needed_nodes(program.slp, roots);
    tape.kernels.push_back(std::move(t));
  }
  return tape;
}

Tape make_tape(const ModelSpec& spec) {
  const SymbolicModel model = derive(spec);
  return make_tape(model, build_program(model, CodegenOptions{}));
}

PlantSpec to_plant_spec(const ModelSpec& spec) {
  PlantSpec p;
  p.name = spec.name;
  const std::vector<int> rows = spec.joint_rows();
  for (int r : rows) p.joint_names.push_back(spec.rows[r].name);
  auto joint_of_row = [&](int row) {
    return static_cast<int>(std::find(rows.begin(), rows.end(), row) - rows.begin());
  };
  for (const Sensor& s : spec.sensors) p.sensors.push_back({joint_of_row(s.row), s.counts_per_rev});
  if (spec.actuator) {
    ActuatorSpec a;
    a.joint = joint_of_row(spec.actuator->row);
    a.torque_limit = spec.evaluate(spec.actuator->torque_limit);
    if (spec.actuator->motor) {
      const Motor& m = *spec.actuator->motor;
      MotorSpec ms;
      ms.kt = spec.evaluate(m.kt);
      ms.resistance = spec.evaluate(m.resistance);
      ms.kv_rpm_per_volt = spec.evaluate(m.kv);
      ms.supply_voltage = spec.evaluate(m.supply_voltage);
      ms.no_load_current = spec.evaluate(m.no_load_current);
      a.motor = ms;
    }
    p.actuator = a;
  }
  return p;
}

}  // namespace furuta
