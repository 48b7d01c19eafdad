#include <gtest/gtest.h>

#include "agent_testing.hpp"
#include "agents/log_softmax.hpp"
#include "agents/relu.hpp"
#include "agents/softmax.hpp"

namespace mrta {

namespace {

// L = Σ f(x) ⊙ R; checks backward's dL/dx, computed in place (dx = dy) as the agents do.
template <class Layer>
void check_input_gradient(const char* name) {
  for (std::uint64_t seed = 1; seed <= 5; ++seed) {
    Pcg64 rng(seed);
    RowMatrix x = test::random_matrix(6, 4, rng, 2.0), r = test::random_matrix(6, 4, rng), y;
    auto loss = [&] {
      RowMatrix out;
      Layer::forward(x, out);
      return test::weighted_sum(out, r);
    };
    Layer::forward(x, y);
    RowMatrix dx = r;
    Layer::backward(y, dx, dx);
    test::expect_gradient(std::string(name) + " seed " + std::to_string(seed) + ": dL/dx", x, dx, loss);
  }
}

}  // namespace

TEST(Relu, ForwardClampsNegativesToZero) {
  RowMatrix x(1, 4), y;
  x << -2, -0.0, 0.5, 3;
  Relu::forward(x, y);
  RowMatrix expected(1, 4);
  expected << 0, 0, 0.5, 3;
  EXPECT_EQ(y, expected);
}

TEST(Relu, GradientMatchesFiniteDifferences) { check_input_gradient<Relu>("relu"); }

TEST(Softmax, RowsAreProbabilitiesEvenForHugeLogits) {
  RowMatrix x(3, 3), y;
  x << 1, 2, 3, 1000, 1000, -1000, -800, -801, -802;
  Softmax::forward(x, y);
  EXPECT_TRUE(y.allFinite());
  for (Eigen::Index r = 0; r < 3; ++r) EXPECT_NEAR(y.row(r).sum(), 1.0, 1e-15);
  EXPECT_NEAR(y(1, 0), 0.5, 1e-15);
  EXPECT_NEAR(y(0, 2), std::exp(3.0) / (std::exp(1.0) + std::exp(2.0) + std::exp(3.0)), 1e-15);
  RowMatrix shifted = x.array() + 7.0, y2;
  Softmax::forward(shifted, y2);
  EXPECT_TRUE(y2.isApprox(y, 1e-12));
}

TEST(Softmax, GradientMatchesFiniteDifferences) { check_input_gradient<Softmax>("softmax"); }

TEST(LogSoftmax, IsTheLogOfSoftmaxAndFiniteForHugeLogits) {
  Pcg64 rng(5);
  RowMatrix x = test::random_matrix(4, 5, rng, 3.0), y, p;
  LogSoftmax::forward(x, y);
  Softmax::forward(x, p);
  EXPECT_TRUE(y.isApprox(p.array().log().matrix(), 1e-12));
  RowMatrix huge(1, 2), out;
  huge << 1000, -1000;
  LogSoftmax::forward(huge, out);
  EXPECT_EQ(out(0, 0), 0.0);
  EXPECT_EQ(out(0, 1), -2000.0);
}

TEST(LogSoftmax, GradientMatchesFiniteDifferences) { check_input_gradient<LogSoftmax>("log-softmax"); }

}  // namespace mrta
