#include <gtest/gtest.h>

#include <cmath>

#include "benchmarks/suite/shift_families.hpp"
#include "env/generators.hpp"
#include "env/rng.hpp"
#include "test_support.hpp"

namespace mrta::bench {

namespace {
constexpr int n = 200;

double distance_to_centre(const Points& points, int i) {
  return std::hypot(points(i, 0) - 0.5, points(i, 1) - 0.5);
}
}  // namespace

TEST(ShiftFamilies, EveryFamilyDrawsNFiniteWaypointsTheSameForASeed) {
  ASSERT_EQ(shift_family_names().size(), 8u);
  for (const auto& family : shift_family_names()) {
    const Instance instance = shift_instance(family, n, 7);
    EXPECT_EQ(instance.size(), n) << family;
    EXPECT_EQ(instance.name, family + "-n200-s7");
    EXPECT_TRUE(instance.waypoints.allFinite()) << family;
    EXPECT_EQ(instance.starts.rows(), 0) << family;  // the depot is waypoint 0, not a dock
    EXPECT_EQ(shift_instance(family, n, 7).waypoints, instance.waypoints) << family;
    EXPECT_NE(shift_instance(family, n, 8).waypoints, instance.waypoints) << family;
  }
}

// The two families the min-max models were trained on are drawn exactly as the trainer draws them.
TEST(ShiftFamilies, UniformAndClusteredAreTheTrainingDraws) {
  EXPECT_EQ(shift_instance("uniform", n, 3).waypoints, uniform_instance(n, 3).waypoints);
  Pcg64 rng(3);
  EXPECT_EQ(shift_instance("clustered", n, 3).waypoints, draw_points(Distribution::clustered, n, rng));
}

TEST(ShiftFamilies, DepotsAndShapesAreWhereTheFamiliesSay) {
  const Points corner = shift_instance("corner-depot", n, 1).waypoints;
  EXPECT_EQ(corner(0, 0), 0.0);
  EXPECT_EQ(corner(0, 1), 0.0);
  EXPECT_GT(corner.bottomRows(n - 1).minCoeff(), 0.0);

  const Points central = shift_instance("central-depot", n, 1).waypoints;
  EXPECT_EQ(central(0, 0), 0.5);
  EXPECT_EQ(central(0, 1), 0.5);

  const Points strip = shift_instance("strip", n, 1).waypoints;
  EXPECT_LT(strip.col(1).maxCoeff(), 0.25);
  EXPECT_GT(strip.col(0).maxCoeff(), 0.9);  // the long side spans the square

  const Points ring = shift_instance("ring", n, 1).waypoints;
  EXPECT_EQ(distance_to_centre(ring, 0), 0.0);
  for (int i = 1; i < n; ++i) {
    EXPECT_GE(distance_to_centre(ring, i), 0.4 - 1e-12) << i;
    EXPECT_LE(distance_to_centre(ring, i), 0.5 + 1e-12) << i;
  }

  const Points aisles = shift_instance("aisles", n, 1).waypoints;
  EXPECT_EQ(aisles(0, 0), 0.0);
  EXPECT_EQ(aisles(0, 1), 0.5);
  for (int i = 1; i < n; ++i) {
    const double aisle = (aisles(i, 1) - 0.1) / 0.2;
    EXPECT_NEAR(aisle, std::round(aisle), 1e-12) << i;
    EXPECT_GE(aisle, -1e-12);
    EXPECT_LE(aisle, 4 + 1e-12);
    EXPECT_GE(aisles(i, 0), 0.1);
  }

  const Points remote = shift_instance("remote-depot", n, 1).waypoints;
  EXPECT_EQ(remote(0, 0), 0.0);
  EXPECT_EQ(remote(0, 1), 0.0);
  // Blobs of spread 0.05 around centres in [0.5, 1)²: almost every target in the far half of each axis.
  const auto targets = remote.bottomRows(n - 1);
  EXPECT_GT((targets.array() > 0.35).rowwise().all().count(), n - 1 - 5);
}

TEST(ShiftFamilies, UnknownFamilyAndTooFewWaypointsAreErrors) {
  EXPECT_NE(test::error_of([] { shift_instance("spiral", 50, 0); })
                .find("unknown instance family 'spiral' (known: uniform, clustered, corner-depot"),
            std::string::npos);
  EXPECT_NE(test::error_of([] { shift_instance("ring", 1, 0); }).find("at least one target, got n = 1"),
            std::string::npos);
  EXPECT_EQ(shift_instance("corner-depot", 2, 0).size(), 2);
}

}  // namespace mrta::bench
