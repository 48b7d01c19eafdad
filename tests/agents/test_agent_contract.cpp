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
    const Batch obs = test::random_observation(2, 4, 2, rng);
    Batch r(2, 4, 3);
    r.data = test::random_matrix(8, 3, rng);
    test::expect_agent_gradients(*agent, obs, r, "seed " + std::to_string(seed) + ": ");
  }
}

TEST_P(AgentContract, GradientsMatchFiniteDifferencesAcrossRowChunks) {
  // 3·100 = 300 rows: two of the fixed row chunks agents split their work into.
  const auto agent = make(3, 4);
  Pcg64 rng(104);
  for (const ParamRef& p : agent->parameters()) *p.value += test::random_matrix(p.value->rows(), p.value->cols(), rng, 0.1);
  const Batch obs = test::random_observation(3, 100, 2, rng);
  ASSERT_GT(obs.data.rows(), row_chunk);
  Batch r(3, 100, 3);
  r.data = test::random_matrix(300, 3, rng);
  test::expect_agent_gradients(*agent, obs, r, "", 1e-7);  // 300 rows summed
}

TEST_P(AgentContract, SameBitsWithoutAPoolAndOnAnyNumberOfThreads) {
  // Default sizes: several row chunks and several column blocks per layer.
  Pcg64 rng(7);
  const Batch obs = test::random_observation(5, 90, 2, rng);
  Batch r(5, 90, 4);
  r.data = test::random_matrix(450, 4, rng);
  auto run = [&](WorkerPool* pool) {
    auto agent = make_agent(GetParam(), {2, 4}, {}, 11);
    agent->set_workers(pool);
    std::vector<RowMatrix> out{agent->forward(obs).data};
    agent->backward(r);
    for (const ParamRef& p : agent->parameters()) out.push_back(*p.grad);
    return out;
  };
  const auto alone = run(nullptr);
  for (int threads : {1, 2, 3}) {
    WorkerPool pool(threads);
    const auto pooled = run(&pool);
    ASSERT_EQ(pooled.size(), alone.size());
    for (std::size_t i = 0; i < alone.size(); ++i)
      EXPECT_TRUE(pooled[i] == alone[i]) << threads << " threads, output " << i << " (0 = logits, then gradients)";
  }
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
        const Batch& logits = agent->forward(test::random_observation(m, n, 2, rng));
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
  const Batch obs = test::random_observation(3, 10, 2, rng);
  const RowMatrix a = make(4, 42)->forward(obs).data;
  EXPECT_EQ(make(4, 42)->forward(obs).data, a);
  EXPECT_NE(make(4, 43)->forward(obs).data, a);
}

TEST_P(AgentContract, BackwardAccumulatesAtTheCachedInputAndZeroGradClears) {
  const auto agent = make(3, 5);
  Pcg64 rng(9);
  Batch obs = test::random_observation(2, 6, 2, rng);
  Batch r(2, 6, 3);
  r.data = test::random_matrix(12, 3, rng);
  agent->zero_grad();
  agent->forward(obs);
  agent->backward(r);
  std::vector<RowMatrix> once;
  for (const ParamRef& p : agent->parameters()) once.push_back(*p.grad);

  obs.data.setConstant(0.5);  // forward kept its own copy: backward must not see this
  agent->backward(r);
  std::size_t i = 0;
  for (const ParamRef& p : agent->parameters()) EXPECT_TRUE(p.grad->isApprox(2 * once[i++])) << p.name;

  agent->zero_grad();
  for (const ParamRef& p : agent->parameters()) EXPECT_TRUE(p.grad->isZero(0.0)) << p.name;
}

TEST_P(AgentContract, ReusesItsBuffersForAFixedShape) {
  const auto agent = make(3, 2);
  Pcg64 rng(4);
  const Batch a = test::random_observation(4, 20, 2, rng), b = test::random_observation(4, 20, 2, rng);
  Batch r(4, 20, 3);
  r.data = test::random_matrix(80, 3, rng);
  const Batch& first = agent->forward(a);
  const double* storage = first.data.data();
  agent->backward(r);
  EXPECT_EQ(agent->forward(b).data.data(), storage);
  EXPECT_EQ(&agent->forward(a), &first);
}

TEST_P(AgentContract, ShapeMistakesAreErrors) {
  const auto agent = make(3, 1);
  Batch r(1, 4, 3);
  EXPECT_THROW(agent->backward(r), Error);  // no forward yet
  EXPECT_THROW(agent->forward(Batch(1, 4, 3)), Error);  // three features, agent takes two
  Batch inconsistent(1, 4, 2);
  inconsistent.n = 5;
  EXPECT_THROW(agent->forward(inconsistent), Error);
  agent->forward(Batch(1, 4, 2));
  EXPECT_THROW(agent->backward(Batch(1, 4, 2)), Error);
  EXPECT_THROW(agent->backward(Batch(1, 5, 3)), Error);
  EXPECT_NO_THROW(agent->backward(r));
}

TEST_P(AgentContract, SaveLoadRoundTripGivesIdenticalLogits) {
  const auto dir = test::scratch_dir("agent-contract-" + GetParam());
  const auto file = dir / "agent.ckpt";
  Pcg64 rng(8);
  const Batch obs = test::random_observation(3, 9, 2, rng);
  const auto saved = make(4, 21);
  saved->save(file);
  const RowMatrix expected = saved->forward(obs).data;

  const auto other = make(4, 22);
  ASSERT_NE(other->forward(obs).data, expected);
  other->load(file);
  EXPECT_EQ(other->forward(obs).data, expected);

  const auto loaded = load_agent(file);
  EXPECT_EQ(loaded->name(), GetParam());
  EXPECT_EQ(loaded->options(), saved->options());
  EXPECT_EQ(loaded->forward(obs).data, expected);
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
