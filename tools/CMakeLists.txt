# furuta::tools — what needs both the modeler and the runtime: a spec read at run time as a
# runtime model, `verify`, the controller designed and exported for firmware, the thesis's
# studies; and the furuta command (cli/). Nothing in modeler/ or runtime/ includes it.
find_package(Threads REQUIRED)
file(GLOB_RECURSE FURUTA_TOOLS_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(furuta_tools ${FURUTA_TOOLS_SOURCES})
add_library(furuta::tools ALIAS furuta_tools)
set_target_properties(furuta_tools PROPERTIES EXPORT_NAME tools OUTPUT_NAME furuta_tools)
target_include_directories(furuta_tools PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_include_directories(furuta_tools PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(furuta_tools
  PUBLIC furuta::modeler furuta::runtime furuta::planning
  PRIVATE fmt::fmt nlohmann_json::nlohmann_json Threads::Threads ${CMAKE_DL_LIBS})
target_compile_options(furuta_tools PRIVATE ${FURUTA_WARNINGS})
target_compile_definitions(furuta_tools PRIVATE FURUTA_CXX_COMPILER="${CMAKE_CXX_COMPILER}")

add_subdirectory(cli)
