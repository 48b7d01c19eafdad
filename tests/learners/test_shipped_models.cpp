// The pretrained models in models/: each loads, is the agent and K its name
// says, and allocates instances of its size without degenerating most of the time.
#include <gtest/gtest.h>

#include <regex>

#include "agents/checkpoint.hpp"
#include "env/generators.hpp"
#include "learners/agent_allocator.hpp"
#include "solvers/solve.hpp"

namespace mrta {

TEST(ShippedModels, EveryModelLoadsAndMatchesItsName) {
  const auto dir = default_models_dir();
  const std::regex pattern("(\\w+)-n(\\d+)-k(\\d+)");
  int seen = 0;
  for (const auto& entry : std::filesystem::directory_iterator(dir)) {
    if (entry.path().extension() != ".agent") continue;
    std::smatch match;
    const std::string stem = entry.path().stem().string();
    ASSERT_TRUE(std::regex_match(stem, match, pattern)) << stem << " is not named <agent>-n<N>-k<K>";
    AgentAllocator allocator(load_agent(entry.path()));
    EXPECT_EQ(allocator.agent().name(), match[1].str()) << stem;
    const int n = std::stoi(match[2].str()), k = std::stoi(match[3].str());
    EXPECT_EQ(allocator.agent().dims().robots, k) << stem;
    SolveDef def;
    def.problem.robots = k;
    int degenerate = 0;
    for (std::uint64_t seed = 0; seed < 8; ++seed) degenerate += solve(uniform_instance(n, seed), def, allocator).plan.degenerate;
    EXPECT_LT(degenerate, 4) << stem << ": degenerate on " << degenerate << " of 8 instances";
    ++seen;
  }
  EXPECT_GE(seen, 6) << "models/ should ship moe for N in {50, 100} x K in {3, 4, 5}";
}

}  // namespace mrta
