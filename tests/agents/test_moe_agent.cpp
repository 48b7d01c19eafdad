#include <gtest/gtest.h>

#include "agent_testing.hpp"
#include "agents/moe_agent.hpp"
#include "agents/registry.hpp"

namespace mrta {

namespace {

std::unique_ptr<MoeAgent> make_moe(const AgentOptions& options, int robots = 3, std::uint64_t seed = 1) {
  auto agent = make_agent("moe", {2, robots}, options, seed);
  return std::unique_ptr<MoeAgent>(dynamic_cast<MoeAgent*>(agent.release()));
}

}  // namespace

// Section V-A: three experts, each a 3-layer MLP (three weight layers) of width 128.
TEST(MoeAgent, DefaultIsThePapersThreeExpertsOfThreeLayerMlpsOf128) {
  const auto agent = make_moe({});
  EXPECT_EQ(agent->experts(), 3);
  std::vector<std::string> names;
  for (const ParamRef& p : agent->parameters()) names.push_back(p.name);
  EXPECT_EQ(names.size(), 2u + 3u * 6u);  // the gate, then 3 linear layers per expert
  const auto params = agent->parameters();
  EXPECT_EQ(params[0].name, "gate.weight");
  EXPECT_EQ(params[0].value->rows(), 2);
  EXPECT_EQ(params[0].value->cols(), 3);
  EXPECT_EQ(params[2].name, "expert0.layer0.weight");
  EXPECT_EQ(params[2].value->cols(), 128);
  EXPECT_EQ(params[4].name, "expert0.layer1.weight");
  EXPECT_EQ(params[4].value->rows(), 128);
  EXPECT_EQ(params[4].value->cols(), 128);
  EXPECT_EQ(params[6].name, "expert0.layer2.weight");
  EXPECT_EQ(params[6].value->rows(), 128);
  EXPECT_EQ(params[6].value->cols(), 3);
}

TEST(MoeAgent, LogitsAreTheGateWeightedSumOfTheExperts) {
  const auto agent = make_moe({{"experts", "4"}, {"hidden", "8"}, {"expert_layers", "2"}}, 5);
  Pcg64 rng(2);
  const RowMatrix logits = agent->forward(test::random_observation(3, 11, 2, rng)).data;
  RowMatrix mixed = RowMatrix::Zero(logits.rows(), logits.cols());
  for (int i = 0; i < agent->experts(); ++i) mixed += agent->gate().col(i).asDiagonal() * agent->expert_logits(i);
  EXPECT_TRUE(logits.isApprox(mixed, 1e-14));
  for (Eigen::Index row = 0; row < agent->gate().rows(); ++row) {
    EXPECT_NEAR(agent->gate().row(row).sum(), 1.0, 1e-14);
    EXPECT_GT(agent->gate().row(row).minCoeff(), 0.0);
  }
}

TEST(MoeAgent, GateDependsOnTheInput) {
  for (std::uint64_t seed = 1; seed <= 5; ++seed) {
    const auto agent = make_moe({{"hidden", "8"}}, 3, seed);
    Batch obs(1, 2, 2);
    obs.data << 0.1, 0.2, 0.9, 0.7;  // two different waypoints
    agent->forward(obs);
    EXPECT_GT((agent->gate().row(0) - agent->gate().row(1)).cwiseAbs().maxCoeff(), 1e-3) << "seed " << seed;
    const RowMatrix gate_here = agent->gate().row(0);
    obs.data.row(1) = obs.data.row(0);
    agent->forward(obs);
    EXPECT_EQ(agent->gate().row(1), gate_here) << "seed " << seed;  // same input, same weights
  }
}

TEST(MoeAgent, OneExpertIsThatExpertAlone) {
  const auto agent = make_moe({{"experts", "1"}, {"hidden", "8"}});
  Pcg64 rng(4);
  const RowMatrix logits = agent->forward(test::random_observation(2, 5, 2, rng)).data;
  EXPECT_TRUE((agent->gate().array() == 1.0).all());
  EXPECT_EQ(logits, agent->expert_logits(0));
}

TEST(MoeAgent, EachWaypointIsScoredOnItsOwn) {
  const auto agent = make_moe({{"hidden", "6"}, {"expert_layers", "2"}}, 4, 7);
  test::expect_scores_each_waypoint_alone(*agent, 8);
}

}  // namespace mrta
