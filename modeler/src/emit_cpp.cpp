#include "furuta/modeler/emit_cpp.hpp"

#include <charconv>
#include <cmath>
#include <cstdio>
#include <map>
#include <set>
#include <sstream>
#include <stdexcept>

#include "sha256.hpp"
#include "furuta/modeler/template_engine.hpp"

#ifndef FURUTA_VERSION
#define FURUTA_VERSION "0.0.0"
#endif

namespace furuta {
namespace {

std::string one_line(std::string s) {
  for (char& c : s)
    if (c == '\n' || c == '\r') c = ' ';
  return s;
}

std::string join(const std::vector<std::string>& items, const std::string& sep) {
  std::string s;
  for (size_t i = 0; i < items.size(); ++i) s += (i ? sep : "") + items[i];
  return s;
}

std::string quoted_list(const std::vector<std::string>& items) {
  std::vector<std::string> q;
  for (const std::string& s : items) q.push_back("\"" + s + "\"");
  return join(q, ", ");
}

// Argument names a kernel receives, by signature.
std::vector<std::string> kernel_args(KernelArgs a) {
  std::vector<std::string> names;
  for (const KernelArray& in : kernel_inputs(a)) names.push_back(in.name);
  names.push_back("p");
  return names;
}

// `indent head(params...)tail`, the parameters filled greedily into lines of at most 97
// characters, continuation lines aligned after the opening parenthesis.
std::string wrapped_call(const std::string& indent, const std::string& head,
                         const std::vector<std::string>& params, const std::string& tail) {
  constexpr size_t kWidth = 97;
  std::string text, line = indent + head + "(";
  const std::string continuation(line.size(), ' ');
  bool first = true;
  for (size_t i = 0; i < params.size(); ++i) {
    const std::string piece = params[i] + (i + 1 < params.size() ? "," : ")" + tail);
    if (!first && line.size() + 1 + piece.size() > kWidth) {
      text += line + "\n";
      line = continuation + piece;
    } else {
      line += (first ? "" : " ") + piece;
    }
    first = false;
  }
  return text + line;
}

// The signature of a kernel: with array extents (declarations, definitions) or as pointers
// (the Model wrappers), followed by `tail`.
std::string signature(const KernelInfo& k, const std::string& indent, const std::string& prefix,
                      bool pointers, const std::string& tail) {
  std::vector<std::string> params;
  auto array = [&](const char* constness, const KernelArray& a) {
    params.push_back(std::string(constness) + "Scalar" +
                     (pointers ? std::string("* ") + a.name
                               : std::string(" ") + a.name + "[" + array_length_text(a.length) + "]"));
  };
  for (const KernelArray& in : kernel_inputs(k.args)) array("const ", in);
  params.push_back("const Parameters& p");
  for (const KernelArray& out : k.outputs) array("", out);
  return wrapped_call(indent, prefix + (k.scalar ? "Scalar " : "void ") + k.name, params, tail);
}

std::string doc_comment(const KernelInfo& k) {
  std::string s = "/// ";
  for (const char* c = k.doc; *c; ++c) s += *c == '\n' ? std::string("\n/// ") : std::string(1, *c);
  return s + "\n";
}

// Whether a joint has the Coulomb or offset term (the table's comment on Q names viscous
// friction only, and stays as it is for models without them).
bool has_coulomb_or_offset(const SymbolicModel& M) {
  for (int k = 0; k < M.n; ++k)
    if (!M.coulomb[k].is_zero() || !M.offset[k].is_zero()) return true;
  return false;
}

// The call a Model wrapper makes: ns::name(arguments).
std::string forwarding_call(const KernelInfo& k, const std::string& ns) {
  std::string s = std::string(k.scalar ? "return " : "") + ns + "::" + k.name + "(";
  for (const std::string& a : kernel_args(k.args)) s += a + ", ";
  for (const KernelArray& out : k.outputs) s += std::string(out.name) + ", ";
  return s.substr(0, s.size() - 2) + ");";
}

class KernelWriter {
 public:
  KernelWriter(const Slp& slp, const Kernel& k, bool fp32, bool fused_trig)
      : slp_(slp), k_(k), info_(k.info()), fp32_(fp32), fused_trig_(fused_trig) {}

  bool used_sin_cos() const { return used_sin_cos_; }

  std::string body(OpCounts& counts) {
    std::vector<int> roots;
    for (const KernelOutput& o : k_.outputs) roots.push_back(o.node);
    if (k_.result >= 0) roots.push_back(k_.result);
    const std::vector<int> ids = needed_nodes(slp_, roots);
    counts = count_ops(slp_, ids);
    std::ostringstream os;
    std::set<std::string> used;
    for (int id : ids)
      if (slp_.node(id).op == Op::kInput) used.insert(input_array(slp_.inputs()[slp_.node(id).input]));
    for (const std::string& a : kernel_args(info_.args))
      if (!used.count(a)) os << "  (void)" << a << ";\n";
    // sin and cos of the same argument: one call of sin_cos() for both.
    std::map<int, int> sin_of, cos_of;  // argument node -> sin / cos node
    for (int id : ids) {
      const SlpNode& n = slp_.node(id);
      if (n.op == Op::kSin) sin_of[n.a] = id;
      if (n.op == Op::kCos) cos_of[n.a] = id;
    }
    for (int id : ids) {
      const SlpNode& n = slp_.node(id);
      if (n.op == Op::kConst || n.op == Op::kInput || temps_.count(id)) continue;
      if (fused_trig_ && (n.op == Op::kSin || n.op == Op::kCos) && sin_of.count(n.a) &&
          cos_of.count(n.a)) {
        const int si = sin_of[n.a], ci = cos_of[n.a];
        temps_[si] = "t" + std::to_string(temps_.size());
        temps_[ci] = "t" + std::to_string(temps_.size());
        os << "  Scalar " << temps_[si] << ", " << temps_[ci] << ";\n  sin_cos(" << operand(n.a)
           << ", " << temps_[si] << ", " << temps_[ci] << ");\n";
        used_sin_cos_ = true;
        continue;
      }
      const std::string name = "t" + std::to_string(temps_.size());
      temps_[id] = name;
      os << "  const Scalar " << name << " = " << expression(n) << ";\n";
    }
    for (const KernelOutput& o : k_.outputs)
      os << "  " << info_.outputs[o.array].name << "[" << o.index << "] = " << operand(o.node)
         << ";\n";
    if (k_.result >= 0) os << "  return " << operand(k_.result) << ";\n";
    return os.str();
  }

 private:
  std::string input_array(const SlpInput& in) const {
    const bool x = info_.args == KernelArgs::kXU;
    switch (in.kind) {
      case SlpInput::Kind::kQ: return x ? "x" : "q";
      case SlpInput::Kind::kQd: return x ? "x" : "qd";
      case SlpInput::Kind::kU: return "u";
      case SlpInput::Kind::kParameter: return "p";
    }
    return "";
  }

  std::string input_text(const SlpInput& in) const {
    const bool x = info_.args == KernelArgs::kXU;
    switch (in.kind) {
      case SlpInput::Kind::kQ:
        return x ? "x[" + std::to_string(2 * in.index) + "]" : "q[" + std::to_string(in.index) + "]";
      case SlpInput::Kind::kQd:
        return x ? "x[" + std::to_string(2 * in.index + 1) + "]"
                 : "qd[" + std::to_string(in.index) + "]";
      case SlpInput::Kind::kU: return "u[" + std::to_string(in.index) + "]";
      case SlpInput::Kind::kParameter: return "p." + in.name;
    }
    return "";
  }

  std::string operand(int id) const {
    const SlpNode& n = slp_.node(id);
    if (n.op == Op::kConst) {
      const std::string lit = cpp_literal(n.value, fp32_);
      return n.value < 0 ? "(" + lit + ")" : lit;
    }
    if (n.op == Op::kInput) return input_text(slp_.inputs()[n.input]);
    return temps_.at(id);
  }

  std::string expression(const SlpNode& n) const {
    switch (n.op) {
      case Op::kAdd: return operand(n.a) + " + " + operand(n.b);
      case Op::kSub: return operand(n.a) + " - " + operand(n.b);
      case Op::kMul: return operand(n.a) + " * " + operand(n.b);
      case Op::kDiv: return operand(n.a) + " / " + operand(n.b);
      case Op::kNeg: return "-" + operand(n.a);
      case Op::kSin: return "std::sin(" + operand(n.a) + ")";
      case Op::kCos: return "std::cos(" + operand(n.a) + ")";
      case Op::kPow:
        return "std::pow(" + operand(n.a) + ", " + cpp_literal(n.value, fp32_) + ")";
      case Op::kCallSin:
      case Op::kCallCos:
      case Op::kTan:
      case Op::kExp:
      case Op::kLog:
      case Op::kSqrt:
      case Op::kAbs:
      case Op::kTanh: return std::string("std::") + call_name(n.op) + "(" + operand(n.a) + ")";
      case Op::kConst:
      case Op::kInput: break;
    }
    return operand(static_cast<int>(&n - &slp_.node(0)));
  }

  const Slp& slp_;
  const Kernel& k_;
  const KernelInfo& info_;
  bool fp32_, fused_trig_;
  bool used_sin_cos_ = false;
  std::map<int, std::string> temps_;
};

std::string op_count_table(const std::map<std::string, OpCounts>& counts,
                           const std::vector<Kernel>& kernels) {
  std::ostringstream os;
  char line[160];
  std::snprintf(line, sizeof line, "//   %-20s %6s %6s %6s %6s\n", "kernel", "mul", "add", "div", "trig");
  os << line;
  for (const Kernel& k : kernels) {
    const OpCounts& c = counts.at(k.info().name);
    std::snprintf(line, sizeof line, "//   %-20s %6d %6d %6d %6d%s\n", k.info().name,
                  c.multiplications, c.additions, c.divisions, c.trigonometric,
                  c.other_calls ? (" + " + std::to_string(c.other_calls) + " other calls").c_str() : "");
    os << line;
  }
  std::string s = os.str();
  s.pop_back();  // the template supplies the final newline
  return s;
}

std::string guard_for(const std::string& base) {
  std::string g = "FURUTA_GENERATED_";
  for (char c : base) g += static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
  return g + "_HPP_";
}

}  // namespace

std::string cpp_literal(double v, bool single_precision) {
  // A literal that would not compile (inf, nan) is an error of the caller, never output.
  if (!std::isfinite(single_precision ? static_cast<double>(static_cast<float>(v)) : v))
    throw std::invalid_argument("cpp_literal: " + std::to_string(v) + " has no finite " +
                                (single_precision ? "float" : "double") + " literal");
  char buf[64];
  auto res = single_precision ? std::to_chars(buf, buf + sizeof buf, static_cast<float>(v))
                              : std::to_chars(buf, buf + sizeof buf, v);
  std::string s(buf, res.ptr);
  if (s.find_first_of(".en") == std::string::npos) s += ".0";
  return single_precision ? s + "f" : s;
}

std::string spec_hash(const ModelSpec& spec) {
  std::string bytes = spec.source_text;
  for (const std::string& o : spec.overrides) bytes += "\n--set " + o;
  return sha256_hex(bytes);
}

GeneratedFiles emit_cpp(const SymbolicModel& M, const Program& P, const EmitOptions& options) {
  const ModelSpec& spec = M.spec;
  const std::string base = options.basename.empty() ? spec.name : options.basename;
  const bool fp32 = options.codegen.single_precision;
  const bool baked = options.codegen.bake_parameters;

  TemplateValues v;
  std::map<std::string, OpCounts> counts;
  bool sin_cos = false;
  std::vector<std::string> declarations, definitions, wrappers;
  for (const Kernel& k : P.kernels) {
    const KernelInfo& info = k.info();
    KernelWriter w(P.slp, k, fp32, options.codegen.fused_trig);
    OpCounts c;
    const std::string body = w.body(c);
    counts[info.name] = c;
    sin_cos = sin_cos || w.used_sin_cos();
    std::string doc = doc_comment(info);
    if (info.id == KernelId::kGeneralizedForces && has_coulomb_or_offset(M))
      doc += "/// Here also Coulomb friction and torque offsets: Q -= fc .* tanh(qd ./ v), Q += tau0.\n";
    declarations.push_back(doc + signature(info, "", "", false, " noexcept;"));
    definitions.push_back(signature(info, "", "", false, " noexcept {") + "\n" + body + "}");
    wrappers.push_back(signature(info, "  ", "static ", true, " noexcept {") + "\n    " +
                       forwarding_call(info, base) + "\n  }");
  }
  v.text["KERNEL_DECLARATIONS"] = join(declarations, "\n");
  v.text["KERNEL_DEFINITIONS"] = join(definitions, "\n\n");
  v.text["MODEL_WRAPPERS"] = join(wrappers, "\n");

  std::string file = spec.source_path;
  const size_t slash = file.find_last_of('/');
  if (slash != std::string::npos) file = file.substr(slash + 1);
  std::string banner = "// Generated by furuta " FURUTA_VERSION " from " + file + " (sha256 " +
                       spec_hash(spec) + "). DO NOT EDIT.\n";
  if (!spec.overrides.empty()) banner += "// Overrides: " + join(spec.overrides, ", ") + "\n";
  banner += std::string("// Options: scalar ") + (fp32 ? "float" : "double") + ", parameters " +
            (baked ? "baked in" : "symbolic (struct Parameters)") + ", sin/cos " +
            (options.codegen.fused_trig ? "of one angle evaluated together (sin_cos)" : "from <cmath>") +
            ".";
  if (!spec.description.empty()) banner += "\n// " + one_line(spec.description);

  const std::vector<int> rows = spec.joint_rows();
  std::vector<std::string> joints, states, inputs;
  for (int r : rows) joints.push_back(spec.rows[r].name);
  for (const std::string& j : joints) {
    states.push_back(j);
    states.push_back(j + "_dot");
  }
  for (int j : M.input_joint) inputs.push_back("torque on " + joints[j]);

  std::vector<std::string> fields, pnames;
  if (!baked) {
    for (const Parameter& p : spec.parameters) {
      if (p.derived) continue;
      std::string comment;
      if (!p.description.empty()) comment = one_line(p.description);
      if (!p.unit.empty()) comment += (comment.empty() ? "" : ", ") + p.unit;
      const double value = spec.evaluate(p.value);
      fields.push_back("  Scalar " + p.name + " = " + cpp_literal(value, fp32) + ";" +
                       (comment.empty() ? "" : "  ///< " + comment));
      pnames.push_back(p.name);
    }
  }

  v.text["BANNER"] = banner;
  v.text["NAME"] = spec.name;
  v.text["NAMESPACE"] = base;
  v.text["HEADER"] = base + ".hpp";
  v.text["GUARD"] = guard_for(base);
  v.text["SCALAR"] = fp32 ? "float" : "double";
  v.text["NQ"] = std::to_string(M.n);
  v.text["NX"] = std::to_string(2 * M.n);
  v.text["NU"] = std::to_string(M.m);
  v.text["NFRAMES"] = std::to_string(M.frame_origins.size());
  v.text["NBODIES"] = std::to_string(M.com_positions.size());
  v.text["NPARAMS"] = std::to_string(pnames.size());
  v.text["BAKED"] = baked ? "true" : "false";
  v.text["JOINT_LIST"] = join(joints, ", ");
  v.text["INPUT_LIST"] = join(inputs, ", ");
  v.text["JOINT_NAMES"] = quoted_list(joints);
  v.text["STATE_NAMES"] = quoted_list(states);
  v.text["PARAMETER_NAMES"] = quoted_list(pnames);
  v.text["PARAMETER_FIELDS"] = join(fields, "\n");
  v.text["OP_COUNTS"] = op_count_table(counts, P.kernels);
  v.flags["HAS_PARAMETERS"] = !pnames.empty();
  v.flags["FUSED_TRIG"] = sin_cos;
  v.flags["FLOAT"] = fp32;

  GeneratedFiles out;
  out.header_name = base + ".hpp";
  out.source_name = base + ".cpp";
  out.header = render_template("model.in.hpp", embedded_template("model.in.hpp"), v);
  out.source = render_template("model.in.cpp", embedded_template("model.in.cpp"), v);
  return out;
}

namespace {

// Single-precision code holds every parameter as a float: a value beyond the float range would
// print as an uncompilable literal (inff), a non-zero one below it would silently become 0.
void check_float_range(const ModelSpec& spec) {
  const GiNaC::exmap values = spec.parameter_values();
  for (const Parameter& p : spec.parameters) {
    const double v = evaluate_with(p.value, values);
    const float f = static_cast<float>(v);
    if (std::isfinite(f) && (v == 0 || f != 0)) continue;
    std::ostringstream found;
    found << "'" << (p.value.text.empty() ? p.name : p.value.text) << "' = " << v;
    throw SpecError(p.value.where, p.value.key,
                    "a value a float can hold (0, or 1.4e-45 to 3.4e38 in magnitude) for "
                    "single-precision code",
                    found.str());
  }
}

}  // namespace

GeneratedFiles generate_cpp(const ModelSpec& spec, const EmitOptions& options) {
  if (options.codegen.single_precision) check_float_range(spec);
  const SymbolicModel model = derive(spec);
  const Program program = build_program(model, options.codegen);
  return emit_cpp(model, program, options);
}

}  // namespace furuta
