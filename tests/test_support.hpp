// Shared helpers for the test suite: where the TSPLIB data is, and how to run the CLI.
#pragma once

#include <filesystem>
#include <functional>
#include <string>

#include "env/error.hpp"

namespace mrta::test {

// MRTA_DATA if set, else ../shared/data beside the source tree.
std::filesystem::path data_dir();
// data_dir()/tsplib/<file>, or an empty path when the file is absent.
std::filesystem::path tsplib_file(const std::string& file);
// A file of this source tree, e.g. source_file("docs/scenarios/warehouse.json").
std::filesystem::path source_file(const std::string& relative);
// A fresh empty directory under the system temp dir, unique to this process and `tag`.
std::filesystem::path scratch_dir(const std::string& tag);

struct CliResult {
  int exit_code = -1;
  std::string out;  // stdout
  std::string err;  // stderr
};
// Runs the built `mrta` binary with `args` (a shell-quoted string).
CliResult run_cli(const std::string& args);
// Runs a shell command line; cli_path() is the built `mrta`, quoted for the shell.
CliResult run_shell(const std::string& command);
std::string cli_path();

// The message of the mrta::Error that f throws, or "(no error)".
inline std::string error_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const Error& e) {
    return e.what();
  }
  return "(no error)";
}

}  // namespace mrta::test

// Skips the current test with a clear message when a TSPLIB file is absent.
#define MRTA_REQUIRE_TSPLIB(path_var, file)                                                   \
  const std::filesystem::path path_var = ::mrta::test::tsplib_file(file);                     \
  if (path_var.empty())                                                                        \
  GTEST_SKIP() << "TSPLIB file " << (file) << " not found under " << ::mrta::test::data_dir() \
               << "/tsplib (set MRTA_DATA to the folder holding tsplib/)"
