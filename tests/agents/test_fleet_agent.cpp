// The any-K `fleet` agent (agents/fleet_agent.cpp): one set of weights for
// every K, robots told apart by their tokens or their circle code, waypoints
// permutation-equivariant, instances independent, bounded logits.
#include <gtest/gtest.h>

#include <numeric>
#include <set>

#include "agent_testing.hpp"
#include "agents/registry.hpp"
#include "env/error.hpp"
#include "env/generators.hpp"
#include "env/kmeans.hpp"
#include "env/single_linkage.hpp"
#include "test_support.hpp"

namespace mrta {

namespace {
std::unique_ptr<Agent> small_fleet(std::uint64_t seed) {
  auto agent = make_agent("fleet", {}, test::small_options("fleet"), seed);
  Pcg64 rng(seed + 50);
  for (const ParamRef& p : agent->parameters()) *p.value += test::random_matrix(p.value->rows(), p.value->cols(), rng, 0.1);
  return agent;
}
}  // namespace

TEST(FleetAgent, OneModelAllocatesToAnyNumberOfRobotsWithCheckedGradients) {
  const auto agent = small_fleet(1);
  Pcg64 rng(2);
  for (int k : {1, 2, 7, 12}) {
    const auto in = test::random_input(*agent, 2, 5, k, rng);
    const Batch& logits = agent->forward(in.obs, in.robots);
    EXPECT_EQ(logits.c, k);
    EXPECT_TRUE(logits.data.allFinite());
    Batch r(2, 5, k);
    r.data = test::random_matrix(10, k, rng);
    test::expect_agent_gradients(*agent, in, r, "K=" + std::to_string(k) + ": ");
  }
}

TEST(FleetAgent, InterchangeableRobotsAreToldApartByTheirCode) {
  const auto agent = make_agent("fleet", {}, {}, 3);
  Pcg64 rng(4);
  const Batch obs = test::random_observation(1, 12, agent->dims().features, rng);
  const Batch robots(1, 4, robot_feature_count());  // all zero: free or shared depots
  const RowMatrix logits = agent->forward(obs, robots).data;
  for (int a = 0; a < 4; ++a)
    for (int b = a + 1; b < 4; ++b) EXPECT_FALSE(logits.col(a).isApprox(logits.col(b))) << a << " vs " << b;
}

TEST(FleetAgent, DocksInTheTokensChangeTheAllocation) {
  const auto agent = make_agent("fleet", {}, {}, 5);
  Pcg64 rng(6);
  const auto in = test::random_input(*agent, 1, 10, 3, rng);
  const RowMatrix before = agent->forward(in.obs, in.robots).data;
  Batch moved = in.robots;
  moved.data(1, 1) += 0.5;  // robot 1's dock moves east
  EXPECT_FALSE(agent->forward(in.obs, moved).data.isApprox(before));
}

TEST(FleetAgent, PermutingWaypointsPermutesTheirLogitsAndInstancesDoNotMix) {
  const auto agent = make_agent("fleet", {}, {}, 7);
  Pcg64 rng(8);
  auto in = test::random_input(*agent, 2, 9, 4, rng);
  const RowMatrix base = agent->forward(in.obs, in.robots).data;
  std::vector<int> order(9);
  std::iota(order.begin(), order.end(), 0);
  std::reverse(order.begin(), order.end());
  Batch permuted = in.obs;
  for (int n = 0; n < 9; ++n) permuted.data.row(n) = in.obs.data.row(order[n]);
  const RowMatrix out = agent->forward(permuted, in.robots).data;
  for (int n = 0; n < 9; ++n) EXPECT_TRUE(out.row(n).isApprox(base.row(order[n]), 1e-12)) << n;
  // Instance 1 is untouched by instance 0's change.
  EXPECT_TRUE(out.bottomRows(9).isApprox(base.bottomRows(9), 1e-12));
}

TEST(FleetAgent, LogitsStayWithinTheClip) {
  const auto agent = make_agent("fleet", {}, {{"clip", "2"}}, 9);
  Pcg64 rng(10);
  for (const ParamRef& p : agent->parameters()) *p.value *= 8.0;  // push u far out
  const auto in = test::random_input(*agent, 2, 20, 5, rng);
  EXPECT_LE(agent->forward(in.obs, in.robots).data.cwiseAbs().maxCoeff(), 2.0);
}

// centre=1 (the default, checked above) and the raw keys of older models.
TEST(FleetAgent, RawKeysHaveCheckedGradientsToo) {
  auto options = test::small_options("fleet");
  options["centre"] = "0";
  auto agent = make_agent("fleet", {}, options, 11);
  Pcg64 rng(12);
  for (const ParamRef& p : agent->parameters()) *p.value += test::random_matrix(p.value->rows(), p.value->cols(), rng, 0.1);
  for (int k : {1, 4}) {
    const auto in = test::random_input(*agent, 2, 5, k, rng);
    Batch r(2, 5, k);
    r.data = test::random_matrix(10, k, rng);
    test::expect_agent_gradients(*agent, in, r, "centre=0 K=" + std::to_string(k) + ": ");
  }
}

// With centred keys a waypoint's K raw scores sum to 0, so no shift common to
// them can push them into the clip together (what froze an uncentred run at
// the uniform policy); with raw keys they do not.
TEST(FleetAgent, CentredKeysLeaveNoShiftCommonToAWaypointsLogits) {
  for (const char* centre : {"1", "0"}) {
    auto agent = make_agent("fleet", {}, {{"clip", "0"}, {"centre", centre}}, 13);
    for (const ParamRef& p : agent->parameters())
      if (p.name == "key.bias") p.value->setConstant(0.5);  // a shift the raw keys pass on
    Pcg64 rng(14);
    const auto in = test::random_input(*agent, 2, 8, 3, rng);
    const RowMatrix logits = agent->forward(in.obs, in.robots).data;
    const double largest_row_sum = logits.rowwise().sum().cwiseAbs().maxCoeff();
    if (std::string(centre) == "1")
      EXPECT_LT(largest_row_sum, 1e-12 * (1.0 + logits.cwiseAbs().maxCoeff()));
    else
      EXPECT_GT(largest_row_sum, 1e-3);
  }
}

// key_init=small: the same draws, the keys' weights a tenth, so with raw keys
// and no clip every score is a tenth of the Xavier agent's (the keys' bias
// starts at 0): a fresh uncentred agent's logits start near 0, where the clip's
// gradient is 1, not at clip·tanh(N(0, 1)), where they saturate together.
TEST(FleetAgent, SmallKeyInitScalesAFreshAgentsScoresByATenth) {
  AgentOptions options = {{"clip", "0"}, {"centre", "0"}};
  const auto xavier = make_agent("fleet", {}, options, 21);
  options["key_init"] = "small";
  const auto small = make_agent("fleet", {}, options, 21);
  Pcg64 rng(22);
  const auto in = test::random_input(*xavier, 2, 9, 4, rng);
  const RowMatrix wide = xavier->forward(in.obs, in.robots).data;
  const RowMatrix narrow = small->forward(in.obs, in.robots).data;
  ASSERT_GT(wide.cwiseAbs().maxCoeff(), 0.1);
  EXPECT_LT((narrow - 0.1 * wide).cwiseAbs().maxCoeff(), 1e-12 * wide.cwiseAbs().maxCoeff());
  // Only the keys differ.
  const auto before = xavier->parameters(), after = small->parameters();
  ASSERT_EQ(before.size(), after.size());
  for (std::size_t i = 0; i < before.size(); ++i) {
    const ParamRef& a = before[i];
    const ParamRef& b = after[i];
    if (a.name == "key.weight")
      EXPECT_LT((*b.value - 0.1 * *a.value).cwiseAbs().maxCoeff(), 1e-15) << a.name;
    else
      EXPECT_EQ(*a.value, *b.value) << a.name;
  }
}

TEST(FleetAgent, SeedsHaveCheckedGradientsForAnyK) {
  auto options = test::small_options("fleet");
  options["seeds"] = "kmeans";
  const auto agent = make_agent("fleet", {}, options, 11);
  Pcg64 rng(12);
  for (const ParamRef& p : agent->parameters()) *p.value += test::random_matrix(p.value->rows(), p.value->cols(), rng, 0.1);
  for (int k : {1, 3, 8}) {
    const auto in = test::random_input(*agent, 2, 6, k, rng);
    Batch r(2, 6, k);
    r.data = test::random_matrix(12, k, rng);
    test::expect_agent_gradients(*agent, in, r, "seeds=kmeans K=" + std::to_string(k) + ": ");
  }
  options["seeds"] = "single-link";
  const auto linked = make_agent("fleet", {}, options, 17);
  for (const ParamRef& p : linked->parameters()) *p.value += test::random_matrix(p.value->rows(), p.value->cols(), rng, 0.1);
  const auto in = test::random_input(*linked, 2, 7, 3, rng);
  Batch r(2, 7, 3);
  r.data = test::random_matrix(14, 3, rng);
  test::expect_agent_gradients(*linked, in, r, "seeds=single-link: ");
}

TEST(FleetAgent, KMeansSeedsGiveTheSameBitsOnAnyNumberOfThreads) {
  Pcg64 rng(15);
  const AgentOptions options{{"seeds", "kmeans"}};
  const auto in = test::random_input(*make_agent("fleet", {}, options), 5, 90, 4, rng);
  Batch r(5, 90, 4);
  r.data = test::random_matrix(450, 4, rng);
  test::expect_same_bits_on_any_thread_count(
      [&] {
        auto agent = make_agent("fleet", {}, options, 16);
        for (const ParamRef& p : agent->parameters())
          if (p.name == "seed_gate.weight") p.value->setConstant(0.05);  // the gate's path to the encoder carries gradient
        return agent;
      },
      in, r);
}

// A fresh seeded agent allocates greedily as its seeds' clustering does,
// robot k taking part k, on uniform points and on blobs.
TEST(FleetAgent, AFreshSeededAgentAllocatesAsItsSeeds) {
  for (const std::string method : {"kmeans", "single-link"})
    for (const Instance& instance : {uniform_instance(60, 14), clustered_instance(60, 14, {3, 0.02})}) {
      const auto agent = make_agent("fleet", {}, {{"seeds", method}}, 13);
      Batch obs(1, 60, agent->dims().features);
      waypoint_features(agent->waypoint_layout(), instance.waypoints, ProblemDef{}, Points(0, 2), obs.instance(0));
      const Batch robots(1, 5, robot_feature_count());
      const RowMatrix logits = agent->forward(obs, robots).data;
      const Eigen::MatrixXd xy = instance.waypoints;
      const std::vector<int> seeds = method == "kmeans" ? kmeans(xy, 5, 1) : single_linkage(xy, 5);
      int differ = 0;
      for (int n = 0; n < 60; ++n) {
        Eigen::Index choice;
        logits.row(n).maxCoeff(&choice);
        differ += choice != seeds[static_cast<std::size_t>(n)];
      }
      EXPECT_EQ(differ, 0) << method << " on " << instance.name;
    }
}

TEST(FleetAgent, BadOptionsAreErrorsNamingThem) {
  EXPECT_NE(test::error_of([] { make_agent("fleet", {}, {{"seeds", "dbscan"}}); }).find("expected none, kmeans or single-link"),
            std::string::npos);
  EXPECT_NE(test::error_of([] { make_agent("fleet", {}, {{"dim", "6"}, {"heads", "4"}}); }).find("divisible"),
            std::string::npos);
  EXPECT_NE(test::error_of([] { make_agent("fleet", {}, {{"harmonics", "0"}}); }).find("harmonics"), std::string::npos);
  EXPECT_NE(test::error_of([] { make_agent("fleet", {}, {{"clip", "-1"}}); }).find("clip"), std::string::npos);
  EXPECT_NE(test::error_of([] { make_agent("fleet", {}, {{"centre", "2"}}); }).find("centre"), std::string::npos);
  for (const char* seeds : {"none", "kmeans"}) {  // with seeds the keys start small anyway: still no silent typo
    const std::string error = test::error_of([&] { make_agent("fleet", {}, {{"key_init", "big"}, {"seeds", seeds}}); });
    EXPECT_NE(error.find("key_init='big': expected xavier or small"), std::string::npos) << seeds << ": " << error;
  }
}

}  // namespace mrta
