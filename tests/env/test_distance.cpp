// TSPLIB 95 distance functions and the dense distance matrix.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "env/distance.hpp"
#include "env/error.hpp"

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

}  // namespace
}  // namespace mrta
