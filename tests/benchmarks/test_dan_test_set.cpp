#include <gtest/gtest.h>

#include "benchmarks/suite/dan_test_set.hpp"
#include "test_support.hpp"

namespace mrta::bench {

namespace {
// Coordinates summed row by row (x, then y), in this order, as Python's
// float additions over the float32 values converted to double.
double sequential_sum(const Points& points) {
  double sum = 0.0;
  for (int i = 0; i < points.rows(); ++i) {
    sum += points(i, 0);
    sum += points(i, 1);
  }
  return sum;
}
}  // namespace

// Expected values printed once by NumPy 1.24.2: numpy.random.seed(i); d = numpy.random.rand(1, 1, 2);
// t = numpy.random.rand(1, n - 1, 2); then numpy.float32(...) of each value, as a Python float.
TEST(DanTestSet, DepotAndTargetsMatchNumpyLegacySeeding) {
  const Instance first = dan_instance(50, 0);
  ASSERT_EQ(first.size(), 50);
  EXPECT_EQ(first.name, "dan-n50-i0");
  EXPECT_EQ(first.waypoints(0, 0), 0.54881352186203);  // depot: float32(0.5488135039273248)
  EXPECT_EQ(first.waypoints(0, 1), 0.7151893377304077);
  EXPECT_EQ(first.waypoints(1, 0), 0.6027633547782898);  // first target
  EXPECT_EQ(first.waypoints(1, 1), 0.5448831915855408);
  EXPECT_EQ(first.waypoints(49, 0), 0.8289400339126587);  // last target
  EXPECT_EQ(first.waypoints(49, 1), 0.004695476032793522);
  EXPECT_EQ(sequential_sum(first.waypoints), 47.27938365470618);

  const Instance second = dan_instance(50, 1);
  EXPECT_EQ(second.waypoints(0, 0), 0.4170219898223877);
  EXPECT_EQ(second.waypoints(1, 0), 0.00011437481589382514);
  EXPECT_EQ(second.waypoints(49, 1), 0.6171449422836304);

  const Instance last = dan_instance(50, 499);
  EXPECT_EQ(last.waypoints(0, 0), 0.9538107514381409);
  EXPECT_EQ(last.waypoints(49, 0), 0.20859655737876892);
  EXPECT_EQ(last.waypoints(49, 1), 0.7787015438079834);

  const Instance large = dan_instance(200, 499);
  EXPECT_EQ(large.waypoints(199, 0), 0.33342087268829346);
  EXPECT_EQ(large.waypoints(199, 1), 0.6957508325576782);
  EXPECT_EQ(sequential_sum(large.waypoints), 203.88200593239162);
}

TEST(DanTestSet, ALargerInstanceExtendsTheSmallerOne) {
  // One stream per seed: the n=50 instance is the first 50 waypoints of n=100.
  const Instance small = dan_instance(50, 7), large = dan_instance(100, 7);
  EXPECT_EQ(large.waypoints.topRows(50), small.waypoints);
}

TEST(DanTestSet, OutOfRangeIsAClearError) {
  EXPECT_NE(test::error_of([] { dan_instance(1, 0); }).find("n = 1"), std::string::npos);
  EXPECT_NE(test::error_of([] { dan_instance(50, 500); }).find("instance 500 does not exist"), std::string::npos);
  EXPECT_NE(test::error_of([] { dan_instance(50, -1); }).find("instance -1"), std::string::npos);
}

}  // namespace mrta::bench
