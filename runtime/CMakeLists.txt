# furuta::runtime — numerics that consume generated models: Eigen + SUNDIALS. It knows no spec
# file, GiNaC or modeler header (tests/architecture checks it). Headers by topic: model/,
# dynamics/, numerics/, control/, estimation/, simulation/; planning/ is its own target below.
file(GLOB_RECURSE FURUTA_RUNTIME_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
list(FILTER FURUTA_RUNTIME_SOURCES EXCLUDE REGEX "/src/planning/")
add_library(furuta_runtime ${FURUTA_RUNTIME_SOURCES})
add_library(furuta::runtime ALIAS furuta_runtime)
set_target_properties(furuta_runtime PROPERTIES EXPORT_NAME runtime OUTPUT_NAME furuta_runtime)
target_include_directories(furuta_runtime PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/firmware/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_include_directories(furuta_runtime PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(furuta_runtime
  PUBLIC Eigen3::Eigen
  PRIVATE SUNDIALS::cvode SUNDIALS::arkode SUNDIALS::nvecserial SUNDIALS::sunmatrixdense SUNDIALS::sunlinsoldense)
target_compile_options(furuta_runtime PRIVATE ${FURUTA_WARNINGS})

# furuta::planning — trajectory optimisation (Hermite–Simpson collocation, IPOPT) on a
# DynamicsModel, and the trajectory files; headers furuta/runtime/planning/.
add_subdirectory(src/planning)
