// The layering of docs/architecture.md, checked on the sources' #include
// lines: cli → benchmarks → learners → agents | solvers | plots → env. A
// module includes only itself and the modules below it, so plots/ (which
// draws env's types and plain data) never makes env depend on anything above.
#include <gtest/gtest.h>

#include <fstream>
#include <map>
#include <set>

#include "test_support.hpp"

namespace mrta {

namespace {
namespace fs = std::filesystem;

// The one include that crosses a layer on purpose: the Router and the
// environment plan tours through the planner contract.
const std::set<std::string> allowed_exceptions = {"env/routing.hpp -> solvers/planner.hpp",
                                                  "env/task_allocation_env.hpp -> solvers/planner.hpp"};

// The path of an `#include "..."` line, or "" for any other line.
std::string quoted_include(const std::string& line) {
  const auto hash = line.find_first_not_of(" \t");
  if (hash == std::string::npos || line[hash] != '#') return "";
  const auto word = line.find_first_not_of(" \t", hash + 1);
  if (word == std::string::npos || line.compare(word, 7, "include") != 0) return "";
  const auto open = line.find('"', word + 7), close = line.find('"', open + 1);
  if (open == std::string::npos || close == std::string::npos) return "";
  return line.substr(open + 1, close - open - 1);
}

std::string module_of(const std::string& path) {
  if (path.starts_with("benchmarks/suite/")) return "benchmarks";
  return path.substr(0, path.find('/'));
}
}  // namespace

TEST(Layering, EveryModuleIncludesOnlyItselfAndTheModulesBelowIt) {
  const std::map<std::string, std::set<std::string>> may_include = {
      {"env", {"env"}},
      {"distributed", {"distributed", "env"}},
      {"plots", {"plots", "env"}},
      {"solvers", {"solvers", "env"}},
      {"agents", {"agents", "env"}},
      {"learners", {"learners", "agents", "solvers", "plots", "distributed", "env"}},
      {"benchmarks", {"benchmarks", "learners", "agents", "solvers", "plots", "distributed", "env"}},
  };
  const fs::path root = test::source_file("");
  int files = 0;
  for (const auto& [module, allowed] : may_include) {
    const fs::path folder = root / (module == "benchmarks" ? "benchmarks/suite" : module);
    ASSERT_TRUE(fs::is_directory(folder)) << folder;
    for (const auto& entry : fs::recursive_directory_iterator(folder)) {
      const auto ext = entry.path().extension();
      if (ext != ".cpp" && ext != ".hpp") continue;
      ++files;
      const std::string file = fs::relative(entry.path(), root).generic_string();
      std::ifstream in(entry.path());
      for (std::string line; std::getline(in, line);)
        if (const std::string target = quoted_include(line);
            !target.empty() && target.find('/') != std::string::npos &&
            fs::is_directory(root / target.substr(0, target.find('/')))) {
          EXPECT_TRUE(allowed.contains(module_of(target)) || allowed_exceptions.contains(file + " -> " + target))
              << file << " includes " << target << ", above " << module;
        }
    }
  }
  EXPECT_GT(files, 100);
}

}  // namespace mrta
