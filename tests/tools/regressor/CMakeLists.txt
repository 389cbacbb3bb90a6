# The inertial-parameter regressor and its base parameters, against the generated kernels'
# program (ProgramModel) and an independent rank computation; the generated base regressor
# compiled at run time (it uses the private shared-library helpers of tools/src).
foreach(test IN ITEMS regressor_test base_parameters_test general_chain_regressor_test
                  emit_regressor_test)
  furuta_add_gtest(${test} SOURCES ${test}.cpp LIBS furuta::tools)
endforeach()
target_include_directories(emit_regressor_test PRIVATE ${PROJECT_SOURCE_DIR}/tools/src)
furuta_add_gtest(cli_base_parameters_test SOURCES cli_base_parameters_test.cpp)
target_compile_definitions(cli_base_parameters_test PRIVATE FURUTA_EXE="$<TARGET_FILE:furuta>")
add_dependencies(cli_base_parameters_test furuta)
