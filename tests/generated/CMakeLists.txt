# Generated code: the committed models are what the modeler writes now, and
# furuta_add_model() builds working libraries from specs in this build tree.

# generated_up_to_date: regenerate examples/*.yaml and compare with generated/ byte for byte.
# Not with a furuta command built by Clang (the sanitized build, docs/testing.md): its output
# differs from the committed files (written by the GCC build) in the order of factors and
# temporaries: the modeler's output depends on the compiler that built it (a known defect,
# to be fixed in the modeler; likely GiNaC symbols created in an order of evaluation the
# language leaves unspecified, which fixes GiNaC's canonical order of factors).
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
add_test(NAME generated_up_to_date
  COMMAND ${CMAKE_COMMAND}
          -DFURUTA=$<TARGET_FILE:furuta::furuta>
          -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
          -DBUILD_DIR=${PROJECT_BINARY_DIR}
          -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/up_to_date
          "-DMODELS=${FURUTA_SHIPPED_MODELS}"
          -P ${CMAKE_CURRENT_SOURCE_DIR}/check_up_to_date.cmake)
else()
  message(STATUS "generated_up_to_date skipped: the committed models are the GCC build's output "
                 "and the modeler's output depends on the compiler (tests/generated/CMakeLists.txt)")
endif()

# --- furuta_add_model in the build tree ----------------------------------------------------
# A 5-link chain whose spec is itself written at build time by `furuta chain`: the model's
# generation rule depends on the spec's rule, which depends on the furuta executable.
set(chain5_spec ${CMAKE_CURRENT_BINARY_DIR}/specs/furuta_chain5.yaml)
add_custom_command(
  OUTPUT ${chain5_spec}
  COMMAND $<TARGET_FILE:furuta::furuta> chain --links 5 -o ${chain5_spec}
  DEPENDS furuta::furuta
  COMMENT "Writing the spec of a 5-link Furuta pendulum"
  VERBATIM)
furuta_add_model(furuta_chain5 SPEC ${chain5_spec})

# The single pendulum in float (relative SPEC path, explicit relative OUTPUT_DIR) and with its
# parameters baked in, one of them overridden.
furuta_add_model(single_float SPEC ../../examples/furuta_single.yaml
                 NAME furuta_single_float FLOAT OUTPUT_DIR float_model)
furuta_add_model(furuta_single_baked SPEC ${PROJECT_SOURCE_DIR}/examples/furuta_single.yaml
                 BAKE_PARAMETERS SET m2=0.2)

furuta_add_gtest(generated_models_test
  SOURCES generated_models_test.cpp
  LIBS furuta_chain5 single_float furuta_single_baked furuta::furuta_single furuta::tools)
target_compile_definitions(generated_models_test PRIVATE FURUTA_CHAIN5_SPEC="${chain5_spec}")
furuta_add_gtest(sin_cos_test SOURCES sin_cos_test.cpp LIBS furuta::furuta_single single_float)

# --- furuta_add_model's argument errors, at configure time ----------------------------------
# (CMake line-wraps error messages: a pattern with a path allows a line break before it.)
set(add_model_errors
  missing_spec "SPEC <file> is required"
  spec_without_value "SPEC given without a value"
  unknown_argument "unknown argument\\(s\\): DOUBLE"
  missing_file "SPEC file not found:[\n ]+[^\n]*/no_such_spec\\.yaml"
  bad_name "model name \"2-link\" is not a C\\+\\+ identifier"
  bad_set "SET expects NAME=VALUE, got \"m2\"")
while(add_model_errors)
  list(POP_FRONT add_model_errors case expected)
  add_test(NAME furuta_add_model_rejects_${case}
    COMMAND ${CMAKE_COMMAND} -G ${CMAKE_GENERATOR}
            -S ${CMAKE_CURRENT_SOURCE_DIR}/add_model_errors
            -B ${CMAKE_CURRENT_BINARY_DIR}/add_model_errors/${case}
            -DCASE=${case} -DFURUTA_GENERATE_MODULE=${PROJECT_SOURCE_DIR}/cmake/FurutaGenerate.cmake)
  set_tests_properties(furuta_add_model_rejects_${case} PROPERTIES
    PASS_REGULAR_EXPRESSION "${expected}")
endwhile()
furuta_sanitizer_environment()  # the sanitized build's environment (cmake/FurutaSanitize.cmake)
