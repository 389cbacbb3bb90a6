/* Arm semihosting (the debugger's, here QEMU's, services through BKPT 0xAB): console output
 * and exit with a status. QEMU: -semihosting-config enable=on,target=native. */
#ifndef FURUTA_FW_SEMIHOSTING_H_
#define FURUTA_FW_SEMIHOSTING_H_

#include <stddef.h>

#ifdef __cplusplus
extern "C" {
#endif

/* Writes n bytes to the host's standard output (":tt" opened for writing). */
void furuta_semihosting_write(const char* data, size_t n);

/* Ends the emulation; status becomes QEMU's exit code (SYS_EXIT_EXTENDED). */
__attribute__((noreturn)) void furuta_semihosting_exit(int status);

#ifdef __cplusplus
}
#endif

#endif /* FURUTA_FW_SEMIHOSTING_H_ */
