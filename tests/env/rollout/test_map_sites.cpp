// The site pool of a map: the scenario's waypoints first, lattice sites only
// where a robot can stand and get to, distances that agree with the
// scenario's own grid distances, and clear errors.
#include <gtest/gtest.h>

#include "env/rollout/map_sites.hpp"
#include "test_support.hpp"

namespace mrta::rollout {

namespace {
Scenario warehouse() { return load_scenario(test::source_file("docs/scenarios/warehouse.json")); }
}  // namespace

TEST(MapSites, WaypointsFirstThenFreeReachableLatticeSites) {
  const Scenario s = warehouse();
  MapSitesDef def;
  def.with_starts = true;
  def.spacing = 1.0;
  WorkerPool workers(2);
  const SitePool pool = map_site_pool(s, def, "warehouse.json", &workers);
  ASSERT_GT(pool.size(), 17 + 100);
  ASSERT_LT(pool.size(), 17 + 20 * 12);  // racks and walls take some of the 20 x 12 lattice
  for (int i = 0; i < 17; ++i) {
    EXPECT_EQ(pool.sites(i, 0), s.waypoints[static_cast<std::size_t>(i)].x);
    EXPECT_EQ(pool.sites(i, 1), s.waypoints[static_cast<std::size_t>(i)].y);
  }
  const OccupancyGrid grid(s, def.grid);
  for (int i = 0; i < pool.size(); ++i) EXPECT_TRUE(grid.free_at({pool.sites(i, 0), pool.sites(i, 1)})) << i;
  EXPECT_EQ(pool.starts.rows(), 3);
  EXPECT_EQ(pool.distances.size(), pool.size() + 3);
  EXPECT_EQ(pool.frame.scale, 20.0);
  EXPECT_EQ(pool.frame.offset, Eigen::RowVector2d(0, 0));

  // Between the waypoints and the docks the pool's distances are the driven
  // path lengths within field_distances' measured bound.
  const DistanceMatrix driven = grid_distances(s, grid, true, "warehouse.json");
  for (int i = 0; i < 20; ++i)
    for (int j = 0; j < 20; ++j) {
      const int pi = i < 17 ? i : pool.size() + i - 17, pj = j < 17 ? j : pool.size() + j - 17;
      EXPECT_NEAR(pool.distances(pi, pj), driven(i, j), 0.037 * driven(i, j)) << i << "-" << j;
    }
}

TEST(MapSites, ProgressCountsEveryNodesDistancesOnceInOrderAndChangesNothing) {
  const Scenario s = warehouse();
  MapSitesDef def;
  def.spacing = 2.0;
  std::vector<std::pair<int, int>> calls;
  def.progress = [&](int done, int total) { calls.emplace_back(done, total); };  // serialised by the pool
  WorkerPool workers(2);
  const SitePool pool = map_site_pool(s, def, "warehouse.json", &workers);
  ASSERT_EQ(static_cast<int>(calls.size()), pool.size());
  for (std::size_t i = 0; i < calls.size(); ++i) {
    EXPECT_EQ(calls[i].first, static_cast<int>(i) + 1);
    EXPECT_EQ(calls[i].second, pool.size());
  }
  MapSitesDef quiet = def;
  quiet.progress = nullptr;
  const SitePool same = map_site_pool(s, quiet, "warehouse.json", &workers);
  for (int i = 0; i < pool.size(); ++i)
    for (int j = 0; j < pool.size(); ++j) ASSERT_EQ(pool.distances(i, j), same.distances(i, j)) << i << "-" << j;
  // Euclidean distances take no time: no progress.
  calls.clear();
  def.grid_distances = false;
  map_site_pool(s, def, "warehouse.json");
  EXPECT_TRUE(calls.empty());
}

TEST(MapSites, EuclideanPoolAndAPocketNoRobotCanReach) {
  // A closed box of walls around (7, 3): its inside is free but unreachable.
  const Scenario s = parse_scenario(nlohmann::json::parse(R"({"workspace": {"width": 10, "height": 6},
    "obstacles": [{"type": "rectangle", "center": [7, 4.6], "size": [3, 0.2]},
                  {"type": "rectangle", "center": [7, 1.4], "size": [3, 0.2]},
                  {"type": "rectangle", "center": [5.6, 3], "size": [0.2, 3.4]},
                  {"type": "rectangle", "center": [8.4, 3], "size": [0.2, 3.4]}],
    "robots": [{"x": 1, "y": 1}], "waypoints": [{"x": 2, "y": 3}]})"), "box.json");
  MapSitesDef def;
  def.spacing = 1.0;
  def.grid_distances = false;
  const SitePool pool = map_site_pool(s, def, "box.json");
  for (int i = 0; i < pool.size(); ++i) {
    const bool inside = pool.sites(i, 0) > 5.6 && pool.sites(i, 0) < 8.4 && pool.sites(i, 1) > 1.4 && pool.sites(i, 1) < 4.6;
    EXPECT_FALSE(inside) << pool.sites(i, 0) << ", " << pool.sites(i, 1);
  }
  EXPECT_DOUBLE_EQ(pool.distances(0, 1), (pool.sites.row(0) - pool.sites.row(1)).norm());
  def.grid_distances = true;
  const SitePool grid_pool = map_site_pool(s, def, "box.json");  // every site reachable: no error
  EXPECT_EQ(grid_pool.size(), pool.size());
}

TEST(MapSites, BadSpacingOrTooManySitesAreErrorsNamingTheFile) {
  const Scenario s = warehouse();
  MapSitesDef def;
  def.spacing = 0.0;
  EXPECT_NE(test::error_of([&] { map_site_pool(s, def, "w.json"); }).find("w.json: site spacing must be a positive"),
            std::string::npos);
  def.spacing = 0.05;
  EXPECT_NE(test::error_of([&] { map_site_pool(s, def, "w.json"); }).find("use a larger spacing"), std::string::npos);
}

}  // namespace mrta::rollout
