// The `mrta solve` command lines the instance and starts targets try: an input
// picks one allocator (or a tiny trained agent), planner, objective, K and depot mode
// from its hash, so one corpus reaches every planner after a clean parse.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace mrta::fuzz {

// Options to append to `mrta solve ...`: --robots, --allocator or --agent (with --force),
// --planner, --objective, maybe --depot 0, --open and --refine. Budgets are
// small (rounds, not seconds) so an input runs in milliseconds.
// `depot`: whether a shared depot may be chosen (not with --starts).
std::vector<std::string> solve_variant(const std::uint8_t* data, std::size_t size, bool depot);

}  // namespace mrta::fuzz
