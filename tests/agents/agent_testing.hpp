// Helpers for the agent tests: random data, and the finite-difference gradient
// check every layer and agent must pass.
#pragma once

#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <limits>
#include <memory>
#include <string>
#include <vector>

#include "agents/agent.hpp"
#include "agents/options.hpp"
#include "env/batch.hpp"
#include "env/features.hpp"
#include "env/parallel.hpp"
#include "env/rng.hpp"

namespace mrta::test {

// Standard normal entries times `scale`.
inline RowMatrix random_matrix(Eigen::Index rows, Eigen::Index cols, Pcg64& rng, double scale = 1.0) {
  RowMatrix x(rows, cols);
  for (Eigen::Index i = 0; i < x.size(); ++i) x.data()[i] = scale * rng.normal();
  return x;
}

// Observations in the unit square, as agents see them.
inline Batch random_observation(int m, int n, int f, Pcg64& rng) {
  Batch obs(m, n, f);
  for (Eigen::Index i = 0; i < obs.data.size(); ++i) obs.data.data()[i] = rng.uniform();
  return obs;
}

// Robot tokens (M, K, G = robot_feature_count()) with uniform entries: a fixed-K
// agent reads only their K, an agent with robot tokens reads them all.
inline Batch random_robots(int m, int k, Pcg64& rng) {
  Batch robots(m, k, robot_feature_count());
  for (Eigen::Index i = 0; i < robots.data.size(); ++i) robots.data.data()[i] = rng.uniform();
  return robots;
}

// An observation and robot tokens for `agent`: its F features per waypoint, K robots.
struct AgentInput {
  Batch obs, robots;
};
inline AgentInput random_input(const Agent& agent, int m, int n, int k, Pcg64& rng) {
  return {random_observation(m, n, agent.dims().features, rng), random_robots(m, k, rng)};
}

inline double weighted_sum(const RowMatrix& y, const RowMatrix& r) { return y.cwiseProduct(r).sum(); }

// The logits and every parameter gradient of an agent from `make()` for
// (in, dlogits r) are the same bits without a pool as on 1, 2 and 3 threads.
inline void expect_same_bits_on_any_thread_count(const std::function<std::unique_ptr<Agent>()>& make,
                                                 const AgentInput& in, const Batch& r) {
  auto run = [&](WorkerPool* pool) {
    auto agent = make();
    agent->set_workers(pool);
    std::vector<RowMatrix> out{agent->forward(in.obs, in.robots).data};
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

// Central differences (h = 1e-6) of `loss` in every entry of `x`, against the
// claimed gradient `analytic`: |a − n| <= 1e-5·max(|a|, |n|) + atol per entry.
// `x` is perturbed in place and restored.
// `atol` may be raised for a loss summed over hundreds of rows, whose rounding
// (about 1e-16·|loss| / h) swamps the smallest gradient entries.
inline void expect_gradient(const std::string& what, RowMatrix& x, const RowMatrix& analytic,
                            const std::function<double()>& loss, double atol = 1e-8) {
  ASSERT_EQ(x.rows(), analytic.rows()) << what;
  ASSERT_EQ(x.cols(), analytic.cols()) << what;
  constexpr double h = 1e-6, rtol = 1e-5;
  int failures = 0;
  for (Eigen::Index i = 0; i < x.size() && failures < 5; ++i) {
    const double saved = x.data()[i];
    x.data()[i] = saved + h;
    const double up = loss();
    x.data()[i] = saved - h;
    const double down = loss();
    x.data()[i] = saved;
    const double numeric = (up - down) / (2 * h), a = analytic.data()[i];
    // The difference quotient cannot resolve less than the loss's own rounding,
    // about ε·|loss| / h: a true zero reads as up to that much.
    const double resolution = 10 * std::numeric_limits<double>::epsilon() * std::max(std::abs(up), std::abs(down)) / h;
    if (!(std::abs(a - numeric) <= rtol * std::max(std::abs(a), std::abs(numeric)) + std::max(atol, resolution))) {
      ++failures;
      ADD_FAILURE() << what << " entry " << i << ": analytic " << a << ", finite difference " << numeric;
    }
  }
}

// Every parameter gradient of `agent` for the loss Σ r ⊙ agent(obs, robots), against
// central differences.
inline void expect_agent_gradients(Agent& agent, const AgentInput& in, const Batch& r, const std::string& what,
                                   double atol = 1e-8) {
  auto loss = [&] { return weighted_sum(agent.forward(in.obs, in.robots).data, r.data); };
  agent.zero_grad();
  // A sum of many terms rounds by about ε·Σ|terms|, however small the sum: the floor of what a difference resolves.
  const double magnitude = agent.forward(in.obs, in.robots).data.cwiseProduct(r.data).cwiseAbs().sum();
  atol = std::max(atol, 10 * std::numeric_limits<double>::epsilon() * magnitude / 1e-6);
  agent.backward(r);
  for (const ParamRef& p : agent.parameters()) {
    const RowMatrix analytic = *p.grad;
    expect_gradient(what + p.name, *p.value, analytic, loss, atol);
  }
}

// Small options for each registered agent, so a gradient check of every
// parameter stays fast; an agent not listed here is tested with its defaults.
inline AgentOptions small_options(const std::string& agent) {
  if (agent == "mlp") return {{"hidden", "6"}, {"layers", "2"}};
  if (agent == "moe") return {{"experts", "3"}, {"hidden", "5"}, {"expert_layers", "3"}};
  if (agent == "attention") return {{"dim", "4"}, {"heads", "2"}, {"layers", "2"}, {"ff", "5"}};
  if (agent == "fleet")
    return {{"dim", "4"}, {"heads", "2"}, {"layers", "1"}, {"robot_layers", "2"}, {"ff", "5"}, {"harmonics", "2"}};
  return {};
}

// A per-waypoint agent: each row of a batched forward equals that waypoint run alone.
inline void expect_scores_each_waypoint_alone(Agent& agent, std::uint64_t seed) {
  Pcg64 rng(seed);
  const Batch obs = random_observation(2, 7, agent.dims().features, rng);
  const RowMatrix batched = agent.forward(obs).data;
  for (Eigen::Index row = 0; row < batched.rows(); ++row) {
    Batch alone(1, 1, agent.dims().features);
    alone.data = obs.data.row(row);
    EXPECT_TRUE(agent.forward(alone).data.isApprox(batched.row(row), 1e-13)) << "row " << row;
  }
}

}  // namespace mrta::test
