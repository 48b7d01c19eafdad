#include "fuzz_cli.hpp"

#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <sstream>
#include <system_error>

#include "cli/run.hpp"
#include "distributed/communicator.hpp"

namespace mrta::fuzz {
namespace {

std::string quoted_command(const std::vector<std::string>& args) {
  std::string line = "mrta";
  for (const std::string& a : args) line += " '" + a + "'";
  return line;
}

[[noreturn]] void finding(const std::string& what, const Run& run) {
  std::fprintf(stderr, "\nFUZZ FINDING: %s\n  command: %s\n  exit code: %d\n  stderr: %s\n", what.c_str(),
               run.command.c_str(), run.exit_code, run.err.c_str());
  std::abort();
}

// Warnings may come first; the error itself is the last line.
bool ends_in_error_line(const std::string& err) {
  if (err.empty() || err.back() != '\n') return false;
  const std::string body = err.substr(0, err.size() - 1);
  const std::size_t newline = body.rfind('\n');
  const std::string last = newline == std::string::npos ? body : body.substr(newline + 1);
  return last.rfind("mrta: error: ", 0) == 0;
}

// Swaps a stream's buffer for a string's while a command runs.
class Capture {
 public:
  explicit Capture(std::ostream& stream) : stream_(stream), saved_(stream.rdbuf(buffer_.rdbuf())) {}
  ~Capture() { stream_.rdbuf(saved_); }
  Capture(const Capture&) = delete;
  Capture& operator=(const Capture&) = delete;
  std::string text() const { return buffer_.str(); }

 private:
  std::ostream& stream_;
  std::ostringstream buffer_;
  std::streambuf* saved_;
};

}  // namespace

const std::filesystem::path& scratch() {
  static const std::filesystem::path folder = [] {
    auto path = std::filesystem::temp_directory_path() / ("mrta-fuzz-" + std::to_string(::getpid()));
    std::filesystem::remove_all(path);
    std::filesystem::create_directories(path);
    std::atexit([] {
      std::error_code ignored;
      std::filesystem::remove_all(scratch(), ignored);
    });
    return path;
  }();
  return folder;
}

std::filesystem::path input_file(const std::string& name, const std::uint8_t* data, std::size_t size) {
  const std::filesystem::path path = scratch() / name;
  std::ofstream file(path, std::ios::binary | std::ios::trunc);
  file.write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
  if (!file.flush()) {
    std::fprintf(stderr, "fuzz: cannot write %s\n", path.c_str());
    std::abort();
  }
  return path;
}

Run run_mrta(const std::vector<std::string>& args) {
  std::vector<const char*> argv{"mrta"};
  for (const std::string& a : args) argv.push_back(a.c_str());
  Run run;
  run.command = quoted_command(args);
  {
    Capture out(std::cout);
    Capture err(std::cerr);
    std::ostringstream errors;
    run.exit_code = cli::run(static_cast<int>(argv.size()), argv.data(), distributed::solo(), errors);
    run.out = out.text();
    run.err = err.text() + errors.str();
  }
  // MRTA_FUZZ_VERBOSE=1 shows what each input ran, to see a corpus reach its commands.
  static const bool verbose = std::getenv("MRTA_FUZZ_VERBOSE") != nullptr;
  if (verbose) std::fprintf(stderr, "%s -> %d %s\n", run.command.c_str(), run.exit_code, run.err.c_str());
  if (run.exit_code != 0 && run.exit_code != 2) finding("exit code other than 0 and 2", run);
  if (run.exit_code == 2 && !ends_in_error_line(run.err)) finding("a failure without its error line", run);
  return run;
}

void require_absent(const std::filesystem::path& path, const Run& run) {
  if (run.exit_code != 0 && std::filesystem::exists(path))
    finding("a failed command left " + path.string() + " behind", run);
}

std::size_t choose(const std::uint8_t* data, std::size_t size, std::size_t options, std::uint64_t salt) {
  // FNV-1a over the salt and the bytes.
  std::uint64_t h = 0xcbf29ce484222325ULL ^ salt;
  for (std::size_t i = 0; i < size; ++i) h = (h ^ data[i]) * 0x100000001b3ULL;
  return static_cast<std::size_t>(h % options);
}

}  // namespace mrta::fuzz
