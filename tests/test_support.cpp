#include "test_support.hpp"

#include <array>
#include <atomic>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <unistd.h>

namespace mrta::test {

std::filesystem::path data_dir() {
  if (const char* env = std::getenv("MRTA_DATA"); env && *env) return env;
  return MRTA_DEFAULT_DATA;
}

std::filesystem::path tsplib_file(const std::string& file) {
  auto path = data_dir() / "tsplib" / file;
  return std::filesystem::exists(path) ? path : std::filesystem::path{};
}

// An absolute path from CMake: __FILE__ is relative when ccache's base_dir rewrites the compile line.
std::filesystem::path source_file(const std::string& relative) { return std::filesystem::path(MRTA_SOURCE_DIR) / relative; }

std::filesystem::path scratch_dir(const std::string& tag) {
  auto dir = std::filesystem::temp_directory_path() / ("mrta-test-" + std::to_string(::getpid()) + "-" + tag);
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

std::string cli_path() { return std::string("'") + MRTA_CLI_PATH + "'"; }

CliResult run_cli(const std::string& args) { return run_shell(cli_path() + " " + args); }

CliResult run_shell(const std::string& command_line) {
  static std::atomic<int> counter = 0;
  const auto dir = scratch_dir("cli-" + std::to_string(counter++));
  const auto out = dir / "stdout", err = dir / "stderr";
  // In a subshell, so the redirections take a whole command list.
  const std::string command = "(" + command_line + ") >'" + out.string() + "' 2>'" + err.string() + "' </dev/null";
  const int status = std::system(command.c_str());
  CliResult result;
  result.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  auto slurp = [](const std::filesystem::path& p) {
    std::ifstream in(p);
    std::stringstream s;
    s << in.rdbuf();
    return s.str();
  };
  result.out = slurp(out);
  result.err = slurp(err);
  std::filesystem::remove_all(dir);
  return result;
}

}  // namespace mrta::test
