# Install rules and the package config: after `cmake --install`, a project uses
#   find_package(furuta REQUIRED)
# and gets the targets furuta::runtime, furuta::planning, furuta::modeler, furuta::tools, furuta::furuta_single,
# furuta::furuta_double, furuta::furuta_triple, the executable furuta::furuta and the
# function furuta_add_model() — the same names as in this build tree, where they are aliases.
include(CMakePackageConfigHelpers)

set(FURUTA_INSTALL_CMAKEDIR ${CMAKE_INSTALL_LIBDIR}/cmake/furuta CACHE STRING
    "Where furutaConfig.cmake is installed, relative to the prefix")
mark_as_advanced(FURUTA_INSTALL_CMAKEDIR)

# A usage requirement other projects need and this tree's global CMAKE_CXX_STANDARD hides: the
# modeler's public headers use C++17 (std::optional in spec.hpp).
target_compile_features(furuta_modeler PUBLIC cxx_std_17)

# The installed furuta command finds shared furuta libraries next to it (static by default).
if(BUILD_SHARED_LIBS AND NOT APPLE AND NOT WIN32)
  file(RELATIVE_PATH furuta_bin_to_lib
       ${CMAKE_INSTALL_PREFIX}/${CMAKE_INSTALL_BINDIR} ${CMAKE_INSTALL_PREFIX}/${CMAKE_INSTALL_LIBDIR})
  set_property(TARGET furuta APPEND PROPERTY INSTALL_RPATH "$ORIGIN/${furuta_bin_to_lib}")
endif()

install(TARGETS furuta_runtime furuta_planning furuta_modeler furuta_tools ${FURUTA_SHIPPED_MODELS} furuta
  EXPORT furutaTargets
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
  RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})

install(DIRECTORY ${PROJECT_SOURCE_DIR}/runtime/include/furuta/runtime
                  ${PROJECT_SOURCE_DIR}/modeler/include/furuta/modeler
                  ${PROJECT_SOURCE_DIR}/tools/include/furuta/tools
                  ${PROJECT_SOURCE_DIR}/firmware/include/furuta/firmware
  DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/furuta
  FILES_MATCHING PATTERN "*.hpp")
foreach(model IN LISTS FURUTA_SHIPPED_MODELS)
  install(FILES ${PROJECT_SOURCE_DIR}/generated/${model}.hpp
          DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/furuta/generated)
endforeach()

install(EXPORT furutaTargets
  NAMESPACE furuta::
  FILE furutaTargets.cmake
  DESTINATION ${FURUTA_INSTALL_CMAKEDIR})

# A static library's PRIVATE dependencies appear in its exported link interface as
# $<LINK_ONLY:...>, so the config must find them too; a shared one needs none of them.
get_target_property(furuta_runtime_type furuta_runtime TYPE)
get_target_property(furuta_planning_type furuta_planning TYPE)
get_target_property(furuta_modeler_type furuta_modeler TYPE)
get_target_property(furuta_tools_type furuta_tools TYPE)
if(furuta_runtime_type STREQUAL "STATIC_LIBRARY")
  set(FURUTA_CONFIG_STATIC_RUNTIME ON)
else()
  set(FURUTA_CONFIG_STATIC_RUNTIME OFF)
endif()
if(furuta_planning_type STREQUAL "STATIC_LIBRARY")
  set(FURUTA_CONFIG_STATIC_PLANNING ON)
else()
  set(FURUTA_CONFIG_STATIC_PLANNING OFF)
endif()
if(furuta_modeler_type STREQUAL "STATIC_LIBRARY" OR furuta_tools_type STREQUAL "STATIC_LIBRARY")
  set(FURUTA_CONFIG_STATIC_MODELER ON)
else()
  set(FURUTA_CONFIG_STATIC_MODELER OFF)
endif()

configure_package_config_file(${PROJECT_SOURCE_DIR}/cmake/furutaConfig.cmake.in
  ${PROJECT_BINARY_DIR}/furutaConfig.cmake
  INSTALL_DESTINATION ${FURUTA_INSTALL_CMAKEDIR})
write_basic_package_version_file(${PROJECT_BINARY_DIR}/furutaConfigVersion.cmake
  VERSION ${PROJECT_VERSION}
  COMPATIBILITY SameMajorVersion)
install(FILES ${PROJECT_BINARY_DIR}/furutaConfig.cmake
              ${PROJECT_BINARY_DIR}/furutaConfigVersion.cmake
              ${PROJECT_SOURCE_DIR}/cmake/FurutaGenerate.cmake
  DESTINATION ${FURUTA_INSTALL_CMAKEDIR})
