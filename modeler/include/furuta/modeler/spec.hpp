// The model specification: what a spec file (YAML) says, parsed and validated.
//
// A spec describes a serial chain by its Denavit–Hartenberg (DH) table, one row per DH
// row, each row a revolute joint or a fixed transform, with the inertial data of the rigid
// body attached to that row's frame, friction (viscous, Coulomb, a torque offset), sensors and
// the actuator.
// The format is documented in docs/spec-format.md.
//
// Conventions (docs/conventions.md):
//  - Standard DH (default): A_i = Rz(θ_i) Tz(d_i) Tx(a_i) Rx(α_i); frame i sits at the end of
//    row i. Modified DH (Craig): A_i = Rx(α_i) Tx(a_i) Rz(θ_i) Tz(d_i), where the row's a and
//    α are those of the previous link (a_{i−1}, α_{i−1} in Craig's notation).
//  - A revolute row's θ is q_k + offset (offset = the row's `theta`, default 0); a fixed
//    row's θ is its `theta` value. z0 is up, gravity acts along −z0.
//  - A body's centre of mass and its inertia tensor (about the centre of mass) are given in
//    the frame of the row it is attached to. Tensor entries are the matrix entries:
//    I_xx = ∫(y²+z²) dm, I_xy = −∫xy dm.
//  - Generalised coordinates q are the revolute rows in table order.
#pragma once

#include <ginac/ginac.h>  // parameter symbols and parsed expressions

#include <map>
#include <optional>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace furuta {

/// A position in a spec file; line and column are 1-based (0 = unknown).
struct SourceLocation {
  std::string file;
  int line = 0;
  int column = 0;
};

/// Bad user input in a spec file or in a --set override. what() reads
/// "FILE:LINE:COLUMN: error: KEY: expected EXPECTED, found FOUND".
class SpecError : public std::runtime_error {
 public:
  SpecError(SourceLocation where, std::string key, std::string expected, std::string found);

  const SourceLocation& where() const { return where_; }
  const std::string& key() const { return key_; }
  const std::string& expected() const { return expected_; }
  const std::string& found() const { return found_; }

 private:
  SourceLocation where_;
  std::string key_, expected_, found_;
};

/// An expression written in the spec, parsed into GiNaC over the parameter symbols.
struct SpecExpr {
  GiNaC::ex value = 0;   ///< in terms of Parameter::symbol (and numbers, Pi)
  std::string text;      ///< as written ("" when defaulted)
  SourceLocation where;  ///< where it was written (line 0 when defaulted)
  std::string key;       ///< its path in the spec, e.g. "dh[2].link.mass" (for messages)
};

/// A named parameter. An independent parameter has a number for value; a derived one has an
/// expression of other parameters (e.g. I1: m1*(2*a0)^2/12). Both stay symbols in the
/// derivation; derived ones are computed from the independent ones by generated code.
struct Parameter {
  std::string name;
  GiNaC::symbol symbol;  ///< the symbol used in every expression of the spec
  SpecExpr value;        ///< number (independent) or expression of other parameters
  bool derived = false;  ///< value depends on other parameters
  std::string unit;         ///< optional, free text ("kg", "m", "kg*m^2")
  std::string description;  ///< optional, free text
};

enum class DhConvention { kStandard, kModified };
enum class JointType { kRevolute, kFixed };

/// The rigid body attached to a DH row's frame.
struct Body {
  SpecExpr mass;                     ///< kg, ≥ 0
  SpecExpr com[3];                   ///< centre of mass in the row's frame, m
  SpecExpr inertia[3][3];            ///< about the centre of mass, in the row's frame, kg·m²
  SourceLocation where;              ///< the `link:` key
  SourceLocation inertia_where;      ///< the `inertia:` value (line 0 when defaulted)
};

/// One DH row.
struct DhRow {
  std::string name;        ///< joint name (revolute) or row name (fixed), unique
  JointType type = JointType::kRevolute;
  bool actuated = false;   ///< revolute only: an input torque acts on this joint
  SpecExpr a, d, alpha;    ///< m, m, rad
  SpecExpr theta;          ///< fixed: the angle; revolute: offset added to q (default 0)
  /// Revolute only, the joint's friction torque −b q̇ − f_c tanh(q̇ / v) + τ0 (N·m):
  SpecExpr friction;       ///< viscous coefficient b ≥ 0, N·m·s/rad (default 0)
  SpecExpr coulomb;        ///< Coulomb friction torque f_c ≥ 0, N·m (default 0)
  SpecExpr smoothing;      ///< velocity v > 0 of the smooth sign tanh(q̇ / v), rad/s (default 0.01)
  SpecExpr offset;         ///< constant torque τ0, any sign, N·m (default 0)
  std::optional<Body> body;
  SourceLocation where;    ///< the row's mapping in the file
};

/// An encoder (or ideal sensor) measuring a joint angle.
struct Sensor {
  std::string joint;         ///< name of a revolute row
  int row = -1;              ///< index into ModelSpec::rows
  long counts_per_rev = 0;   ///< 0 = ideal (no quantisation)
  SourceLocation where;
};

/// DC motor data (optional), for the voltage command V = R τ / Kt + Ke θ̇, Ke = 60/(2π Kv).
struct Motor {
  SpecExpr kt;               ///< torque constant, N·m/A
  SpecExpr resistance;       ///< armature resistance, Ω
  SpecExpr kv;               ///< speed constant, rpm/V
  SpecExpr supply_voltage;   ///< V
  SpecExpr no_load_current;  ///< A (default 0)
  SourceLocation where;
};

/// The actuator driving the actuated joint.
struct Actuator {
  std::string joint;     ///< name of the actuated revolute row
  int row = -1;          ///< index into ModelSpec::rows
  SpecExpr torque_limit; ///< N·m, > 0 (saturation |τ| ≤ limit)
  std::optional<Motor> motor;
  SourceLocation where;
};

/// A parsed, validated spec. Invariants established by parse_spec:
///  - names unique, at least one revolute row, at least one actuated revolute row, at least
///    one body with positive mass downstream of a revolute joint;
///  - every expression uses only declared parameters (no cycles among derived ones);
///  - with the parameter values: masses ≥ 0, inertia tensors symmetric, positive
///    semi-definite, principal moments obey the triangle inequality.
struct ModelSpec {
  std::string name;          ///< identifier: [A-Za-z_][A-Za-z0-9_]*
  std::string description;
  std::string source_path;   ///< as given to load_spec
  std::string source_text;   ///< the file's bytes (hashed into generated code)
  DhConvention convention = DhConvention::kStandard;
  SpecExpr gravity;          ///< magnitude g along −z0, m/s²
  std::vector<Parameter> parameters;  ///< in file order
  std::vector<DhRow> rows;
  std::vector<Sensor> sensors;
  std::optional<Actuator> actuator;
  /// --set overrides applied, as NAME=VALUE text, in the order given (part of the hash).
  std::vector<std::string> overrides;

  /// Indices into rows of the revolute rows, i.e. of q_0, q_1, … in order.
  std::vector<int> joint_rows() const;
  /// Indices into joint_rows() of the actuated joints (the inputs u, in order).
  std::vector<int> actuated_joints() const;
  /// Parameter by name, or nullptr.
  const Parameter* find_parameter(const std::string& name) const;
  /// Numeric values of all parameters (derived ones evaluated), for GiNaC subs. Each value
  /// is a GiNaC::numeric: an exact rational when the value is rational (I1 = 3/200),
  /// otherwise a float (a value such as 90deg or sqrt(2)).
  /// Derived parameters are evaluated in dependency order (Kahn's algorithm over the
  /// parameters each one uses, ties to the earlier in the file): O(n log n + total expression
  /// size) for n parameters. Before a value is computed, a bound on the digits of its exact
  /// numbers is checked against detail::kMaxNumberDigits (SpecError at the parameter).
  GiNaC::exmap parameter_values() const;
  /// Evaluate an expression of parameters to a double (throws SpecError if not numeric).
  double evaluate(const SpecExpr& e) const;
};

/// Evaluates `e` with the values of parameter_values() (computed once for many expressions) to
/// a finite real double; SpecError at the expression's place otherwise, also when the exact
/// numbers of the substituted expression could pass detail::kMaxNumberDigits (checked first).
double evaluate_with(const SpecExpr& e, const GiNaC::exmap& values);

/// One --set override: NAME=VALUE, VALUE an expression (may use other parameters).
struct Override {
  std::string name;
  std::string value;
};

/// Parses "NAME=VALUE"; throws SpecError (file "--set") when malformed.
Override parse_override(const std::string& text);

// Limits on a spec, each checked before the work it bounds; a spec past one is a SpecError
// naming the limit (docs/spec-format.md, "Limits"; the expression limits are in
// expression_parser.hpp).

/// The largest spec file load_spec reads, bytes (the shipped examples are under 4 KiB).
inline constexpr std::size_t kMaxSpecBytes = 1 << 20;
/// The most entries of `parameters` (the examples have 12 to 22; a generated n-link spec has
/// 6 + 5 n, 66 for 12 links).
inline constexpr std::size_t kMaxParameters = 1000;
/// The most rows of the `dh` table, revolute and fixed: the arm, the pivot row and 12 links,
/// the longest chain make_n_link_spec writes. The derivation's cost grows steeply with the
/// chain (docs/spec-format.md, "Limits", gives measured times).
inline constexpr std::size_t kMaxDhRows = 14;

/// Reads and validates a spec file. Throws SpecError on any problem (file, line, column,
/// key, expected vs found), std::runtime_error if the file cannot be read, is a directory or
/// is larger than kMaxSpecBytes (read no further than that: a device never ends).
ModelSpec load_spec(const std::string& path, const std::vector<Override>& overrides = {});

/// Same, from text; `filename` is used in messages.
ModelSpec parse_spec(const std::string& text, const std::string& filename,
                     const std::vector<Override>& overrides = {});

}  // namespace furuta
