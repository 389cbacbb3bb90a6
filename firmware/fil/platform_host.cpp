// The FIL harness on the host: output to stdout; the stack is not measured.
#include <cstdio>

#include "fil_platform.hpp"

namespace furuta_fil {

void write(const char* data, std::size_t n) noexcept { std::fwrite(data, 1, n, stdout); }

void stack_paint() noexcept {}

long stack_used() noexcept { return -1; }

}  // namespace furuta_fil
