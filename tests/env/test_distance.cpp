// TSPLIB 95 distance functions and the distance matrix, dense or computed on the fly.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <utility>
#include <vector>

#include "env/distance.hpp"
#include "env/error.hpp"
#include "env/rng.hpp"

namespace mrta {
namespace {

double d(EdgeWeightType type, double xi, double yi, double xj, double yj) {
  return tsplib_distance(type, xi, yi, xj, yj);
}

TEST(DistanceTsplib, Euc2dRoundsToTheNearestInteger) {
  EXPECT_EQ(d(EdgeWeightType::euc_2d, 0, 0, 3, 4), 5.0);
  EXPECT_EQ(d(EdgeWeightType::euc_2d, 0, 0, 1, 1), 1.0);      // 1.414
  EXPECT_EQ(d(EdgeWeightType::euc_2d, 0, 0, 1.5, 0), 2.0);    // nint rounds halves up
  EXPECT_EQ(d(EdgeWeightType::euc_2d, 0, 0, 2.49, 0), 2.0);
  EXPECT_EQ(d(EdgeWeightType::euc_2d, 7, 7, 7, 7), 0.0);
}

TEST(DistanceTsplib, Ceil2dRoundsUp) {
  EXPECT_EQ(d(EdgeWeightType::ceil_2d, 0, 0, 1, 1), 2.0);
  EXPECT_EQ(d(EdgeWeightType::ceil_2d, 0, 0, 3, 4), 5.0);     // exact stays exact
  EXPECT_EQ(d(EdgeWeightType::ceil_2d, 0, 0, 0.1, 0), 1.0);
}

// ATT: r = sqrt((dx² + dy²) / 10), t = nint(r), t + 1 when t < r.
TEST(DistanceTsplib, AttIsPseudoEuclidean) {
  EXPECT_EQ(d(EdgeWeightType::att, 0, 0, 10, 0), 4.0);   // r = 3.162: t = 3 < r
  EXPECT_EQ(d(EdgeWeightType::att, 0, 0, 30, 40), 16.0); // r = 15.81: t = 16 >= r
  EXPECT_EQ(d(EdgeWeightType::att, 0, 0, 9, 3), 3.0);    // r = 3 exactly
  EXPECT_EQ(d(EdgeWeightType::att, 5, 5, 5, 5), 0.0);
}

// burma14 (GEO, DDD.MM coordinates) and its optimal tour, published length 3323.
TEST(DistanceTsplib, GeoGivesTheBurma14Optimum) {
  const double burma14[14][2] = {{16.47, 96.10}, {16.47, 94.44}, {20.09, 92.54}, {22.39, 93.37}, {25.23, 97.24},
                                 {22.00, 96.05}, {20.47, 97.02}, {17.20, 96.29}, {16.30, 97.38}, {14.05, 98.12},
                                 {16.53, 97.38}, {21.52, 95.59}, {19.41, 97.13}, {20.09, 94.55}};
  const int tour[14] = {1, 2, 14, 3, 4, 5, 6, 12, 7, 13, 8, 11, 9, 10};
  double length = 0.0;
  for (int i = 0; i < 14; ++i) {
    const auto& a = burma14[tour[i] - 1];
    const auto& b = burma14[tour[(i + 1) % 14] - 1];
    length += d(EdgeWeightType::geo, a[0], a[1], b[0], b[1]);
  }
  EXPECT_EQ(length, 3323.0);
}

TEST(DistanceTsplib, GeoIsSymmetricAndZeroOnItself) {
  EXPECT_EQ(d(EdgeWeightType::geo, 16.47, 96.10, 16.47, 96.10), 0.0);
  EXPECT_EQ(d(EdgeWeightType::geo, 16.47, 96.10, -33.52, 151.13), d(EdgeWeightType::geo, -33.52, 151.13, 16.47, 96.10));
}

TEST(DistanceMatrix, EuclideanIsSymmetricWithAZeroDiagonal) {
  Points points(3, 2);
  points << 0, 0, 3, 4, 1, 1;
  const DistanceMatrix m(points);
  ASSERT_EQ(m.size(), 3);
  for (int i = 0; i < 3; ++i) {
    EXPECT_EQ(m(i, i), 0.0);
    for (int j = 0; j < 3; ++j) EXPECT_EQ(m(i, j), m(j, i));
  }
  EXPECT_EQ(m(0, 1), 5.0);
  EXPECT_EQ(m(0, 2), std::sqrt(2.0));  // real distances, not rounded
}

TEST(DistanceMatrix, TsplibMetricUsesTheEdgeWeightType) {
  Points points(2, 2);
  points << 0, 0, 1, 1;
  EXPECT_EQ(DistanceMatrix(points, Metric::tsplib, EdgeWeightType::euc_2d)(0, 1), 1.0);
  EXPECT_EQ(DistanceMatrix(points, Metric::tsplib, EdgeWeightType::ceil_2d)(0, 1), 2.0);
}

TEST(DistanceMatrix, ParsesMetricNames) {
  EXPECT_EQ(parse_metric("euclidean"), Metric::euclidean);
  EXPECT_EQ(parse_metric("tsplib"), Metric::tsplib);
  try {
    parse_metric("manhattan");
    ADD_FAILURE() << "no mrta::Error thrown";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("'manhattan'"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("euclidean, tsplib"), std::string::npos) << e.what();
  }
}

// Points spread over a large range with a few duplicates, the kind that would
// show a difference in the last bit.
Points awkward_points(int n, std::uint64_t seed) {
  Pcg64 rng(seed);
  Points points(n, 2);
  for (int i = 0; i < n; ++i) points.row(i) << 1e4 * rng.uniform() - 3e3, 7.0 * rng.uniform() + 1e3;
  for (int i = 5; i < n; i += 97) points.row(i) = points.row(i - 5);
  return points;
}

// What the dense matrix held before distances were computed on the fly: the
// upper triangle from these very expressions, the lower one a copy.
double dense_entry(const Points& p, int i, int j, Metric metric, EdgeWeightType type) {
  if (i > j) std::swap(i, j);
  return metric == Metric::euclidean ? (p.row(i) - p.row(j)).norm()
                                     : tsplib_distance(type, p(i, 0), p(i, 1), p(j, 0), p(j, 1));
}

TEST(DistanceMatrix, DenseUpToTheLimitThenComputedWithTheSameBits) {
  const int n = DistanceMatrix::dense_limit + 300;
  const Points points = awkward_points(n, 3);
  const struct {
    Metric metric;
    EdgeWeightType type;
  } kinds[] = {{Metric::euclidean, EdgeWeightType::euc_2d}, {Metric::tsplib, EdgeWeightType::euc_2d},
               {Metric::tsplib, EdgeWeightType::ceil_2d}, {Metric::tsplib, EdgeWeightType::att},
               {Metric::tsplib, EdgeWeightType::geo}};
  Pcg64 rng(5);
  for (const auto& kind : kinds) {
    const DistanceMatrix computed(points, kind.metric, kind.type);
    const DistanceMatrix dense(points.topRows(DistanceMatrix::dense_limit), kind.metric, kind.type);
    ASSERT_FALSE(computed.dense());
    ASSERT_TRUE(dense.dense());
    ASSERT_EQ(computed.size(), n);
    ASSERT_NE(computed.coordinates(), nullptr);
    for (int s = 0; s < 20000; ++s) {
      const int i = static_cast<int>(rng.below(static_cast<std::uint64_t>(n)));
      const int j = s % 50 == 0 ? i : static_cast<int>(rng.below(static_cast<std::uint64_t>(n)));
      const double expected = dense_entry(points, i, j, kind.metric, kind.type);
      // EXPECT_EQ on doubles: the same bits, not merely close.
      ASSERT_EQ(computed(i, j), expected) << i << "-" << j;
      ASSERT_EQ(computed(j, i), expected);
      if (i < DistanceMatrix::dense_limit && j < DistanceMatrix::dense_limit) {
        ASSERT_EQ(dense(i, j), expected);
      }
    }
    // Every pair of a few nodes, and the bound over them.
    const int limit = DistanceMatrix::dense_limit;
    const std::vector<int> nodes = {0, 7, 99, n - 1, n / 2, 5, limit - 1, limit};
    double largest = 0.0;
    for (const int i : nodes)
      for (const int j : nodes) largest = std::max(largest, computed(i, j));
    EXPECT_GE(computed.bound(nodes), largest);
    EXPECT_GE(dense.bound(std::vector<int>{0, 7, 99, limit - 1}), dense(0, limit - 1));
  }
}

TEST(DistanceMatrix, GivenEntriesStayDenseWithoutCoordinates) {
  const DistanceMatrix given = DistanceMatrix::from_entries(2, {0.0, 3.5, 3.5, 0.0}, "test");
  EXPECT_TRUE(given.dense());
  EXPECT_EQ(given.coordinates(), nullptr);
  EXPECT_EQ(given(0, 1), 3.5);
  EXPECT_THROW(given.bound(std::vector<int>{0, 1}), Error);
}

TEST(DistanceMatrix, FarBeyondTheOldCapInLinearMemory) {
  const Points points = awkward_points(200'000, 9);  // a dense matrix would need 320 GB
  const DistanceMatrix dist(points);
  EXPECT_FALSE(dist.dense());
  EXPECT_EQ(dist(199'999, 3), dense_entry(points, 3, 199'999, Metric::euclidean, EdgeWeightType::euc_2d));
}

}  // namespace
}  // namespace mrta
