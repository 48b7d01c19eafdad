// What every fuzz target shares: the input written as a file in a scratch
// folder, and in-process runs of `mrta` (cli/run.hpp) that turn a broken
// promise into a finding: any exit code but 0 and 2, an error that is not one
// line, or a file left behind by a command that failed. A finding aborts, so
// libFuzzer (or the replay main, tests/fuzz/replay_main.cpp) reports the input.
#pragma once

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

namespace mrta::fuzz {

// A folder under the system temp dir, made once per process and removed at exit.
const std::filesystem::path& scratch();

// Writes the input to scratch()/name and returns that path.
std::filesystem::path input_file(const std::string& name, const std::uint8_t* data, std::size_t size);

struct Run {
  std::string command;  // as a shell would quote it
  int exit_code = -1;
  std::string out;  // what the command printed on stdout
  std::string err;  // what it printed on stderr (the error line, warnings)
};

// Runs `mrta args...` in this process, capturing stdout and stderr. Aborts,
// printing the command and its stderr, unless the exit code is 0 or 2, and
// unless a failure (exit 2) ends in its one error line, "mrta: error: ...".
// With MRTA_FUZZ_VERBOSE set, prints each command and its outcome.
Run run_mrta(const std::vector<std::string>& args);

// Aborts unless `path` is absent: the failed `run` must not have written it.
void require_absent(const std::filesystem::path& path, const Run& run);

// A choice in [0, options) fixed by the whole input and `salt`: the same input
// always takes the same command-line variant, and a mutation may take another.
std::size_t choose(const std::uint8_t* data, std::size_t size, std::size_t options, std::uint64_t salt);

}  // namespace mrta::fuzz
