// The accepted coordinate range (env/coordinates.hpp), checked by every loader:
// NaN, infinity and |value| > 1e150 are refused naming the file, the line and
// the value; points spanning less than 1e-150 (but not nothing) are refused.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <limits>

#include "env/coordinates.hpp"
#include "env/loaders.hpp"
#include "test_support.hpp"

namespace mrta {
namespace {

namespace fs = std::filesystem;
using test::error_of;

class Coordinates : public ::testing::Test {
 protected:
  fs::path dir = test::scratch_dir("coordinates");
  void TearDown() override { fs::remove_all(dir); }
  fs::path file(const std::string& name, const std::string& content) {
    std::ofstream(dir / name, std::ios::binary) << content;
    return dir / name;
  }
  static void expect_has(const std::string& message, std::initializer_list<std::string> parts) {
    for (const auto& part : parts) EXPECT_NE(message.find(part), std::string::npos) << message << "\nmissing: " << part;
  }
};

TEST_F(Coordinates, TheRangeIsInclusiveAndNamesTheValue) {
  EXPECT_EQ(error_of([] { check_coordinate(1e150, "f", 3, "x"); }), "(no error)");
  EXPECT_EQ(error_of([] { check_coordinate(-1e150, "f", 3, "x"); }), "(no error)");
  EXPECT_EQ(error_of([] { check_coordinate(1.0000001e150, "f.csv", 3, "x"); }),
            "f.csv line 3: x 1e+150 is out of range (|value| <= 1e+150)");
  EXPECT_EQ(error_of([] { check_coordinate(std::nan(""), "f.json", 0, "waypoints[2] y"); }),
            "f.json: waypoints[2] y is NaN");
  EXPECT_EQ(error_of([] { check_coordinate(-INFINITY, "f", 0, "x"); }), "f: x is infinite");
}

TEST_F(Coordinates, EveryInstanceFormatRefusesHugeValuesWithTheLine) {
  expect_has(error_of([&] { load_csv(file("c.csv", "x,y\n1e308,0\n1,1\n2,0\n3,5\n")); }),
             {"c.csv line 2: x 1e+308 is out of range"});
  expect_has(error_of([&] { load_csv(file("d.csv", "0,0\n1,-2e151\n")); }), {"d.csv line 2: y -2e+151 is out of range"});
  expect_has(error_of([&] {
               load_tsplib(file("t.tsp", "NAME : t\nTYPE : TSP\nDIMENSION : 2\nEDGE_WEIGHT_TYPE : EUC_2D\n"
                                         "NODE_COORD_SECTION\n1 0 0\n2 1e200 0\nEOF\n"));
             }),
             {"t.tsp line 7: x coordinate 1e+200 is out of range"});
  expect_has(error_of([&] { load_json(file("j.json", R"({"waypoints": [[0, 0], [1, 1e300]]})")); }),
             {"j.json: waypoints[1] y 1e+300 is out of range"});
  expect_has(error_of([&] { load_json(file("s.json", R"({"waypoints": [[0, 0]], "starts": [[-1e160, 0]]})")); }),
             {"s.json: starts[0] x -1e+160 is out of range"});
}

TEST_F(Coordinates, StartsFilesAreCheckedTheSameWay) {
  expect_has(error_of([&] { load_starts(file("s.csv", "1,2\n3,1e155\n")); }), {"s.csv line 2: y 1e+155 is out of range"});
  expect_has(error_of([&] { load_starts(file("s.json", "[[1, 2], [1e308, 0]]")); }),
             {"s.json: starts[1] x 1e+308 is out of range"});
}

TEST_F(Coordinates, ValidateChecksInstancesBuiltInMemory) {
  Instance instance;
  instance.waypoints = Points::Zero(3, 2);
  instance.waypoints(2, 1) = 1e151;
  EXPECT_EQ(error_of([&] { validate(instance, "mem"); }), "mem: waypoint 2 y 1e+151 is out of range (|value| <= 1e+150)");
  instance.waypoints(2, 1) = 0;
  instance.starts = Points::Zero(1, 2);
  instance.starts(0, 0) = std::numeric_limits<double>::quiet_NaN();
  EXPECT_EQ(error_of([&] { validate(instance, "mem"); }), "mem: start 0 x is NaN");
}

// Distances of points 1e-300 apart underflow to 0: refused rather than reported as a cost of 0.
TEST_F(Coordinates, ATinyNonZeroExtentIsRefusedButCoincidentPointsAreNot) {
  expect_has(error_of([&] { load_csv(file("tiny.csv", "0,0\n1e-300,0\n0,1e-300\n")); }),
             {"tiny.csv: the points span only 1e-300", "at least 1e-150"});
  EXPECT_EQ(load_csv(file("same.csv", "5,5\n5,5\n")).size(), 2);
  EXPECT_EQ(load_csv(file("small.csv", "0,0\n1e-150,0\n")).size(), 2);
  // Starts count: a dock 1e-200 from a single waypoint is as unmeasurable.
  Instance instance;
  instance.waypoints = Points::Zero(1, 2);
  instance.starts = Points::Constant(1, 2, 1e-200);
  expect_has(error_of([&] { validate(instance, "docks"); }), {"docks: the points span only 1e-200"});
}

}  // namespace
}  // namespace mrta
