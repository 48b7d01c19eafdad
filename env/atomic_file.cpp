#include "env/atomic_file.hpp"

#include <fstream>
#include <system_error>
#include <unistd.h>

#include "env/error.hpp"

namespace mrta {

void write_file_atomically(const std::filesystem::path& path, std::string_view content) {
  const std::filesystem::path dir = path.has_parent_path() ? path.parent_path() : ".";
  if (!std::filesystem::is_directory(dir)) throw Error(path.string() + ": folder " + dir.string() + " does not exist");
  if (std::filesystem::is_directory(path)) throw Error(path.string() + ": is a folder, not a file");
  // The pid keeps concurrent writers (two runs into one folder) from sharing a temporary.
  std::filesystem::path temporary = path;
  temporary += ".tmp." + std::to_string(::getpid());
  {
    std::ofstream out(temporary, std::ios::binary | std::ios::trunc);
    out.write(content.data(), static_cast<std::streamsize>(content.size()));
    out.flush();
    if (!out) {
      std::error_code ignored;
      std::filesystem::remove(temporary, ignored);
      throw Error(path.string() + ": cannot write file");
    }
  }
  std::error_code error;
  std::filesystem::rename(temporary, path, error);
  if (error) {
    std::error_code ignored;
    std::filesystem::remove(temporary, ignored);
    throw Error(path.string() + ": cannot replace file (" + error.message() + ")");
  }
}

}  // namespace mrta
