# Identification: the excitation's optimiser and simulation against independent computations,
# and furuta excite end to end (its CSV read back and checked here).
foreach(test IN ITEMS nelder_mead_test excitation_test)
  furuta_add_gtest(${test} SOURCES ${test}.cpp LIBS furuta::tools)
endforeach()
furuta_add_gtest(cli_excite_test SOURCES cli_excite_test.cpp LIBS furuta::tools)
target_compile_definitions(cli_excite_test PRIVATE FURUTA_EXE="$<TARGET_FILE:furuta>")
add_dependencies(cli_excite_test furuta)
