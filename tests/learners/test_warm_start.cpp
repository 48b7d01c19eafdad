// warm_start (learners/warm_start.hpp): weights copied by name, a weight
// that gained inputs keeps its old rows with zeros below, new parameters keep
// their init, and a misfit is an error that changes nothing.
#include <gtest/gtest.h>

#include "agents/agent_testing.hpp"
#include "agents/registry.hpp"
#include "env/error.hpp"
#include "learners/warm_start.hpp"
#include "test_support.hpp"

namespace mrta {
namespace {

std::unique_ptr<Agent> fleet(const AgentOptions& extra, std::uint64_t seed) {
  AgentOptions options = test::small_options("fleet");
  for (const auto& [key, value] : extra) options[key] = value;
  return make_agent("fleet", {}, options, seed);
}

std::vector<RowMatrix> weights(Agent& agent) {
  std::vector<RowMatrix> out;
  for (const ParamRef& p : agent.parameters()) out.push_back(*p.value);
  return out;
}

TEST(WarmStart, TheSameAgentIsCopiedWhole) {
  const auto source = fleet({}, 1), agent = fleet({}, 2);
  const auto counts = warm_start(*agent, *source, "source");
  EXPECT_EQ(counts.copied, static_cast<int>(agent->parameters().size()));
  EXPECT_EQ(counts.grown + counts.fresh, 0);
  Pcg64 rng(3);
  const auto in = test::random_input(*agent, 2, 7, 4, rng);
  EXPECT_TRUE(agent->forward(in.obs, in.robots).data == source->forward(in.obs, in.robots).data);
}

TEST(WarmStart, NewInputsStartAtZeroAndNewParametersKeepTheirInit) {
  const auto source = fleet({}, 1), agent = fleet({{"seeds", "kmeans"}}, 2);
  const auto fresh_gate = [&] {
    for (const ParamRef& p : agent->parameters())
      if (p.name == "seed_gate.bias") return (*p.value)(0, 0);
    return 0.0;
  }();
  const auto counts = warm_start(*agent, *source, "source");
  EXPECT_EQ(counts.grown, 1);  // robot_embed.weight: five seed inputs more
  EXPECT_EQ(counts.fresh, 2);  // seed_gate.weight, seed_gate.bias
  EXPECT_EQ(counts.copied + counts.grown + counts.fresh, static_cast<int>(agent->parameters().size()));
  for (const ParamRef& p : agent->parameters()) {
    if (p.name == "robot_embed.weight") {
      EXPECT_TRUE(p.value->bottomRows(5).isZero(0.0));
    }
    if (p.name == "seed_gate.bias") {
      EXPECT_EQ((*p.value)(0, 0), fresh_gate);
      (*p.value)(0, 0) = -60.0;  // β = softplus(−60) ≈ 1e-26: the seeds have no say
    }
  }
  // With the seeds' inputs at zero and their prior shut, the warm agent is its source.
  Pcg64 rng(4);
  const auto in = test::random_input(*source, 2, 9, 3, rng);
  Batch robots = in.robots;
  EXPECT_TRUE(agent->forward(in.obs, robots).data.isApprox(source->forward(in.obs, in.robots).data, 1e-12));
}

TEST(WarmStart, MisfitsAreErrorsNamingTheParameterAndChangeNothing) {
  const auto deeper = fleet({{"layers", "2"}}, 1), plain = fleet({}, 2), wide = fleet({{"dim", "8"}}, 3);
  const auto before = weights(*plain);
  EXPECT_NE(test::error_of([&] { warm_start(*plain, *deeper, "deeper.agent"); })
                .find("deeper.agent: parameter layer1.attention"),
            std::string::npos);
  EXPECT_NE(test::error_of([&] { warm_start(*plain, *wide, "wide.agent"); })
                .find("parameter embed.weight is 8×8 there and 8×4 here"),
            std::string::npos);
  const auto mlp = make_agent("mlp", {2, 3}, test::small_options("mlp"), 4);
  EXPECT_NE(test::error_of([&] { warm_start(*plain, *mlp, "mlp.agent"); }).find("weights of agent 'mlp', not 'fleet'"),
            std::string::npos);
  EXPECT_TRUE(weights(*plain) == before);
}

// The options of a warm-started run: the source's, then what the user gave.
TEST(WarmStart, OptionsFollowTheSourceWhereTheUserGivesNone) {
  const auto source = fleet({{"dim", "6"}}, 1);
  EXPECT_EQ(warm_start_options("fleet", {}, *source), source->options());
  const AgentOptions given = {{"seeds", "kmeans"}, {"heads", "3"}};
  AgentOptions expected = source->options();
  expected["seeds"] = "kmeans";
  expected["heads"] = "3";
  EXPECT_EQ(warm_start_options("fleet", given, *source), expected);
  // Another agent's weights: nothing taken from them (warm_start names the misfit).
  EXPECT_EQ(warm_start_options("attention", given, *source), given);
}

}  // namespace
}  // namespace mrta
