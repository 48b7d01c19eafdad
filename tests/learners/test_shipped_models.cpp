// The pretrained models in models/: each loads, is the agent and K its name
// says, and allocates instances of its size without degenerating most of the time.
#include <gtest/gtest.h>

#include <optional>

#include "agents/checkpoint.hpp"
#include "env/generators.hpp"
#include "learners/agent_allocator.hpp"
#include "solvers/solve.hpp"

namespace mrta {

namespace {
struct ModelName {
  std::string agent;
  int n = 0, k = 0;
};

// "<agent>-n<N>-k<K>", or nothing.
std::optional<ModelName> parse_model_name(const std::string& stem) {
  const auto k_at = stem.rfind("-k"), n_at = stem.rfind("-n", k_at);
  if (k_at == std::string::npos || n_at == std::string::npos || n_at == 0) return std::nullopt;
  const std::string n = stem.substr(n_at + 2, k_at - n_at - 2), k = stem.substr(k_at + 2);
  auto digits = [](const std::string& s) { return !s.empty() && s.find_first_not_of("0123456789") == std::string::npos; };
  if (!digits(n) || !digits(k)) return std::nullopt;
  return ModelName{stem.substr(0, n_at), std::stoi(n), std::stoi(k)};
}
}  // namespace

TEST(ShippedModels, EveryModelLoadsAndMatchesItsName) {
  const auto dir = default_models_dir();
  int seen = 0;
  for (const auto& entry : std::filesystem::directory_iterator(dir)) {
    if (entry.path().extension() != ".agent") continue;
    const std::string stem = entry.path().stem().string();
    const auto name = parse_model_name(stem);
    ASSERT_TRUE(name) << stem << " is not named <agent>-n<N>-k<K>";
    AgentAllocator allocator(load_agent(entry.path()));
    EXPECT_EQ(allocator.agent().name(), name->agent) << stem;
    const int n = name->n, k = name->k;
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
