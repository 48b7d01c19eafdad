#include "solve_variants.hpp"

#include "fuzz_cli.hpp"

namespace mrta::fuzz {

std::vector<std::string> solve_variant(const std::uint8_t* data, std::size_t size, bool depot) {
  // Salts keep the choices independent of each other.
  const auto pick = [&](std::size_t options, std::uint64_t salt) { return choose(data, size, options, salt); };
  std::vector<std::string> args{"--robots", std::to_string(1 + pick(4, 1))};
  static const char* const allocators[] = {"kmeans", "random", "spectral", "mincut", "search", "exact-mtsp"};
  static const char* const agents[] = {"minsum", "minmax-depot"};
  const std::size_t a = pick(8, 2);
  if (a < 6) {
    args.insert(args.end(), {"--allocator", allocators[a]});
    if (a == 4) args.insert(args.end(), {"--search-budget", "20"});
  } else {
    args.insert(args.end(), {"--agent", agents[a - 6], "--force"});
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
