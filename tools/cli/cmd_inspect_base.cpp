// furuta inspect SPEC --base-parameters [--regressor-out DIR]: the base inertial parameters
// of the spec's chain (furuta/modeler/base_parameters.hpp), each as its combination of the
// standard parameters π (furuta/modeler/regressor.hpp), in the spec's parameters, and its
// value; with --regressor-out, the generated Y_base (emit_regressor.hpp) written to DIR too.
#include <cstdio>
#include <iostream>
#include <sstream>

#include "cli_common.hpp"
#include "furuta/modeler/base_parameters.hpp"
#include "furuta/modeler/emit_regressor.hpp"

namespace furuta::cli {

std::string base_parameters_text(const ModelSpec& spec, const std::string& regressor_dir) {
  const Regressor r = derive_regressor(spec);
  const BaseParameters b = find_base_parameters(r);
  if (!regressor_dir.empty()) {
    const GeneratedFiles f = emit_base_regressor_cpp(r, b);
    write_files_atomically(regressor_dir, {{f.header_name, f.header}, {f.source_name, f.source}});
  }
  std::ostringstream out;
  char value[64];
  out << "Base parameters of " << spec.name << ": " << b.base.size() << " of " << r.p
      << " standard parameters (numerical rank " << b.rank << " of the regressor stacked at "
      << b.samples << " random states).\n";
  out << "Geometry symbols (DH lengths, gravity) the coefficients are written in:";
  for (const std::string& g : b.geometry) out << " " << g;
  out << "\n\n";
  for (size_t j = 0; j < b.base.size(); ++j) {
    const BaseParameter& B = b.base[j];
    std::snprintf(value, sizeof value, "%.9g", B.value);
    out << "  " << j + 1 << ". " << b.combination(r, static_cast<int>(j)) << "\n"
        << "     = " << B.expression_text << "\n"
        << "     = " << value << (B.exact ? "" : "   (coefficients numeric: not reconstructed)")
        << "\n";
  }
  out << "\nNever in the dynamics (" << b.absent.size() << "):";
  for (int k : b.absent) out << " " << r.parameters[k].name;
  out << "\n";
  return out.str();
}

}  // namespace furuta::cli
