// kmeans_seeds (agents/kmeans_seeds.hpp): each seed is the centroid of the
// waypoints nearest it, shares add up to 1, the prior is 0 at a waypoint's
// nearest seed, and the fit is far tighter on blobs than on uniform points.
#include <gtest/gtest.h>

#include <cmath>

#include "agents/kmeans_seeds.hpp"
#include "env/generators.hpp"

namespace mrta {
namespace {

TEST(KMeansSeeds, CentroidsSharesAndPriorAgree) {
  const Instance points = clustered_instance(80, 3, {4, 0.02});
  RowMatrix tokens(4, kmeans_seed_count), prior(80, 4);
  kmeans_seeds(points.waypoints, tokens, prior);
  EXPECT_NEAR(tokens.col(4).sum(), 1.0, 1e-12);
  const Eigen::RowVector2d middle = points.waypoints.colwise().mean();
  double own = 0;
  for (int k = 0; k < 4; ++k) {
    EXPECT_NEAR(tokens(k, 2), tokens(k, 0) - middle.x(), 1e-12);
    EXPECT_NEAR(tokens(k, 3), tokens(k, 1) - middle.y(), 1e-12);
    Eigen::RowVector2d sum = Eigen::RowVector2d::Zero();
    int count = 0;
    for (int n = 0; n < 80; ++n) {
      Eigen::Index nearest;
      prior.row(n).minCoeff(&nearest);
      if (nearest != k) continue;
      sum += points.waypoints.row(n);
      ++count;
      own += prior(n, k);
    }
    ASSERT_GT(count, 0) << "seed " << k;
    EXPECT_NEAR(tokens(k, 4), count / 80.0, 1e-12) << "seed " << k;
    EXPECT_LT((sum / count - tokens.row(k).leftCols(2)).norm(), 1e-9) << "seed " << k;
  }
  EXPECT_NEAR(own, 0.0, 1e-12);  // relative to the nearest seed
}

TEST(KMeansSeeds, TheFitTellsBlobsFromUniformPoints) {
  RowMatrix tokens(4, kmeans_seed_count), prior(100, 4);
  const double uniform = kmeans_seeds(uniform_instance(100, 6).waypoints, tokens, prior).log_spread_ratio;
  const double blobs = kmeans_seeds(clustered_instance(100, 6, {4, 0.02}).waypoints, tokens, prior).log_spread_ratio;
  EXPECT_NEAR(uniform, -std::log(4.0), 0.7);  // k-means on uniform points: spread about 1/K of the whole
  EXPECT_LT(blobs, uniform - 2.0);
}

TEST(KMeansSeeds, MoreRobotsThanWaypointsStaysFinite) {
  const Instance points = uniform_instance(2, 5);
  RowMatrix tokens(5, kmeans_seed_count), prior(2, 5);
  kmeans_seeds(points.waypoints, tokens, prior);
  EXPECT_TRUE(tokens.allFinite());
  EXPECT_TRUE(prior.allFinite());
  EXPECT_NEAR(tokens.col(4).sum(), 1.0, 1e-12);
}

}  // namespace
}  // namespace mrta
