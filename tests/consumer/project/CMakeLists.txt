# A project outside the furuta tree that uses an installed furuta: the runtime and a shipped
# model (furuta_consumer), a model of its own generated at build time with furuta_add_model()
# (my_pendulum), the modeler as a library (furuta_consumer_modeler), and trajectory
# optimisation (furuta_consumer_planning: furuta::planning, IPOPT found by the package).
cmake_minimum_required(VERSION 3.22)
project(furuta_consumer LANGUAGES CXX)

set(FURUTA_EXAMPLES_DIR "" CACHE PATH "examples/ of the furuta sources (for furuta_double.yaml)")
if(NOT EXISTS "${FURUTA_EXAMPLES_DIR}/furuta_double.yaml")
  message(FATAL_ERROR "Set FURUTA_EXAMPLES_DIR to the examples/ directory of the furuta sources")
endif()

find_package(furuta 0.1 REQUIRED)

# The double pendulum example, generated here by the installed furuta command.
furuta_add_model(my_pendulum SPEC ${FURUTA_EXAMPLES_DIR}/furuta_double.yaml)

add_executable(furuta_consumer main.cpp)
target_link_libraries(furuta_consumer PRIVATE furuta::runtime furuta::furuta_single my_pendulum)

# furuta::tools brings the modeler (GiNaC, yaml-cpp) and the runtime, which find_package(furuta)
# found for it.
add_executable(furuta_consumer_modeler modeler_main.cpp)
target_link_libraries(furuta_consumer_modeler PRIVATE furuta::tools furuta::furuta_single)

# furuta::planning: collocation with IPOPT, which find_package(furuta) found for it.
add_executable(furuta_consumer_planning planning_main.cpp)
target_link_libraries(furuta_consumer_planning PRIVATE furuta::planning)
