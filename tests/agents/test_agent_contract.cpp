// The agent contract (agents/agent.hpp), checked on every registered agent: a
// new agent is tested here as soon as agents/registry.cpp lists it.
#include <gtest/gtest.h>

#include <cctype>
#include <set>

#include "agent_testing.hpp"
#include "agents/checkpoint.hpp"
#include "agents/registry.hpp"
#include "agents/row_tasks.hpp"
#include "env/error.hpp"
#include "test_support.hpp"

namespace mrta {

namespace {

class AgentContract : public ::testing::TestWithParam<std::string> {
 protected:
  std::unique_ptr<Agent> make(int robots, std::uint64_t seed) const {
    return make_agent(GetParam(), {2, robots}, test::small_options(GetParam()), seed);
  }
};

}  // namespace

TEST_P(AgentContract, GradientsOfEveryParameterMatchFiniteDifferences) {
  for (std::uint64_t seed = 1; seed <= 3; ++seed) {
    const auto agent = make(3, seed);
    Pcg64 rng(100 + seed);
    // Off the initialisation: zero biases put a waypoint whose units are all
    // dead exactly on the next ReLU's kink, where central differences halve the slope.
    for (const ParamRef& p : agent->parameters()) *p.value += test::random_matrix(p.value->rows(), p.value->cols(), rng, 0.1);
    const auto in = test::random_input(*agent, 2, 4, 3, rng);
    Batch r(2, 4, 3);
    r.data = test::random_matrix(8, 3, rng);
    test::expect_agent_gradients(*agent, in, r, "seed " + std::to_string(seed) + ": ");
  }
}

TEST_P(AgentContract, GradientsMatchFiniteDifferencesAcrossRowChunks) {
  // 3·100 = 300 rows: two of the fixed row chunks agents split their work into.
  const auto agent = make(3, 4);
  Pcg64 rng(104);
  for (const ParamRef& p : agent->parameters()) *p.value += test::random_matrix(p.value->rows(), p.value->cols(), rng, 0.1);
  const auto in = test::random_input(*agent, 3, 100, 3, rng);
  ASSERT_GT(in.obs.data.rows(), row_chunk);
  Batch r(3, 100, 3);
  r.data = test::random_matrix(300, 3, rng);
  test::expect_agent_gradients(*agent, in, r, "", 1e-7);  // 300 rows summed
}

TEST_P(AgentContract, SameBitsWithoutAPoolAndOnAnyNumberOfThreads) {
  // Default sizes: several row chunks and several column blocks per layer.
  Pcg64 rng(7);
  const auto in = test::random_input(*make_agent(GetParam(), {2, 4}), 5, 90, 4, rng);
  Batch r(5, 90, 4);
  r.data = test::random_matrix(450, 4, rng);
  test::expect_same_bits_on_any_thread_count([&] { return make_agent(GetParam(), {2, 4}, {}, 11); }, in, r);
}

TEST_P(AgentContract, ParametersHaveUniqueNamesAndGradientsOfTheirShape) {
  const auto agent = make(3, 1);
  std::set<std::string> names;
  std::size_t scalars = 0;
  for (const ParamRef& p : agent->parameters()) {
    EXPECT_TRUE(names.insert(p.name).second) << "duplicate " << p.name;
    EXPECT_EQ(p.grad->rows(), p.value->rows()) << p.name;
    EXPECT_EQ(p.grad->cols(), p.value->cols()) << p.name;
    EXPECT_TRUE(p.value->allFinite()) << p.name;
    scalars += static_cast<std::size_t>(p.value->size());
  }
  EXPECT_GT(scalars, 0u);
  EXPECT_EQ(agent->parameter_count(), scalars);
}

TEST_P(AgentContract, LogitsHaveShapeMNKForAnyBatch) {
  for (int robots : {1, 3, 5}) {
    const auto agent = make(robots, 7);
    Pcg64 rng(robots);
    for (int m : {1, 2, 5})
      for (int n : {1, 7, 50}) {
        const auto in = test::random_input(*agent, m, n, robots, rng);
        const Batch& logits = agent->forward(in.obs, in.robots);
        EXPECT_EQ(logits.m, m);
        EXPECT_EQ(logits.n, n);
        EXPECT_EQ(logits.c, robots);
        EXPECT_EQ(logits.data.rows(), m * n);
        EXPECT_EQ(logits.data.cols(), robots);
        EXPECT_TRUE(logits.data.allFinite());
      }
  }
}

TEST_P(AgentContract, SameSeedSameAgentOtherSeedOtherAgent) {
  Pcg64 rng(3);
  const auto in = test::random_input(*make(4, 42), 3, 10, 4, rng);
  const RowMatrix a = make(4, 42)->forward(in.obs, in.robots).data;
  EXPECT_EQ(make(4, 42)->forward(in.obs, in.robots).data, a);
  EXPECT_NE(make(4, 43)->forward(in.obs, in.robots).data, a);
}

TEST_P(AgentContract, BackwardAccumulatesAtTheCachedInputAndZeroGradClears) {
  const auto agent = make(3, 5);
  Pcg64 rng(9);
  auto in = test::random_input(*agent, 2, 6, 3, rng);
  Batch r(2, 6, 3);
  r.data = test::random_matrix(12, 3, rng);
  agent->zero_grad();
  agent->forward(in.obs, in.robots);
  agent->backward(r);
  std::vector<RowMatrix> once;
  for (const ParamRef& p : agent->parameters()) once.push_back(*p.grad);

  in.obs.data.setConstant(0.5);  // forward kept its own copies: backward must not see these
  in.robots.data.setConstant(0.5);
  agent->backward(r);
  std::size_t i = 0;
  for (const ParamRef& p : agent->parameters()) EXPECT_TRUE(p.grad->isApprox(2 * once[i++])) << p.name;

  agent->zero_grad();
  for (const ParamRef& p : agent->parameters()) EXPECT_TRUE(p.grad->isZero(0.0)) << p.name;
}

TEST_P(AgentContract, ReusesItsBuffersForAFixedShape) {
  const auto agent = make(3, 2);
  Pcg64 rng(4);
  const auto a = test::random_input(*agent, 4, 20, 3, rng), b = test::random_input(*agent, 4, 20, 3, rng);
  Batch r(4, 20, 3);
  r.data = test::random_matrix(80, 3, rng);
  const Batch& first = agent->forward(a.obs, a.robots);
  const double* storage = first.data.data();
  agent->backward(r);
  EXPECT_EQ(agent->forward(b.obs, b.robots).data.data(), storage);
  EXPECT_EQ(&agent->forward(a.obs, a.robots), &first);
}

TEST_P(AgentContract, ShapeMistakesAreErrors) {
  const auto agent = make(3, 1);
  const int f = agent->dims().features;
  Pcg64 rng(2);
  const Batch robots = test::random_robots(1, 3, rng);
  Batch r(1, 4, 3);
  EXPECT_THROW(agent->backward(r), Error);  // no forward yet
  EXPECT_THROW(agent->forward(Batch(1, 4, f + 1), robots), Error);  // one feature too many
  Batch inconsistent(1, 4, f);
  inconsistent.n = 5;
  EXPECT_THROW(agent->forward(inconsistent, robots), Error);
  EXPECT_THROW(agent->forward(Batch(2, 4, f), robots), Error);  // tokens for one instance, observations for two
  agent->forward(Batch(1, 4, f), robots);
  EXPECT_THROW(agent->backward(Batch(1, 4, 2)), Error);
  EXPECT_THROW(agent->backward(Batch(1, 5, 3)), Error);
  EXPECT_NO_THROW(agent->backward(r));
  if (agent->any_robots()) {
    EXPECT_THROW(agent->forward(Batch(1, 4, f)), Error);  // no tokens: how many robots?
    EXPECT_THROW(agent->forward(Batch(1, 4, f), Batch(1, 3, 2)), Error);  // tokens of the wrong width
  } else {
    EXPECT_THROW(agent->forward(Batch(1, 4, f), test::random_robots(1, 4, rng)), Error);  // four robots, built for three
  }
}

TEST_P(AgentContract, SaveLoadRoundTripGivesIdenticalLogits) {
  const auto dir = test::scratch_dir("agent-contract-" + GetParam());
  const auto file = dir / "agent.ckpt";
  Pcg64 rng(8);
  const auto saved = make(4, 21);
  const auto in = test::random_input(*saved, 3, 9, 4, rng);
  TrainedFor record;
  record.robots_min = record.robots_max = 4;
  saved->set_trained_for(record);
  saved->save(file);
  const RowMatrix expected = saved->forward(in.obs, in.robots).data;

  const auto other = make(4, 22);
  ASSERT_NE(other->forward(in.obs, in.robots).data, expected);
  other->load(file);
  EXPECT_EQ(other->forward(in.obs, in.robots).data, expected);
  EXPECT_FALSE(other->trained_for());  // load() replaces weights, not the record

  const auto loaded = load_agent(file);
  EXPECT_EQ(loaded->name(), GetParam());
  EXPECT_EQ(loaded->options(), saved->options());
  EXPECT_EQ(loaded->dims().robots, saved->dims().robots);
  ASSERT_TRUE(loaded->trained_for());
  EXPECT_EQ(*loaded->trained_for(), record);
  EXPECT_EQ(loaded->forward(in.obs, in.robots).data, expected);
  std::filesystem::remove_all(dir);
}

INSTANTIATE_TEST_SUITE_P(Registered, AgentContract, ::testing::ValuesIn(agent_names()),
                         [](const auto& info) {  // test names allow only letters, digits and '_'
                           std::string name = info.param;
                           for (char& c : name)
                             if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
                           return name;
                         });

}  // namespace mrta
