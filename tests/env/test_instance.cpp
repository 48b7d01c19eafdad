// Instance validation and unit-square normalisation.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <string>

#include "env/error.hpp"
#include "env/generators.hpp"
#include "env/instance.hpp"

namespace mrta {
namespace {

// Closed tour 0, 1, ..., n-1, 0 under real Euclidean distances.
double tour_length(const Points& points) {
  double length = 0.0;
  for (Eigen::Index i = 0; i < points.rows(); ++i) length += (points.row(i) - points.row((i + 1) % points.rows())).norm();
  return length;
}

// n points on [x0, x0 + width] × [y0, y0 + height], corners included so the extents are exact.
Points box(int n, double x0, double y0, double width, double height, std::uint64_t seed) {
  Points points = uniform_instance(n, seed).waypoints;
  points.row(0) << 0, 0;
  points.row(1) << 1, 1;
  points.col(0) = points.col(0).array() * width + x0;
  points.col(1) = points.col(1).array() * height + y0;
  return points;
}

std::string error_of(const Instance& instance) {
  try {
    validate(instance, "field.json");
  } catch (const Error& e) {
    return e.what();
  }
  return "no error";
}

// ---------------------------------------------------------------- Normalisation

TEST(Normalisation, MapsIntoTheUnitSquareKeepingAspect) {
  const Points raw = box(200, 100, -30, 400, 100, 1);
  const Normalisation norm = Normalisation::fit(raw);
  EXPECT_EQ(norm.scale, 400.0);
  EXPECT_EQ(norm.offset, Eigen::RowVector2d(100, -30));
  const Points unit = norm.apply(raw);
  EXPECT_EQ(unit.col(0).minCoeff(), 0.0);
  EXPECT_EQ(unit.col(1).minCoeff(), 0.0);
  EXPECT_EQ(unit.col(0).maxCoeff(), 1.0);
  EXPECT_NEAR(unit.col(1).maxCoeff(), 0.25, 1e-15);  // aspect 4:1 kept, not stretched to 1
}

TEST(Normalisation, TallInstancesAreScaledByTheirHeight) {
  const Points unit = Normalisation::fit(box(50, -5, 7, 2, 8, 2)).apply(box(50, -5, 7, 2, 8, 2));
  EXPECT_EQ(unit.col(1).maxCoeff(), 1.0);
  EXPECT_NEAR(unit.col(0).maxCoeff(), 0.25, 1e-15);
}

TEST(Normalisation, CostsScaleBackExactly) {
  for (std::uint64_t seed = 0; seed < 10; ++seed) {
    const Points raw = box(100, 1e4 * static_cast<double>(seed), -3e3, 3000 + 500.0 * static_cast<double>(seed), 1234, seed);
    const Normalisation norm = Normalisation::fit(raw);
    const double back = norm.to_units(tour_length(norm.apply(raw)));
    EXPECT_NEAR(back / tour_length(raw), 1.0, 1e-9) << "seed " << seed;
  }
}

TEST(Normalisation, AppliesTheSameMapToOtherPoints) {
  const Points raw = box(20, 10, 10, 10, 5, 3);
  const Normalisation norm = Normalisation::fit(raw);
  Points docks(2, 2);
  docks << 10, 10, 30, 0;  // one at the corner, one outside the waypoints' box
  const Points unit = norm.apply(docks);
  EXPECT_EQ(unit.row(0), Eigen::RowVector2d(0, 0));
  EXPECT_EQ(unit.row(1), Eigen::RowVector2d(2, -1));
}

TEST(Normalisation, IdenticalPointsMapToTheOriginWithUnitScale) {
  const Points raw = Points::Constant(5, 2, 42.5);
  const Normalisation norm = Normalisation::fit(raw);
  EXPECT_EQ(norm.scale, 1.0);
  const Points unit = norm.apply(raw);
  EXPECT_TRUE(unit.allFinite());
  EXPECT_EQ(unit, Points::Zero(5, 2));
  EXPECT_EQ(norm.to_units(tour_length(unit)), 0.0);
}

// ---------------------------------------------------------------- validate

TEST(InstanceValidate, AcceptsDuplicateWaypoints) {
  Instance instance;
  instance.waypoints = Points::Constant(3, 2, 1.0);
  EXPECT_NO_THROW(validate(instance, "field.json"));
}

TEST(InstanceValidate, RejectsAnEmptyInstance) {
  EXPECT_EQ(error_of(Instance{}), "field.json: the instance has no waypoints");
}

TEST(InstanceValidate, RejectsNonFiniteWaypointsNamingTheIndex) {
  Instance instance;
  instance.waypoints = Points::Zero(4, 2);
  instance.waypoints(2, 1) = std::numeric_limits<double>::quiet_NaN();
  EXPECT_EQ(error_of(instance), "field.json: waypoint 2 y is NaN");
  instance.waypoints(2, 1) = 0.0;
  instance.waypoints(0, 0) = -std::numeric_limits<double>::infinity();
  EXPECT_EQ(error_of(instance), "field.json: waypoint 0 x is infinite");
}

TEST(InstanceValidate, RejectsNonFiniteStarts) {
  Instance instance;
  instance.waypoints = Points::Zero(2, 2);
  instance.starts = Points::Zero(2, 2);
  instance.starts(1, 0) = std::numeric_limits<double>::infinity();
  EXPECT_EQ(error_of(instance), "field.json: start 1 x is infinite");
}

}  // namespace
}  // namespace mrta
