# cmake -DOUTPUT=<file.cpp> -DTEMPLATES="<a;b;...>" [-DFIRMWARE_HEADERS="<x.hpp;...>"] -P EmbedTemplates.cmake
# Writes a C++ source defining furuta::embedded_template() with each template's text, and
# furuta::embedded_firmware_headers(): the (file name, text) of each header-only firmware
# controller file (firmware/include/furuta/firmware/), which the controller export writes
# beside the generated code. The texts are data: nothing here includes them.
set(body "// Generated at build time from templates/ and firmware/include/furuta/firmware/. DO NOT EDIT.\n#include <map>\n#include <stdexcept>\n#include <string>\n#include <utility>\n#include <vector>\n\nnamespace furuta {\n\nconst std::string& embedded_template(const std::string& name) {\n  static const std::map<std::string, std::string> files = {\n")
foreach(file IN LISTS TEMPLATES)
  get_filename_component(name "${file}" NAME)
  file(READ "${file}" text)
  set(body "${body}    {\"${name}\", R\"FURUTA_TEMPLATE(${text})FURUTA_TEMPLATE\"},\n")
endforeach()
set(body "${body}  };\n  auto it = files.find(name);\n  if (it == files.end()) throw std::out_of_range(\"no template named \" + name);\n  return it->second;\n}\n\n")
set(body "${body}const std::vector<std::pair<std::string, std::string>>& embedded_firmware_headers() {\n  static const std::vector<std::pair<std::string, std::string>> files = {\n")
foreach(file IN LISTS FIRMWARE_HEADERS)
  get_filename_component(name "${file}" NAME)
  file(READ "${file}" text)
  set(body "${body}    {\"${name}\", R\"FURUTA_TEMPLATE(${text})FURUTA_TEMPLATE\"},\n")
endforeach()
set(body "${body}  };\n  return files;\n}\n\n}  // namespace furuta\n")
file(WRITE "${OUTPUT}.tmp" "${body}")
file(COPY_FILE "${OUTPUT}.tmp" "${OUTPUT}" ONLY_IF_DIFFERENT)
file(REMOVE "${OUTPUT}.tmp")
