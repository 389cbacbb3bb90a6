// A model's kernels as data: the straight-line program `furuta generate` emits as C++,
// here as a list of operations that TapeModel interprets. Lets the runtime use a spec read
// at run time (the furuta command) with the very same analytic kernels — same operations in
// the same order as the generated C++ — without a compiler.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "furuta/runtime/model/model.hpp"

namespace furuta {

enum class TapeOp : std::uint8_t {
  kConst, kInput, kAdd, kSub, kMul, kDiv, kNeg, kSin, kCos, kTan, kExp, kLog, kSqrt, kAbs, kPow
};

struct TapeNode {
  TapeOp op = TapeOp::kConst;
  int a = -1, b = -1;   ///< operands; kInput: the input slot in a
  double value = 0.0;   ///< kConst: the value; kPow: the exponent
};

enum class TapeInputKind : std::uint8_t { kQ, kQd, kU, kParameter };

struct TapeInput {
  TapeInputKind kind = TapeInputKind::kQ;
  int index = 0;       ///< joint / input / parameter index
};

struct TapeOutput {
  int array = 0;  ///< index into TapeKernel::arrays
  int index = 0;  ///< element of that array
  int node = 0;
};

struct TapeKernel {
  std::string name;                 ///< as in generated code: "dynamics_jacobians", …
  std::vector<std::string> arrays;  ///< output arrays in argument order, e.g. {"xdot","A","B"}
  std::vector<int> program;         ///< nodes to evaluate, in dependency order
  std::vector<TapeOutput> outputs;
  int result = -1;                  ///< node returned by scalar kernels, or −1
};

struct TapeParameter {
  std::string name;
  double value = 0.0;
};

struct Tape {
  std::string model;
  int num_joints = 0, num_inputs = 0;
  std::vector<std::string> joint_names;
  std::vector<TapeNode> nodes;
  std::vector<TapeInput> inputs;
  std::vector<TapeKernel> kernels;
  std::vector<TapeParameter> parameters;  ///< independent parameters (none when baked)

  /// Throws std::out_of_range for an unknown kernel.
  const TapeKernel& kernel(const std::string& name) const;
};

/// Interprets a Tape. Thread-safe (scratch registers are per thread).
class TapeModel final : public DynamicsModel {
 public:
  explicit TapeModel(Tape tape);

  /// Changes a parameter's value; throws std::invalid_argument for an unknown name.
  void set_parameter(const std::string& name, double value);
  const Tape& tape() const { return tape_; }

  std::string name() const override { return tape_.model; }
  int num_joints() const override { return tape_.num_joints; }
  int num_inputs() const override { return tape_.num_inputs; }
  std::vector<std::string> joint_names() const override { return tape_.joint_names; }
  void dynamics(const double* x, const double* u, double* xdot) const override;
  void dynamics_jacobians(const double* x, const double* u, double* xdot, double* A,
                          double* B) const override;
  void mass_matrix(const double* q, double* H) const override;
  double kinetic_energy(const double* q, const double* qd) const override;
  double potential_energy(const double* q) const override;

  /// Runs any kernel: q, qd, u may be null when the kernel does not read them; `out` holds
  /// one pointer per output array. Returns the scalar result (0 for array kernels).
  double run(const TapeKernel& k, const double* q, const double* qd, const double* u,
             double* const* out) const;

 private:
  Tape tape_;
  std::vector<double> parameter_values_;
  const TapeKernel *dynamics_, *jacobians_, *mass_matrix_, *kinetic_, *potential_;
};

}  // namespace furuta
