/* Linker script for QEMU's mps2-an386 (Arm MPS2 with the AN386 Cortex-M4 image):
 * code memory at 0x00000000 (4 MiB, "flash" here), data memory at 0x20000000 (4 MiB).
 * The vector table comes first in flash (the core reads the initial stack pointer and the
 * reset handler from address 0); .data is loaded in flash and copied to RAM by the reset
 * handler (firmware/src/startup.cpp); .bss is zeroed there. No heap: nothing may allocate.
 * Exception tables are not discarded: the check (firmware/cmake/check_symbols.cmake) fails
 * if any end up in the image. */
ENTRY(Reset_Handler)

MEMORY
{
  FLASH (rx)  : ORIGIN = 0x00000000, LENGTH = 4M
  RAM   (rwx) : ORIGIN = 0x20000000, LENGTH = 4M
}

/* Stack at the top of RAM; the FIL harness measures how much of it one controller step
 * uses, the linker only reserves this much. */
__stack_size = 16K;

SECTIONS
{
  .isr_vector ORIGIN(FLASH) :
  {
    KEEP(*(.isr_vector))
  } > FLASH

  .text :
  {
    . = ALIGN(4);
    *(.text .text.*)
    *(.rodata .rodata.*)
    . = ALIGN(4);
  } > FLASH

  .preinit_array :
  {
    PROVIDE_HIDDEN(__preinit_array_start = .);
    KEEP(*(.preinit_array*))
    PROVIDE_HIDDEN(__preinit_array_end = .);
  } > FLASH
  .init_array :
  {
    PROVIDE_HIDDEN(__init_array_start = .);
    KEEP(*(SORT(.init_array.*)))
    KEEP(*(.init_array*))
    PROVIDE_HIDDEN(__init_array_end = .);
  } > FLASH

  /* Unwinding tables: none are expected (-fno-exceptions); kept so that the check sees them. */
  .ARM.extab : { *(.ARM.extab* .gnu.linkonce.armextab.*) } > FLASH
  .ARM.exidx :
  {
    PROVIDE_HIDDEN(__exidx_start = .);
    *(.ARM.exidx* .gnu.linkonce.armexidx.*)
    PROVIDE_HIDDEN(__exidx_end = .);
  } > FLASH

  .data :
  {
    . = ALIGN(4);
    __data_start__ = .;
    *(.data .data.*)
    . = ALIGN(4);
    __data_end__ = .;
  } > RAM AT > FLASH
  __data_load__ = LOADADDR(.data);

  .bss (NOLOAD) :
  {
    . = ALIGN(4);
    __bss_start__ = .;
    *(.bss .bss.* COMMON)
    . = ALIGN(4);
    __bss_end__ = .;
  } > RAM

  .stack (NOLOAD) :
  {
    . = ALIGN(8);
    __stack_limit__ = .;
    . = . + __stack_size;
    . = ALIGN(8);
    __stack_top__ = .;
  } > RAM
}
