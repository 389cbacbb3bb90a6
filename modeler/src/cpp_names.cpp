#include "furuta/modeler/cpp_names.hpp"

#include <algorithm>
#include <cctype>
#include <set>

namespace furuta {
namespace {

const std::set<std::string>& keywords() {
  static const std::set<std::string> k = {
      "alignas", "alignof", "and", "and_eq", "asm", "auto", "bitand", "bitor", "bool", "break",
      "case", "catch", "char", "char8_t", "char16_t", "char32_t", "class", "compl", "concept",
      "const", "consteval", "constexpr", "constinit", "const_cast", "continue", "co_await",
      "co_return", "co_yield", "decltype", "default", "delete", "do", "double", "dynamic_cast",
      "else", "enum", "explicit", "export", "extern", "false", "float", "for", "friend", "goto",
      "if", "inline", "int", "long", "mutable", "namespace", "new", "noexcept", "not", "not_eq",
      "nullptr", "operator", "or", "or_eq", "private", "protected", "public", "register",
      "reinterpret_cast", "requires", "return", "short", "signed", "sizeof", "static",
      "static_assert", "static_cast", "struct", "switch", "template", "this", "thread_local",
      "throw", "true", "try", "typedef", "typeid", "typename", "union", "unsigned", "using",
      "virtual", "void", "volatile", "wchar_t", "while", "xor", "xor_eq"};
  return k;
}

// Declared by every generated header (templates/model.in.hpp) or needed by its code.
const std::set<std::string>& generated_names() {
  static const std::set<std::string> g = {
      "Scalar", "Parameters", "Model", "std", "sin_cos", "kNumJoints", "kNumStates",
      "kNumInputs", "kNumFrames", "kNumBodies", "kNumParameters", "kModelName", "kJointNames",
      "kStateNames", "kParameterNames", "kBakedParameters"};
  return g;
}

// Object-like macros of <cmath> / <math.h> (C and POSIX) that would replace the name.
const std::set<std::string>& cmath_macros() {
  static const std::set<std::string> m = {
      "M_E", "M_LOG2E", "M_LOG10E", "M_LN2", "M_LN10", "M_PI", "M_PI_2", "M_PI_4", "M_1_PI",
      "M_2_PI", "M_2_SQRTPI", "M_SQRT2", "M_SQRT1_2", "NAN", "INFINITY", "HUGE_VAL", "HUGE_VALF",
      "HUGE_VALL", "FP_NAN", "FP_INFINITE", "FP_ZERO", "FP_SUBNORMAL", "FP_NORMAL", "FP_ILOGB0",
      "FP_ILOGBNAN", "MATH_ERRNO", "MATH_ERREXCEPT", "math_errhandling", "EDOM", "ERANGE",
      "EILSEQ", "errno", "assert", "NULL", "EOF"};
  return m;
}

}  // namespace

std::string cpp_name_problem(const std::string& name) {
  const auto ident_char = [](char c) { return std::isalnum(static_cast<unsigned char>(c)) || c == '_'; };
  if (name.empty() || std::isdigit(static_cast<unsigned char>(name[0])) ||
      !std::all_of(name.begin(), name.end(), ident_char))
    return "not an identifier ([A-Za-z_][A-Za-z0-9_]*)";
  if (keywords().count(name)) return "a C++ keyword";
  if (generated_names().count(name)) return "a name the generated code declares";
  if (cmath_macros().count(name)) return "a macro of <cmath>";
  if (name.find("__") != std::string::npos ||
      (name.size() > 1 && name[0] == '_' && std::isupper(static_cast<unsigned char>(name[1]))))
    return "reserved for the C++ implementation";
  return "";
}

}  // namespace furuta
