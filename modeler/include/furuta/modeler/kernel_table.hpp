// The kernels of a generated model, described once: name, how each receives the state,
// its output arrays and their lengths, whether it returns a scalar, and its documentation.
//
// This table drives everything that is written or done per kernel:
//   - the declarations, definitions and `Model` wrappers of the generated code (emit_cpp
//     fills {{KERNEL_DECLARATIONS}}, {{KERNEL_DEFINITIONS}} and {{MODEL_WRAPPERS}} of
//     templates/model.in.{hpp,cpp} from it);
//   - the extern "C" entry points that `furuta verify` compiles and loads by name
//     (tools/src/compiled_model.cpp);
//   - the interpreter of the program (furuta::ProgramModel, furuta/tools/program_model.hpp).
//
// Adding a kernel means: a KernelId before kCount, its row in kernel_table()
// (kernel_table.cpp), and the nodes it computes in build_program (codegen.cpp). Nothing
// else names the kernels one by one; build_program checks that it built every kernel of
// the table with outputs of the lengths given here.
#pragma once

#include <string>
#include <vector>

namespace furuta {

/// The kernels, in the order they appear in generated code.
enum class KernelId : int {
  kMassMatrix,
  kBiasForces,
  kGravityForces,
  kGeneralizedForces,
  kCoriolisMatrix,
  kForwardDynamics,
  kDynamics,
  kDynamicsJacobians,
  kKineticEnergy,
  kPotentialEnergy,
  kTotalEnergy,
  kFrameOrigins,
  kComPositions,
  kCount
};
inline constexpr int kNumKernels = static_cast<int>(KernelId::kCount);

/// How a kernel receives the state (the parameters p always come last).
enum class KernelArgs {
  kQ,     ///< (q, p)
  kQQd,   ///< (q, qd, p)
  kQdU,   ///< (qd, u, p)
  kQQdU,  ///< (q, qd, u, p)
  kXU,    ///< (x, u, p), x = [q0, qd0, q1, qd1, …]
};

/// Length of an argument array in the model's dimensions: nq joints, nx = 2 nq states, nu
/// inputs, frames = DH rows + 1 frame origins, bodies centres of mass.
enum class ArrayLength { kNq, kNx, kNu, kNqNq, kNxNx, kNxNu, kFrames3, kBodies3 };

struct ModelSizes {
  int nq = 0, nu = 0, frames = 0, bodies = 0;
};

/// The number of elements, e.g. nq·nq for kNqNq.
int array_length(ArrayLength length, const ModelSizes& sizes);
/// The length as the generated code spells it, e.g. "kNumJoints * kNumJoints".
const char* array_length_text(ArrayLength length);

struct KernelArray {
  const char* name;  ///< argument name, e.g. "H"
  ArrayLength length;
};

struct KernelInfo {
  KernelId id;
  const char* name;                 ///< function name in generated code
  KernelArgs args;
  std::vector<KernelArray> outputs; ///< output arrays, in argument order (row-major)
  bool scalar;                      ///< returns a Scalar (energies)
  const char* doc;                  ///< header comment, lines separated by '\n' (no "///")
};

/// Every kernel, indexed by KernelId.
const std::vector<KernelInfo>& kernel_table();
inline const KernelInfo& kernel_info(KernelId id) {
  return kernel_table()[static_cast<int>(id)];
}
/// Throws std::out_of_range for a name that is not in the table.
const KernelInfo& kernel_info(const std::string& name);

/// The state arrays a signature receives, in argument order: e.g. {q, qd} for kQQd,
/// {x, u} for kXU.
std::vector<KernelArray> kernel_inputs(KernelArgs args);

}  // namespace furuta
