# cmake -DBUILD_DIR=... -DSOURCE_DIR=... -DPREFIX=... -DCONSUMER_SOURCE_DIR=...
#       -DCONSUMER_BINARY_DIR=... -DGENERATOR=... -DMAKE_PROGRAM=... -DCONFIG=...
#       -DCXX_COMPILER=... [-DCXX_FLAGS=<list>]
#       -P run_consumer.cmake
# 1. cmake --install BUILD_DIR into a fresh PREFIX;
# 2. checks that the installed CMake files do not point into the source or build tree;
# 3. configures the consumer with CMAKE_PREFIX_PATH=PREFIX only, checks that find_package
#    found the package in PREFIX, builds it and runs its executables.
foreach(var IN ITEMS BUILD_DIR SOURCE_DIR PREFIX CONSUMER_SOURCE_DIR CONSUMER_BINARY_DIR
                     GENERATOR MAKE_PROGRAM CXX_COMPILER)
  if(NOT DEFINED ${var} OR "${${var}}" STREQUAL "")
    message(FATAL_ERROR "run_consumer.cmake: -D${var}=... is required")
  endif()
endforeach()

# Runs a command, echoing it; stops with its output on failure.
function(run step)
  string(JOIN " " shown ${ARGN})
  message("-- ${step}: ${shown}")
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE result OUTPUT_VARIABLE out ERROR_VARIABLE out)
  if(NOT result EQUAL 0)
    message(FATAL_ERROR "${step} failed (${result}):\n${out}")
  endif()
  set(last_output "${out}" PARENT_SCOPE)
endfunction()

file(REMOVE_RECURSE "${PREFIX}" "${CONSUMER_BINARY_DIR}")

set(config_args "")
if(CONFIG)
  set(config_args --config ${CONFIG})
endif()
run(install ${CMAKE_COMMAND} --install ${BUILD_DIR} --prefix ${PREFIX} ${config_args})

file(GLOB_RECURSE package_files "${PREFIX}/*/cmake/furuta/*.cmake")
if(NOT package_files)
  message(FATAL_ERROR "no furuta package files under ${PREFIX}")
endif()
foreach(file IN LISTS package_files)
  file(READ "${file}" text)
  foreach(tree IN ITEMS "${SOURCE_DIR}" "${BUILD_DIR}")
    string(FIND "${text}" "${tree}" at)
    if(NOT at EQUAL -1)
      message(FATAL_ERROR "${file} refers to ${tree}: the installed package is not relocatable")
    endif()
  endforeach()
endforeach()

# The flags the installed libraries were built with beyond the build type's (a sanitized
# build's -fsanitize=...), for compiling and linking the consumer.
string(JOIN " " cxx_flags ${CXX_FLAGS})
set(build_type_arg "")
if(CONFIG)
  set(build_type_arg -DCMAKE_BUILD_TYPE=${CONFIG})
endif()
run(configure ${CMAKE_COMMAND} -G ${GENERATOR}
    -S ${CONSUMER_SOURCE_DIR} -B ${CONSUMER_BINARY_DIR}
    -DCMAKE_PREFIX_PATH=${PREFIX}
    -DCMAKE_CXX_COMPILER=${CXX_COMPILER}
    "-DCMAKE_CXX_FLAGS=${cxx_flags}"
    "-DCMAKE_EXE_LINKER_FLAGS=${cxx_flags}"
    -DCMAKE_MAKE_PROGRAM=${MAKE_PROGRAM}
    -DCMAKE_FIND_USE_PACKAGE_REGISTRY=OFF
    -DFURUTA_EXAMPLES_DIR=${SOURCE_DIR}/examples
    ${build_type_arg})
file(STRINGS "${CONSUMER_BINARY_DIR}/CMakeCache.txt" furuta_dir REGEX "^furuta_DIR:")
string(REGEX REPLACE "^furuta_DIR:[A-Z]+=" "" furuta_dir "${furuta_dir}")
string(FIND "${furuta_dir}" "${PREFIX}/" at)
if(NOT at EQUAL 0)
  message(FATAL_ERROR "find_package(furuta) used ${furuta_dir}, not the package in ${PREFIX}")
endif()
message("-- found furuta in ${furuta_dir}")

run(build ${CMAKE_COMMAND} --build ${CONSUMER_BINARY_DIR} ${config_args})

# The executables, in the build directory or (multi-config generators) its CONFIG subdirectory.
set(exe_dir "${CONSUMER_BINARY_DIR}")
if(NOT EXISTS "${exe_dir}/furuta_consumer" AND CONFIG)
  set(exe_dir "${CONSUMER_BINARY_DIR}/${CONFIG}")
endif()
run(run ${exe_dir}/furuta_consumer)
message("${last_output}")
run(run ${exe_dir}/furuta_consumer_modeler ${SOURCE_DIR}/examples/furuta_single.yaml)
message("${last_output}")
run(run ${exe_dir}/furuta_consumer_planning)
message("${last_output}")
