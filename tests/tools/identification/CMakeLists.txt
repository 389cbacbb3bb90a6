# Identification: the excitation's optimiser and simulation against independent computations,
# and furuta excite end to end (its CSV read back and checked here).
foreach(test IN ITEMS nelder_mead_test excitation_test)
  furuta_add_gtest(${test} SOURCES ${test}.cpp LIBS furuta::tools)
endforeach()
furuta_add_gtest(cli_excite_test SOURCES cli_excite_test.cpp LIBS furuta::tools)
target_compile_definitions(cli_excite_test PRIVATE FURUTA_EXE="$<TARGET_FILE:furuta>")
add_dependencies(cli_excite_test furuta)
# Identification: the zero-phase filter against closed forms, identify() on simulated logs of
# the single pendulum against the spec's base parameters, and `furuta identify` end to end
# (bad logs: exit 2, nothing written; the identified spec loads and verifies).
foreach(test IN ITEMS zero_phase_filter_test identify_test)
  furuta_add_gtest(${test} SOURCES ${test}.cpp LIBS furuta::tools)
endforeach()
furuta_add_gtest(cli_identify_test SOURCES cli_identify_test.cpp
                 LIBS furuta::tools nlohmann_json::nlohmann_json)
target_compile_definitions(cli_identify_test PRIVATE FURUTA_EXE="$<TARGET_FILE:furuta>")
add_dependencies(cli_identify_test furuta)
