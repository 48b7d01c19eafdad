// `mrta export nav2`: the per-robot YAML files a Nav2 FollowWaypoints client
// loads, and that they hold the legs the rollout drives. ROS 2 is not here, so
// the files' content and schema are checked.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>

#include "env/rollout/nav2_export.hpp"
#include "env/rollout/rollout.hpp"
#include "test_support.hpp"

namespace mrta::rollout {

namespace {
std::string slurp(const std::filesystem::path& path) {
  std::ifstream in(path);
  return {std::istreambuf_iterator<char>(in), {}};
}
const char* two_robots = R"({"name": "yard", "workspace": {"width": 6, "height": 4},
  "robots": [{"x": 1, "y": 1, "yaw_deg": 90}, {"x": 5, "y": 1}],
  "waypoints": [{"x": 3, "y": 1}, {"x": 3, "y": 3, "heading_deg": 180}, {"x": 5, "y": 3}]})";

struct Yard {
  Scenario scenario = parse_scenario(nlohmann::json::parse(two_robots), "yard.json");
  OccupancyGrid grid{scenario, RolloutDef{}.grid};
  RolloutPlan plan_of(const std::string& text) const {
    return parse_plan(nlohmann::json::parse(text), "plan.json", scenario);
  }
  std::vector<ExportPose> poses(const RolloutPlan& plan, int robot) const {
    return export_poses(scenario, robot_legs(scenario, plan, grid, robot), robot);
  }
};
}  // namespace

TEST(Nav2Export, PosesInOrderWithHeadingsAsQuaternions) {
  const Yard yard;
  const RolloutPlan plan = yard.plan_of(R"({"routes": [[0, 1], [2]], "depot": "starts", "open": false})");
  const auto poses = yard.poses(plan, 0);
  ASSERT_EQ(poses.size(), 3u);  // two waypoints, then back to the dock
  EXPECT_EQ(poses[0].waypoint, 0);
  EXPECT_EQ(poses[2].leg, LegKind::start);
  EXPECT_NEAR(poses[0].yaw, 0.0, 1e-12);       // no heading: the way it drove in (east)
  EXPECT_NEAR(poses[1].yaw, M_PI, 1e-12);      // the required heading
  EXPECT_EQ(poses[2].waypoint, -1);
  EXPECT_NEAR(poses[2].yaw, M_PI / 2, 1e-12);  // the dock's own yaw

  const std::string expected =
      "# mrta export nav2: robot 1 of scenario \"yard\", 2 poses in visiting order.\n"
      "# \"poses\" is a list of geometry_msgs/PoseStamped: the goal of nav2_msgs/action/FollowWaypoints.\n"
      "# legs: visit = a planned waypoint, depot = out to the shared depot,\n"
      "# close = back to where the tour began (the depot or its entry waypoint), start = back to the dock.\n"
      "robot: 1\n"
      "frame_id: map\n"
      "waypoints: [2, start]\n"
      "legs: [visit, start]\n"
      "poses:\n"
      "  - header:\n"
      "      frame_id: map\n"
      "    pose:\n"
      "      position: {x: 5.0, y: 3.0, z: 0.0}\n"
      "      orientation: {x: 0.0, y: 0.0, z: 0.707106781, w: 0.707106781}\n"
      "  - header:\n"
      "      frame_id: map\n"
      "    pose:\n"
      "      position: {x: 5.0, y: 1.0, z: 0.0}\n"
      "      orientation: {x: 0.0, y: 0.0, z: 0.000000000, w: 1.000000000}\n";
  EXPECT_EQ(nav2_yaml(yard.scenario, robot_legs(yard.scenario, plan, yard.grid, 1), 1), expected);
}

TEST(Nav2Export, DepotAndLoopClosingPosesAreTheRolloutsLegs) {
  const Yard yard;
  // Shared depot 0: out to it, the tour, back to it.
  const RolloutPlan shared = yard.plan_of(R"({"routes": [[1], [2]], "depot": "0", "open": false})");
  const auto out_and_back = yard.poses(shared, 0);
  ASSERT_EQ(out_and_back.size(), 3u);
  EXPECT_EQ(out_and_back[0].leg, LegKind::depot);
  EXPECT_EQ(out_and_back[0].waypoint, 0);
  EXPECT_NEAR(out_and_back[0].yaw, 0.0, 1e-12);  // driven east into the depot
  EXPECT_EQ(out_and_back[1].leg, LegKind::visit);
  EXPECT_NEAR(out_and_back[1].yaw, M_PI, 1e-12);
  EXPECT_EQ(out_and_back[2].leg, LegKind::close);
  EXPECT_EQ(out_and_back[2].waypoint, 0);
  EXPECT_NEAR(out_and_back[2].yaw, -M_PI / 2, 1e-12);  // driven south back into it
  const std::string yaml = nav2_yaml(yard.scenario, robot_legs(yard.scenario, shared, yard.grid, 0), 0);
  EXPECT_NE(yaml.find("waypoints: [0, 1, 0]\nlegs: [depot, visit, close]\n"), std::string::npos) << yaml;

  // Free cycle 1 -> 2 -> 0 from the dock at (1, 1): entered at 0 (2 m away), closed back to 0.
  const RolloutPlan free = yard.plan_of(R"({"routes": [[1, 2, 0], []], "depot": "none", "open": false})");
  const auto cycle = yard.poses(free, 0);
  ASSERT_EQ(cycle.size(), 4u);
  EXPECT_EQ(cycle[0].waypoint, 0);
  EXPECT_EQ(cycle[3].leg, LegKind::close);
  EXPECT_EQ(cycle[3].waypoint, 0);
  EXPECT_NEAR(cycle[3].yaw, -3 * M_PI / 4, 1e-12);  // from waypoint 2 at (5, 3) to (3, 1)
  EXPECT_TRUE(yard.poses(free, 1).empty());  // nothing to do: it stays docked
  EXPECT_NE(nav2_yaml(yard.scenario, robot_legs(yard.scenario, free, yard.grid, 1), 1).find("poses: []\n"), std::string::npos);

  // The rollout drives exactly these legs.
  for (const RolloutPlan& plan : {shared, free}) {
    const Report report = run_rollout(yard.scenario, plan);
    for (int k = 0; k < 2; ++k) {
      const auto poses = yard.poses(plan, k);
      const auto& legs = report.robots[static_cast<std::size_t>(k)].legs;
      ASSERT_EQ(legs.size(), poses.size()) << k;
      for (std::size_t i = 0; i < legs.size(); ++i) {
        EXPECT_EQ(legs[i].kind, poses[i].leg) << k << " " << i;
        EXPECT_EQ(legs[i].waypoint, poses[i].waypoint) << k << " " << i;
        EXPECT_EQ(legs[i].target.x, poses[i].x);
        EXPECT_EQ(legs[i].target.y, poses[i].y);
      }
    }
    EXPECT_TRUE(report.all_visited) << to_json(report).dump();
  }
}

TEST(Nav2Export, CommandWritesOneSchemaValidFilePerRobot) {
  const auto dir = test::scratch_dir("nav2-export");
  std::ofstream(dir / "yard.json") << two_robots;
  std::ofstream(dir / "plan.json") << R"({"routes": [[1, 0], [2]], "depot": "starts", "open": true})";
  const auto r = test::run_cli("export nav2 --plan '" + (dir / "plan.json").string() + "' --scenario '" +
                               (dir / "yard.json").string() + "' --out '" + (dir / "out").string() + "'");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  for (int k = 0; k < 2; ++k) {
    const std::string yaml = slurp(dir / "out" / ("robot_" + std::to_string(k) + ".yaml"));
    ASSERT_FALSE(yaml.empty()) << k;
    EXPECT_NE(yaml.find("robot: " + std::to_string(k) + "\nframe_id: map\n"), std::string::npos);
    // Schema: every pose is a PoseStamped in the map frame with a unit quaternion about z.
    std::size_t poses = 0, at = 0;
    while ((at = yaml.find("  - header:\n      frame_id: map\n    pose:\n      position: {x: ", at)) != std::string::npos) {
      ++poses;
      const auto o = yaml.find("orientation: {x: 0.0, y: 0.0, z: ", at);
      ASSERT_NE(o, std::string::npos);
      const double z = std::stod(yaml.substr(o + 33));
      const double w = std::stod(yaml.substr(yaml.find("w: ", o) + 3));
      EXPECT_NEAR(z * z + w * w, 1.0, 1e-8);
      at = o;
    }
    EXPECT_EQ(poses, k == 0 ? 2u : 1u);  // open tours: no return pose
  }
  EXPECT_NE(slurp(dir / "out" / "robot_0.yaml").find("waypoints: [1, 0]\nlegs: [visit, visit]\n"), std::string::npos);

  // A free cycle, with the entry picked on a finer grid: robot 1 at (5, 1) enters at 2 and closes back to it.
  std::ofstream(dir / "free.json") << R"({"routes": [[0], [1, 2]], "depot": "none", "open": false})";
  const auto free = test::run_cli("export nav2 --plan '" + (dir / "free.json").string() + "' --scenario '" +
                                  (dir / "yard.json").string() + "' --out '" + (dir / "free").string() +
                                  "' --grid-resolution 0.05");
  ASSERT_EQ(free.exit_code, 0) << free.err;
  EXPECT_NE(free.out.find("robot 1, 2 waypoints in 3 poses"), std::string::npos) << free.out;
  EXPECT_NE(slurp(dir / "free" / "robot_1.yaml").find("waypoints: [2, 1, 2]\nlegs: [visit, visit, close]\n"),
            std::string::npos);

  const auto bad = test::run_cli("export nav2 --plan '" + (dir / "plan.json").string() + "' --scenario '" +
                                 (dir / "missing.json").string() + "' --out '" + (dir / "out").string() + "'");
  EXPECT_EQ(bad.exit_code, 2);
  EXPECT_NE(bad.err.find("missing.json"), std::string::npos) << bad.err;
}

}  // namespace mrta::rollout
