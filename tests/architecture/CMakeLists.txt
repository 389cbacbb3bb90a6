# What each library may include and link (docs/architecture.md). The second test runs the
# same check on a small tree that breaks each rule, so the check is known to be able to fail.
file(GENERATE OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/links.txt CONTENT
"furuta_modeler: $<JOIN:$<TARGET_PROPERTY:furuta_modeler,LINK_LIBRARIES>, >
furuta_runtime: $<JOIN:$<TARGET_PROPERTY:furuta_runtime,LINK_LIBRARIES>, >
")
add_test(NAME architecture_layering
         COMMAND ${CMAKE_COMMAND} -DROOT=${PROJECT_SOURCE_DIR}
                 -DLINKS_FILE=${CMAKE_CURRENT_BINARY_DIR}/links.txt
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/check_layering.cmake)
add_test(NAME architecture_layering_detects_violations
         COMMAND ${CMAKE_COMMAND} -DROOT=${CMAKE_CURRENT_SOURCE_DIR}/violation
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/check_layering.cmake)
set_tests_properties(architecture_layering_detects_violations PROPERTIES
  PASS_REGULAR_EXPRESSION "modeler/src/uses_runtime.cpp: #include \"furuta/runtime/model/model.hpp\".*runtime/src/uses_ginac.cpp: #include <ginac/ginac.h>.*firmware/include/uses_eigen.hpp: #include <Eigen/Dense>")
furuta_sanitizer_environment()  # the sanitized build's environment (cmake/FurutaSanitize.cmake)
