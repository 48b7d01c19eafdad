#include <gtest/gtest.h>

#include <cmath>

#include "env/rng.hpp"
#include "learners/categorical_policy.hpp"

namespace mrta {

namespace {
Batch random_logits(int m, int n, int k, std::uint64_t seed) {
  Pcg64 rng(seed);
  Batch logits(m, n, k);
  for (Eigen::Index i = 0; i < logits.data.size(); ++i) logits.data.data()[i] = 2.0 * rng.normal();
  return logits;
}

// grad must be d objective / d logits: checked entry by entry by central differences.
template <class Objective>
void expect_gradient(const Batch& logits, const Batch& grad, Objective objective) {
  const double h = 1e-6;
  for (Eigen::Index i = 0; i < logits.data.size(); ++i) {
    Batch up = logits, down = logits;
    up.data.data()[i] += h;
    down.data.data()[i] -= h;
    EXPECT_NEAR(grad.data.data()[i], (objective(up) - objective(down)) / (2 * h), 1e-7) << "entry " << i;
  }
}
}  // namespace

TEST(CategoricalPolicy, ProbabilitiesAreSoftmaxRowsEvenForHugeLogits) {
  Batch logits = random_logits(3, 5, 4, 1);
  logits.data(0, 0) = 1e4;  // would overflow a naive exp
  CategoricalPolicy policy;
  policy.set_logits(logits);
  const auto& p = policy.probabilities().data;
  EXPECT_TRUE(p.allFinite());
  for (Eigen::Index r = 0; r < p.rows(); ++r) EXPECT_NEAR(p.row(r).sum(), 1.0, 1e-12);
  EXPECT_NEAR(p(0, 0), 1.0, 1e-12);
  // Summed one by one: Eigen's vectorised exp of a row trips a false -Wuninitialized in GCC 12's AVX-512 intrinsics.
  double total = 0.0;
  for (Eigen::Index k = 0; k < logits.data.cols(); ++k) total += std::exp(logits.data(1, k));
  const double expected = std::exp(logits.data(1, 2)) / total;
  EXPECT_NEAR(p(1, 2), expected, 1e-12);
}

TEST(CategoricalPolicy, SamplesFollowTheProbabilitiesAndTheSeed) {
  Batch logits(1, 20000, 3);
  for (Eigen::Index r = 0; r < logits.data.rows(); ++r) logits.data.row(r) << std::log(0.2), std::log(0.5), std::log(0.3);
  CategoricalPolicy policy;
  policy.set_logits(logits);
  Labels a, b;
  policy.sample(7, a);
  policy.sample(7, b);
  EXPECT_EQ(a, b);
  int counts[3] = {0, 0, 0};
  for (Eigen::Index i = 0; i < a.size(); ++i) ++counts[a.data()[i]];
  EXPECT_NEAR(counts[0] / 20000.0, 0.2, 0.015);
  EXPECT_NEAR(counts[1] / 20000.0, 0.5, 0.015);
  EXPECT_NEAR(counts[2] / 20000.0, 0.3, 0.015);
  policy.sample(8, b);
  EXPECT_NE(a, b);
}

TEST(CategoricalPolicy, GreedyLogProbAndEntropy) {
  const Batch logits = random_logits(2, 6, 3, 2);
  CategoricalPolicy policy;
  policy.set_logits(logits);
  Labels greedy;
  policy.greedy(greedy);
  for (int m = 0; m < 2; ++m)
    for (int n = 0; n < 6; ++n) {
      Eigen::Index best;
      logits.instance(m).row(n).maxCoeff(&best);
      EXPECT_EQ(greedy(m, n), best);
    }
  const auto log_p = policy.log_prob(greedy);
  double expected = 0;
  for (int n = 0; n < 6; ++n) expected += std::log(policy.probabilities().instance(1)(n, greedy(1, n)));
  EXPECT_NEAR(log_p[1], expected, 1e-12);

  Batch uniform(1, 4, 5);
  policy.set_logits(uniform);
  EXPECT_NEAR(policy.mean_entropy(), std::log(5.0), 1e-12);
}

TEST(CategoricalPolicy, LogProbGradientMatchesFiniteDifferences) {
  Batch logits = random_logits(3, 4, 3, 3);
  CategoricalPolicy policy;
  policy.set_logits(logits);
  Labels labels;
  policy.sample(1, labels);
  const std::vector<double> weight = {0.7, -1.3, 0.4};
  Batch grad;
  policy.log_prob_gradient(labels, weight, grad);
  auto objective = [&](const Batch& z) {
    CategoricalPolicy p;
    p.set_logits(z);
    const auto lp = p.log_prob(labels);
    return weight[0] * lp[0] + weight[1] * lp[1] + weight[2] * lp[2];
  };
  expect_gradient(logits, grad, objective);
}

TEST(CategoricalPolicy, ProbabilityGradientChainsThroughTheSoftmax) {
  const Batch logits = random_logits(2, 3, 4, 4);
  const Batch g = random_logits(2, 3, 4, 5);  // any dL/dp
  CategoricalPolicy policy;
  policy.set_logits(logits);
  Batch grad(2, 3, 4);
  policy.add_probability_gradient(g, grad);
  auto objective = [&](const Batch& z) {
    CategoricalPolicy p;
    p.set_logits(z);
    return (p.probabilities().data.array() * g.data.array()).sum();
  };
  expect_gradient(logits, grad, objective);
}

TEST(CategoricalPolicy, SeveralSamplesPerInstanceShareItsProbabilities) {
  const Batch logits = random_logits(3, 5, 4, 6);
  CategoricalPolicy policy;
  policy.set_logits(logits);
  Labels one, four;
  policy.sample(9, one);
  policy.sample(9, four, 4);
  ASSERT_EQ(four.rows(), 12);
  ASSERT_EQ(four.cols(), 5);
  // Row m·S + s draws from stream derive_seed(seed, m·S + s): S = 1 row m is stream m, the same as row m of four.
  EXPECT_EQ(four.row(0), one.row(0));
  EXPECT_NE(four.row(0), four.row(1));
  // Each row is scored against its own instance's probabilities.
  const auto lp = policy.log_prob(four);
  ASSERT_EQ(lp.size(), 12u);
  double expected = 0;
  for (int n = 0; n < 5; ++n) expected += std::log(policy.probabilities().data(2 * 5 + n, four(9, n)));
  EXPECT_DOUBLE_EQ(lp[9], expected);
}

TEST(CategoricalPolicy, LogProbGradientOverSeveralSamplesMatchesFiniteDifferences) {
  Batch logits = random_logits(2, 4, 3, 7);
  CategoricalPolicy policy;
  policy.set_logits(logits);
  Labels labels;
  policy.sample(2, labels, 3);
  const std::vector<double> weight = {0.7, -1.3, 0.4, 2.0, -0.2, 0.9};
  Batch grad;
  policy.log_prob_gradient(labels, weight, grad);
  auto objective = [&](const Batch& z) {
    CategoricalPolicy p;
    p.set_logits(z);
    const auto lp = p.log_prob(labels);
    double total = 0;
    for (std::size_t r = 0; r < lp.size(); ++r) total += weight[r] * lp[r];
    return total;
  };
  expect_gradient(logits, grad, objective);
}

TEST(CategoricalPolicy, EntropyGradientMatchesFiniteDifferencesAndRaisesEntropy) {
  Batch logits = random_logits(2, 3, 4, 8);
  CategoricalPolicy policy;
  policy.set_logits(logits);
  Batch grad(2, 3, 4);
  policy.add_entropy_gradient(1.5, grad);
  auto objective = [](const Batch& z) {
    CategoricalPolicy p;
    p.set_logits(z);
    return 1.5 * p.mean_entropy();
  };
  expect_gradient(logits, grad, objective);
  // A small step up the gradient raises the entropy.
  Batch stepped = logits;
  stepped.data += 1e-3 * grad.data;
  CategoricalPolicy after;
  after.set_logits(stepped);
  EXPECT_GT(after.mean_entropy(), policy.mean_entropy());
}

}  // namespace mrta
