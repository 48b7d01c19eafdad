// single_linkage (env/single_linkage.hpp): blobs are parts whatever K is,
// the longest tree edges go first, and ties and duplicates are deterministic.
#include <gtest/gtest.h>

#include <set>

#include "env/error.hpp"
#include "env/generators.hpp"
#include "env/single_linkage.hpp"

namespace mrta {
namespace {

TEST(SingleLinkage, SeparatedBlobsAreParts) {
  const Instance blobs = clustered_instance(90, 3, {3, 0.01});
  const auto labels = single_linkage(blobs.waypoints, 3);
  for (int i = 0; i < 90; ++i)
    for (int j = i + 1; j < 90; ++j)
      if ((blobs.waypoints.row(i) - blobs.waypoints.row(j)).norm() < 0.05) {
        EXPECT_EQ(labels[i], labels[j]) << i << " and " << j;
      }
  EXPECT_EQ(std::set<int>(labels.begin(), labels.end()).size(), 3u);
}

TEST(SingleLinkage, CutsTheLongestEdgesAndNumbersPartsByFirstPoint) {
  Eigen::MatrixXd points(5, 2);
  points << 0.0, 0.0, 0.1, 0.0, 0.9, 0.0, 0.2, 0.0, 1.0, 0.0;  // {0, 1, 3} | {2, 4}
  EXPECT_EQ(single_linkage(points, 2), (std::vector<int>{0, 0, 1, 0, 1}));
  EXPECT_EQ(single_linkage(points, 1), (std::vector<int>(5, 0)));
  // K = 3 cuts the next longest edge, 0.1 long: a tie among three, the latest joined (1–3 or 2–4) goes.
  const auto three = single_linkage(points, 3);
  EXPECT_EQ(std::set<int>(three.begin(), three.end()).size(), 3u);
  EXPECT_EQ(three, single_linkage(points, 3));
  EXPECT_EQ(single_linkage(points, 7), (std::vector<int>{0, 1, 2, 3, 4}));  // K > N: a part each
}

TEST(SingleLinkage, DuplicatePointsAndBadKAreHandled) {
  const Eigen::MatrixXd same = Eigen::MatrixXd::Constant(6, 2, 0.5);
  const auto labels = single_linkage(same, 3);
  EXPECT_EQ(std::set<int>(labels.begin(), labels.end()).size(), 3u);
  EXPECT_THROW(single_linkage(same, 0), Error);
  EXPECT_TRUE(single_linkage(Eigen::MatrixXd(0, 2), 2).empty());
}

}  // namespace
}  // namespace mrta
