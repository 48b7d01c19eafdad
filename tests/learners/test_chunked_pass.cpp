#include "learners/chunked_pass.hpp"

#include <gtest/gtest.h>

#include "agents/registry.hpp"
#include "distributed/thread_team.hpp"
#include "env/parallel.hpp"
#include "env/rng.hpp"

namespace mrta {
namespace {

Batch random_batch(int m, int n, int c, std::uint64_t seed) {
  Batch b(m, n, c);
  Pcg64 rng(seed);
  for (Eigen::Index i = 0; i < b.data.size(); ++i) b.data.data()[i] = rng.uniform() - 0.5;
  return b;
}

std::vector<RowMatrix> gradients(Agent& agent) {
  std::vector<RowMatrix> out;
  for (const auto& p : agent.parameters()) out.push_back(*p.grad);
  return out;
}

// 7 instances in chunks of 3 (the last one short).
struct Fixture {
  std::unique_ptr<Agent> agent = make_agent("mlp", {2, 3}, {{"hidden", "16"}}, 5);
  Batch features = random_batch(7, 10, 2, 1), robots = Batch(7, 3, 0), dlogits = random_batch(7, 10, 3, 2);
};

TEST(ChunkedPass, TheChunksGradientIsTheWholeBatchsAndTheLogitsAreTheAgents) {
  Fixture f;
  const Batch whole_logits = f.agent->forward(f.features, f.robots);
  f.agent->zero_grad();
  f.agent->backward(f.dlogits);
  const auto whole = gradients(*f.agent);

  ChunkedPass pass(*f.agent, 3, distributed::solo());
  EXPECT_EQ(pass.chunks(7), 3);
  const Batch& logits = pass.forward(f.features, f.robots);
  EXPECT_TRUE(logits.data.isApprox(whole_logits.data, 1e-14));
  pass.backward(f.dlogits);
  const auto chunked = gradients(*f.agent);
  ASSERT_EQ(chunked.size(), whole.size());
  // The same sum in another order: equal to rounding, not bit for bit.
  for (std::size_t i = 0; i < whole.size(); ++i) EXPECT_TRUE(chunked[i].isApprox(whole[i], 1e-12)) << i;
}

TEST(ChunkedPass, ReplicasAndRerunForwardsGiveTheSameBits) {
  Fixture a, b;
  ChunkedPass replicated(*a.agent, 3, distributed::solo());
  ChunkedPass rerun(*b.agent, 3, distributed::solo(), nullptr, 0);  // no budget for replicas
  replicated.forward(a.features, a.robots);
  replicated.backward(a.dlogits);
  rerun.forward(b.features, b.robots);
  rerun.backward(b.dlogits);
  const auto ga = gradients(*a.agent), gb = gradients(*b.agent);
  for (std::size_t i = 0; i < ga.size(); ++i) EXPECT_EQ(ga[i], gb[i]) << i;
}

TEST(ChunkedPass, EveryRankEndsWithTheSameBitsAsOne) {
  Fixture one;
  ChunkedPass alone(*one.agent, 3, distributed::solo());
  alone.forward(one.features, one.robots);
  alone.backward(one.dlogits);
  const auto expected = gradients(*one.agent);
  for (int ranks = 2; ranks <= 3; ++ranks) {
    std::vector<std::vector<RowMatrix>> got(static_cast<std::size_t>(ranks));
    const auto outcomes = test::run_ranks(ranks, [&](distributed::Communicator& job) {
      Fixture f;
      ChunkedPass pass(*f.agent, 3, job);
      const distributed::Share mine = pass.owned_instances(7);
      const Batch& logits = pass.forward(f.features, f.robots);
      // Only this rank's instances are forwarded; the others' rows stay zero.
      for (int m = 0; m < 7; ++m)
        EXPECT_EQ(logits.instance(m).isZero(), m < mine.begin || m >= mine.end()) << "rank " << job.rank() << " instance " << m;
      pass.backward(f.dlogits);
      got[static_cast<std::size_t>(job.rank())] = gradients(*f.agent);
    });
    for (const auto& o : outcomes) EXPECT_EQ(o, "");
    for (const auto& g : got)
      for (std::size_t i = 0; i < g.size(); ++i) EXPECT_EQ(g[i], expected[i]) << ranks << " ranks, parameter " << i;
  }
}

// 3 chunks on 2 or 3 threads run side by side, a chunk per thread; on 4
// threads each chunk's layers spread over them. Both give the bits of no pool.
TEST(ChunkedPass, ChunksOnAnyNumberOfThreadsGiveTheBitsOfNone) {
  for (const std::string name : {"mlp", "fleet"}) {
    const AgentOptions options = name == "mlp" ? AgentOptions{{"hidden", "16"}} : AgentOptions{{"dim", "8"}, {"ff", "16"}};
    auto run = [&](WorkerPool* pool) {
      auto agent = make_agent(name, {2, 3}, options, 5);
      ChunkedPass pass(*agent, 3, distributed::solo(), pool);
      const AgentDims& dims = agent->dims();  // fleet reads its relative features: 8 per waypoint, 6 per robot
      const Batch features = random_batch(7, 10, dims.features, 1), robots = random_batch(7, 3, dims.robot_features, 3);
      const Batch logits = pass.forward(features, robots);
      pass.backward(random_batch(7, 10, 3, 2));
      return std::make_pair(logits.data, gradients(*agent));
    };
    const auto [expected_logits, expected] = run(nullptr);
    for (int threads = 2; threads <= 4; ++threads) {
      WorkerPool pool(threads);
      const auto [logits, got] = run(&pool);
      EXPECT_EQ(logits, expected_logits) << name << ", " << threads << " threads";
      for (std::size_t i = 0; i < got.size(); ++i) EXPECT_EQ(got[i], expected[i]) << name << ", " << threads << " threads, parameter " << i;
    }
  }
}

TEST(ChunkedPass, AChunkOfNoInstanceIsAnError) {
  Fixture f;
  EXPECT_THROW(ChunkedPass(*f.agent, 0, distributed::solo()), Error);
}

}  // namespace
}  // namespace mrta
