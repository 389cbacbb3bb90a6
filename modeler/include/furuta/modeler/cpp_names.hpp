// Names that become C++ identifiers in generated code (the model's name is its namespace,
// each parameter a field of its Parameters struct) must compile there.
#pragma once

#include <string>

namespace furuta {

/// Why `name` cannot be a C++ name of generated code, or "" when it can: not an identifier, a
/// C++ keyword or alternative token, a name the generated code itself declares (Scalar,
/// Parameters, Model, …), a macro of <cmath> (M_PI, NAN, …), or reserved for the C++
/// implementation (a double underscore, or an underscore and a capital letter at the start).
std::string cpp_name_problem(const std::string& name);

}  // namespace furuta
