// Writing a set of output files whole or not at all (the furuta command's outputs, a
// study's results).
#pragma once

#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace furuta {

/// An output that cannot be written, with the operating system's reason.
class OutputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Writes all files or none: every target must be a file or absent; each goes to a temporary
/// file beside its target first, and only when every one is written are they renamed into
/// place (a file whose bytes are unchanged is left as it is, so build systems see no change).
/// Creates `dir` (and the subdirectories in names such as "furuta/firmware/x.hpp") if needed.
/// @throws OutputError naming the file and the reason, read when the error happened.
void write_files_atomically(const std::string& dir,
                            const std::vector<std::pair<std::string, std::string>>& files);

}  // namespace furuta
