// The FIL harness on the Cortex-M4F: output through semihosting; the stack one controller
// step uses, by painting the free stack below the caller with a pattern before the step and
// finding the deepest word overwritten after it.
#include <cstdint>

#include "../fil/fil_platform.hpp"
#include "semihosting.h"

extern "C" std::uint32_t __stack_limit__[];  // lowest address of the stack (linker script)

namespace furuta_fil {
namespace {

constexpr std::uint32_t kPattern = 0xa5c3e187u;
constexpr std::uint32_t kDepth = 8192;  // bytes painted (the stack is 16 KiB)
std::uint32_t* painted_top = nullptr;   // the caller's stack pointer

}  // namespace

void write(const char* data, std::size_t n) noexcept { furuta_semihosting_write(data, n); }

// A leaf that pushes nothing: its stack pointer is its caller's.
__attribute__((noinline)) void stack_paint() noexcept {
  std::uint32_t* sp;
  asm volatile("mov %0, sp" : "=r"(sp));
  std::uint32_t* low = sp - kDepth / 4;
  if (low < __stack_limit__) low = __stack_limit__;
  for (volatile std::uint32_t* p = low; p < sp; ++p) *p = kPattern;
  painted_top = sp;
}

long stack_used() noexcept {
  if (painted_top == nullptr) return -1;
  std::uint32_t* low = painted_top - kDepth / 4;
  if (low < __stack_limit__) low = __stack_limit__;
  const volatile std::uint32_t* p = low;
  while (p < painted_top && *p == kPattern) ++p;
  return static_cast<long>(reinterpret_cast<std::uintptr_t>(painted_top) -
                           reinterpret_cast<std::uintptr_t>(p));
}

}  // namespace furuta_fil
