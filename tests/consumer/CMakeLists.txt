# consumer_find_package: install this build tree into a scratch prefix, then configure, build
# and run the project in project/ against it with find_package(furuta) — as another project
# would on a machine where furuta was built and installed but not put in a system prefix.
add_test(NAME consumer_find_package
  COMMAND ${CMAKE_COMMAND}
          -DBUILD_DIR=${PROJECT_BINARY_DIR}
          -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
          -DPREFIX=${CMAKE_CURRENT_BINARY_DIR}/consumer-prefix
          -DCONSUMER_SOURCE_DIR=${CMAKE_CURRENT_SOURCE_DIR}/project
          -DCONSUMER_BINARY_DIR=${CMAKE_CURRENT_BINARY_DIR}/consumer-build
          -DGENERATOR=${CMAKE_GENERATOR}
          -DMAKE_PROGRAM=${CMAKE_MAKE_PROGRAM}
          -DCONFIG=$<CONFIG>
          -DCXX_COMPILER=${CMAKE_CXX_COMPILER}
          "-DCXX_FLAGS=${FURUTA_SANITIZER_FLAGS}"
          -P ${CMAKE_CURRENT_SOURCE_DIR}/run_consumer.cmake)
# CXX_FLAGS: the flags every object of this build was compiled and linked with beyond the build
# type's (in a sanitized build, the sanitizer flags): the consumer is built with them, as a
# project linking the installed static libraries has to be.
# It installs and compiles a whole project: give it time, and the machine to itself.
set_tests_properties(consumer_find_package PROPERTIES TIMEOUT 900 RUN_SERIAL TRUE)
furuta_sanitizer_environment()  # the sanitized build's environment (cmake/FurutaSanitize.cmake)
