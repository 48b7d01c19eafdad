#include "env/atomic_file.hpp"

#include <signal.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <charconv>
#include <cstdio>
#include <limits>
#include <string_view>
#include <system_error>

#include "env/error.hpp"

namespace mrta {

void write_file_atomically(const std::filesystem::path& path, std::string_view content) {
  const std::filesystem::path dir = path.has_parent_path() ? path.parent_path() : ".";
  std::error_code ignored;
  if (!std::filesystem::is_directory(dir, ignored))
    throw Error(path.string() + (std::filesystem::exists(dir, ignored) ? ": " + dir.string() + " is not a folder"
                                                                       : ": folder " + dir.string() + " does not exist"));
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

void create_folder(const std::filesystem::path& dir) {
  std::error_code error;
  std::filesystem::create_directories(dir, error);
  if (error) throw Error(dir.string() + ": cannot create the folder (" + error.message() + ")");
}

namespace {
// The pid of a temporary's name "<name>.tmp.<pid>.<n>", or 0 for any other name.
long temporary_pid(std::string_view name) {
  const auto tmp = name.rfind(".tmp.");
  if (tmp == std::string_view::npos) return 0;
  std::string_view rest = name.substr(tmp + 5);
  const auto dot = rest.find('.');
  if (dot == std::string_view::npos || dot == 0 || dot + 1 == rest.size()) return 0;
  long pid = 0;
  unsigned long counter = 0;
  const std::string_view pid_text = rest.substr(0, dot), counter_text = rest.substr(dot + 1);
  const auto [pid_end, pid_error] = std::from_chars(pid_text.data(), pid_text.data() + pid_text.size(), pid);
  const auto [n_end, n_error] = std::from_chars(counter_text.data(), counter_text.data() + counter_text.size(), counter);
  if (pid_error != std::errc() || pid_end != pid_text.data() + pid_text.size() || n_error != std::errc() ||
      n_end != counter_text.data() + counter_text.size() || pid <= 0)
    return 0;
  return pid;
}

bool running(long pid) {
  if (pid > std::numeric_limits<pid_t>::max()) return false;  // no such process can exist
  return ::kill(static_cast<pid_t>(pid), 0) == 0 || errno == EPERM;
}
}  // namespace

void remove_stale_temporaries(const std::filesystem::path& dir) {
  std::error_code error;
  for (const auto& entry : std::filesystem::directory_iterator(dir, error)) {
    const long pid = temporary_pid(entry.path().filename().string());
    if (pid > 0 && pid != ::getpid() && !running(pid) && entry.is_regular_file(error))
      std::filesystem::remove(entry.path(), error);
  }
}

}  // namespace mrta
