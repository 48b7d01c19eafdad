// `mrta export nav2`: the per-robot YAML files a Nav2 FollowWaypoints client
// loads. ROS 2 is not here, so the files' content and schema are checked.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>

#include "env/rollout/nav2_export.hpp"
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
}  // namespace

TEST(Nav2Export, PosesInOrderWithHeadingsAsQuaternions) {
  const Scenario s = parse_scenario(nlohmann::json::parse(two_robots), "yard.json");
  const RolloutPlan plan = parse_plan(nlohmann::json::parse(R"({"routes": [[0, 1], [2]], "depot": "starts", "open": false})"),
                                      "plan.json", s);
  const auto poses = export_poses(s, plan, 0);
  ASSERT_EQ(poses.size(), 3u);  // two waypoints, then back to the dock
  EXPECT_EQ(poses[0].waypoint, 0);
  EXPECT_NEAR(poses[0].yaw, 0.0, 1e-12);       // no heading: the way it drove in (east)
  EXPECT_NEAR(poses[1].yaw, M_PI, 1e-12);      // the required heading
  EXPECT_EQ(poses[2].waypoint, -1);
  EXPECT_NEAR(poses[2].yaw, M_PI / 2, 1e-12);  // the dock's own yaw

  const std::string expected =
      "# mrta export nav2: robot 1 of scenario \"yard\", 2 poses in visiting order.\n"
      "# \"poses\" is a list of geometry_msgs/PoseStamped: the goal of nav2_msgs/action/FollowWaypoints.\n"
      "robot: 1\n"
      "frame_id: map\n"
      "waypoints: [2, start]\n"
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
  EXPECT_EQ(nav2_yaml(s, plan, 1), expected);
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
  EXPECT_NE(slurp(dir / "out" / "robot_0.yaml").find("waypoints: [1, 0]\n"), std::string::npos);

  const auto bad = test::run_cli("export nav2 --plan '" + (dir / "plan.json").string() + "' --scenario '" +
                                 (dir / "missing.json").string() + "' --out '" + (dir / "out").string() + "'");
  EXPECT_EQ(bad.exit_code, 2);
  EXPECT_NE(bad.err.find("missing.json"), std::string::npos) << bad.err;
}

}  // namespace mrta::rollout
