/* Start-up for the Cortex-M4F of mps2-an386: the vector table at address 0, the reset
 * handler (FPU on, .data copied from flash to RAM, .bss zeroed, constructors, main, exit
 * with main's status through semihosting) and a handler for unexpected exceptions that
 * reports and ends the emulation with status 3. */
#include <stdint.h>

#include "semihosting.h"

/* From the linker script (firmware/mps2-an386.ld). */
extern uint32_t __data_start__[], __data_end__[], __data_load__[];
extern uint32_t __bss_start__[], __bss_end__[];
extern uint32_t __stack_top__[];
extern void (*__preinit_array_start[])(void);
extern void (*__preinit_array_end[])(void);
extern void (*__init_array_start[])(void);
extern void (*__init_array_end[])(void);

int main(void);
void Reset_Handler(void);
void Default_Handler(void);
void furuta_fw_start(void);

typedef void (*Vector)(void);
typedef struct {
  uint32_t* initial_stack_pointer;
  Vector handlers[15];
} VectorTable;

/* The core reads the initial stack pointer and the reset handler from the first two words. */
__attribute__((section(".isr_vector"), used)) static const VectorTable kVectors = {
    __stack_top__,
    {
        Reset_Handler,
        Default_Handler, /* NMI */
        Default_Handler, /* HardFault */
        Default_Handler, /* MemManage */
        Default_Handler, /* BusFault */
        Default_Handler, /* UsageFault */
        0, 0, 0, 0,
        Default_Handler, /* SVCall */
        Default_Handler, /* DebugMonitor */
        0,
        Default_Handler, /* PendSV */
        Default_Handler, /* SysTick */
    },
};

/* The FPU is off at reset: CP10 and CP11 full access in CPACR (0xE000ED88, bits 20-23),
 * then dsb and isb, before any floating-point instruction; so this part is assembly, ahead
 * of C code that the compiler could give a VPUSH. */
__attribute__((naked, noreturn)) void Reset_Handler(void) {
  __asm__ volatile(
      "ldr r0, =0xE000ED88\n\t"
      "ldr r1, [r0]\n\t"
      "orr r1, r1, #(0xF << 20)\n\t"
      "str r1, [r0]\n\t"
      "dsb\n\t"
      "isb\n\t"
      "b furuta_fw_start\n\t"
      ".ltorg");
}

__attribute__((noreturn, used)) void furuta_fw_start(void) {
  /* Volatile accesses: the loops must not become calls to memcpy and memset. */
  volatile uint32_t* dst = __data_start__;
  for (const uint32_t* src = __data_load__; dst < __data_end__;) *dst++ = *src++;
  for (volatile uint32_t* p = __bss_start__; p < __bss_end__;) *p++ = 0;
  for (void (**f)(void) = __preinit_array_start; f < __preinit_array_end; ++f) (*f)();
  for (void (**f)(void) = __init_array_start; f < __init_array_end; ++f) (*f)();
  furuta_semihosting_exit(main());
}

__attribute__((noreturn)) void Default_Handler(void) {
  static const char kMessage[] = "# fault: unexpected exception, stopping\n";
  furuta_semihosting_write(kMessage, sizeof kMessage - 1);
  furuta_semihosting_exit(3);
}
