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

TEST(Mlp, GradientsMatchFiniteDifferencesAcrossRowChunksAndColumnBlocks) {
  // More rows than one chunk and wider than one column block, so the forward
  // runs in chunks and every weight gradient is assembled from blocks.
  Pcg64 rng(5);
  const int width = static_cast<int>(column_block) + 3;
  Mlp mlp(2, width, 2, 3, rng);
  const auto params = mlp.parameters("mlp");
  for (const ParamRef& p : params) *p.value += test::random_matrix(p.value->rows(), p.value->cols(), rng, 0.1);
  const Eigen::Index rows = row_chunk + 9;
  const RowMatrix x = test::random_matrix(rows, 2, rng), r = test::random_matrix(rows, 3, rng);
  WorkerPool pool(2);
  RowMatrix y;
  auto loss = [&] {
    mlp.forward(x, y, &pool);
    return test::weighted_sum(y, r);
  };
  mlp.forward(x, y, &pool);
  mlp.backward(x, r, &pool);
  EXPECT_GT(mlp.gradient_tasks(), 3);  // the 35-wide layers take two blocks each
  for (const ParamRef& p : params) {
    const RowMatrix analytic = *p.grad;
    test::expect_gradient(p.name, *p.value, analytic, loss, 1e-7);  // 265 rows summed
  }
}

TEST(RowTasks, RangesCoverEveryIndexOnceWhateverTheSize) {
  for (Eigen::Index size : {0, 1, 63, 64, 65, 300}) {
    std::vector<int> seen(static_cast<std::size_t>(size), 0);
    const int count = range_count(size, 64);
    for (int i = 0; i < count; ++i) {
      const IndexRange range = range_at(i, size, 64);
      EXPECT_GT(range.count, 0);
      EXPECT_LE(range.count, 64);
      for (Eigen::Index j = range.begin; j < range.begin + range.count; ++j) ++seen[static_cast<std::size_t>(j)];
    }
    for (int s : seen) EXPECT_EQ(s, 1) << "size " << size;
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
