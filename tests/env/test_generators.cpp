// Seeded generators: NumPy-exact uniform instances, Gaussian-blob clustered ones,
// and the training distributions drawn from them.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstring>
#include <limits>
#include <set>

#include "env/error.hpp"
#include "env/generators.hpp"

namespace mrta {
namespace {

bool same_bytes(const Points& a, const Points& b) {
  return a.rows() == b.rows() && std::memcmp(a.data(), b.data(), sizeof(double) * a.size()) == 0;
}

// Root-mean-square distance from each point to its nearest centre.
double rms_to_nearest(const Points& points, const Points& centres) {
  double sum = 0.0;
  for (Eigen::Index i = 0; i < points.rows(); ++i)
    sum += (centres.rowwise() - points.row(i)).rowwise().squaredNorm().minCoeff();
  return std::sqrt(sum / static_cast<double>(points.rows()));
}

// The centres clustered_instance draws first (documented in generators.hpp).
Points centres_of(std::uint64_t seed, int clusters) {
  Pcg64 rng(seed);
  return uniform_points(clusters, rng);
}

// ---------------------------------------------------------------- uniform

// numpy.random.default_rng(1234).random((3, 2))
TEST(UniformGenerator, MatchesNumpyDefaultRng) {
  const Instance instance = uniform_instance(3, 1234);
  Points expected(3, 2);
  expected << 0.9766997666981422, 0.3801957350196178,  //
      0.9232462337639554, 0.2616924238635442,          //
      0.31909705841419755, 0.11809123296664281;
  ASSERT_EQ(instance.size(), 3);
  for (int i = 0; i < 3; ++i)
    for (int c = 0; c < 2; ++c) EXPECT_EQ(instance.waypoints(i, c), expected(i, c)) << "row " << i << " col " << c;
}

TEST(UniformGenerator, NamesTheInstance) {
  EXPECT_EQ(uniform_instance(3, 1234).name, "uniform-n3-s1234");
  EXPECT_EQ(uniform_instance(100, 0).name, "uniform-n100-s0");
}

TEST(UniformGenerator, SameSeedSameBytesDifferentSeedsDiffer) {
  EXPECT_TRUE(same_bytes(uniform_instance(500, 42).waypoints, uniform_instance(500, 42).waypoints));
  EXPECT_FALSE(same_bytes(uniform_instance(500, 42).waypoints, uniform_instance(500, 43).waypoints));
}

TEST(UniformGenerator, FillsTheUnitSquareEvenly) {
  const Points points = uniform_instance(10000, 5).waypoints;
  EXPECT_GE(points.minCoeff(), 0.0);
  EXPECT_LT(points.maxCoeff(), 1.0);
  // Each axis mean is 0.5 with standard error 0.29/100: 0.015 is five of them.
  EXPECT_NEAR(points.col(0).mean(), 0.5, 0.015);
  EXPECT_NEAR(points.col(1).mean(), 0.5, 0.015);
}

TEST(UniformGenerator, PointsContinueTheCallersStream) {
  Pcg64 split(9), whole(9);
  const Points first = uniform_points(2, split);
  const Points second = uniform_points(3, split);
  const Points all = uniform_points(5, whole);
  EXPECT_EQ(first, all.topRows(2));
  EXPECT_EQ(second, all.bottomRows(3));
  EXPECT_EQ(uniform_points(0, whole).rows(), 0);
}

TEST(UniformGenerator, RejectsBadSizes) {
  Pcg64 rng(1);
  EXPECT_THROW(uniform_points(-1, rng), Error);
  EXPECT_THROW(uniform_instance(0, 1), Error);
}

// ---------------------------------------------------------------- clustered

TEST(ClusteredGenerator, NamesTheInstance) {
  EXPECT_EQ(clustered_instance(50, 9, {4, 0.02}).name, "clustered-n50-c4-s9");
  EXPECT_EQ(clustered_instance(10, 0).name, "clustered-n10-c3-s0");
}

TEST(ClusteredGenerator, SameSeedSameBytesDifferentSeedsDiffer) {
  EXPECT_TRUE(same_bytes(clustered_instance(300, 3).waypoints, clustered_instance(300, 3).waypoints));
  EXPECT_FALSE(same_bytes(clustered_instance(300, 3).waypoints, clustered_instance(300, 4).waypoints));
}

// A 2-D Gaussian blob of per-axis deviation s has RMS radius sqrt(2)·s; uniform
// points around the same centres sit several times farther out.
TEST(ClusteredGenerator, PointsSitCloserToTheirCentresThanUniformOnes) {
  const ClusteredDef def{3, 0.05};
  const Points centres = centres_of(11, def.clusters);
  const double clustered = rms_to_nearest(clustered_instance(3000, 11, def).waypoints, centres);
  const double uniform = rms_to_nearest(uniform_instance(3000, 11).waypoints, centres);
  EXPECT_GT(clustered, 0.8 * std::sqrt(2.0) * def.spread);
  EXPECT_LT(clustered, 1.05 * std::sqrt(2.0) * def.spread);
  EXPECT_GT(uniform, 3.0 * clustered);
}

TEST(ClusteredGenerator, SpreadScalesTheBlobs) {
  const Points centres = centres_of(2, 3);
  const double tight = rms_to_nearest(clustered_instance(2000, 2, {3, 0.01}).waypoints, centres);
  const double loose = rms_to_nearest(clustered_instance(2000, 2, {3, 0.05}).waypoints, centres);
  EXPECT_NEAR(tight / loose, 0.2, 0.03);
}

// With a tiny spread each point's centre is unambiguous: the choice must be uniform.
TEST(ClusteredGenerator, PicksCentresUniformly) {
  const int n = 4000, clusters = 4;
  const Points centres = centres_of(21, clusters);
  const Points points = clustered_instance(n, 21, {clusters, 1e-6}).waypoints;
  Eigen::VectorXi counts = Eigen::VectorXi::Zero(clusters);
  for (int i = 0; i < n; ++i) {
    Eigen::Index nearest = 0;
    (centres.rowwise() - points.row(i)).rowwise().squaredNorm().minCoeff(&nearest);
    ++counts(nearest);
  }
  // Binomial(4000, 1/4): standard deviation 27; allow five.
  for (int c = 0; c < clusters; ++c) EXPECT_NEAR(counts(c), n / clusters, 137) << "cluster " << c;
}

TEST(ClusteredGenerator, RejectsBadDefinitions) {
  EXPECT_THROW(clustered_instance(0, 1), Error);
  EXPECT_THROW(clustered_instance(10, 1, {0, 0.05}), Error);
  EXPECT_THROW(clustered_instance(10, 1, {-2, 0.05}), Error);
  EXPECT_THROW(clustered_instance(10, 1, {3, 0.0}), Error);
  EXPECT_THROW(clustered_instance(10, 1, {3, -0.1}), Error);
  EXPECT_THROW(clustered_instance(10, 1, {3, std::numeric_limits<double>::quiet_NaN()}), Error);
  EXPECT_THROW(clustered_instance(10, 1, {3, std::numeric_limits<double>::infinity()}), Error);
}

// ---------------------------------------------------------------- training distributions

TEST(Distributions, NamesRoundTripAndAnUnknownOneListsThem) {
  for (const char* name : {"uniform", "clustered", "mixed", "apart", "varied"})
    EXPECT_EQ(to_string(parse_distribution(name)), name);
  try {
    parse_distribution("blobs");
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_STREQ(e.what(), "unknown distribution 'blobs' (known: uniform, clustered, mixed, apart, varied)");
  }
}

// apart is the clustered draw with waypoint 0 drawn again, uniform, after it.
TEST(Distributions, ApartIsClusteredWithWaypointZeroRedrawnUniform) {
  for (std::uint64_t seed : {1u, 2u, 3u}) {
    Pcg64 expected_rng(seed), rng(seed);
    const Points blobs = draw_points(Distribution::clustered, 60, expected_rng);
    const double x = expected_rng.uniform(), y = expected_rng.uniform();
    Distribution drawn = Distribution::uniform;
    const Points points = draw_points(Distribution::apart, 60, rng, &drawn);
    EXPECT_EQ(drawn, Distribution::apart);
    EXPECT_TRUE(same_bytes(points.bottomRows(59), blobs.bottomRows(59))) << seed;
    EXPECT_EQ(points(0, 0), x);
    EXPECT_EQ(points(0, 1), y);
    EXPECT_NE(points(0, 0), blobs(0, 0));
    EXPECT_EQ(rng(), expected_rng());  // the same stream position after
  }
  Pcg64 rng(4);
  EXPECT_EQ(draw_points(Distribution::apart, 0, rng).rows(), 0);
}

// varied draws one side per instance, a third each, then exactly that side's draw.
TEST(Distributions, VariedDrawsUniformClusteredOrApart) {
  std::set<Distribution> sides;
  int apart = 0;
  constexpr int instances = 300;
  for (std::uint64_t seed = 0; seed < instances; ++seed) {
    Pcg64 rng(seed), replay(seed);
    Distribution drawn = Distribution::varied;
    const Points points = draw_points(Distribution::varied, 30, rng, &drawn);
    constexpr std::array choices{Distribution::uniform, Distribution::clustered, Distribution::apart};
    const Distribution side = choices[replay.below(3)];
    EXPECT_EQ(drawn, side) << seed;
    EXPECT_TRUE(same_bytes(points, draw_points(side, 30, replay))) << seed;
    sides.insert(drawn);
    apart += drawn == Distribution::apart;
  }
  EXPECT_EQ(sides.size(), 3u);
  EXPECT_GT(apart, instances / 4);
  EXPECT_LT(apart, instances * 5 / 12);
}

}  // namespace
}  // namespace mrta
