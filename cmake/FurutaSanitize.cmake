# The sanitized build (docs/testing.md).
#
# FURUTA_SANITIZE=<list>   e.g. "address,undefined": every target of the project is compiled
#                          and linked with -fsanitize=<list> -fno-omit-frame-pointer, and with
#                          -fno-sanitize-recover=undefined when "undefined" is in the list (the
#                          first undefined operation ends the program). The CTests of such a
#                          build get ASAN_OPTIONS / UBSAN_OPTIONS / LSAN_OPTIONS through
#                          furuta_sanitizer_environment(), so `ctest` in the build directory
#                          runs sanitized on its own. Tests that cannot run sanitized check
#                          FURUTA_SANITIZE and are skipped where they are declared.
# FURUTA_BUILD_FUZZERS=ON  the libFuzzer targets of tests/fuzz (Clang only: -fsanitize=fuzzer).
set(FURUTA_SANITIZE "" CACHE STRING "Sanitizers for every target, e.g. address,undefined")
option(FURUTA_BUILD_FUZZERS "Build the libFuzzer targets of tests/fuzz (needs Clang)" OFF)

set(FURUTA_SANITIZER_FLAGS "")
if(FURUTA_SANITIZE)
  set(FURUTA_SANITIZER_FLAGS -fsanitize=${FURUTA_SANITIZE} -fno-omit-frame-pointer)
  if(FURUTA_SANITIZE MATCHES "undefined")
    list(APPEND FURUTA_SANITIZER_FLAGS -fno-sanitize-recover=undefined)
  endif()
  add_compile_options(${FURUTA_SANITIZER_FLAGS})
  add_link_options(${FURUTA_SANITIZER_FLAGS})
  message(STATUS "Sanitized build: ${FURUTA_SANITIZER_FLAGS}")
endif()
if(FURUTA_BUILD_FUZZERS AND NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "FURUTA_BUILD_FUZZERS needs Clang (libFuzzer, -fsanitize=fuzzer); "
                      "configure with -DCMAKE_CXX_COMPILER=clang++ (Debian: clang, libclang-rt-14-dev)")
endif()

# The environment of a test in a sanitized build: every report is fatal, stack traces on, the
# leak checker told about the third-party leaks of tests/sanitizers/lsan.supp.
set(FURUTA_ASAN_OPTIONS
    "detect_leaks=1:abort_on_error=0:strict_string_checks=1:detect_stack_use_after_return=1:check_initialization_order=1")
set(FURUTA_UBSAN_OPTIONS "print_stacktrace=1:halt_on_error=1")
set(FURUTA_LSAN_OPTIONS "suppressions=${PROJECT_SOURCE_DIR}/tests/sanitizers/lsan.supp:print_suppressions=0")
set(FURUTA_SANITIZER_ENV "ASAN_OPTIONS=${FURUTA_ASAN_OPTIONS}" "UBSAN_OPTIONS=${FURUTA_UBSAN_OPTIONS}"
                         "LSAN_OPTIONS=${FURUTA_LSAN_OPTIONS}")
# Reports name functions and lines only with llvm-symbolizer (Debian: llvm-14, installed with clang).
find_program(FURUTA_LLVM_SYMBOLIZER NAMES llvm-symbolizer llvm-symbolizer-14
             HINTS /usr/lib/llvm-14/bin)
if(FURUTA_SANITIZE AND FURUTA_LLVM_SYMBOLIZER)
  list(APPEND FURUTA_SANITIZER_ENV "ASAN_SYMBOLIZER_PATH=${FURUTA_LLVM_SYMBOLIZER}")
endif()

# furuta_sanitizer_environment(): in a sanitized build, gives every add_test() test declared so
# far in the calling directory the sanitizer environment (CMake sets test properties per
# directory: each directory with add_test() calls this after its tests; the GoogleTest tests
# of furuta_add_gtest() get it through gtest_discover_tests).
function(furuta_sanitizer_environment)
  if(NOT FURUTA_SANITIZE)
    return()
  endif()
  get_property(tests DIRECTORY PROPERTY TESTS)
  foreach(t IN LISTS tests)
    set_property(TEST ${t} APPEND PROPERTY ENVIRONMENT ${FURUTA_SANITIZER_ENV})
  endforeach()
endfunction()

# The same settings compiled into every executable of a sanitized build, as the sanitizers'
# defaults (__asan_default_options, __ubsan_default_options, __lsan_default_options: the
# suppression file by its path), for the runs CTest does not start: the furuta command
# generating models during the build, the GoogleTest discovery after each link, an executable
# started by hand. The environment still wins where it is set.
function(furuta_sanitizer_defaults)
  if(NOT FURUTA_SANITIZE)
    return()
  endif()
  set(source ${PROJECT_BINARY_DIR}/furuta_sanitizer_defaults.cpp)
  configure_file(${PROJECT_SOURCE_DIR}/tests/sanitizers/sanitizer_defaults.cpp.in ${source} @ONLY)
  set(dirs ${PROJECT_SOURCE_DIR})
  while(dirs)
    list(POP_FRONT dirs dir)
    get_property(targets DIRECTORY ${dir} PROPERTY BUILDSYSTEM_TARGETS)
    foreach(t IN LISTS targets)
      get_target_property(type ${t} TYPE)
      if(type STREQUAL "EXECUTABLE")
        target_sources(${t} PRIVATE ${source})
      endif()
    endforeach()
    get_property(subdirs DIRECTORY ${dir} PROPERTY SUBDIRECTORIES)
    list(APPEND dirs ${subdirs})
  endwhile()
endfunction()
