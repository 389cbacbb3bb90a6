// A minimal text template engine for the files in templates/ (the generated models and the
// exported controller are rendered through it).
//
//   {{KEY}}                 replaced by the value of KEY
//   {{#FLAG}} … {{/FLAG}}   kept when FLAG is true
//   {{^FLAG}} … {{/FLAG}}   kept when FLAG is false
// A section tag alone on its line takes the whole line. Unknown keys and flags throw
// std::runtime_error (a template and its filler must agree).
#pragma once

#include <map>
#include <string>
#include <utility>
#include <vector>

namespace furuta {

struct TemplateValues {
  std::map<std::string, std::string> text;
  std::map<std::string, bool> flags;
};

std::string render_template(const std::string& name, const std::string& source,
                            const TemplateValues& values);

/// The text of a template shipped in templates/ and embedded at build time, by file name
/// (e.g. "model.in.hpp"). Throws std::out_of_range for an unknown name.
const std::string& embedded_template(const std::string& name);

/// The header-only firmware controller's files (firmware/include/furuta/firmware/), embedded as
/// text at build time (cmake/EmbedTemplates.cmake), as (file name, text) pairs in name order,
/// for `furuta generate --controller` to write next to the exported controller. The modeler
/// only carries their text; it never includes them.
const std::vector<std::pair<std::string, std::string>>& embedded_firmware_headers();

}  // namespace furuta
