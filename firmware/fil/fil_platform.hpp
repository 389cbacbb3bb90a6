// What the firmware-in-the-loop harness needs from the machine it runs on: an output for
// its lines, and (on the target) a measurement of the stack one controller step uses.
// firmware/fil/platform_host.cpp implements it with stdio; firmware/src/platform_target.cpp
// with semihosting and stack painting.
#pragma once

#include <cstddef>

namespace furuta_fil {

/// Appends n bytes to the run's output (standard output).
void write(const char* data, std::size_t n) noexcept;

/// Fills the free stack below the caller with a pattern (no-op where not measured).
void stack_paint() noexcept;

/// Bytes of stack used below the caller of stack_paint() since then; −1 if not measured.
long stack_used() noexcept;

}  // namespace furuta_fil
