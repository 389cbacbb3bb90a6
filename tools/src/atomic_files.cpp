// Writing a set of files all or none; see atomic_files.hpp.
#include "furuta/tools/atomic_files.hpp"

#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace furuta {

void write_files_atomically(const std::string& dir,
                            const std::vector<std::pair<std::string, std::string>>& files) {
  namespace fs = std::filesystem;
  std::error_code ec;
  // Every target must be a file (or absent) before anything is replaced, so that the set is
  // written whole or not at all.
  for (const auto& [name, content] : files) {
    const fs::path target = fs::path(dir) / name;
    if (fs::exists(target, ec) && !fs::is_regular_file(target, ec))
      throw OutputError("cannot write " + target.string() + ": it exists and is not a file");
  }
  for (const auto& [name, content] : files) {
    const fs::path parent = (fs::path(dir) / name).parent_path();
    fs::create_directories(parent, ec);
    if (ec) throw OutputError("cannot create directory " + parent.string() + ": " + ec.message());
  }
  std::vector<std::pair<fs::path, fs::path>> staged;
  auto discard = [&] {
    std::error_code ignored;
    for (const auto& [tmp, target] : staged) fs::remove(tmp, ignored);
  };
  for (const auto& [name, content] : files) {
    const fs::path target = fs::path(dir) / name;
    const fs::path tmp = target.parent_path() / ("." + target.filename().string() + ".tmp" + std::to_string(::getpid()));
    errno = 0;
    std::ofstream out(tmp, std::ios::binary);
    const int open_error = errno;  // read before anything else can change it
    if (out.is_open()) {
      out << content;
      out.close();
    }
    if (!out) {
      const int error = open_error != 0 ? open_error : errno;
      discard();
      std::error_code ignored;
      fs::remove(tmp, ignored);
      throw OutputError("cannot write " + tmp.string() + ": " +
                               (error != 0 ? std::strerror(error) : "write failed"));
    }
    staged.emplace_back(tmp, target);
  }
  for (const auto& [tmp, target] : staged) {
    // Skip rewriting identical files so build systems see no change.
    std::ifstream old(target, std::ios::binary);
    std::ifstream neu(tmp, std::ios::binary);
    std::stringstream a, b;
    a << old.rdbuf();
    b << neu.rdbuf();
    if (old && a.str() == b.str()) {
      fs::remove(tmp, ec);
      continue;
    }
    fs::rename(tmp, target, ec);
    if (ec) {
      const std::string why = ec.message();  // before discard() can touch any error state
      discard();
      throw OutputError("cannot rename into " + target.string() + ": " + why);
    }
  }
}

}  // namespace furuta
