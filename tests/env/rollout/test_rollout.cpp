// The Box2D rollout: physics facts (time bounds, contacts or separation),
// determinism, unreachable waypoints, and `mrta rollout` / `mrta solve
// --scenario` end to end on the shipped warehouse.
#include <gtest/gtest.h>

#include <cmath>
#include <fmt/format.h>

#include <fstream>

#include "env/rollout/rollout.hpp"
#include "test_support.hpp"

namespace mrta::rollout {

namespace {
using test::run_cli;

Scenario scenario_of(const std::string& text) { return parse_scenario(nlohmann::json::parse(text), "test.json"); }
RolloutPlan plan_of(const std::string& text, const Scenario& s) {
  return parse_plan(nlohmann::json::parse(text), "plan.json", s);
}
std::filesystem::path shipped_warehouse() {
  return std::filesystem::path(__FILE__).parent_path().parent_path().parent_path().parent_path() / "docs" /
         "scenarios" / "warehouse.json";
}
std::string slurp(const std::filesystem::path& path) {
  std::ifstream in(path);
  return {std::istreambuf_iterator<char>(in), {}};
}

// Two robots sent towards each other's end of one corridor `width` metres wide.
std::string corridor(double width) {
  return fmt::format(R"({{"workspace": {{"width": 8, "height": {0}}},
    "robots": [{{"x": 0.6, "y": {1}, "yaw_deg": 0}}, {{"x": 7.4, "y": {1}, "yaw_deg": 180}}],
    "waypoints": [{{"x": 7.0, "y": {1}}}, {{"x": 1.0, "y": {1}}}]}})",
                     width, width / 2);
}
}  // namespace

TEST(Rollout, SingleRobotTakesAtLeastDistanceOverTopSpeedPlusTurns) {
  // Ahead, then a quarter turn on arrival; and one behind a quarter turn first.
  const Scenario s = scenario_of(R"({"workspace": {"width": 6, "height": 5},
    "robots": [{"x": 1, "y": 1, "yaw_deg": 0}],
    "waypoints": [{"x": 5, "y": 1, "heading_deg": 90}, {"x": 5, "y": 4}]})");
  const Report r = run_rollout(s, plan_of(R"({"routes": [[0, 1]]})", s));
  ASSERT_TRUE(r.all_visited);
  ASSERT_TRUE(r.robots[0].completion_s);
  EXPECT_EQ(r.robots[0].visited, (std::vector<int>{0, 1}));
  EXPECT_TRUE(r.collisions.empty());
  // 7 m at 0.26 m/s, a quarter turn at <= 1 rad/s (arrival at 0); the leg north needs no other turn.
  const double bound = 7.0 / 0.26 + (M_PI / 2 - 0.05) / 1.0;
  EXPECT_GE(*r.robots[0].completion_s, bound);
  EXPECT_LE(*r.robots[0].completion_s, 1.25 * bound);
  EXPECT_NEAR(r.robots[0].distance_m, 7.0, 0.3);
  EXPECT_EQ(r.makespan_s, *r.robots[0].completion_s);
}

TEST(Rollout, RequiredHeadingIsMetOnArrival) {
  const Scenario s = scenario_of(R"({"workspace": {"width": 4, "height": 4},
    "robots": [{"x": 1, "y": 1, "yaw_deg": 0}], "waypoints": [{"x": 2.5, "y": 1, "heading_deg": -135}]})");
  const Report r = run_rollout(s, plan_of(R"({"routes": [[0]]})", s));
  ASSERT_TRUE(r.all_visited);
  EXPECT_NEAR(std::remainder(r.robots[0].final_pose.yaw + 0.75 * M_PI, 2 * M_PI), 0.0, 0.06);
  EXPECT_GE(*r.robots[0].completion_s, 1.5 / 0.26 + 0.75 * M_PI - 0.05);
}

TEST(Rollout, HeadOnInOneCorridorReportsContactOrSeparation) {
  for (const double width : {0.7, 1.4}) {
    const Scenario s = scenario_of(corridor(width));
    RolloutDef def;
    def.time_limit = 80;
    const Report r = run_rollout(s, plan_of(R"({"routes": [[0], [1]]})", s), def);
    const nlohmann::json j = to_json(r);
    const int contacts = j["robot_robot_contacts"];
    if (contacts > 0) {
      EXPECT_EQ(j["separation"], "contact") << width;
      EXPECT_EQ(r.collisions[0].with, "robot");
    } else {
      EXPECT_EQ(j["separation"], "kept") << width;
      EXPECT_GT(r.min_separation_m, 0.0) << width;
    }
    // Either way the rollout ends, and every robot's outcome is in the report.
    EXPECT_LE(r.simulated_s, 80.0 + 0.1);
    for (const auto& robot : r.robots) EXPECT_EQ(robot.visited.size() + robot.missed.size(), 1u) << width;
    if (width > 1.0) {
      EXPECT_TRUE(r.all_visited) << "a 1.4 m corridor is wide enough to pass: " << j.dump();
    }
  }
}

TEST(Rollout, SameScenarioAndPlanGiveTheSameReport) {
  const Scenario s = scenario_of(corridor(1.4));
  const RolloutPlan plan = plan_of(R"({"routes": [[0], [1]]})", s);
  const Report a = run_rollout(s, plan), b = run_rollout(s, plan);
  EXPECT_EQ(to_json(a).dump(), to_json(b).dump());
  EXPECT_EQ(trace_csv(a), trace_csv(b));
}

TEST(Rollout, UnreachableWaypointIsReportedNotLoopedOn) {
  // Waypoint 1 sits in a closed pen; the robot reports it and goes on to waypoint 2.
  const Scenario s = scenario_of(R"({"workspace": {"width": 8, "height": 6},
    "obstacles": [{"type": "rectangle", "center": [5, 4], "size": [2, 0.2]},
                  {"type": "rectangle", "center": [5, 2], "size": [2, 0.2]},
                  {"type": "rectangle", "center": [4, 3], "size": [0.2, 2]},
                  {"type": "rectangle", "center": [6, 3], "size": [0.2, 2]}],
    "robots": [{"x": 1, "y": 1}],
    "waypoints": [{"x": 2, "y": 1}, {"x": 5, "y": 3}, {"x": 2, "y": 4}]})");
  const Report r = run_rollout(s, plan_of(R"({"routes": [[0, 1, 2]]})", s));
  EXPECT_EQ(r.robots[0].visited, (std::vector<int>{0, 2}));
  EXPECT_EQ(r.robots[0].missed, (std::vector<int>{1}));
  EXPECT_FALSE(r.all_visited);
  EXPECT_FALSE(r.time_limit_reached);
  ASSERT_EQ(r.stops.size(), 1u);
  EXPECT_EQ(r.stops[0].robot, 0);
  EXPECT_EQ(r.stops[0].waypoint, 1);
  EXPECT_EQ(r.stops[0].reason, "no path on the grid");
  EXPECT_NEAR(r.stops[0].x, 2.0, 0.15);  // where it was when it gave up: at waypoint 0
  EXPECT_LT(r.simulated_s, 40.0);
  const auto j = to_json(r);
  EXPECT_EQ(j["stops"][0]["reason"], "no path on the grid");
}

TEST(Rollout, TimeLimitStopsAndSaysWhere) {
  const Scenario s = scenario_of(R"({"workspace": {"width": 10, "height": 3},
    "robots": [{"x": 1, "y": 1}], "waypoints": [{"x": 9, "y": 1}, {"x": 9, "y": 2}]})");
  RolloutDef def;
  def.time_limit = 5;
  const Report r = run_rollout(s, plan_of(R"({"routes": [[0, 1]]})", s), def);
  EXPECT_TRUE(r.time_limit_reached);
  EXPECT_FALSE(r.robots[0].completion_s);
  EXPECT_EQ(r.robots[0].missed, (std::vector<int>{0, 1}));
  ASSERT_EQ(r.stops.size(), 2u);
  EXPECT_EQ(r.stops[0].reason, "time limit");
  EXPECT_GT(r.stops[0].x, 1.5);
  EXPECT_LT(r.stops[0].x, 1 + 5 * 0.26 + 0.01);
}

TEST(Rollout, BadPlansAreErrorsNamingThePlan) {
  const Scenario s = scenario_of(corridor(1.4));
  auto error = [&](const std::string& text) { return test::error_of([&] { plan_of(text, s); }); };
  EXPECT_NE(error(R"({"cost": 3})").find("plan.json: missing \"routes\""), std::string::npos);
  EXPECT_NE(error(R"({"routes": [[0]]})").find("one per robot"), std::string::npos);
  EXPECT_NE(error(R"({"routes": [[0], [5]]})").find("routes[1][0] = 5 is outside"), std::string::npos);
  EXPECT_NE(error(R"({"routes": [[0], [0]]})").find("waypoint 0 is on route 0 and again on route 1"), std::string::npos);
  EXPECT_NE(error(R"({"routes": [[0], [1]], "coordinates": [[0, 0], [1, 1]]})").find("coordinates[0]"), std::string::npos);
}

TEST(RolloutCommand, WarehousePlanFromSolveCompletesWithoutTouchingARack) {
  const auto dir = test::scratch_dir("rollout-warehouse");
  const auto solved = run_cli("solve --scenario '" + shipped_warehouse().string() +
                              "' --from-starts --distance grid --objective max --json");
  ASSERT_EQ(solved.exit_code, 0) << solved.err;
  const auto plan_json = nlohmann::json::parse(solved.out);
  EXPECT_EQ(plan_json["distance"], "grid");
  EXPECT_EQ(plan_json["depot"], "starts");
  EXPECT_EQ(plan_json["robots"], 3);
  std::ofstream(dir / "plan.json") << solved.out;

  const auto r = run_cli("rollout --scenario '" + shipped_warehouse().string() + "' --plan '" + (dir / "plan.json").string() +
                         "' --json --plot '" + (dir / "map.svg").string() + "' --trace '" + (dir / "trace.csv").string() + "'");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  for (const char* field : {"collisions", "min_separation_m", "makespan_s", "robots", "stops"})
    EXPECT_TRUE(j.contains(field)) << field;
  EXPECT_EQ(j["robot_obstacle_contacts"], 0) << j["collisions"].dump();
  EXPECT_TRUE(j["all_visited"]) << r.out;
  EXPECT_FALSE(j["time_limit_reached"]);
  int visited = 0;
  double makespan = 0;
  for (std::size_t k = 0; k < 3; ++k) {
    const auto& robot = j["robots"][k];
    EXPECT_EQ(robot["visited"], plan_json["routes"][k]);  // in the planned order
    EXPECT_TRUE(robot["missed"].empty());
    EXPECT_GT(robot["distance_m"].get<double>(), 0.0);
    makespan = std::max(makespan, robot["completion_s"].get<double>());
    visited += static_cast<int>(robot["visited"].size());
    // Grid lengths: never below the straight-line tour from the dock and back.
    const auto& route = plan_json["routes"][k];
    auto at = [&](int node) { return plan_json["coordinates"][static_cast<std::size_t>(node)]; };
    auto dist = [](const nlohmann::json& p, const nlohmann::json& q) {
      return std::hypot(p[0].get<double>() - q[0].get<double>(), p[1].get<double>() - q[1].get<double>());
    };
    const auto& dock = plan_json["starts"][k];
    double straight = dist(dock, at(route[0])) + dist(at(route[route.size() - 1]), dock);
    for (std::size_t i = 1; i < route.size(); ++i) straight += dist(at(route[i - 1]), at(route[i]));
    EXPECT_GT(plan_json["route_lengths"][k].get<double>(), straight);  // every tour here has to go round a rack
    // Never faster than the planned (grid) tour at top speed.
    EXPECT_GE(robot["completion_s"].get<double>(), plan_json["route_lengths"][k].get<double>() / 0.26 - 1e-6);
  }
  EXPECT_EQ(visited, 17);
  EXPECT_DOUBLE_EQ(j["makespan_s"].get<double>(), makespan);

  const std::string svg = slurp(dir / "map.svg");
  EXPECT_NE(svg.find("<svg"), std::string::npos);
  EXPECT_NE(svg.find("class=\"driven\""), std::string::npos);
  EXPECT_NE(svg.find("class=\"planned\""), std::string::npos);
  const std::string trace = slurp(dir / "trace.csv");
  EXPECT_EQ(trace.rfind("time_s,robot,x,y,yaw,v,omega\n", 0), 0u);
  EXPECT_GT(std::count(trace.begin(), trace.end(), '\n'), 100);
}

TEST(RolloutCommand, BadScenarioOrPlanIsExitCode2NamingTheFile) {
  const auto dir = test::scratch_dir("rollout-bad");
  std::ofstream(dir / "plan.json") << R"({"routes": [[0], [1]]})";
  const std::string plan = " --plan '" + (dir / "plan.json").string() + "'";
  auto expect_bad = [&](const std::string& name, const std::string& text, const std::string& message) {
    std::ofstream(dir / name) << text;
    const auto r = run_cli("rollout --scenario '" + (dir / name).string() + "'" + plan);
    EXPECT_EQ(r.exit_code, 2) << name << ": " << r.err;
    EXPECT_NE(r.err.find((dir / name).string()), std::string::npos) << r.err;
    EXPECT_NE(r.err.find(message), std::string::npos) << r.err;
  };
  expect_bad("malformed.json", "{\"workspace\": ", "invalid JSON");
  expect_bad("nan.json", R"({"workspace": {"width": NaN, "height": 2}})", "invalid JSON");
  expect_bad("missing.json", R"({"workspace": {"width": 8, "height": 2}, "robots": [{"x": 1, "y": 1}]})",
             "missing \"waypoints\"");
  expect_bad("negative.json", R"({"workspace": {"width": -8, "height": 2}, "robots": [], "waypoints": []})",
             "\"width\" must be positive");
  expect_bad("inside.json", R"({"workspace": {"width": 8, "height": 2},
    "obstacles": [{"type": "circle", "center": [4, 1], "radius": 0.5}],
    "robots": [{"x": 1, "y": 1}], "waypoints": [{"x": 4, "y": 1.2}]})", "is inside obstacles[0]");
  expect_bad("type.json", R"({"workspace": {"width": 8, "height": 2},
    "obstacles": [{"type": "polygon", "center": [4, 1]}],
    "robots": [{"x": 1, "y": 1}], "waypoints": [{"x": 4, "y": 1.2}]})", "unknown obstacle type \"polygon\"");

  std::ofstream(dir / "ok.json") << corridor(1.4);
  std::ofstream(dir / "bad-plan.json") << R"({"routes": [[0], [7]]})";
  const auto r = run_cli("rollout --scenario '" + (dir / "ok.json").string() + "' --plan '" + (dir / "bad-plan.json").string() + "'");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("bad-plan.json: routes[1][0] = 7 is outside"), std::string::npos) << r.err;
  const auto s = run_cli("solve --random 10 --robots 2 --distance grid");
  EXPECT_EQ(s.exit_code, 2);
  EXPECT_NE(s.err.find("--distance grid needs --scenario"), std::string::npos) << s.err;
  const auto k = run_cli("solve --scenario '" + (dir / "ok.json").string() + "' --robots 3");
  EXPECT_EQ(k.exit_code, 2);
  EXPECT_NE(k.err.find("--robots 3 but the scenario has 2 robots"), std::string::npos) << k.err;
}

}  // namespace mrta::rollout
