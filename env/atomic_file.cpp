#include "env/atomic_file.hpp"

#include <atomic>
#include <cstdio>
#include <system_error>
#include <unistd.h>

#include "env/error.hpp"

namespace mrta {

void write_file_atomically(const std::filesystem::path& path, std::string_view content) {
  const std::filesystem::path dir = path.has_parent_path() ? path.parent_path() : ".";
  if (!std::filesystem::is_directory(dir)) throw Error(path.string() + ": folder " + dir.string() + " does not exist");
  if (std::filesystem::is_directory(path)) throw Error(path.string() + ": is a folder, not a file");
  // pid + a per-process counter: concurrent writers, in one process or many, never share a temporary.
  static std::atomic<unsigned> counter{0};
  std::filesystem::path temporary = path;
  temporary += ".tmp." + std::to_string(::getpid()) + "." + std::to_string(counter++);
  auto fail = [&](const std::string& why) {
    std::error_code ignored;
    std::filesystem::remove(temporary, ignored);
    throw Error(path.string() + ": " + why);
  };
  std::FILE* file = std::fopen(temporary.c_str(), "wb");
  if (!file) fail("cannot write file");
  const bool written = std::fwrite(content.data(), 1, content.size(), file) == content.size() &&
                       std::fflush(file) == 0 && ::fsync(::fileno(file)) == 0;  // on disk before the rename
  if (std::fclose(file) != 0 || !written) fail("cannot write file");
  std::error_code error;
  std::filesystem::rename(temporary, path, error);
  if (error) fail("cannot replace file (" + error.message() + ")");
}

}  // namespace mrta
