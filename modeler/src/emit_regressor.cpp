// Generated C++ of the base-parameter regressor (see emit_regressor.hpp).
#include "furuta/modeler/emit_regressor.hpp"

#include <cctype>
#include <cstdio>
#include <map>
#include <set>
#include <sstream>

#include "slp_builder.hpp"

namespace furuta {
namespace {

using GiNaC::ex;

// Prints the needed nodes of `outputs` as `const Scalar tN = …;` lines, then
// `array[i] = …;`. q̈_j and σ_j are inputs of kind kU, indices j and n + j.
class Writer {
 public:
  Writer(const Slp& slp, int n) : slp_(slp), n_(n) {}

  std::string body(const std::string& array, const std::vector<int>& outputs, OpCounts& counts) {
    const std::vector<int> ids = needed_nodes(slp_, outputs);
    counts = count_ops(slp_, ids);
    temps_.clear();  // each function computes what it needs
    std::ostringstream os;
    for (int id : ids) {
      const SlpNode& node = slp_.node(id);
      if (node.op == Op::kConst || node.op == Op::kInput || temps_.count(id)) continue;
      const std::string name = "t" + std::to_string(temps_.size());
      os << "  const Scalar " << name << " = " << expression(node) << ";\n";
      temps_[id] = name;
    }
    for (size_t i = 0; i < outputs.size(); ++i)
      os << "  " << array << "[" << i << "] = " << operand(outputs[i]) << ";\n";
    return os.str();
  }
  std::set<SlpInput::Kind> used_kinds(const std::vector<int>& outputs) const {
    std::set<SlpInput::Kind> kinds;
    for (int id : needed_nodes(slp_, outputs))
      if (slp_.node(id).op == Op::kInput) kinds.insert(slp_.inputs()[slp_.node(id).input].kind);
    return kinds;
  }

 private:
  std::string operand(int id) const {
    const SlpNode& node = slp_.node(id);
    if (node.op == Op::kConst) {
      const std::string lit = cpp_literal(node.value, false);
      return node.value < 0 ? "(" + lit + ")" : lit;
    }
    if (node.op == Op::kInput) {
      const SlpInput& in = slp_.inputs()[node.input];
      switch (in.kind) {
        case SlpInput::Kind::kQ: return "q[" + std::to_string(in.index) + "]";
        case SlpInput::Kind::kQd: return "qd[" + std::to_string(in.index) + "]";
        case SlpInput::Kind::kU:
          return in.index < n_ ? "qdd[" + std::to_string(in.index) + "]"
                               : "sigma[" + std::to_string(in.index - n_) + "]";
        case SlpInput::Kind::kParameter: return "p." + in.name;
      }
    }
    return temps_.at(id);
  }
  std::string expression(const SlpNode& node) const {
    switch (node.op) {
      case Op::kAdd: return operand(node.a) + " + " + operand(node.b);
      case Op::kSub: return operand(node.a) + " - " + operand(node.b);
      case Op::kMul: return operand(node.a) + " * " + operand(node.b);
      case Op::kDiv: return operand(node.a) + " / " + operand(node.b);
      case Op::kNeg: return "-" + operand(node.a);
      case Op::kSin: return "std::sin(" + operand(node.a) + ")";
      case Op::kCos: return "std::cos(" + operand(node.a) + ")";
      case Op::kPow:
        return "std::pow(" + operand(node.a) + ", " + cpp_literal(node.value, false) + ")";
      default: return std::string("std::") + call_name(node.op) + "(" + operand(node.a) + ")";
    }
  }

  const Slp& slp_;
  int n_;
  std::map<int, std::string> temps_;
};

std::string escaped(const std::string& s) {
  std::string out;
  for (char c : s) {
    if (c == '"' || c == '\\') out += '\\';
    out += c;
  }
  return out;
}

std::string counts_line(const char* name, const OpCounts& c) {
  char line[128];
  std::snprintf(line, sizeof line, "//   %-20s %6d %6d %6d %6d\n", name, c.multiplications,
                c.additions, c.divisions, c.trigonometric);
  return line;
}

}  // namespace

GeneratedFiles emit_base_regressor_cpp(const Regressor& R, const BaseParameters& b,
                                       const std::string& basename) {
  const ModelSpec& spec = R.spec;
  const std::string base = basename.empty() ? spec.name : basename;
  DeriveOptions d;
  d.jacobians = false;
  const SymbolicModel M = derive(spec, d);  // the variable table and basis of the builder
  Slp slp;
  CodegenOptions options;
  options.fused_trig = false;
  SlpBuilder builder(M, options, slp);
  const int n = R.n, nb = static_cast<int>(b.base.size());

  GiNaC::exmap to_model, zero_rest;
  // The regressor's basis has symbols of its own: the model's stand in for them.
  auto same_angles = [&](const std::vector<TrigAngle>& from, const std::vector<TrigAngle>& to) {
    for (size_t a = 0; a < from.size(); ++a) {
      to_model[from[a].s] = to[a].s;
      to_model[from[a].c] = to[a].c;
    }
  };
  same_angles(R.basis.cumulative(), M.basis.cumulative());
  same_angles(R.basis.joint_angles(), M.basis.joint_angles());
  same_angles(R.basis.constants(), M.basis.constants());
  for (int k = 0; k < n; ++k) {
    to_model[R.qd[k]] = M.qd[k];
    zero_rest[R.qdd[k]] = 0;
    zero_rest[R.sigma[k]] = 0;
  }
  // Y_ij = c0 + Σ_k c_k q̈_k + Σ_k s_k σ_k, each coefficient a function of q and q̇.
  std::vector<int> Y(n * nb);
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < nb; ++j) {
      const ex e = R.Y[i][b.base[j].column].subs(to_model).expand();
      int node = builder.build(e.subs(zero_rest));
      for (int k = 0; k < n; ++k) {
        const ex c = e.coeff(R.qdd[k], 1), s = e.coeff(R.sigma[k], 1);
        if (!c.is_zero()) {
          const int cn = builder.build(c);
          node = slp.add(node, slp.mul(cn, slp.input({SlpInput::Kind::kU, k, ""})));
        }
        if (!s.is_zero()) {
          const int sn = builder.build(s);
          node = slp.add(node, slp.mul(sn, slp.input({SlpInput::Kind::kU, n + k, ""})));
        }
      }
      Y[i * nb + j] = node;
    }
  std::vector<int> pib(nb);
  for (int j = 0; j < nb; ++j) pib[j] = builder.build(b.base[j].expression);

  Writer w(slp, n);
  OpCounts cy, cp;
  const std::string body_y = w.body("Y", Y, cy);
  const std::string body_p = w.body("pi_base", pib, cp);

  std::string file = spec.source_path;
  const size_t slash = file.find_last_of('/');
  if (slash != std::string::npos) file = file.substr(slash + 1);
  std::ostringstream h, c;
  const std::string banner = "// Generated by furuta " FURUTA_VERSION " from " + file +
                             " (sha256 " + spec_hash(spec) + "). DO NOT EDIT.\n";
  h << banner
    << "// Base-parameter regressor of " << spec.name << ": tau = Y_base(q, qd, qdd, sigma) pi_base\n"
    << "// with tau = H qdd + h + g - Q_friction, sigma_k = tanh(qd_k / v_k) (Coulomb friction).\n"
    << "// " << nb << " base parameters of " << R.p << " standard ones (numerical rank " << b.rank
    << "), each a combination of the standard parameters pi (furuta/modeler/regressor.hpp):\n";
  for (int j = 0; j < nb; ++j) h << "//   " << j << ": " << b.combination(R, j) << "\n";
  h << "//\n// Operation counts (multiplications incl. negations, additions, divisions, sin/cos calls):\n"
    << "//   function                mul    add    div   trig\n"
    << counts_line("base_regressor", cy) << counts_line("base_parameters", cp);
  std::string guard = "FURUTA_GENERATED_" + base + "_REGRESSOR_HPP_";
  for (char& ch : guard) ch = static_cast<char>(std::toupper(static_cast<unsigned char>(ch)));
  h << "#ifndef " << guard << "\n#define " << guard << "\n\n#include \"" << base << ".hpp\"\n\n"
    << "namespace " << base << " {\n\n"
    << "inline constexpr int kNumBaseParameters = " << nb << ";\n\n"
    << "/// Each base parameter as its combination of the standard parameters.\n"
    << "extern const char* const kBaseParameterNames[kNumBaseParameters];\n\n"
    << "/// Y_base(q, qd, qdd, sigma), kNumJoints x kNumBaseParameters, row-major.\n"
    << "void base_regressor(const Scalar q[kNumJoints], const Scalar qd[kNumJoints],\n"
    << "                    const Scalar qdd[kNumJoints], const Scalar sigma[kNumJoints],\n"
    << "                    const Parameters& p, Scalar Y[kNumJoints * kNumBaseParameters]) noexcept;\n\n"
    << "/// The base parameters' values for the parameters p.\n"
    << "void base_parameters(const Parameters& p, Scalar pi_base[kNumBaseParameters]) noexcept;\n\n"
    << "}  // namespace " << base << "\n\n#endif  // " << guard << "\n";

  c << banner << "#include \"" << base << "_regressor.hpp\"\n\n#include <cmath>\n\nnamespace " << base
    << " {\n\nconst char* const kBaseParameterNames[kNumBaseParameters] = {\n";
  for (int j = 0; j < nb; ++j) c << "    \"" << escaped(b.combination(R, j)) << "\",\n";
  c << "};\n\n";
  const std::set<SlpInput::Kind> ky = w.used_kinds(Y), kp = w.used_kinds(pib);
  c << "void base_regressor(const Scalar q[kNumJoints], const Scalar qd[kNumJoints],\n"
    << "                    const Scalar qdd[kNumJoints], const Scalar sigma[kNumJoints],\n"
    << "                    const Parameters& p, Scalar Y[kNumJoints * kNumBaseParameters]) noexcept {\n";
  if (!ky.count(SlpInput::Kind::kQ)) c << "  (void)q;\n";
  if (!ky.count(SlpInput::Kind::kQd)) c << "  (void)qd;\n";
  if (!ky.count(SlpInput::Kind::kParameter)) c << "  (void)p;\n";
  c << "  (void)qdd;\n  (void)sigma;\n" << body_y << "}\n\n";
  c << "void base_parameters(const Parameters& p, Scalar pi_base[kNumBaseParameters]) noexcept {\n";
  if (!kp.count(SlpInput::Kind::kParameter)) c << "  (void)p;\n";
  c << body_p << "}\n\n}  // namespace " << base << "\n";
  return GeneratedFiles{base + "_regressor.hpp", base + "_regressor.cpp", h.str(), c.str()};
}

}  // namespace furuta
