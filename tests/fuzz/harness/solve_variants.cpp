#include "solve_variants.hpp"

#include <cstdio>
#include <cstdlib>

#include "fuzz_cli.hpp"

namespace mrta::fuzz {
namespace {

// A tiny fleet agent (any K), trained for two steps once per process: it reads
// the same features a shipped model does, and loads in microseconds, where a
// shipped model's 1.4 MB take a second under the sanitizers.
std::string tiny_agent() {
  static const std::string path = [] {
    const auto run = scratch() / "tiny-agent";
    const Run made = run_mrta({"train", "--agent", "fleet", "--agent-option", "dim=4", "--agent-option", "heads=2",
                               "--agent-option", "ff=4", "--agent-option", "layers=1", "--agent-option",
                               "robot_layers=1", "--waypoints", "8", "--robots", "2:4", "--objective", "max",
                               "--depot", "first", "--steps", "2", "--batch", "2", "--validation-size", "1",
                               "--threads", "1", "--quiet", "--out", run.string()});
    if (made.exit_code != 0) {
      std::fprintf(stderr, "fuzz: training the tiny agent failed: %s\n", made.err.c_str());
      std::abort();
    }
    return (run / "checkpoints" / "best.agent").string();
  }();
  return path;
}

}  // namespace

std::vector<std::string> solve_variant(const std::uint8_t* data, std::size_t size, bool depot) {
  // Salts keep the choices independent of each other.
  const auto pick = [&](std::size_t options, std::uint64_t salt) { return choose(data, size, options, salt); };
  std::vector<std::string> args{"--robots", std::to_string(1 + pick(4, 1))};
  static const char* const allocators[] = {"kmeans", "random", "spectral", "mincut", "search", "exact-mtsp",
                                           "single-link"};
  const std::size_t a = pick(8, 2);
  if (a < 7) {
    args.insert(args.end(), {"--allocator", allocators[a]});
    if (a == 4) args.insert(args.end(), {"--search-budget", "20"});
  } else {
    args.insert(args.end(), {"--agent", tiny_agent(), "--force"});
    if (pick(2, 8) == 0) args.insert(args.end(), {"--samples", "2", "--augment", "8"});
  }
  static const char* const planners[] = {"two-opt", "nearest", "ils", "exact"};
  args.insert(args.end(), {"--planner", planners[pick(4, 3)], "--ils-iterations", "20"});
  args.insert(args.end(), {"--objective", pick(2, 4) == 0 ? "sum" : "max"});
  if (depot && pick(3, 5) == 0) args.insert(args.end(), {"--depot", "0"});
  if (pick(3, 6) == 0) args.push_back("--open");
  if (pick(3, 7) == 0) args.insert(args.end(), {"--refine", "20"});
  return args;
}

}  // namespace mrta::fuzz
