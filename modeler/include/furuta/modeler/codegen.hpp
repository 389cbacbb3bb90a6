// From a SymbolicModel to the kernels of generated code: one straight-line program (Slp)
// shared by all kernels, so that common subexpressions are computed once.
//
// Each symbolic quantity is converted to a deterministic polynomial (Poly), written in the
// trigonometric basis where it is cheaper (cumulative angles ψ or joint angles φ), and
// evaluated by a two-level Horner scheme: parameter-only coefficients first (shared between
// quantities), then a Horner scheme over sines, cosines, velocities and inputs. sin and cos
// of each joint angle are computed once; sines and cosines of angle sums follow from the
// addition formulas. Forward dynamics solves H q̈ = Q − h − g by an unrolled LDLᵀ
// factorisation (H symmetric positive definite); its Jacobians follow without H⁻¹:
//   ∂q̈/∂q_k = H⁻¹ (∂(Q − h − g)/∂q_k − (∂H/∂q_k) q̈),   ∂q̈/∂q̇_k = H⁻¹ ∂(Q − h)/∂q̇_k,
//   ∂q̈/∂u = H⁻¹ B,
// with the same factorisation for every right-hand side.
//
// The kernels themselves (names, signatures, output arrays) are listed in kernel_table.hpp;
// build_program (codegen.cpp) computes the nodes of each.
#pragma once

#include <string>
#include <vector>

#include "furuta/modeler/kernel_table.hpp"
#include "furuta/modeler/poly.hpp"
#include "furuta/modeler/slp.hpp"
#include "furuta/modeler/symbolic_model.hpp"

namespace furuta {

struct CodegenOptions {
  bool bake_parameters = false;   ///< parameter values become literals
  bool single_precision = false;  ///< Scalar = float
  /// sin and cos of one angle by one shared range reduction and polynomials (sin_cos in the
  /// generated file) instead of two <cmath> calls.
  bool fused_trig = true;
  enum class Basis { kAuto, kCumulative, kJoint } basis = Basis::kCumulative;
};

/// One element of an output array of a kernel.
struct KernelOutput {
  int array = 0;  ///< index into the kernel's KernelInfo::outputs
  int index = 0;  ///< element of that array (row-major)
  int node = 0;
};

/// The nodes of one kernel of kernel_table().
struct Kernel {
  KernelId id = KernelId::kMassMatrix;
  std::vector<KernelOutput> outputs;  ///< every element of every output array, in order
  int result = -1;                    ///< node returned as the function's value, or −1
  const KernelInfo& info() const { return kernel_info(id); }
};

struct Program {
  Slp slp;
  std::vector<Kernel> kernels;  ///< one per KernelId, indexed by it
  const Kernel& kernel(KernelId id) const { return kernels[static_cast<int>(id)]; }
  /// Throws std::out_of_range for an unknown name.
  const Kernel& kernel(const std::string& name) const { return kernel(kernel_info(name).id); }
};

/// Builds every kernel of kernel_table() on one Slp. Throws std::logic_error if a kernel of
/// the table is not built or its outputs do not have the table's lengths.
Program build_program(const SymbolicModel& model, const CodegenOptions& options);

/// Exact values of every parameter (derived ones resolved), as a GiNaC substitution map.
GiNaC::exmap exact_parameter_values(const ModelSpec& spec);

}  // namespace furuta
