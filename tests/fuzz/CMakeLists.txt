# libFuzzer targets (FURUTA_BUILD_FUZZERS, Clang; docs/testing.md), each with its corpus in
# corpus/<name>/ (seeds from examples/ and tests/, and the regression inputs regress_*):
#   fuzz_spec               spec YAML → parse_spec (validation) → to_plant_spec
#   fuzz_expression         the spec expression language (parse_expression)
#   fuzz_controller_config  controller config YAML → parse_controller_config
#   fuzz_controller_step    the exported controller's step() on decoded sample sequences,
#                           asserting its invariants (controller_step_fuzzer.cpp)
# Each CTest (fuzz_<name>) runs every corpus input, then a fixed number of mutated inputs
# from a fixed seed (run_fuzzer.cmake); new inputs go to the build tree, never to corpus/.
# In a sanitized build (FURUTA_SANITIZE=address,undefined) the fuzzers are sanitized too.
if(NOT FURUTA_BUILD_FUZZERS)
  return()
endif()

# The exported controllers of tests/firmware/controller (double default, double window-off,
# float on the float model) are that directory's targets.
set(fuzz_runs 3000)         # mutated inputs a CTest run (the long runs: docs/testing.md)
set(fuzz_time 240)          # s: -max_total_time, below the CTest timeout
set(fuzz_unit_timeout 10)   # s an input at most: a slower input is a failure (a "timeout")

# The code under test, compiled once more with libFuzzer's coverage instrumentation
# (-fsanitize=fuzzer-no-link) so the fuzzers are guided by its branches: the spec reader and
# its validation, the expression language, the controller config reader and the spec→plant
# bridge. Their objects are linked into the fuzzers ahead of the libraries (which then supply
# only the rest: GiNaC-side derivation, the runtime). The exported controller is header-only,
# instrumented where controller_step_fuzzer.cpp instantiates it.
set(fuzzed_sources
  ${PROJECT_SOURCE_DIR}/modeler/src/expression_parser.cpp
  ${PROJECT_SOURCE_DIR}/modeler/src/spec.cpp
  ${PROJECT_SOURCE_DIR}/modeler/src/spec_devices.cpp
  ${PROJECT_SOURCE_DIR}/modeler/src/spec_parameters.cpp
  ${PROJECT_SOURCE_DIR}/modeler/src/spec_parser.cpp
  ${PROJECT_SOURCE_DIR}/modeler/src/spec_rows.cpp
  ${PROJECT_SOURCE_DIR}/modeler/src/spec_validate.cpp
  ${PROJECT_SOURCE_DIR}/modeler/src/spec_yaml.cpp
  ${PROJECT_SOURCE_DIR}/tools/src/controller_config.cpp
  ${PROJECT_SOURCE_DIR}/tools/src/plant_from_spec.cpp)
add_library(furuta_fuzzed_code OBJECT ${fuzzed_sources})
target_link_libraries(furuta_fuzzed_code PUBLIC furuta::tools fmt::fmt)
target_include_directories(furuta_fuzzed_code PRIVATE ${PROJECT_SOURCE_DIR}/modeler/src
                                                      ${PROJECT_SOURCE_DIR}/tools/src)
target_compile_definitions(furuta_fuzzed_code PRIVATE FURUTA_VERSION="${PROJECT_VERSION}")
target_compile_options(furuta_fuzzed_code PRIVATE ${FURUTA_WARNINGS} -fsanitize=fuzzer-no-link)

# furuta_add_fuzzer(<name> SOURCE <file> LIBS <targets...> MAX_LEN <bytes>)
function(furuta_add_fuzzer name)
  cmake_parse_arguments(ARG "" "SOURCE;MAX_LEN" "LIBS" ${ARGN})
  add_executable(furuta_fuzz_${name} ${ARG_SOURCE})
  target_link_libraries(furuta_fuzz_${name} PRIVATE ${ARG_LIBS})
  target_compile_options(furuta_fuzz_${name} PRIVATE ${FURUTA_WARNINGS} -fsanitize=fuzzer)
  target_link_options(furuta_fuzz_${name} PRIVATE -fsanitize=fuzzer)
  add_test(NAME fuzz_${name}
           COMMAND ${CMAKE_COMMAND}
                   -DFUZZER=$<TARGET_FILE:furuta_fuzz_${name}>
                   -DCORPUS=${CMAKE_CURRENT_SOURCE_DIR}/corpus/${name}
                   -DWORK=${CMAKE_CURRENT_BINARY_DIR}/${name}
                   -DRUNS=${fuzz_runs} -DMAX_LEN=${ARG_MAX_LEN} -DMAX_TIME=${fuzz_time}
                   -DUNIT_TIMEOUT=${fuzz_unit_timeout}
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/run_fuzzer.cmake)
  set_tests_properties(fuzz_${name} PROPERTIES TIMEOUT 300 LABELS fuzz)
endfunction()

furuta_add_fuzzer(spec SOURCE spec_fuzzer.cpp LIBS furuta_fuzzed_code furuta::tools MAX_LEN 16384)
furuta_add_fuzzer(expression SOURCE expression_fuzzer.cpp LIBS furuta_fuzzed_code furuta::modeler
                  MAX_LEN 4096)
furuta_add_fuzzer(controller_config SOURCE controller_config_fuzzer.cpp LIBS furuta_fuzzed_code furuta::tools
                  MAX_LEN 4096)
furuta_add_fuzzer(controller_step SOURCE controller_step_fuzzer.cpp
                  LIBS furuta::firmware_controller furuta::furuta_single fw_unit_single_double
                       fw_unit_single_off fw_unit_single_float fw_unit_float_model
                  MAX_LEN 4096)

# The spec reader's largest file (kMaxSpecBytes, 1 MiB) as one input: a description of
# 1 MiB less the rest of examples/furuta_single.yaml, written here (not committed).
file(READ ${PROJECT_SOURCE_DIR}/examples/furuta_single.yaml single_spec)
string(LENGTH "${single_spec}" single_length)
math(EXPR fill "1048576 - ${single_length} - 64")
string(REPEAT "x" ${fill} long_value)
string(REPLACE "description: Single rotary inverted pendulum (thesis parameters)"
               "description: \"${long_value}\"" long_spec "${single_spec}")
file(WRITE ${CMAKE_CURRENT_BINARY_DIR}/spec_1mb_value.yaml "${long_spec}")
add_test(NAME fuzz_spec_1mb_value
         COMMAND furuta_fuzz_spec -timeout=${fuzz_unit_timeout} -rss_limit_mb=4096
                 ${CMAKE_CURRENT_BINARY_DIR}/spec_1mb_value.yaml)
set_tests_properties(fuzz_spec_1mb_value PROPERTIES TIMEOUT 120 LABELS fuzz)

furuta_sanitizer_environment()
