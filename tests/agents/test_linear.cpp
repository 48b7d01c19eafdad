#include <gtest/gtest.h>

#include "agent_testing.hpp"
#include "agents/linear.hpp"

namespace mrta {

TEST(LinearLayer, ForwardIsInputTimesWeightPlusBias) {
  Linear layer(2, 3);
  layer.weight << 1, 2, 3, 4, 5, 6;
  layer.bias << 0.5, -1, 2;
  RowMatrix x(2, 2), y;
  x << 1, 0, -1, 2;
  layer.forward(x, y);
  RowMatrix expected(2, 3);
  expected << 1.5, 1, 5, 7.5, 7, 11;
  EXPECT_EQ(y, expected);
}

TEST(LinearLayer, GradientsMatchFiniteDifferences) {
  for (std::uint64_t seed = 1; seed <= 5; ++seed) {
    Pcg64 rng(seed);
    Linear layer(3, 4);
    layer.init_he(rng);
    layer.bias = test::random_matrix(1, 4, rng);
    RowMatrix x = test::random_matrix(5, 3, rng), r = test::random_matrix(5, 4, rng), y, dx;
    auto loss = [&] {
      RowMatrix out;
      layer.forward(x, out);
      return test::weighted_sum(out, r);
    };
    layer.forward(x, y);
    layer.backward(r, dx);
    layer.gradient(x, r);
    const std::string tag = "seed " + std::to_string(seed) + ": ";
    test::expect_gradient(tag + "dL/dx", x, dx, loss);
    test::expect_gradient(tag + "dL/dW", layer.weight, layer.weight_grad, loss);
    test::expect_gradient(tag + "dL/db", layer.bias, layer.bias_grad, loss);
  }
}

TEST(LinearLayer, GradientAccumulates) {
  Pcg64 rng(3);
  Linear layer(2, 2);
  layer.init_xavier(rng);
  const RowMatrix x = test::random_matrix(4, 2, rng), dy = test::random_matrix(4, 2, rng);
  layer.gradient(x, dy);
  const RowMatrix once = layer.weight_grad, bias_once = layer.bias_grad;
  layer.gradient(x, dy);
  EXPECT_TRUE(layer.weight_grad.isApprox(2 * once));
  EXPECT_TRUE(layer.bias_grad.isApprox(2 * bias_once));
}

TEST(LinearLayer, InitialisationsHaveTheirScaleAndFollowTheSeed) {
  Pcg64 rng(11);
  Linear he(200, 300), xavier(200, 300);
  he.init_he(rng);
  xavier.init_xavier(rng);
  const auto variance = [](const RowMatrix& w) { return w.array().square().mean() - std::pow(w.mean(), 2); };
  EXPECT_NEAR(variance(he.weight), 2.0 / 200, 0.05 * 2.0 / 200);
  const double a = std::sqrt(6.0 / 500);
  EXPECT_LE(xavier.weight.cwiseAbs().maxCoeff(), a);
  EXPECT_NEAR(variance(xavier.weight), a * a / 3, 0.05 * a * a / 3);
  EXPECT_TRUE(he.bias.isZero(0.0));
  EXPECT_TRUE(xavier.bias.isZero(0.0));

  Pcg64 again(11);
  Linear same(200, 300);
  same.init_he(again);
  EXPECT_EQ(same.weight, he.weight);
}

TEST(LinearLayer, ParametersAreNamedWeightAndBias) {
  Linear layer(2, 3);
  const auto refs = layer.parameters("out");
  ASSERT_EQ(refs.size(), 2u);
  EXPECT_EQ(refs[0].name, "out.weight");
  EXPECT_EQ(refs[0].value, &layer.weight);
  EXPECT_EQ(refs[0].grad, &layer.weight_grad);
  EXPECT_EQ(refs[1].name, "out.bias");
  EXPECT_EQ(refs[1].value, &layer.bias);
}

}  // namespace mrta
