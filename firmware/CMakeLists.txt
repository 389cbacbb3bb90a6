# The furuta controller as firmware for a Cortex-M4F (QEMU's mps2-an386), a standalone
# project cross-built with the toolchain file of this directory:
#
#   furuta generate examples/furuta_single.yaml --controller -o gen
#   cmake -S firmware -B build-arm -DCMAKE_TOOLCHAIN_FILE=firmware/cmake/arm-none-eabi.cmake \
#         -DFURUTA_GENERATED_DIR=$PWD/gen
#   cmake --build build-arm
#
# Targets:
#   furuta_controller            static library: the generated controller and model alone
#   furuta_fil.elf               firmware in the loop: the controller against the float plant
#                                model, output and exit status through semihosting
#   furuta_controller_only.elf,  the controller alone in a minimal image, and that image
#   furuta_baseline.elf          without it: their difference is the controller's footprint
#   furuta_step_count.elf        steps in swing-up and balance mode between markers, for
#                                counting instructions under QEMU (scripts/firmware.sh icount)
#   furuta_forbidden_canary      an object that allocates (for the check's own test)
#   furuta_firmware_checks       (in ALL) fails the build if heap or exception machinery is
#                                linked; writes size-report.txt and fails over the limits
# docs/firmware.md describes the whole.
cmake_minimum_required(VERSION 3.22)
project(furuta_firmware LANGUAGES C CXX)

set(FURUTA_GENERATED_DIR "" CACHE PATH
    "Directory written by `furuta generate SPEC --controller -o DIR`")
set(FURUTA_MODEL_NAME "furuta_single" CACHE STRING
    "Name of the generated model (files <name>.cpp and <name>_controller.cpp)")
set(FURUTA_FLASH_LIMIT 16384 CACHE STRING "Most flash (bytes) the linked controller may take")
set(FURUTA_RAM_LIMIT 2048 CACHE STRING
    "Most RAM (bytes) the controller may take: static data plus the stack of one step")
set(FURUTA_FIL_DURATION 10 CACHE STRING "Simulated seconds of the FIL run")
set(FURUTA_COUNT_STEPS 100 CACHE STRING "Steps per mode in furuta_step_count.elf")
option(FURUTA_FIRMWARE_WERROR "Warnings are errors" ON)

if(NOT CMAKE_CROSSCOMPILING)
  message(FATAL_ERROR "firmware/ is built for the target: configure with "
                      "-DCMAKE_TOOLCHAIN_FILE=${CMAKE_CURRENT_SOURCE_DIR}/cmake/arm-none-eabi.cmake")
endif()
if(NOT FURUTA_GENERATED_DIR)
  message(FATAL_ERROR "Set -DFURUTA_GENERATED_DIR=<dir> (furuta generate SPEC --controller -o <dir>)")
endif()
set(gen "${FURUTA_GENERATED_DIR}")
set(name "${FURUTA_MODEL_NAME}")
foreach(f IN ITEMS ${name}.hpp ${name}.cpp ${name}_controller.hpp ${name}_controller.cpp
                  furuta/firmware/controller.hpp)
  if(NOT EXISTS "${gen}/${f}")
    message(FATAL_ERROR "${gen}/${f} not found: generate it with "
                        "`furuta generate SPEC --controller -o ${gen}`")
  endif()
endforeach()

set(CMAKE_C_STANDARD 11)
set(CMAKE_C_STANDARD_REQUIRED ON)
set(CMAKE_C_EXTENSIONS OFF)
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

set(warnings -Wall -Wextra -Wpedantic)
if(FURUTA_FIRMWARE_WERROR)
  list(APPEND warnings -Werror)
endif()
set(linker_script "${CMAKE_CURRENT_SOURCE_DIR}/mps2-an386.ld")

# --- the controller alone ------------------------------------------------------------------
add_library(furuta_controller STATIC "${gen}/${name}_controller.cpp" "${gen}/${name}.cpp")
target_include_directories(furuta_controller PUBLIC "${gen}")
target_compile_options(furuta_controller PRIVATE ${warnings} -fstack-usage)

# --- start-up and semihosting --------------------------------------------------------------
add_library(furuta_startup OBJECT src/startup.c src/semihosting.c)
target_compile_options(furuta_startup PRIVATE ${warnings})

function(furuta_firmware_image target)
  add_executable(${target} ${ARGN} $<TARGET_OBJECTS:furuta_startup>)
  target_include_directories(${target} PRIVATE src)
  target_compile_options(${target} PRIVATE ${warnings})
  target_link_options(${target} PRIVATE "-T${linker_script}"
                      "-Wl,-Map=$<TARGET_FILE:${target}>.map" -Wl,--print-memory-usage)
  set_target_properties(${target} PROPERTIES LINK_DEPENDS "${linker_script}")
endfunction()

set(controller_defs
    FURUTA_FW_CONTROLLER_HEADER="${name}_controller.hpp"
    FURUTA_FW_CONTROLLER_NS=${name}_controller)

# --- firmware in the loop ------------------------------------------------------------------
furuta_firmware_image(furuta_fil.elf fil/fil.cpp fil/main.cpp src/platform_target.cpp)
target_link_libraries(furuta_fil.elf PRIVATE furuta_controller)
target_compile_definitions(furuta_fil.elf PRIVATE
  FURUTA_FIL_MODEL_HEADER="${name}.hpp" FURUTA_FIL_CONTROLLER_HEADER="${name}_controller.hpp"
  FURUTA_FIL_MODEL_NS=${name} FURUTA_FIL_CONTROLLER_NS=${name}_controller
  FURUTA_FIL_DURATION=${FURUTA_FIL_DURATION})

# --- footprint -----------------------------------------------------------------------------
furuta_firmware_image(furuta_controller_only.elf src/controller_only.cpp)
target_link_libraries(furuta_controller_only.elf PRIVATE furuta_controller)
target_compile_definitions(furuta_controller_only.elf PRIVATE ${controller_defs})
furuta_firmware_image(furuta_baseline.elf src/baseline.cpp)

# --- instructions per step (scripts/firmware.sh icount) ------------------------------------
furuta_firmware_image(furuta_step_count.elf src/step_count.cpp)
target_link_libraries(furuta_step_count.elf PRIVATE furuta_controller)
target_compile_definitions(furuta_step_count.elf PRIVATE ${controller_defs}
                           FURUTA_FW_COUNT_STEPS=${FURUTA_COUNT_STEPS})

# --- what the check must reject ------------------------------------------------------------
add_library(furuta_forbidden_canary OBJECT src/forbidden_canary.cpp)
target_compile_options(furuta_forbidden_canary PRIVATE ${warnings})

# --- checks --------------------------------------------------------------------------------
find_program(FURUTA_ARM_READELF ${FURUTA_ARM_PREFIX}readelf REQUIRED)  # set by the toolchain file
set(checked_files
    "$<TARGET_FILE:furuta_controller>|$<TARGET_FILE:furuta_fil.elf>|$<TARGET_FILE:furuta_controller_only.elf>|$<TARGET_FILE:furuta_step_count.elf>")
add_custom_target(furuta_firmware_checks ALL
  COMMAND "${CMAKE_COMMAND}" -DNM=${CMAKE_NM} -DREADELF=${FURUTA_ARM_READELF}
          "-DFILES=${checked_files}" -P "${CMAKE_CURRENT_SOURCE_DIR}/cmake/check_symbols.cmake"
  COMMAND "${CMAKE_COMMAND}" -DSIZE=${CMAKE_SIZE} -DNM=${CMAKE_NM}
          -DLIBRARY=$<TARGET_FILE:furuta_controller>
          -DIMAGE=$<TARGET_FILE:furuta_controller_only.elf>
          -DBASELINE=$<TARGET_FILE:furuta_baseline.elf>
          -DSU_DIR=${CMAKE_CURRENT_BINARY_DIR}/CMakeFiles/furuta_controller.dir
          -DFLASH_LIMIT=${FURUTA_FLASH_LIMIT} -DRAM_LIMIT=${FURUTA_RAM_LIMIT}
          -DOUTPUT=${CMAKE_CURRENT_BINARY_DIR}/size-report.txt
          -P "${CMAKE_CURRENT_SOURCE_DIR}/cmake/size_report.cmake"
  DEPENDS furuta_controller furuta_fil.elf furuta_controller_only.elf furuta_baseline.elf
          furuta_step_count.elf
  COMMENT "Checking the controller for heap and exception machinery; size report"
  VERBATIM)

# The host tests (tests/firmware) read these.
file(GENERATE OUTPUT "${CMAKE_CURRENT_BINARY_DIR}/firmware-files.txt" CONTENT
"controller_library=$<TARGET_FILE:furuta_controller>
fil_image=$<TARGET_FILE:furuta_fil.elf>
controller_image=$<TARGET_FILE:furuta_controller_only.elf>
baseline_image=$<TARGET_FILE:furuta_baseline.elf>
step_count_image=$<TARGET_FILE:furuta_step_count.elf>
canary_objects=$<JOIN:$<TARGET_OBJECTS:furuta_forbidden_canary>,|>
nm=${CMAKE_NM}
readelf=${FURUTA_ARM_READELF}
size=${CMAKE_SIZE}
")
