#include <gtest/gtest.h>

#include <algorithm>

#include "allocator_testing.hpp"
#include "env/error.hpp"
#include "env/generators.hpp"
#include "env/rng.hpp"
#include "solvers/allocator.hpp"
#include "solvers/spectral_allocator.hpp"

namespace mrta {

using test::Blobs;
using test::counts_of;
using test::make_blobs;
using test::same_partition;

namespace {

const std::vector<Eigen::RowVector2d> kThreeCentres = {{0.2, 0.2}, {0.8, 0.3}, {0.45, 0.85}};

}  // namespace

TEST(SpectralAllocator, IsRegisteredByName) {
  const auto names = allocator_names();
  EXPECT_NE(std::find(names.begin(), names.end(), "spectral"), names.end());
  EXPECT_EQ(make_allocator("spectral")->name(), "spectral");
}

TEST(SpectralAllocator, SamePartitionHelperRejectsAMerge) {
  EXPECT_TRUE(same_partition({0, 0, 1, 2}, {2, 2, 0, 1}));
  EXPECT_FALSE(same_partition({0, 0, 1, 2}, {0, 0, 1, 1}));
  EXPECT_FALSE(same_partition({0, 0, 1, 1}, {0, 1, 1, 1}));
}

TEST(SpectralAllocator, RecoversWellSeparatedBlobsExactly) {
  ProblemDef problem;
  problem.robots = 3;
  for (std::uint64_t seed = 0; seed < 4; ++seed) {
    const Blobs b = make_blobs(kThreeCentres, 30, 0.03, seed);
    const auto labels = SpectralAllocator().allocate(b.points, problem, seed);
    EXPECT_TRUE(same_partition(labels, b.truth)) << "seed " << seed;
  }
}

TEST(SpectralAllocator, RecoversElongatedClustersThatKMeansSplits) {
  // Two long parallel strips, 0.2 apart, each 1.0 long: k-means (compact
  // clusters) prefers cutting both strips across; the 10-NN graph is two
  // components, so spectral separates the strips.
  Points p(120, 2);
  std::vector<int> truth;
  for (int i = 0; i < 120; ++i) {
    const int strip = i / 60;
    p(i, 0) = (i % 60) / 59.0;
    p(i, 1) = 0.4 + 0.2 * strip;
    truth.push_back(strip);
  }
  ProblemDef problem;
  problem.robots = 2;
  EXPECT_TRUE(same_partition(SpectralAllocator().allocate(p, problem, 3), truth));
  EXPECT_FALSE(same_partition(make_allocator("kmeans")->allocate(p, problem, 3), truth));
}

TEST(SpectralAllocator, EmbeddingHasUnitRowsOfKColumns) {
  const Points p = uniform_instance(50, 2).waypoints;
  const Eigen::MatrixXd u = spectral_embedding(p, 3);
  ASSERT_EQ(u.rows(), 50);
  ASSERT_EQ(u.cols(), 3);
  for (Eigen::Index i = 0; i < u.rows(); ++i) EXPECT_NEAR(u.row(i).norm(), 1.0, 1e-9);
  EXPECT_TRUE(u.allFinite());
}

TEST(SpectralAllocator, MoreComponentsThanRobotsKeepsEachComponentWhole) {
  // Five tight, far-apart blobs (five 10-NN components) for three robots:
  // without the bridge some embedding rows would be zero; with it each blob
  // embeds as (nearly) one point and k-means never splits one.
  const std::vector<Eigen::RowVector2d> centres = {{0.1, 0.1}, {0.9, 0.1}, {0.5, 0.5}, {0.1, 0.9}, {0.9, 0.9}};
  const Blobs b = make_blobs(centres, 15, 0.005, 7);
  const Eigen::MatrixXd u = spectral_embedding(b.points, 3);
  EXPECT_TRUE(u.allFinite());
  for (Eigen::Index i = 0; i < u.rows(); ++i) EXPECT_NEAR(u.row(i).norm(), 1.0, 1e-9);
  ProblemDef problem;
  problem.robots = 3;
  const auto labels = SpectralAllocator().allocate(b.points, problem, 1);
  for (std::size_t i = 0; i < labels.size(); ++i) EXPECT_EQ(labels[i], labels[(i / 15) * 15]) << "point " << i;
  const auto counts = counts_of(labels, 3);
  EXPECT_GE(*std::min_element(counts.begin(), counts.end()), 1);
}

TEST(SpectralAllocator, FewerThanElevenPointsAndNEqualsK) {
  ProblemDef problem;
  problem.robots = 3;
  for (int n : {3, 4, 8, 11, 12}) {
    const Points p = uniform_instance(n, static_cast<std::uint64_t>(n)).waypoints;
    const auto labels = SpectralAllocator().allocate(p, problem, 0);
    ASSERT_EQ(labels.size(), static_cast<std::size_t>(n));
    const auto counts = counts_of(labels, 3);
    EXPECT_GE(*std::min_element(counts.begin(), counts.end()), 1) << "n = " << n;
    if (n == 3) {
      EXPECT_EQ(counts, (std::vector<int>{1, 1, 1}));
    }
  }
  problem.robots = 1;
  EXPECT_EQ(SpectralAllocator().allocate(uniform_instance(1, 0).waypoints, problem, 0), std::vector<int>{0});
}

TEST(SpectralAllocator, DuplicatePointsGiveAValidAllocation) {
  // Three locations, 20 copies each: each location is its own 10-NN
  // component, so the three copies-groups are recovered exactly.
  Points p(60, 2);
  std::vector<int> truth;
  for (int i = 0; i < 60; ++i) {
    p.row(i) = kThreeCentres[i % 3];
    truth.push_back(i % 3);
  }
  ProblemDef problem;
  problem.robots = 3;
  EXPECT_TRUE(same_partition(SpectralAllocator().allocate(p, problem, 2), truth));

  Points same = Points::Constant(30, 2, 0.5);  // every point identical
  problem.min_per_robot = 4;
  const auto labels = SpectralAllocator().allocate(same, problem, 2);
  const auto counts = counts_of(labels, 3);
  EXPECT_GE(*std::min_element(counts.begin(), counts.end()), 4);
  EXPECT_EQ(counts[0] + counts[1] + counts[2], 30);
}

TEST(SpectralAllocator, RefusesMoreWaypointsThanTheDenseSolverCanTake) {
  const Points p = uniform_instance(kSpectralMaxWaypoints + 1, 0).waypoints;
  ProblemDef problem;
  EXPECT_THROW(SpectralAllocator().allocate(p, problem, 0), Error);
}

}  // namespace mrta
