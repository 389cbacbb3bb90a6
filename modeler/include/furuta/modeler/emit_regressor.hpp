// Generated C++ of the base-parameter regressor Y_base(q, q̇, q̈, σ) (base_parameters.hpp),
// beside a model's generated files: <base>_regressor.hpp and <base>_regressor.cpp, which
// include "<base>.hpp" (emit_cpp.hpp, symbolic parameters, double) for Scalar, Parameters
// and kNumJoints. Like the model's kernels: one straight-line program (slp.hpp) built by the
// code generator's two-level Horner scheme, common subexpressions shared between the two
// functions, no allocation, noexcept, operation counts in the header comment; sin and cos
// from <cmath>.
//
// The generated file declares, in namespace <base>:
//   kNumBaseParameters, kBaseParameterNames (each a combination of the standard parameters
//   π of regressor.hpp, e.g. "mcx_theta2 + a1*m_theta2"),
//   base_regressor(q, qd, qdd, sigma, p, Y)  Y: kNumJoints × kNumBaseParameters, row-major,
//       σ_k = tanh(q̇_k / v_k), so that τ = Y π_base (τ = H q̈ + h + g − Q_friction);
//   base_parameters(p, pi_base)  π_base from the spec's parameters in p.
#pragma once

#include <string>

#include "furuta/modeler/base_parameters.hpp"
#include "furuta/modeler/emit_cpp.hpp"

namespace furuta {

/// Renders the files; `basename` as in EmitOptions ("" = the spec's name).
GeneratedFiles emit_base_regressor_cpp(const Regressor& r, const BaseParameters& b,
                                       const std::string& basename = "");

}  // namespace furuta
