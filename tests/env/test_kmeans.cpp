// kmeans() (env/kmeans.hpp): separated blobs get one label each, the same
// seed gives the same labels, and more clusters than points is no error.
#include <gtest/gtest.h>

#include <set>

#include "env/generators.hpp"
#include "env/kmeans.hpp"

namespace mrta {
namespace {

TEST(KMeans, RecoversWellSeparatedBlobs) {
  const Instance blobs = clustered_instance(90, 3, {3, 0.01});
  const auto labels = kmeans(blobs.waypoints, 3, 1);
  // Points of one blob share a label: check that near pairs agree.
  int disagreements = 0;
  for (int i = 0; i < 90; ++i)
    for (int j = i + 1; j < 90; ++j)
      if ((blobs.waypoints.row(i) - blobs.waypoints.row(j)).norm() < 0.02 && labels[i] != labels[j]) ++disagreements;
  EXPECT_EQ(disagreements, 0);
  EXPECT_EQ(std::set<int>(labels.begin(), labels.end()).size(), 3u);
}

TEST(KMeans, SameSeedSameLabels) {
  const Instance points = uniform_instance(60, 7);
  EXPECT_EQ(kmeans(points.waypoints, 5, 11, 1), kmeans(points.waypoints, 5, 11, 1));
}

TEST(KMeans, MoreClustersThanPointsLeavesSomeEmpty) {
  const Instance points = uniform_instance(3, 2);
  const auto labels = kmeans(points.waypoints, 6, 1);
  ASSERT_EQ(labels.size(), 3u);
  for (int label : labels) {
    EXPECT_GE(label, 0);
    EXPECT_LT(label, 6);
  }
}

}  // namespace
}  // namespace mrta
