# furuta_add_model(): a static library of dependency-free C++ generated from a spec at build
# time by `furuta generate`, in the manner of protobuf_generate().
#
#   furuta_add_model(<target> SPEC <file>
#                    [NAME <name>] [FLOAT] [BAKE_PARAMETERS]
#                    [CONTROLLER [CONTROLLER_CONFIG <file>]]
#                    [SET <NAME=VALUE>...] [OUTPUT_DIR <dir>])
#
#   SPEC             the model's YAML spec; a relative path is taken from
#                    CMAKE_CURRENT_SOURCE_DIR. It may be the OUTPUT of an add_custom_command()
#                    of the same directory (a spec written at build time).
#   NAME             base name of the files and C++ namespace (default: <target>); must be a
#                    C++ identifier.
#   FLOAT            Scalar = float instead of double (--float).
#   BAKE_PARAMETERS  parameter values written into the kernels as numbers (--bake-parameters).
#   CONTROLLER       also the firmware controller, <name>_controller.hpp/.cpp (--controller),
#                    and the header-only code it instantiates, furuta/firmware/*.hpp, in the
#                    same directory: the model is then written float (unless the config says
#                    double) with its parameters baked in, and FLOAT/BAKE_PARAMETERS have no
#                    effect.
#   CONTROLLER_CONFIG  the controller's YAML config (docs/firmware.md); default: the thesis's.
#   SET              parameter overrides NAME=VALUE, passed on as --set NAME=VALUE.
#   OUTPUT_DIR       where <name>.hpp and <name>.cpp are written (default:
#                    ${CMAKE_CURRENT_BINARY_DIR}/furuta_generated/<target>; a relative path is
#                    taken from CMAKE_CURRENT_BINARY_DIR). It is the library's PUBLIC include
#                    directory, so users write #include "<name>.hpp".
#
# The files are regenerated when the spec or the furuta executable changes (the templates are
# compiled into the executable). The generator is the target furuta::furuta: the executable of
# the build tree (an ALIAS) or of an installed package (IMPORTED, from furutaConfig.cmake).
include_guard(GLOBAL)

function(furuta_add_model target)
  set(usage "furuta_add_model(<target> SPEC <file> [NAME <name>] [FLOAT] [BAKE_PARAMETERS] "
            "[CONTROLLER [CONTROLLER_CONFIG <file>]] [SET <NAME=VALUE>...] [OUTPUT_DIR <dir>])")
  string(JOIN "" usage ${usage})
  cmake_parse_arguments(PARSE_ARGV 1 arg "FLOAT;BAKE_PARAMETERS;CONTROLLER"
                        "SPEC;NAME;OUTPUT_DIR;CONTROLLER_CONFIG" "SET")

  # --- Arguments --------------------------------------------------------------------------
  if(arg_UNPARSED_ARGUMENTS)
    list(JOIN arg_UNPARSED_ARGUMENTS " " unknown)
    message(FATAL_ERROR "furuta_add_model(${target}): unknown argument(s): ${unknown}\n"
                        "Usage: ${usage}")
  endif()
  foreach(keyword IN LISTS arg_KEYWORDS_MISSING_VALUES)
    message(FATAL_ERROR "furuta_add_model(${target}): ${keyword} given without a value\n"
                        "Usage: ${usage}")
  endforeach()
  if(NOT DEFINED arg_SPEC)
    message(FATAL_ERROR "furuta_add_model(${target}): SPEC <file> is required\n"
                        "Usage: ${usage}")
  endif()
  if(TARGET ${target})
    message(FATAL_ERROR "furuta_add_model(${target}): a target named ${target} already exists")
  endif()

  if(DEFINED arg_NAME)
    set(name "${arg_NAME}")
  else()
    set(name "${target}")
  endif()
  if(NOT name MATCHES "^[A-Za-z_][A-Za-z0-9_]*$")
    message(FATAL_ERROR "furuta_add_model(${target}): the model name \"${name}\" is not a C++ "
                        "identifier (it is the namespace of the generated code); pass NAME <name>")
  endif()

  foreach(override IN LISTS arg_SET)
    if(NOT override MATCHES "^[A-Za-z_][A-Za-z0-9_]*=.+$")
      message(FATAL_ERROR "furuta_add_model(${target}): SET expects NAME=VALUE, got \"${override}\"")
    endif()
  endforeach()

  cmake_path(ABSOLUTE_PATH arg_SPEC BASE_DIRECTORY "${CMAKE_CURRENT_SOURCE_DIR}" NORMALIZE
             OUTPUT_VARIABLE spec)
  if(NOT EXISTS "${spec}")
    # A spec written at build time is fine: it is the OUTPUT of a custom command.
    get_source_file_property(spec_is_generated "${spec}" GENERATED)
    if(NOT spec_is_generated)
      message(FATAL_ERROR "furuta_add_model(${target}): SPEC file not found: ${spec}")
    endif()
  endif()

  if(DEFINED arg_OUTPUT_DIR)
    cmake_path(ABSOLUTE_PATH arg_OUTPUT_DIR BASE_DIRECTORY "${CMAKE_CURRENT_BINARY_DIR}"
               NORMALIZE OUTPUT_VARIABLE out_dir)
  else()
    set(out_dir "${CMAKE_CURRENT_BINARY_DIR}/furuta_generated/${target}")
  endif()

  if(NOT TARGET furuta::furuta)
    message(FATAL_ERROR "furuta_add_model(${target}): the generator furuta::furuta is not "
                        "defined; use find_package(furuta) or build inside the furuta project")
  endif()

  # --- Generation rule --------------------------------------------------------------------
  set(header "${out_dir}/${name}.hpp")
  set(source "${out_dir}/${name}.cpp")
  set(generate_args generate "${spec}" -o "${out_dir}" --name "${name}")
  set(outputs "${header}" "${source}")
  set(depends "${spec}" furuta::furuta)
  if(DEFINED arg_CONTROLLER_CONFIG AND NOT arg_CONTROLLER)
    message(FATAL_ERROR "furuta_add_model(${target}): CONTROLLER_CONFIG needs CONTROLLER\n"
                        "Usage: ${usage}")
  endif()
  if(arg_CONTROLLER)
    # The firmware controller and the model it needs (float unless its config says double,
    # parameters baked in): <name>_controller.hpp/.cpp beside <name>.hpp/.cpp.
    list(APPEND outputs "${out_dir}/${name}_controller.hpp" "${out_dir}/${name}_controller.cpp")
    if(DEFINED arg_CONTROLLER_CONFIG)
      cmake_path(ABSOLUTE_PATH arg_CONTROLLER_CONFIG BASE_DIRECTORY "${CMAKE_CURRENT_SOURCE_DIR}"
                 NORMALIZE OUTPUT_VARIABLE controller_config)
      list(APPEND generate_args --controller "${controller_config}")
      list(APPEND depends "${controller_config}")
    else()
      list(APPEND generate_args --controller)
    endif()
  endif()
  if(arg_FLOAT)
    list(APPEND generate_args --float)
  endif()
  if(arg_BAKE_PARAMETERS)
    list(APPEND generate_args --bake-parameters)
  endif()
  foreach(override IN LISTS arg_SET)
    list(APPEND generate_args --set "${override}")
  endforeach()
  list(APPEND generate_args -q)

  cmake_path(GET spec FILENAME spec_name)
  add_custom_command(
    OUTPUT ${outputs}
    COMMAND $<TARGET_FILE:furuta::furuta> ${generate_args}
    DEPENDS ${depends}
    COMMENT "Generating furuta model ${name} from ${spec_name}"
    VERBATIM)

  # --- Library ----------------------------------------------------------------------------
  add_library(${target} STATIC)
  target_sources(${target} PRIVATE ${outputs})
  target_include_directories(${target} PUBLIC "$<BUILD_INTERFACE:${out_dir}>")
  # The header uses C++17 (inline constexpr variables).
  target_compile_features(${target} PUBLIC cxx_std_17)
  target_compile_options(${target} PRIVATE
    "$<$<COMPILE_LANG_AND_ID:CXX,GNU,Clang,AppleClang>:-Wall;-Wextra;-Wpedantic>")
  set_target_properties(${target} PROPERTIES FURUTA_SPEC "${spec}" FURUTA_MODEL_NAME "${name}")
endfunction()
