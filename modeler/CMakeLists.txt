# furuta::modeler — spec parsing, symbolic derivation (GiNaC), code generation. It includes and
# links nothing of the runtime (tests/architecture checks it).
file(GLOB FURUTA_MODELER_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)

# The files of templates/ are compiled into the modeler, so the furuta command is
# self-contained; a template edit rebuilds it (and, through it, every generated model).
file(GLOB FURUTA_TEMPLATE_FILES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/templates/*.in.*)
# The header-only firmware controller is embedded as text too (the controller export writes
# it beside the generated files); the modeler does not include it.
file(GLOB FURUTA_FIRMWARE_HEADERS CONFIGURE_DEPENDS
     ${PROJECT_SOURCE_DIR}/firmware/include/furuta/firmware/*.hpp)
set(FURUTA_EMBEDDED_TEMPLATES ${CMAKE_CURRENT_BINARY_DIR}/embedded_templates.cpp)
add_custom_command(
  OUTPUT ${FURUTA_EMBEDDED_TEMPLATES}
  COMMAND ${CMAKE_COMMAND} -DOUTPUT=${FURUTA_EMBEDDED_TEMPLATES}
          "-DTEMPLATES=${FURUTA_TEMPLATE_FILES}"
          "-DFIRMWARE_HEADERS=${FURUTA_FIRMWARE_HEADERS}" -P ${PROJECT_SOURCE_DIR}/cmake/EmbedTemplates.cmake
  DEPENDS ${FURUTA_TEMPLATE_FILES} ${FURUTA_FIRMWARE_HEADERS} ${PROJECT_SOURCE_DIR}/cmake/EmbedTemplates.cmake
  COMMENT "Embedding templates/ and the firmware controller headers"
  VERBATIM)

add_library(furuta_modeler ${FURUTA_MODELER_SOURCES} ${FURUTA_EMBEDDED_TEMPLATES})
add_library(furuta::modeler ALIAS furuta_modeler)
set_target_properties(furuta_modeler PROPERTIES EXPORT_NAME modeler OUTPUT_NAME furuta_modeler)
target_include_directories(furuta_modeler PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(furuta_modeler
  PUBLIC PkgConfig::GINAC yaml-cpp Eigen3::Eigen
  PRIVATE fmt::fmt)
target_compile_options(furuta_modeler PRIVATE ${FURUTA_WARNINGS})
target_compile_definitions(furuta_modeler PRIVATE FURUTA_VERSION="${PROJECT_VERSION}")
