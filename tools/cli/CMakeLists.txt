# The furuta command: one executable with a subcommand per task.
file(GLOB FURUTA_CLI_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_executable(furuta ${FURUTA_CLI_SOURCES})
add_executable(furuta::furuta ALIAS furuta)
target_link_libraries(furuta PRIVATE furuta::tools furuta::planning CLI11::CLI11
                                     nlohmann_json::nlohmann_json fmt::fmt ${CMAKE_DL_LIBS})
target_compile_options(furuta PRIVATE ${FURUTA_WARNINGS})
target_compile_definitions(furuta PRIVATE FURUTA_VERSION="${PROJECT_VERSION}"
                                          FURUTA_CXX_COMPILER="${CMAKE_CXX_COMPILER}")
