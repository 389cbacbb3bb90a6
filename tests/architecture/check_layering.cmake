# The libraries' dependencies run one way (docs/architecture.md):
#   modeler/  includes nothing of the runtime or the tools, no SUNDIALS (Eigen, a header-only
#             library, serves its numeric evaluation);
#   runtime/  includes nothing of the modeler or the tools, no GiNaC, no yaml-cpp (it may
#             include the dependency-free firmware controller);
#   firmware/ includes nothing of furuta's libraries, no Eigen, no GiNaC;
#   and the CMake targets link accordingly (LINKS_FILE: one "target: libraries" per line).
# Usage: cmake -DROOT=<source tree> [-DLINKS_FILE=<file>] -P check_layering.cmake
# Fails (FATAL_ERROR) naming each offending file, line and include.
if(NOT ROOT)
  message(FATAL_ERROR "check_layering: set ROOT")
endif()

set(rules
  "modeler|furuta/runtime/|the runtime"
  "modeler|furuta/tools/|the tools layer"
  "modeler|cvode/|SUNDIALS (a runtime dependency)"
  "modeler|arkode/|SUNDIALS (a runtime dependency)"
  "runtime|furuta/modeler/|the modeler"
  "runtime|furuta/tools/|the tools layer"
  "runtime|ginac|GiNaC (a modeler dependency)"
  "runtime|yaml-cpp|yaml-cpp (spec files are the modeler's)"
  "firmware|furuta/runtime/|the runtime"
  "firmware|furuta/modeler/|the modeler"
  "firmware|furuta/tools/|the tools layer"
  "firmware|Eigen/|Eigen (firmware is dependency-free)"
  "firmware|ginac|GiNaC (firmware is dependency-free)")

set(violations "")
foreach(rule IN LISTS rules)
  string(REPLACE "|" ";" parts "${rule}")
  list(GET parts 0 dir)
  list(GET parts 1 needle)
  list(GET parts 2 what)
  file(GLOB_RECURSE files "${ROOT}/${dir}/*.hpp" "${ROOT}/${dir}/*.cpp" "${ROOT}/${dir}/*.h")
  foreach(f IN LISTS files)
    file(STRINGS "${f}" lines REGEX "^[ \t]*#[ \t]*include")
    foreach(line IN LISTS lines)
      string(FIND "${line}" "${needle}" at)
      if(NOT at EQUAL -1)
        file(RELATIVE_PATH rel "${ROOT}" "${f}")
        string(STRIP "${line}" line)
        string(APPEND violations "  ${rel}: ${line}  (${dir}/ must not include ${what})\n")
      endif()
    endforeach()
  endforeach()
endforeach()

if(LINKS_FILE)
  file(STRINGS "${LINKS_FILE}" links)
  foreach(entry IN LISTS links)
    if(entry MATCHES "^furuta_modeler:(.*)$")
      if(CMAKE_MATCH_1 MATCHES "furuta_runtime|furuta::runtime|furuta_tools|furuta::tools|SUNDIALS")
        string(APPEND violations "  target furuta_modeler links${CMAKE_MATCH_1}\n")
      endif()
    elseif(entry MATCHES "^furuta_runtime:(.*)$")
      if(CMAKE_MATCH_1 MATCHES "furuta_modeler|furuta::modeler|furuta_tools|furuta::tools|GINAC|yaml")
        string(APPEND violations "  target furuta_runtime links${CMAKE_MATCH_1}\n")
      endif()
    endif()
  endforeach()
endif()

if(violations)
  message(FATAL_ERROR "dependencies run the wrong way:\n${violations}")
endif()
message(STATUS "layering: modeler/ and runtime/ include and link only their own side")
