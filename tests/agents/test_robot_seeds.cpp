// robot_seeds (agents/robot_seeds.hpp): each seed is the centroid of the
// waypoints its clustering gave it, shares add up to 1, the prior is 0 on a
// waypoint's own seed and 1 elsewhere, and the fit is far tighter on blobs
// than on uniform points.
#include <gtest/gtest.h>

#include <cmath>

#include "agents/robot_seeds.hpp"
#include "env/generators.hpp"

namespace mrta {
namespace {

class RobotSeeds : public testing::TestWithParam<SeedMethod> {};

TEST_P(RobotSeeds, CentroidsSharesAndPriorAgree) {
  const Instance points = clustered_instance(80, 3, {4, 0.02});
  RowMatrix tokens(4, robot_seed_count), prior(80, 4);
  robot_seeds(GetParam(), points.waypoints, tokens, prior);
  EXPECT_NEAR(tokens.col(4).sum(), 1.0, 1e-12);
  const Eigen::RowVector2d middle = points.waypoints.colwise().mean();
  for (int n = 0; n < 80; ++n) EXPECT_EQ(prior.row(n).sum(), 3.0) << "one seed per waypoint, at 0";
  for (int k = 0; k < 4; ++k) {
    EXPECT_NEAR(tokens(k, 2), tokens(k, 0) - middle.x(), 1e-12);
    EXPECT_NEAR(tokens(k, 3), tokens(k, 1) - middle.y(), 1e-12);
    Eigen::RowVector2d sum = Eigen::RowVector2d::Zero();
    int count = 0;
    for (int n = 0; n < 80; ++n)
      if (prior(n, k) == 0.0) {
        sum += points.waypoints.row(n);
        ++count;
      }
    ASSERT_GT(count, 0) << "seed " << k;
    EXPECT_NEAR(tokens(k, 4), count / 80.0, 1e-12) << "seed " << k;
    EXPECT_LT((sum / count - tokens.row(k).leftCols(2)).norm(), 1e-9) << "seed " << k;
  }
}

TEST_P(RobotSeeds, TheFitTellsBlobsFromUniformPoints) {
  RowMatrix tokens(4, robot_seed_count), prior(100, 4);
  const double uniform = robot_seeds(GetParam(), uniform_instance(100, 6).waypoints, tokens, prior).log_spread_ratio;
  const double blobs =
      robot_seeds(GetParam(), clustered_instance(100, 6, {4, 0.02}).waypoints, tokens, prior).log_spread_ratio;
  EXPECT_LT(blobs, uniform - 2.0);
}

TEST_P(RobotSeeds, MoreRobotsThanWaypointsStaysFinite) {
  const Instance points = uniform_instance(2, 5);
  RowMatrix tokens(5, robot_seed_count), prior(2, 5);
  robot_seeds(GetParam(), points.waypoints, tokens, prior);
  EXPECT_TRUE(tokens.allFinite());
  EXPECT_TRUE(prior.allFinite());
  EXPECT_NEAR(tokens.col(4).sum(), 1.0, 1e-12);
}

TEST(RobotSeedsKMeans, UniformPointsFitAboutOneKth) {
  RowMatrix tokens(4, robot_seed_count), prior(100, 4);
  const double fit = robot_seeds(SeedMethod::kmeans, uniform_instance(100, 6).waypoints, tokens, prior).log_spread_ratio;
  EXPECT_NEAR(fit, -std::log(4.0), 0.7);
}

INSTANTIATE_TEST_SUITE_P(Methods, RobotSeeds, testing::Values(SeedMethod::kmeans, SeedMethod::single_link),
                         [](const auto& info) { return info.param == SeedMethod::kmeans ? "kmeans" : "single_link"; });

}  // namespace
}  // namespace mrta
