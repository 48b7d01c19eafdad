// The pretrained models in models/: each loads with its training record, a
// paper model is the agent and K its name says, and every model allocates the
// problems its record names without degenerating most of the time.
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

// Every model carries its training record; a model named <agent>-n<N>-k<K> is that agent at that K and N.
// Each solves instances of the smallest and largest K and N its record names, shared depot
// included where it was trained with one, without degenerating most of the time.
TEST(ShippedModels, EveryModelLoadsAndSolvesWhatItsRecordSays) {
  const auto dir = default_models_dir();
  int paper = 0, any_k = 0;
  for (const auto& entry : std::filesystem::directory_iterator(dir)) {
    if (entry.path().extension() != ".agent") continue;
    const std::string stem = entry.path().stem().string();
    AgentAllocator allocator(load_agent(entry.path()));
    const Agent& agent = allocator.agent();
    ASSERT_TRUE(agent.trained_for()) << stem << " has no training record";
    const TrainedFor& record = *agent.trained_for();
    if (const auto name = parse_model_name(stem)) {
      EXPECT_EQ(agent.name(), name->agent) << stem;
      EXPECT_EQ(agent.dims().robots, name->k) << stem;
      EXPECT_EQ(record.waypoints_min, name->n) << stem;
      ++paper;
    } else {
      EXPECT_TRUE(agent.any_robots()) << stem << " is neither <agent>-n<N>-k<K> nor an any-K model";
      ++any_k;
    }
    for (int k : {record.robots_min, record.robots_max})
      for (int n : {record.waypoints_min, record.waypoints_max}) {
        SolveDef def;
        def.problem.robots = k;
        def.problem.objective = record.objective;
        if (record.depot == DepotKind::shared) {
          def.problem.depot = DepotKind::shared;
          def.problem.depot_index = 0;
        }
        int degenerate = 0;
        for (std::uint64_t seed = 0; seed < 8; ++seed)
          degenerate += solve(uniform_instance(n, seed), def, allocator).plan.degenerate;
        EXPECT_LT(degenerate, 4) << stem << " K=" << k << " N=" << n << ": degenerate on " << degenerate << " of 8";
      }
  }
  EXPECT_GE(paper, 6) << "models/ should ship moe for N in {50, 100} x K in {3, 4, 5}";
  EXPECT_GE(any_k, 2) << "models/ should ship minmax-depot and minsum";
}

}  // namespace mrta
