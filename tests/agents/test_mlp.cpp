#include <gtest/gtest.h>

#include "agent_testing.hpp"
#include "agents/mlp.hpp"

namespace mrta {

TEST(Mlp, GradientsOfEveryLayerMatchFiniteDifferences) {
  for (int depth = 1; depth <= 3; ++depth)
    for (std::uint64_t seed = 1; seed <= 3; ++seed) {
      Pcg64 rng(seed);
      Mlp mlp(2, 5, depth, 3, rng);
      const auto params = mlp.parameters("mlp");
      for (const ParamRef& p : params) *p.value += test::random_matrix(p.value->rows(), p.value->cols(), rng, 0.1);
      const RowMatrix x = test::random_matrix(6, 2, rng), r = test::random_matrix(6, 3, rng);
      RowMatrix y;
      auto loss = [&] {
        mlp.forward(x, y);
        return test::weighted_sum(y, r);
      };
      mlp.forward(x, y);
      EXPECT_EQ(y.rows(), 6);
      EXPECT_EQ(y.cols(), 3);
      mlp.backward(x, r);
      ASSERT_EQ(params.size(), 2u * static_cast<std::size_t>(depth + 1));
      for (const ParamRef& p : params) {
        const RowMatrix analytic = *p.grad;
        test::expect_gradient("depth " + std::to_string(depth) + " seed " + std::to_string(seed) + ": " + p.name,
                              *p.value, analytic, loss);
      }
    }
}

TEST(Mlp, HiddenLayersUseReluSoNegativeInputsToThemAreCut) {
  Pcg64 rng(1);
  Mlp mlp(1, 1, 1, 1, rng);
  const auto params = mlp.parameters("m");
  params[0].value->setConstant(1.0);   // hidden = relu(x)
  params[2].value->setConstant(2.0);   // y = 2·hidden + 0.5
  params[3].value->setConstant(0.5);
  RowMatrix x(2, 1), y;
  x << -3, 4;
  mlp.forward(x, y);
  EXPECT_EQ(y(0, 0), 0.5);
  EXPECT_EQ(y(1, 0), 8.5);
}

}  // namespace mrta
