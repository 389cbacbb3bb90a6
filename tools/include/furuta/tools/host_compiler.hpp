// The host C++ compiler that the tools run on generated code at run time: `furuta verify`,
// CompiledModelLibrary (compiled_dynamics_model.hpp) and ExportedControllerLibrary
// (exported_controller.hpp).
#pragma once

#include <string>

namespace furuta {

/// The C++ compiler used by default to compile generated code: $CXX if set and not empty,
/// else the one furuta was built with. It is run without a shell: one program, not a
/// command line.
std::string default_compiler();

}  // namespace furuta
