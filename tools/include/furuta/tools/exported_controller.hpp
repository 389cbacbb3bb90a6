// The exported firmware controller (`furuta generate SPEC --controller [CONFIG]`,
// controller_export.hpp) compiled by the host C++ compiler and loaded at run time, so that a
// study runs the very float (or double) code the firmware runs, for any spec read at run time,
// in the runtime's closed loop (run_closed_loop, closed_loop.hpp).
//
// compile() writes the generated model, the controller and the header-only firmware
// (furuta/firmware/) into a fresh private temporary directory, adds a shim of extern "C"
// entry points over the controller's interface (<base>_controller.hpp: reset, step, estimate,
// its constants), compiles all with `compiler -std=c++17 -O2 -fPIC -shared
// -fvisibility=hidden -I<dir>` (the generated code is dependency-free; only the shim's entry
// points are exported), loads the library and removes the directory. Each library of a
// process gets generated names of its own (furuta_exported_<n>), so that any number of them,
// of any specs and configs, can be loaded at once.
// Either firmware controller works: the single pendulum's energy swing-up
// (furuta/firmware/controller.hpp) and the multi-link planned one
// (furuta/firmware/planned_controller.hpp), as the export picks them (for a multi-link
// model the export plans the swing-up at generation time: seconds).
//
// make_controller() gives a fresh controller on the loaded code: its own state, in storage
// of the state's size and alignment, reset as the firmware's reset() leaves it (pendulum
// hanging at rest, counts 0 there, swing-up). It is a CountsController
// (furuta/runtime/simulation/firmware_controller.hpp): readings → counts with the export's
// counts per revolution and zero angles, dt from the sample times (the nominal period at the
// first sample), no operator stop; on the same readings it commands bit for bit what
// FirmwareController<M, C> on the same generated code compiled into a program commands. It
// keeps the library loaded while it lives.
#pragma once

#include <cstddef>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "furuta/modeler/spec.hpp"
#include "furuta/runtime/simulation/firmware_controller.hpp"
#include "furuta/tools/controller_config.hpp"
#include "furuta/tools/host_compiler.hpp"  // default_compiler

namespace furuta {

class SharedLibrary;  // tools/src/shared_library.hpp

class ExportedControllerLibrary : public std::enable_shared_from_this<ExportedControllerLibrary> {
 public:
  /// Generates the controller of `spec` with `config` (generate_controller), compiles and
  /// loads it. @throws SpecError when the model cannot have this controller (as
  /// generate_controller); std::runtime_error with the compiler's command and output when the
  /// compilation fails (or the compiler cannot be run), or when the temporary directory cannot
  /// be made or the library cannot be loaded. Nothing is left on disk in any case.
  static std::shared_ptr<const ExportedControllerLibrary> compile(
      const ModelSpec& spec, const ControllerConfig& config,
      const std::string& compiler = default_compiler());

  ~ExportedControllerLibrary();
  ExportedControllerLibrary(const ExportedControllerLibrary&) = delete;
  ExportedControllerLibrary& operator=(const ExportedControllerLibrary&) = delete;

  /// A fresh controller on this code (see the top of this file).
  std::unique_ptr<CountsController> make_controller() const;

  int num_states() const { return num_states_; }
  int num_sensors() const { return static_cast<int>(counts_per_rev_.size()); }
  /// The export's constants, as double: counts per revolution N_j and zero angles z_j (rad)
  /// per sensor, the nominal sample period T (s) and the torque limit U_max (N·m).
  const std::vector<std::int32_t>& counts_per_rev() const { return counts_per_rev_; }
  const std::vector<double>& zero_angles() const { return zero_angles_; }
  double sample_period() const { return sample_period_; }
  double torque_limit() const { return torque_limit_; }
  /// true when the controller computes in double, false in float.
  bool double_precision() const { return scalar_bytes_ == sizeof(double); }
  /// true for the multi-link planned controller, false for the energy swing-up.
  bool planned() const { return planned_; }
  /// The data the export baked in, as its header records them (comment lines "//   …").
  const std::string& summary() const { return summary_; }
  /// The compiler's command line (shell-quoted) and its diagnostics (empty when clean).
  const std::string& command() const { return command_; }
  const std::string& diagnostics() const { return diagnostics_; }

  /// The shim's entry points (state: storage of state_size bytes aligned to state_align).
  struct Entry {
    void (*construct)(void* state) = nullptr;  ///< value-initialises and resets
    double (*step)(void* state, const std::int32_t* counts, double dt, double* x_hat, int* mode) = nullptr;
  };

 private:
  ExportedControllerLibrary() = default;

  std::unique_ptr<SharedLibrary> library_;
  Entry entry_;
  std::size_t state_size_ = 0, state_align_ = 0;
  int num_states_ = 0, scalar_bytes_ = 0;
  bool planned_ = false;
  std::vector<std::int32_t> counts_per_rev_;
  std::vector<double> zero_angles_;
  double sample_period_ = 0, torque_limit_ = 0;
  std::string summary_, command_, diagnostics_;
};

}  // namespace furuta
