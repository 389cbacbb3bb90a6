cmake_minimum_required(VERSION 3.22)
project(furuta VERSION 0.1.0 LANGUAGES C CXX
        DESCRIPTION "Modeller, code generator and control runtime for n-link Furuta pendulums")

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(FURUTA_BUILD_TESTS "Build the tests" ON)
option(FURUTA_BUILD_BENCHMARKS "Build furuta_benchmarks (needs Google Benchmark)" ON)

include(GNUInstallDirs)

# --- Dependencies, all from Debian 12 packages -------------------------------------------
find_package(PkgConfig REQUIRED)
pkg_check_modules(GINAC REQUIRED IMPORTED_TARGET ginac)    # libginac-dev: symbolic algebra
find_package(Eigen3 3.3 REQUIRED NO_MODULE)                 # libeigen3-dev: dense linear algebra
find_package(SUNDIALS 6 REQUIRED)                           # libsundials-dev: CVODE integrator
find_package(fmt REQUIRED)                                  # libfmt-dev: formatting
find_package(yaml-cpp REQUIRED)                             # libyaml-cpp-dev: spec files
find_package(CLI11 REQUIRED)                                # libcli11-dev: command line
find_package(nlohmann_json 3 REQUIRED)                      # nlohmann-json3-dev: JSON output
pkg_check_modules(IPOPT REQUIRED IMPORTED_TARGET ipopt)     # coinor-libipopt-dev: NLP solver (planning)

set(FURUTA_WARNINGS -Wall -Wextra -Wpedantic)

include(cmake/FurutaSanitize.cmake)  # FURUTA_SANITIZE, FURUTA_BUILD_FUZZERS

include(cmake/FurutaGenerate.cmake)

# furuta::firmware_controller — the header-only controller of firmware/include/furuta/firmware/
# (dependency-free C++17): the runtime calls its swing-up and supervisor, the controller
# export writes it beside the generated code.
add_library(furuta_firmware_controller INTERFACE)
add_library(furuta::firmware_controller ALIAS furuta_firmware_controller)
target_include_directories(furuta_firmware_controller INTERFACE
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/firmware/include>)
target_compile_features(furuta_firmware_controller INTERFACE cxx_std_17)

add_subdirectory(runtime)   # furuta::runtime: Eigen, SUNDIALS
add_subdirectory(modeler)   # furuta::modeler: GiNaC, yaml-cpp
add_subdirectory(tools)     # furuta::tools and the furuta command: both of the above
add_subdirectory(generated)

if(FURUTA_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  add_subdirectory(tests)
endif()
if(FURUTA_BUILD_BENCHMARKS)
  find_package(benchmark QUIET)
  if(benchmark_FOUND)
    add_subdirectory(bench)
  else()
    message(STATUS "Google Benchmark not found: furuta_benchmarks is not built")
  endif()
endif()

include(cmake/FurutaInstall.cmake)
furuta_sanitizer_defaults()
