#include "furuta/tools/tape.hpp"

#include <cmath>
#include <stdexcept>

namespace furuta {

const TapeKernel& Tape::kernel(const std::string& name) const {
  for (const TapeKernel& k : kernels)
    if (k.name == name) return k;
  throw std::out_of_range("tape of " + model + " has no kernel " + name);
}

TapeModel::TapeModel(Tape tape) : tape_(std::move(tape)) {
  for (const TapeParameter& p : tape_.parameters) parameter_values_.push_back(p.value);
  dynamics_ = &tape_.kernel("dynamics");
  jacobians_ = &tape_.kernel("dynamics_jacobians");
  mass_matrix_ = &tape_.kernel("mass_matrix");
  kinetic_ = &tape_.kernel("kinetic_energy");
  potential_ = &tape_.kernel("potential_energy");
}

void TapeModel::set_parameter(const std::string& name, double value) {
  for (size_t i = 0; i < tape_.parameters.size(); ++i)
    if (tape_.parameters[i].name == name) {
      parameter_values_[i] = value;
      return;
    }
  throw std::invalid_argument("model " + tape_.model + " has no parameter " + name);
}

double TapeModel::run(const TapeKernel& k, const double* q, const double* qd, const double* u,
                      double* const* out) const {
  thread_local std::vector<double> r;
  if (r.size() < tape_.nodes.size()) r.resize(tape_.nodes.size());
  for (int id : k.program) {
    const TapeNode& n = tape_.nodes[id];
    double v = 0;
    switch (n.op) {
      case TapeOp::kConst: v = n.value; break;
      case TapeOp::kInput: {
        const TapeInput& in = tape_.inputs[n.a];
        switch (in.kind) {
          case TapeInputKind::kQ: v = q[in.index]; break;
          case TapeInputKind::kQd: v = qd[in.index]; break;
          case TapeInputKind::kU: v = u[in.index]; break;
          case TapeInputKind::kParameter: v = parameter_values_[in.index]; break;
        }
        break;
      }
      case TapeOp::kAdd: v = r[n.a] + r[n.b]; break;
      case TapeOp::kSub: v = r[n.a] - r[n.b]; break;
      case TapeOp::kMul: v = r[n.a] * r[n.b]; break;
      case TapeOp::kDiv: v = r[n.a] / r[n.b]; break;
      case TapeOp::kNeg: v = -r[n.a]; break;
      case TapeOp::kSin: v = std::sin(r[n.a]); break;
      case TapeOp::kCos: v = std::cos(r[n.a]); break;
      case TapeOp::kTan: v = std::tan(r[n.a]); break;
      case TapeOp::kExp: v = std::exp(r[n.a]); break;
      case TapeOp::kLog: v = std::log(r[n.a]); break;
      case TapeOp::kSqrt: v = std::sqrt(r[n.a]); break;
      case TapeOp::kAbs: v = std::fabs(r[n.a]); break;
      case TapeOp::kPow: v = std::pow(r[n.a], n.value); break;
    }
    r[id] = v;
  }
  for (const TapeOutput& o : k.outputs) out[o.array][o.index] = r[o.node];
  return k.result >= 0 ? r[k.result] : 0.0;
}

void TapeModel::dynamics(const double* x, const double* u, double* xdot) const {
  const int n = num_joints();
  thread_local std::vector<double> q, qd;
  q.resize(n), qd.resize(n);
  for (int k = 0; k < n; ++k) q[k] = x[2 * k], qd[k] = x[2 * k + 1];
  double* out[] = {xdot};
  run(*dynamics_, q.data(), qd.data(), u, out);
}

void TapeModel::dynamics_jacobians(const double* x, const double* u, double* xdot, double* A,
                                   double* B) const {
  const int n = num_joints();
  thread_local std::vector<double> q, qd;
  q.resize(n), qd.resize(n);
  for (int k = 0; k < n; ++k) q[k] = x[2 * k], qd[k] = x[2 * k + 1];
  double* out[] = {xdot, A, B};
  run(*jacobians_, q.data(), qd.data(), u, out);
}

void TapeModel::mass_matrix(const double* q, double* H) const {
  double* out[] = {H};
  run(*mass_matrix_, q, nullptr, nullptr, out);
}

double TapeModel::kinetic_energy(const double* q, const double* qd) const {
  return run(*kinetic_, q, qd, nullptr, nullptr);
}

double TapeModel::potential_energy(const double* q) const {
  return run(*potential_, q, nullptr, nullptr, nullptr);
}

}  // namespace furuta
