#include "furuta/tools/program_model.hpp"

#include <cmath>
#include <stdexcept>

namespace furuta {

ProgramModel::ProgramModel(const SymbolicModel& model, Program program)
    : program_(std::move(program)), name_(model.spec.name), nq_(model.n), nu_(model.m) {
  const ModelSpec& spec = model.spec;
  for (int r : spec.joint_rows()) joint_names_.push_back(spec.rows[r].name);
  parameter_names_.assign(spec.parameters.size(), "");
  parameter_values_.assign(spec.parameters.size(), 0.0);
  const Slp& slp = program_.slp;
  for (const SlpInput& in : slp.inputs())
    if (in.kind == SlpInput::Kind::kParameter) {
      const Parameter& p = spec.parameters[in.index];
      parameter_names_[in.index] = p.name;
      parameter_values_[in.index] = spec.evaluate(p.value);
    }
  for (const Kernel& k : program_.kernels) {
    std::vector<int> roots;
    for (const KernelOutput& o : k.outputs) roots.push_back(o.node);
    if (k.result >= 0) roots.push_back(k.result);
    schedules_.push_back(needed_nodes(slp, roots));
  }
}

void ProgramModel::set_parameter(const std::string& name, double value) {
  for (size_t i = 0; i < parameter_names_.size(); ++i)
    if (!name.empty() && parameter_names_[i] == name) {
      parameter_values_[i] = value;
      return;
    }
  throw std::invalid_argument("model " + name_ + " has no parameter " + name);
}

// One pass over the nodes in id order, constants and inputs where they fall: measured
// faster than evaluating constants and inputs in separate passes first.
template <bool kFromX>
double ProgramModel::evaluate(KernelId kernel, const double* q, const double* qd, const double* u,
                              double* const* out) const {
  const Slp& slp = program_.slp;
  const std::vector<SlpInput>& inputs = slp.inputs();
  const double* parameters = parameter_values_.data();
  // Scratch: on the stack for programs of up to kStackNodes nodes, else per thread.
  constexpr int kStackNodes = 2048;
  double stack[kStackNodes];
  double* r = stack;
  if (slp.size() > kStackNodes) {
    thread_local std::vector<double> scratch;
    if (scratch.size() < static_cast<size_t>(slp.size())) scratch.resize(slp.size());
    r = scratch.data();
  }
  for (int id : schedules_[static_cast<int>(kernel)]) {
    const SlpNode& n = slp.node(id);
    double v = 0;
    switch (n.op) {
      case Op::kConst: v = n.value; break;
      case Op::kInput: {
        const SlpInput& in = inputs[n.input];
        switch (in.kind) {
          case SlpInput::Kind::kQ: v = kFromX ? q[2 * in.index] : q[in.index]; break;
          case SlpInput::Kind::kQd: v = kFromX ? q[2 * in.index + 1] : qd[in.index]; break;
          case SlpInput::Kind::kU: v = u[in.index]; break;
          case SlpInput::Kind::kParameter: v = parameters[in.index]; break;
        }
        break;
      }
      case Op::kAdd: v = r[n.a] + r[n.b]; break;
      case Op::kSub: v = r[n.a] - r[n.b]; break;
      case Op::kMul: v = r[n.a] * r[n.b]; break;
      case Op::kDiv: v = r[n.a] / r[n.b]; break;
      case Op::kNeg: v = -r[n.a]; break;
      case Op::kSin:
      case Op::kCallSin: v = std::sin(r[n.a]); break;
      case Op::kCos:
      case Op::kCallCos: v = std::cos(r[n.a]); break;
      case Op::kTan: v = std::tan(r[n.a]); break;
      case Op::kExp: v = std::exp(r[n.a]); break;
      case Op::kLog: v = std::log(r[n.a]); break;
      case Op::kSqrt: v = std::sqrt(r[n.a]); break;
      case Op::kAbs: v = std::fabs(r[n.a]); break;
      case Op::kPow: v = std::pow(r[n.a], n.value); break;
      case Op::kTanh: v = std::tanh(r[n.a]); break;
    }
    r[id] = v;
  }
  const Kernel& k = program_.kernel(kernel);
  for (const KernelOutput& o : k.outputs) out[o.array][o.index] = r[o.node];
  return k.result >= 0 ? r[k.result] : 0.0;
}

double ProgramModel::run(KernelId kernel, const double* q, const double* qd, const double* u,
                         double* const* out) const {
  // (x, u) kernels read q and qd through the kQ / kQd inputs, so both signatures run on
  // q and qd here.
  return evaluate<false>(kernel, q, qd, u, out);
}

void ProgramModel::dynamics(const double* x, const double* u, double* xdot) const {
  double* out[] = {xdot};
  evaluate<true>(KernelId::kDynamics, x, nullptr, u, out);
}

void ProgramModel::dynamics_jacobians(const double* x, const double* u, double* xdot, double* A,
                                      double* B) const {
  double* out[] = {xdot, A, B};
  evaluate<true>(KernelId::kDynamicsJacobians, x, nullptr, u, out);
}

void ProgramModel::mass_matrix(const double* q, double* H) const {
  double* out[] = {H};
  run(KernelId::kMassMatrix, q, nullptr, nullptr, out);
}

double ProgramModel::kinetic_energy(const double* q, const double* qd) const {
  return run(KernelId::kKineticEnergy, q, qd, nullptr, nullptr);
}

double ProgramModel::potential_energy(const double* q) const {
  return run(KernelId::kPotentialEnergy, q, nullptr, nullptr, nullptr);
}

ProgramModel make_program_model(const ModelSpec& spec) {
  const SymbolicModel model = derive(spec);
  return ProgramModel(model, build_program(model, CodegenOptions{}));
}

}  // namespace furuta
