{{BANNER}}
//
// Dynamics of the serial chain {{NAME}}: H(q) qdd + h(q, qd) + g(q) = Q(qd, u),
// state x = [q0, qd0, q1, qd1, ...] (nx = {{NX}}), input u (nu = {{NU}}), f(x, u) = dx/dt.
// Joints: {{JOINT_LIST}}. Inputs: {{INPUT_LIST}}.
// Units: SI (rad, rad/s, N*m, m, kg). Angles as in the spec: zero where its DH table puts
// them (for the pendulum links of the shipped examples: upright).
// Matrices are row-major arrays. Dependency-free: <cmath> only; no allocation, no
// exceptions; every function is noexcept and thread-safe.
//
// Operation counts (multiplications incl. negations, additions, divisions, sin/cos calls):
{{OP_COUNTS}}
#ifndef {{GUARD}}
#define {{GUARD}}

namespace {{NAMESPACE}} {

using Scalar = {{SCALAR}};

inline constexpr int kNumJoints = {{NQ}};
inline constexpr int kNumStates = {{NX}};
inline constexpr int kNumInputs = {{NU}};
inline constexpr int kNumFrames = {{NFRAMES}};  ///< frame 0 (base) and one per DH row
inline constexpr int kNumBodies = {{NBODIES}};
inline constexpr int kNumParameters = {{NPARAMS}};  ///< fields of Parameters

extern const char* const kModelName;
extern const char* const kJointNames[kNumJoints];
extern const char* const kStateNames[kNumStates];
{{#HAS_PARAMETERS}}
extern const char* const kParameterNames[kNumParameters];
{{/HAS_PARAMETERS}}

{{#HAS_PARAMETERS}}
/// Model parameters; defaults are the spec's values.
struct Parameters {
{{PARAMETER_FIELDS}}
};
{{/HAS_PARAMETERS}}
{{^HAS_PARAMETERS}}
/// Parameters are baked into the kernels as numbers; this struct is empty.
struct Parameters {};
{{/HAS_PARAMETERS}}

{{KERNEL_DECLARATIONS}}

/// The model as one type, for code templated on a model (e.g. furuta::GeneratedModel).
struct Model {
  using Scalar = {{NAMESPACE}}::Scalar;
  using Parameters = {{NAMESPACE}}::Parameters;
  static constexpr int kNumJoints = {{NAMESPACE}}::kNumJoints;
  static constexpr int kNumStates = {{NAMESPACE}}::kNumStates;
  static constexpr int kNumInputs = {{NAMESPACE}}::kNumInputs;
  static constexpr int kNumFrames = {{NAMESPACE}}::kNumFrames;
  static constexpr int kNumBodies = {{NAMESPACE}}::kNumBodies;
  static constexpr bool kBakedParameters = {{BAKED}};
  static const char* name() noexcept { return kModelName; }
  static const char* joint_name(int k) noexcept { return kJointNames[k]; }
  static const char* state_name(int i) noexcept { return kStateNames[i]; }
{{MODEL_WRAPPERS}}
};

}  // namespace {{NAMESPACE}}

#endif  // {{GUARD}}
