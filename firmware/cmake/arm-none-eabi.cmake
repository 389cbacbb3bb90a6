# Toolchain file: GCC for bare-metal Arm (Debian's gcc-arm-none-eabi), Cortex-M4F with its
# single-precision FPU, newlib-nano. Use:
#   cmake -S firmware -B build-arm -DCMAKE_TOOLCHAIN_FILE=firmware/cmake/arm-none-eabi.cmake
set(CMAKE_SYSTEM_NAME Generic)
set(CMAKE_SYSTEM_PROCESSOR arm)

set(FURUTA_ARM_PREFIX "arm-none-eabi-" CACHE STRING "Prefix of the cross tools")
find_program(CMAKE_C_COMPILER ${FURUTA_ARM_PREFIX}gcc REQUIRED)
find_program(CMAKE_CXX_COMPILER ${FURUTA_ARM_PREFIX}g++ REQUIRED)
find_program(CMAKE_ASM_COMPILER ${FURUTA_ARM_PREFIX}gcc REQUIRED)
find_program(CMAKE_OBJCOPY ${FURUTA_ARM_PREFIX}objcopy REQUIRED)
find_program(CMAKE_SIZE ${FURUTA_ARM_PREFIX}size REQUIRED)
find_program(CMAKE_NM ${FURUTA_ARM_PREFIX}nm REQUIRED)
find_program(FURUTA_ARM_READELF ${FURUTA_ARM_PREFIX}readelf REQUIRED)

# The compiler checks link a program; without start-up code that fails, so check a library.
set(CMAKE_TRY_COMPILE_TARGET_TYPE STATIC_LIBRARY)

# Cortex-M4 with FPv4-SP, hard-float calling convention.
set(FURUTA_ARM_CPU_FLAGS "-mcpu=cortex-m4 -mthumb -mfpu=fpv4-sp-d16 -mfloat-abi=hard")
# -ffp-contract=off: no fused multiply-add (VFMA), so that float results are those of the
# host build compiled the same way (the FIL comparison). -fno-math-errno: sqrtf is VSQRT.
set(FURUTA_ARM_COMMON_FLAGS
    "${FURUTA_ARM_CPU_FLAGS} -ffunction-sections -fdata-sections -ffp-contract=off -fno-math-errno")
set(CMAKE_C_FLAGS_INIT "${FURUTA_ARM_COMMON_FLAGS}")
set(CMAKE_CXX_FLAGS_INIT
    "${FURUTA_ARM_COMMON_FLAGS} -fno-exceptions -fno-rtti -fno-threadsafe-statics -fno-use-cxa-atexit")
set(CMAKE_ASM_FLAGS_INIT "${FURUTA_ARM_CPU_FLAGS}")
# Release optimises for size. (As cache entries: CMake would append its own -O3 to a
# *_FLAGS_RELEASE_INIT.)
set(CMAKE_C_FLAGS_RELEASE "-Os -DNDEBUG" CACHE STRING "C flags of Release builds")
set(CMAKE_CXX_FLAGS_RELEASE "-Os -DNDEBUG" CACHE STRING "C++ flags of Release builds")
# newlib-nano for libm and the little of libc that libm needs; no start files (firmware/src
# has the vector table and the reset handler), no heap, unused sections dropped.
set(CMAKE_EXE_LINKER_FLAGS_INIT
    "${FURUTA_ARM_CPU_FLAGS} --specs=nano.specs -nostartfiles -Wl,--gc-sections")

set(CMAKE_FIND_ROOT_PATH_MODE_PROGRAM NEVER)
set(CMAKE_FIND_ROOT_PATH_MODE_LIBRARY ONLY)
set(CMAKE_FIND_ROOT_PATH_MODE_INCLUDE ONLY)
set(CMAKE_FIND_ROOT_PATH_MODE_PACKAGE ONLY)
