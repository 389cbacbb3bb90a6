#include "semihosting.h"

#include <stdint.h>

enum {
  kSysOpen = 0x01,
  kSysWrite = 0x05,
  kSysExit = 0x18,
  kSysExitExtended = 0x20,
  kApplicationExit = 0x20026,    /* ADP_Stopped_ApplicationExit */
  kRunTimeErrorUnknown = 0x20023 /* ADP_Stopped_RunTimeErrorUnknown */
};

static uint32_t semihosting_call(uint32_t op, const void* arg) {
  uint32_t result;
  __asm__ volatile("mov r0, %1\n\tmov r1, %2\n\tbkpt 0xab\n\tmov %0, r0"
                   : "=r"(result)
                   : "r"(op), "r"(arg)
                   : "r0", "r1", "memory");
  return result;
}

static int stdout_handle = -1;

void furuta_semihosting_write(const char* data, size_t n) {
  if (stdout_handle < 0) {
    static const char kName[] = ":tt";
    /* Mode 4 is "w": QEMU maps ":tt" opened for writing to its standard output. */
    const uint32_t block[3] = {(uint32_t)kName, 4, sizeof kName - 1};
    stdout_handle = (int)semihosting_call(kSysOpen, block);
  }
  while (n > 0) {
    const uint32_t block[3] = {(uint32_t)stdout_handle, (uint32_t)data, (uint32_t)n};
    const uint32_t left = semihosting_call(kSysWrite, block); /* bytes not written */
    if (left >= n) break;
    data += n - left;
    n = left;
  }
}

void furuta_semihosting_exit(int status) {
  const uint32_t block[2] = {kApplicationExit, (uint32_t)status};
  semihosting_call(kSysExitExtended, block);
  /* A host without the extended call: 0 or 1 from the reason alone. */
  semihosting_call(kSysExit, (const void*)(uintptr_t)(status == 0 ? kApplicationExit
                                                                  : kRunTimeErrorUnknown));
  for (;;) {
  }
}
