# furuta::planning: links furuta::runtime publicly, IPOPT (PkgConfig::IPOPT) and nlohmann_json
# (the trajectory JSON reader) privately.
add_library(furuta_planning collocation.cpp trajectory.cpp)
add_library(furuta::planning ALIAS furuta_planning)
set_target_properties(furuta_planning PROPERTIES EXPORT_NAME planning OUTPUT_NAME furuta_planning)
target_link_libraries(furuta_planning
  PUBLIC furuta::runtime
  PRIVATE PkgConfig::IPOPT nlohmann_json::nlohmann_json)
target_compile_options(furuta_planning PRIVATE ${FURUTA_WARNINGS})
