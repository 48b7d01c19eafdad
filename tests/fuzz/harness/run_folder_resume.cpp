#include "run_folder_resume.hpp"

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <map>

#include "fuzz_cli.hpp"

namespace mrta::fuzz {
namespace {

namespace fs = std::filesystem;

// Every file under `dir` (but the lock, which any writer touches first) and its bytes.
std::map<std::string, std::string> folder_contents(const fs::path& dir) {
  std::map<std::string, std::string> contents;
  for (const auto& entry : fs::recursive_directory_iterator(dir)) {
    if (!entry.is_regular_file() || entry.path().filename() == ".lock") continue;
    std::ifstream file(entry.path(), std::ios::binary);
    contents[fs::relative(entry.path(), dir).string()] = {std::istreambuf_iterator<char>(file),
                                                          std::istreambuf_iterator<char>()};
  }
  return contents;
}

// Two steps of a small linear agent, validated and checkpointed at each.
const fs::path& template_run() {
  static const fs::path dir = [] {
    const fs::path run = scratch() / "template-run";
    const Run made = run_mrta({"train", "--agent", "linear", "--waypoints", "8", "--robots", "2", "--steps", "2",
                               "--batch", "4", "--validate-every", "1", "--validation-size", "2",
                               "--checkpoint-every", "1", "--threads", "1", "--quiet", "--out", run.string()});
    if (made.exit_code != 0) {
      std::fprintf(stderr, "fuzz: the template run failed: %s\n", made.err.c_str());
      std::abort();
    }
    return run;
  }();
  return dir;
}

}  // namespace

void resume_with(const std::string& file, const std::uint8_t* data, std::size_t size) {
  const fs::path work = scratch() / "run";
  fs::remove_all(work);
  fs::copy(template_run(), work, fs::copy_options::recursive);
  {
    std::ofstream replaced(work / file, std::ios::binary | std::ios::trunc);
    replaced.write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
  }
  const auto before = folder_contents(work);
  const Run resumed = run_mrta({"train", "--resume", "--out", work.string(), "--steps", "3", "--threads", "1", "--quiet"});
  if (resumed.exit_code != 0 && folder_contents(work) != before) {
    std::fprintf(stderr, "\nFUZZ FINDING: a failed resume changed the run folder\n  command: %s\n  stderr: %s\n",
                 resumed.command.c_str(), resumed.err.c_str());
    std::abort();
  }
}

}  // namespace mrta::fuzz
