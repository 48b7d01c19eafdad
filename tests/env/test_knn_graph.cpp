#include <gtest/gtest.h>

#include "env/error.hpp"
#include "env/generators.hpp"
#include "env/knn_graph.hpp"

namespace mrta {

namespace {
Eigen::MatrixXd dense(const KnnGraph& g) { return Eigen::MatrixXd(g.adjacency); }
}  // namespace

TEST(KnnGraph, SymmetricBinaryWithZeroDiagonalAndDegreesAsRowSums) {
  for (std::uint64_t seed = 0; seed < 5; ++seed) {
    const Points p = uniform_instance(40, seed).waypoints;
    const KnnGraph g = knn_graph(p, 4);
    const Eigen::MatrixXd a = dense(g);
    EXPECT_TRUE(a.isApprox(a.transpose()));
    EXPECT_EQ(a.diagonal().cwiseAbs().sum(), 0.0);
    EXPECT_TRUE(((a.array() == 0.0) || (a.array() == 1.0)).all());
    EXPECT_TRUE(g.degree.isApprox(a.rowwise().sum()));
    // Every node keeps its own κ nearest, so its degree is at least κ.
    EXPECT_GE(g.degree.minCoeff(), 4.0);
  }
}

TEST(KnnGraph, LinksExactlyTheNearestNeighbours) {
  // Points on a line at 0, 1, 3, 7: with κ = 1, 0~1, 1~0, 3~1 (distance 2 < 4), 7~3.
  Points p(4, 2);
  p << 0, 0, 1, 0, 3, 0, 7, 0;
  const Eigen::MatrixXd a = dense(knn_graph(p, 1));
  Eigen::MatrixXd expected(4, 4);
  expected << 0, 1, 0, 0,  //
      1, 0, 1, 0,          //
      0, 1, 0, 1,          //
      0, 0, 1, 0;
  EXPECT_EQ(a, expected);
}

TEST(KnnGraph, GaussianWeightsFavourNearNeighbours) {
  Points p(3, 2);
  p << 0, 0, 1, 0, 5, 0;
  const Eigen::MatrixXd a = dense(knn_graph(p, 2, EdgeWeighting::gaussian));
  EXPECT_GT(a(0, 1), a(0, 2));  // a similarity: the near pair weighs more
  EXPECT_GT(a(0, 2), 0.0);
  EXPECT_LE(a.maxCoeff(), 1.0);
}

TEST(KnnGraph, KappaAtLeastNMinusOneIsComplete) {
  const Points p = uniform_instance(6, 3).waypoints;
  const Eigen::MatrixXd a = dense(knn_graph(p, 10));
  EXPECT_EQ(a.sum(), 6.0 * 5.0);
}

TEST(KnnGraph, DuplicatePointsBreakTiesByIndex) {
  Points p(4, 2);
  p << 0.5, 0.5, 0.5, 0.5, 0.5, 0.5, 0.9, 0.9;
  const KnnGraph first = knn_graph(p, 1), second = knn_graph(p, 1);
  EXPECT_EQ(dense(first), dense(second));
  EXPECT_EQ(dense(first)(0, 1), 1.0);  // 0's nearest among equals is the lowest index
  EXPECT_TRUE(dense(first).allFinite());
}

TEST(KnnGraph, SinglePointHasNoEdges) {
  Points p(1, 2);
  p << 0.2, 0.3;
  const KnnGraph g = knn_graph(p, 4);
  EXPECT_EQ(g.adjacency.nonZeros(), 0);
  EXPECT_EQ(g.degree.size(), 1);
}

TEST(KnnGraph, RejectsKappaBelowOneAndUnknownWeighting) {
  const Points p = uniform_instance(5, 1).waypoints;
  EXPECT_THROW(knn_graph(p, 0), Error);
  EXPECT_THROW(parse_edge_weighting("distance"), Error);
  EXPECT_EQ(parse_edge_weighting("gaussian"), EdgeWeighting::gaussian);
}

}  // namespace mrta
