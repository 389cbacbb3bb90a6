# The furuta command end to end: help, generate, inspect, eval, verify, chain, plan, and the
# behaviour on bad input (exit code 2, message, nothing written).
foreach(name IN ITEMS cli_generate_test cli_inspect_eval_test cli_bad_input_test cli_verify_test
                     cli_linear_test cli_simulate_test cli_plan_test)
  furuta_add_gtest(${name} SOURCES ${name}.cpp LIBS nlohmann_json::nlohmann_json Eigen3::Eigen)
  target_compile_definitions(${name} PRIVATE FURUTA_EXE="$<TARGET_FILE:furuta>"
                                             FURUTA_CLI_TEST_DIR="${CMAKE_CURRENT_SOURCE_DIR}")
  add_dependencies(${name} furuta)
endforeach()
