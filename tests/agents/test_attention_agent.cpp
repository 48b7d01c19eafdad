// The `attention` agent (agents/attention_agent.cpp) and its self-attention
// layer (agents/self_attention.hpp): gradients, that a waypoint sees its own
// instance and only it, permutation equivariance, determinism, options.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <filesystem>
#include <functional>
#include <numeric>
#include <vector>

#include "agent_testing.hpp"
#include "agents/checkpoint.hpp"
#include "agents/log_softmax.hpp"
#include "agents/registry.hpp"
#include "agents/multi_head_attention.hpp"
#include "env/error.hpp"
#include "test_support.hpp"

namespace mrta {

namespace {

AgentOptions small(const std::string& norm, int dim = 4, int heads = 2, int layers = 2, int ff = 5) {
  return {{"dim", std::to_string(dim)}, {"heads", std::to_string(heads)}, {"layers", std::to_string(layers)},
          {"ff", std::to_string(ff)}, {"norm", norm}};
}

// Moves every parameter off its initialisation (zero biases, unit gains), so
// every term of the gradient is exercised and no ReLU sits on its kink.
void perturb(Agent& agent, Pcg64& rng) {
  for (const ParamRef& p : agent.parameters())
    *p.value += test::random_matrix(p.value->rows(), p.value->cols(), rng, 0.1);
}

void check_every_parameter(Agent& agent, const std::string& what, const std::function<double()>& loss) {
  for (const ParamRef& p : agent.parameters()) {
    const RowMatrix analytic = *p.grad;
    test::expect_gradient(what + ": " + p.name, *p.value, analytic, loss);
  }
}

}  // namespace

TEST(AttentionAgent, DefaultsAndParameterLayout) {
  EXPECT_EQ(make_agent("attention", {2, 3})->options(),
            (AgentOptions{{"dim", "64"}, {"features", "xy"}, {"heads", "4"}, {"layers", "2"}, {"ff", "128"}, {"norm", "pre"}}));
  // The layout without the layer norms' gains and biases.
  const auto agent = make_agent("attention", {2, 3}, {{"norm", "none"}});
  std::vector<std::string> names;
  for (const ParamRef& p : agent->parameters()) names.push_back(p.name);
  const std::vector<std::string> layer_params = {
      "attention.query.weight", "attention.query.bias", "attention.key.weight",    "attention.key.bias",
      "attention.value.weight", "attention.value.bias", "attention.output.weight", "attention.output.bias",
      "ff0.weight",             "ff0.bias",             "ff1.weight",              "ff1.bias"};
  std::vector<std::string> expected = {"embed.weight", "embed.bias"};
  for (const char* layer : {"layer0.", "layer1."})
    for (const auto& name : layer_params) expected.push_back(layer + name);
  expected.insert(expected.end(), {"head.weight", "head.bias"});
  EXPECT_EQ(names, expected);
  const auto params = agent->parameters();
  EXPECT_EQ(params[0].value->rows(), 2);
  EXPECT_EQ(params[0].value->cols(), 64);
  EXPECT_EQ(params[2].value->rows(), 64);   // query: d×d
  EXPECT_EQ(params[2].value->cols(), 64);
  EXPECT_EQ(params[10].value->cols(), 128);  // ff0: d×ff
  EXPECT_EQ(params[12].value->rows(), 128);  // ff1: ff×d
  EXPECT_EQ(params.back().value->cols(), 3);
  // embed 2·64+64, per layer 4·(64·64+64) + 64·128+128 + 128·64+64, head 64·3+3
  EXPECT_EQ(agent->parameter_count(), 192u + 2u * (16640u + 8320u + 8256u) + 195u);

  names.clear();
  const auto normed = make_agent("attention", {2, 3}, {{"norm", "pre"}, {"layers", "1"}});
  for (const ParamRef& p : normed->parameters()) names.push_back(p.name);
  EXPECT_EQ(names[2], "layer0.norm0.gain");
  EXPECT_EQ(names[3], "layer0.norm0.bias");
  EXPECT_EQ(names[12], "layer0.norm1.gain");
  EXPECT_EQ(names[names.size() - 4], "norm.gain");
  EXPECT_EQ(names.back(), "head.bias");
}

TEST(AttentionAgent, GradientsOfEveryParameterMatchFiniteDifferences) {
  struct Case {
    AgentOptions options;
    int m, n;
  };
  const std::vector<Case> cases = {
      {small("none"), 1, 1}, {small("none"), 3, 1}, {small("none"), 2, 5}, {small("none", 6, 3, 1, 4), 3, 4},
      {small("pre"), 1, 1},  {small("pre"), 3, 1},  {small("pre"), 2, 5},  {small("pre", 3, 1, 3, 2), 2, 3},
  };
  for (const Case& c : cases)
    for (std::uint64_t seed = 1; seed <= 2; ++seed) {
      const auto agent = make_agent("attention", {2, 3}, c.options, seed);
      Pcg64 rng(50 + seed);
      perturb(*agent, rng);
      const Batch obs = test::random_observation(c.m, c.n, 2, rng);
      Batch r(c.m, c.n, 3);
      r.data = test::random_matrix(c.m * c.n, 3, rng);
      auto loss = [&] { return test::weighted_sum(agent->forward(obs).data, r.data); };
      agent->zero_grad();
      agent->forward(obs);
      agent->backward(r);
      check_every_parameter(*agent,
                            "norm=" + c.options.at("norm") + " dim=" + c.options.at("dim") + " M=" +
                                std::to_string(c.m) + " N=" + std::to_string(c.n) + " seed " + std::to_string(seed),
                            loss);
    }
}

// The path a learner takes: a policy-gradient loss Σ a·log softmax(logits)[label]
// gives dL/dlogits through LogSoftmax, and backward carries it to every parameter.
TEST(AttentionAgent, GradientOfAPolicyLossThroughTheLogitsMatchesFiniteDifferences) {
  for (const char* norm : {"none", "pre"}) {
    const int m = 3, n = 4, k = 3;
    const auto agent = make_agent("attention", {2, k}, small(norm), 7);
    Pcg64 rng(11);
    perturb(*agent, rng);
    const Batch obs = test::random_observation(m, n, 2, rng);
    std::vector<int> label(m * n);
    for (int& l : label) l = static_cast<int>(rng.below(k));
    const RowMatrix advantage = test::random_matrix(m * n, 1, rng);
    RowMatrix logp;
    auto loss = [&] {
      LogSoftmax::forward(agent->forward(obs).data, logp);
      double sum = 0;
      for (int i = 0; i < m * n; ++i) sum += advantage(i, 0) * logp(i, label[static_cast<std::size_t>(i)]);
      return sum;
    };
    agent->zero_grad();
    const Batch& logits = agent->forward(obs);
    LogSoftmax::forward(logits.data, logp);
    Batch dlogits(m, n, k);
    RowMatrix dlogp = RowMatrix::Zero(m * n, k);
    for (int i = 0; i < m * n; ++i) dlogp(i, label[static_cast<std::size_t>(i)]) = advantage(i, 0);
    LogSoftmax::backward(logp, dlogp, dlogits.data);
    agent->backward(dlogits);
    check_every_parameter(*agent, std::string("norm=") + norm, loss);
  }
}

TEST(SelfAttention, InputAndParameterGradientsMatchFiniteDifferences) {
  for (const auto& shape : std::vector<std::array<int, 4>>{{4, 2, 2, 3}, {6, 3, 1, 5}, {3, 1, 3, 1}}) {
    // Named, not structured bindings: clang 14 cannot capture those in a lambda.
    const int dim = shape[0], heads = shape[1], m = shape[2], n = shape[3];
    Pcg64 rng(static_cast<std::uint64_t>(dim * 100 + n));
    MultiHeadAttention attention(dim, heads, rng);
    const auto params = attention.parameters("attention");
    for (const ParamRef& p : params) *p.value += test::random_matrix(p.value->rows(), p.value->cols(), rng, 0.1);
    RowMatrix x = test::random_matrix(m * n, dim, rng);
    const RowMatrix r = test::random_matrix(m * n, dim, rng);
    RowMatrix y;
    auto loss = [&] {
      attention.forward(x, n, y);
      return test::weighted_sum(y, r);
    };
    attention.forward(x, n, y);
    const RowMatrix offset = test::random_matrix(m * n, dim, rng);
    RowMatrix dx = offset;  // backward adds to dx
    attention.backward(x, r, dx);
    const std::string what = "dim " + std::to_string(dim) + " heads " + std::to_string(heads);
    test::expect_gradient(what + ": input", x, dx - offset, loss);
    for (const ParamRef& p : params) {
      const RowMatrix analytic = *p.grad;
      test::expect_gradient(what + ": " + p.name, *p.value, analytic, loss);
    }
    // dx may be dy: the residual form dx = dy + dL/dx.
    RowMatrix in_place = r;
    attention.forward(x, n, y);
    attention.backward(x, in_place, in_place);
    EXPECT_TRUE(in_place.isApprox(r + (dx - offset), 1e-13)) << what;
  }
}

TEST(SelfAttention, WeightsAreAProbabilityRowPerTokenHeadAndInstance) {
  Pcg64 rng(3);
  MultiHeadAttention attention(8, 4, rng);
  const RowMatrix x = test::random_matrix(3 * 5, 8, rng);
  RowMatrix y;
  attention.forward(x, 5, y);
  const RowMatrix& p = attention.weights();
  ASSERT_EQ(p.rows(), 3 * 4 * 5);
  ASSERT_EQ(p.cols(), 5);
  EXPECT_GT(p.minCoeff(), 0.0);
  for (Eigen::Index row = 0; row < p.rows(); ++row) EXPECT_NEAR(p.row(row).sum(), 1.0, 1e-14);
  attention.forward(x.topRows(0), 5, y);  // no rows: nothing to do
  EXPECT_EQ(y.rows(), 0);
}

TEST(AttentionAgent, AWaypointSeesTheOtherWaypointsOfItsInstanceAndNoOthers) {
  for (const char* norm : {"none", "pre"})
    for (std::uint64_t seed = 1; seed <= 3; ++seed) {
      const auto agent = make_agent("attention", {2, 3}, {{"norm", norm}}, seed);
      Pcg64 rng(seed);
      const int m = 3, n = 6;
      Batch obs = test::random_observation(m, n, 2, rng);
      const RowMatrix before = agent->forward(obs).data;
      // Another waypoint of instance 1 moves: waypoint 0 of instance 1 scores differently.
      obs.data.row(1 * n + 4) << 0.95, 0.05;
      const RowMatrix moved = agent->forward(obs).data;
      const std::string what = std::string("norm=") + norm + " seed " + std::to_string(seed);
      EXPECT_GT((moved.row(1 * n) - before.row(1 * n)).cwiseAbs().maxCoeff(), 1e-6) << what;
      // Instances 0 and 2 do not see it, to the bit.
      EXPECT_EQ(RowMatrix(moved.topRows(n)), RowMatrix(before.topRows(n))) << what;
      EXPECT_EQ(RowMatrix(moved.bottomRows(n)), RowMatrix(before.bottomRows(n))) << what;
    }
}

TEST(AttentionAgent, ABatchIsEachInstanceOnItsOwn) {
  const auto agent = make_agent("attention", {2, 4}, small("pre", 8, 2, 2, 6), 5);
  Pcg64 rng(6);
  const Batch obs = test::random_observation(4, 7, 2, rng);
  const RowMatrix batched = agent->forward(obs).data;
  for (int i = 0; i < obs.m; ++i) {
    Batch alone(1, obs.n, 2);
    alone.data = obs.instance(i);
    EXPECT_TRUE(agent->forward(alone).data.isApprox(batched.middleRows(i * obs.n, obs.n), 1e-13)) << "instance " << i;
  }
}

TEST(AttentionAgent, PermutingAnInstancesWaypointsPermutesItsLogits) {
  for (const char* norm : {"none", "pre"}) {
    const auto agent = make_agent("attention", {2, 3}, {{"norm", norm}}, 9);
    Pcg64 rng(10);
    const int m = 3, n = 9;
    const Batch obs = test::random_observation(m, n, 2, rng);
    const RowMatrix logits = agent->forward(obs).data;
    Batch permuted(m, n, 2);
    std::vector<std::vector<int>> order(m, std::vector<int>(n));
    for (int i = 0; i < m; ++i) {
      std::iota(order[i].begin(), order[i].end(), 0);
      for (int j = n - 1; j > 0; --j) std::swap(order[i][j], order[i][rng.below(static_cast<std::uint64_t>(j) + 1)]);
      for (int j = 0; j < n; ++j) permuted.data.row(i * n + j) = obs.data.row(i * n + order[i][j]);
    }
    const RowMatrix& out = agent->forward(permuted).data;
    for (int i = 0; i < m; ++i)
      for (int j = 0; j < n; ++j)
        EXPECT_LE((out.row(i * n + j) - logits.row(i * n + order[i][j])).cwiseAbs().maxCoeff(), 1e-12)
            << "norm=" << norm << " instance " << i << " position " << j;
  }
}

TEST(AttentionAgent, SameSeedSameWeightsAndLogits) {
  Pcg64 rng(12);
  const Batch obs = test::random_observation(2, 8, 2, rng), other = test::random_observation(5, 3, 2, rng);
  const auto a = make_agent("attention", {2, 3}, {{"norm", "pre"}}, 77);
  const auto b = make_agent("attention", {2, 3}, {{"norm", "pre"}}, 77);
  const auto params_a = a->parameters(), params_b = b->parameters();
  ASSERT_EQ(params_a.size(), params_b.size());
  for (std::size_t i = 0; i < params_a.size(); ++i)
    EXPECT_EQ(*params_a[i].value, *params_b[i].value) << params_a[i].name;
  const RowMatrix first = a->forward(obs).data;
  EXPECT_EQ(b->forward(obs).data, first);
  a->forward(other);  // another shape in between resizes the buffers, and changes nothing
  EXPECT_EQ(a->forward(obs).data, first);
  EXPECT_NE(make_agent("attention", {2, 3}, {{"norm", "pre"}}, 78)->forward(obs).data, first);
}

TEST(AttentionAgent, EmptyBatchesGiveEmptyLogits) {
  const auto agent = make_agent("attention", {2, 3}, small("pre"), 1);
  for (const auto& [m, n] : std::vector<std::array<int, 2>>{{0, 5}, {3, 0}, {0, 0}}) {
    const Batch& logits = agent->forward(Batch(m, n, 2));
    EXPECT_EQ(logits.data.rows(), 0);
    EXPECT_EQ(logits.data.cols(), 3);
    agent->zero_grad();
    agent->backward(Batch(m, n, 3));
    for (const ParamRef& p : agent->parameters()) EXPECT_TRUE(p.grad->isZero(0.0)) << p.name;
  }
}

TEST(AttentionAgent, OptionsAreCheckedAndErrorsNameThem) {
  std::string message = test::error_of([] { make_agent("attention", {2, 3}, {{"dim", "6"}, {"heads", "4"}}); });
  EXPECT_NE(message.find("dim='6'"), std::string::npos) << message;
  EXPECT_NE(message.find("heads='4'"), std::string::npos) << message;
  EXPECT_NE(message.find("divisible"), std::string::npos) << message;
  message = test::error_of([] { make_agent("attention", {2, 3}, {{"heads", "0"}}); });
  EXPECT_NE(message.find("heads='0'"), std::string::npos) << message;
  message = test::error_of([] { make_agent("attention", {2, 3}, {{"layers", "0"}}); });
  EXPECT_NE(message.find("layers='0'"), std::string::npos) << message;
  message = test::error_of([] { make_agent("attention", {2, 3}, {{"ff", "x"}}); });
  EXPECT_NE(message.find("ff='x'"), std::string::npos) << message;
  message = test::error_of([] { make_agent("attention", {2, 3}, {{"norm", "post"}}); });
  EXPECT_NE(message.find("norm='post'"), std::string::npos) << message;
  message = test::error_of([] { make_agent("attention", {2, 3}, {{"hidden", "8"}}); });
  EXPECT_NE(message.find("'hidden'"), std::string::npos) << message;
  EXPECT_NO_THROW(make_agent("attention", {2, 3}, {{"dim", "12"}, {"heads", "3"}, {"layers", "1"}, {"ff", "1"}}));
  EXPECT_NO_THROW(make_agent("attention", {2, 3}, {{"dim", "1"}, {"heads", "1"}}));
}

TEST(AttentionAgent, CheckpointRoundTripKeepsOptionsAndLogits) {
  const auto dir = test::scratch_dir("attention-agent");
  const auto file = dir / "attention.ckpt";
  const AgentOptions options = small("pre", 6, 3, 3, 7);
  const auto saved = make_agent("attention", {2, 5}, options, 3);
  Pcg64 rng(13);
  perturb(*saved, rng);  // gains and biases off 1 and 0, so they must be stored too
  saved->save(file);
  const Batch obs = test::random_observation(2, 10, 2, rng);
  const RowMatrix expected = saved->forward(obs).data;
  const auto loaded = load_agent(file);
  EXPECT_EQ(loaded->name(), "attention");
  EXPECT_EQ(loaded->options(), saved->options());
  EXPECT_EQ(loaded->forward(obs).data, expected);
  const auto mismatched = make_agent("attention", {2, 5}, small("none", 6, 3, 3, 7), 3);
  EXPECT_THROW(mismatched->load(file), Error);  // no layer norms: other parameters
  std::filesystem::remove_all(dir);
}

}  // namespace mrta
