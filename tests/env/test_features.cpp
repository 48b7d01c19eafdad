// The observation's feature layouts (env/features.hpp).
#include <gtest/gtest.h>

#include <cmath>

#include "env/error.hpp"
#include "env/features.hpp"
#include "test_support.hpp"

namespace mrta {

namespace {
Points square_points() {
  Points p(4, 2);
  p << 0.5, 0.5,  //
      1.0, 0.5,   //
      0.5, 0.0,   //
      0.0, 1.0;
  return p;
}
}  // namespace

TEST(Features, LayoutsNameTheirColumns) {
  EXPECT_EQ(feature_count(WaypointLayout::xy), 2);
  EXPECT_EQ(feature_count(WaypointLayout::relative), 8);
  EXPECT_EQ(feature_names(WaypointLayout::relative)[4], "dist");
  EXPECT_EQ(robot_feature_count(), 6);
  EXPECT_EQ(parse_waypoint_layout(to_string(WaypointLayout::relative)), WaypointLayout::relative);
  EXPECT_NE(test::error_of([] { parse_waypoint_layout("polar"); }).find("xy, relative"), std::string::npos);
}

TEST(Features, XyIsThePositionAlone) {
  RowMatrix out(4, 2);
  waypoint_features(WaypointLayout::xy, square_points(), ProblemDef{}, Points(0, 2), out);
  EXPECT_TRUE(out.isApprox(RowMatrix(square_points())));
}

TEST(Features, RelativeToASharedDepotMarksItAndHasNoDirectionThere) {
  ProblemDef problem;
  problem.depot = DepotKind::shared;
  problem.depot_index = 0;
  RowMatrix out(4, 8);
  waypoint_features(WaypointLayout::relative, square_points(), problem, Points(0, 2), out);
  // The depot itself: no offset, no direction, flagged.
  EXPECT_EQ(out.row(0).segment(2, 5).cwiseAbs().sum(), 0.0);
  EXPECT_EQ(out(0, 7), 1.0);
  // (1, 0.5) is 0.5 east of it: dx 0.5, dist 0.5, direction (1, 0).
  EXPECT_DOUBLE_EQ(out(1, 2), 0.5);
  EXPECT_DOUBLE_EQ(out(1, 3), 0.0);
  EXPECT_DOUBLE_EQ(out(1, 4), 0.5);
  EXPECT_DOUBLE_EQ(out(1, 5), 1.0);
  EXPECT_DOUBLE_EQ(out(1, 6), 0.0);
  EXPECT_EQ(out(1, 7), 0.0);
  // (0, 1): north-west, at distance √0.5.
  EXPECT_DOUBLE_EQ(out(3, 4), std::sqrt(0.5));
  EXPECT_NEAR(out(3, 5), -std::sqrt(0.5), 1e-15);
  EXPECT_NEAR(out(3, 6), std::sqrt(0.5), 1e-15);
}

TEST(Features, RelativeToTheNearestDockOrTheCentroid) {
  ProblemDef starts;
  starts.depot = DepotKind::starts;
  starts.robots = 2;
  Points docks(2, 2);
  docks << 0.0, 0.0, 1.0, 1.0;
  RowMatrix out(4, 8);
  waypoint_features(WaypointLayout::relative, square_points(), starts, docks, out);
  EXPECT_DOUBLE_EQ(out(2, 2), 0.5);   // (0.5, 0) is nearest to the dock at the origin
  EXPECT_DOUBLE_EQ(out(1, 3), -0.5);  // (1, 0.5) to the one at (1, 1)
  RowMatrix free(4, 8);
  waypoint_features(WaypointLayout::relative, square_points(), ProblemDef{}, Points(0, 2), free);
  // The centroid is (0.5, 0.5): waypoint 0 sits on it.
  EXPECT_EQ(free(0, 4), 0.0);
  EXPECT_EQ(free.col(7).sum(), 0.0);
}

TEST(Features, RobotTokensCarryDocksOrNothing) {
  ProblemDef starts;
  starts.depot = DepotKind::starts;
  starts.robots = 2;
  Points docks(2, 2);
  docks << 0.0, 0.0, 1.0, 1.0;
  RowMatrix tokens(2, 6);
  robot_features(square_points(), starts, docks, tokens);
  EXPECT_EQ(tokens(0, 0), 1.0);
  EXPECT_EQ(tokens(1, 1), 1.0);
  EXPECT_DOUBLE_EQ(tokens(1, 3), 0.5);  // the dock (1, 1) minus the centroid (0.5, 0.5)
  EXPECT_DOUBLE_EQ(tokens(1, 5), std::sqrt(0.5));
  RowMatrix shared = RowMatrix::Ones(2, 6);
  robot_features(square_points(), ProblemDef{}, Points(0, 2), shared);
  EXPECT_TRUE(shared.isZero(0.0));  // interchangeable robots
  EXPECT_THROW(robot_features(square_points(), starts, Points(1, 2), tokens), Error);
}

}  // namespace mrta
