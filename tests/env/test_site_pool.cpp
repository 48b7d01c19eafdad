// Site pools: distinct uniform draws, sub-matrices in the frame's units, and
// pools whose distances do not cover their nodes rejected.
#include <gtest/gtest.h>

#include <set>

#include "env/error.hpp"
#include "env/site_pool.hpp"
#include "test_support.hpp"

namespace mrta {

namespace {
// Five sites on a line 0, 1, ..., 4 m and one dock at 10 m; the frame divides by 4.
SitePool line_pool() {
  SitePool pool;
  pool.name = "line";
  pool.sites = Points(5, 2);
  pool.sites << 0, 0, 1, 0, 2, 0, 3, 0, 4, 0;
  pool.starts = Points(1, 2);
  pool.starts << 10, 0;
  Points all(6, 2);
  all << pool.sites, pool.starts;
  pool.distances = DistanceMatrix(all);
  pool.frame.scale = 4.0;
  return pool;
}
}  // namespace

TEST(SitePool, DrawsDistinctSitesUniformlyAndReproducibly) {
  const SitePool pool = line_pool();
  std::vector<int> picked(5, 0);
  Pcg64 rng(7);
  for (int draw = 0; draw < 5000; ++draw) {
    const std::vector<int> sites = draw_sites(pool, 2, rng);
    ASSERT_EQ(sites.size(), 2u);
    EXPECT_NE(sites[0], sites[1]);
    for (int s : sites) ++picked[static_cast<std::size_t>(s)];
  }
  // Each site is in 2/5 of the draws: 2000 expected, SD about 35.
  for (int count : picked) EXPECT_NEAR(count, 2000, 200);
  Pcg64 a(11), b(11);
  EXPECT_EQ(draw_sites(pool, 5, a), draw_sites(pool, 5, b));
  std::vector<int> all = draw_sites(pool, 5, a);
  EXPECT_EQ(std::set<int>(all.begin(), all.end()).size(), 5u);
}

TEST(SitePool, DistancesAreTheSubMatrixInFrameUnits) {
  const SitePool pool = line_pool();
  const DistanceMatrix d = site_distances(pool, {4, 1}, false);
  ASSERT_EQ(d.size(), 2);
  EXPECT_DOUBLE_EQ(d(0, 1), 3.0 / 4.0);
  const DistanceMatrix with_dock = site_distances(pool, {4, 1}, true);
  ASSERT_EQ(with_dock.size(), 3);
  EXPECT_DOUBLE_EQ(with_dock(0, 2), 6.0 / 4.0);
  EXPECT_DOUBLE_EQ(with_dock(2, 1), 9.0 / 4.0);
}

TEST(SitePool, BadDrawsAndPoolsAreErrorsNamingThePool) {
  SitePool pool = line_pool();
  Pcg64 rng(1);
  EXPECT_NE(test::error_of([&] { draw_sites(pool, 6, rng); }).find("line: cannot draw 6 distinct waypoints from 5 sites"),
            std::string::npos);
  EXPECT_THROW(draw_sites(pool, 0, rng), Error);
  pool.starts = Points(0, 2);  // 6 distance rows for 5 nodes
  EXPECT_NE(test::error_of([&] { validate(pool); }).find("line: the site pool has 6 distance rows"), std::string::npos);
}

}  // namespace mrta
