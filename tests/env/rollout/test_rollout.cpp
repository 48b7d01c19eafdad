// The Box2D rollout: physics facts (time bounds, contacts or separation),
// determinism, unreachable waypoints, the legs of every depot mode, visits as
// observations (out of order), and `mrta rollout` / `mrta solve --scenario`
// end to end on the shipped warehouse.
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

// An empty 8 × 6 m room with one robot at (1, 1) facing east, and these waypoints.
Scenario room(const std::string& waypoints) {
  return scenario_of(R"({"workspace": {"width": 8, "height": 6}, "robots": [{"x": 1, "y": 1, "yaw_deg": 0}], "waypoints": )" +
                     waypoints + "}");
}
std::vector<LegKind> kinds(const std::vector<Leg>& legs) {
  std::vector<LegKind> out;
  for (const auto& leg : legs) out.push_back(leg.kind);
  return out;
}
std::vector<int> targets(const std::vector<Leg>& legs) {
  std::vector<int> out;
  for (const auto& leg : legs) out.push_back(leg.waypoint);
  return out;
}
double distance_to(const Pose& p, double x, double y) { return std::hypot(p.x - x, p.y - y); }
}  // namespace

TEST(Rollout, SingleRobotTakesAtLeastDistanceOverTopSpeedPlusTurns) {
  // Ahead, then a quarter turn on arrival; and one behind a quarter turn first.
  const Scenario s = scenario_of(R"({"workspace": {"width": 6, "height": 5},
    "robots": [{"x": 1, "y": 1, "yaw_deg": 0}],
    "waypoints": [{"x": 5, "y": 1, "heading_deg": 90}, {"x": 5, "y": 4}]})");
  const Report r = run_rollout(s, plan_of(R"({"routes": [[0, 1]], "depot": "starts", "open": true})", s));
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
  const Report r = run_rollout(s, plan_of(R"({"routes": [[0, 1, 2]], "depot": "starts", "open": true})", s));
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

TEST(Rollout, ARobotComesHomeToADockInABlockedCellOfACoarseGrid) {
  // The dock's 0.4 m cell is blocked (its centre is within footprint + margin of the wall).
  const Scenario s = scenario_of(R"({"workspace": {"width": 6, "height": 3},
    "robots": [{"x": 0.21, "y": 1.5, "yaw_deg": 0}], "waypoints": [{"x": 3, "y": 1.5}, {"x": 5, "y": 2}]})");
  RolloutDef def;
  def.grid.resolution = 0.4;
  const Report r = run_rollout(s, plan_of(R"({"routes": [[0, 1]], "depot": "starts", "open": false})", s), def);
  ASSERT_TRUE(r.all_visited);
  EXPECT_TRUE(r.stops.empty());
  EXPECT_TRUE(r.robots[0].completed);
  EXPECT_LT(distance_to(r.robots[0].final_pose, 0.21, 1.5), def.position_tolerance + 0.02);
}

TEST(Rollout, TimeLimitStopsAndSaysWhere) {
  const Scenario s = scenario_of(R"({"workspace": {"width": 10, "height": 3},
    "robots": [{"x": 1, "y": 1}], "waypoints": [{"x": 9, "y": 1}, {"x": 9, "y": 2}]})");
  RolloutDef def;
  def.time_limit = 5;
  const Report r = run_rollout(s, plan_of(R"({"routes": [[0, 1]], "depot": "starts", "open": true})", s), def);
  EXPECT_TRUE(r.time_limit_reached);
  EXPECT_FALSE(r.robots[0].completion_s);
  EXPECT_EQ(r.robots[0].missed, (std::vector<int>{0, 1}));
  ASSERT_EQ(r.stops.size(), 2u);
  EXPECT_EQ(r.stops[0].reason, "time limit");
  EXPECT_GT(r.stops[0].x, 1.5);
  EXPECT_LT(r.stops[0].x, 1 + 5 * 0.26 + 0.01);
}

TEST(Rollout, FreeClosedTourEntersAtTheNearestWaypointAndClosesTheLoop) {
  // The cycle 0 -> 1 -> 2 -> 0; waypoint 1 is 1 m from the dock, so the robot
  // drives 1 -> 2 -> 0 -> 1: 1 + 4 + 3 + 5 m.
  const Scenario s = room(R"([{"x": 6, "y": 4}, {"x": 2, "y": 1}, {"x": 6, "y": 1}])");
  const Report r = run_rollout(s, plan_of(R"({"routes": [[0, 1, 2]], "depot": "none", "open": false})", s));
  const RobotReport& robot = r.robots[0];
  EXPECT_EQ(robot.planned, (std::vector<int>{1, 2, 0}));
  EXPECT_EQ(kinds(robot.legs), (std::vector<LegKind>{LegKind::visit, LegKind::visit, LegKind::visit, LegKind::close}));
  EXPECT_EQ(targets(robot.legs), (std::vector<int>{1, 2, 0, 1}));
  ASSERT_TRUE(r.all_visited);
  EXPECT_EQ(robot.visited, (std::vector<int>{1, 2, 0}));
  EXPECT_TRUE(robot.out_of_order.empty());
  EXPECT_NEAR(robot.distance_m, 13.0, 0.4);
  EXPECT_LT(distance_to(robot.final_pose, 2, 1), 0.12);  // back at its entry
  const auto j = to_json(r);
  EXPECT_EQ(j["robots"][0]["planned"], nlohmann::json::parse("[1, 2, 0]"));
  EXPECT_EQ(j["robots"][0]["legs"][3], nlohmann::json::parse(R"({"leg": "close", "waypoint": 1})"));
}

TEST(Rollout, FreeOpenTourStartsFromTheNearerEnd) {
  // The path 0 - 1 listed from its far end: driven 1 -> 0 (2.24 + 4.12 m, not 5.83 + 4.12).
  const Scenario s = room(R"([{"x": 6, "y": 4}, {"x": 2, "y": 3}])");
  const Report r = run_rollout(s, plan_of(R"({"routes": [[0, 1]], "depot": "none", "open": true})", s));
  const RobotReport& robot = r.robots[0];
  EXPECT_EQ(robot.planned, (std::vector<int>{1, 0}));
  EXPECT_EQ(kinds(robot.legs), (std::vector<LegKind>{LegKind::visit, LegKind::visit}));  // no loop to close
  ASSERT_TRUE(r.all_visited);
  EXPECT_EQ(robot.visited, (std::vector<int>{1, 0}));
  EXPECT_NEAR(robot.distance_m, std::hypot(1, 2) + std::hypot(4, 1), 0.3);
  EXPECT_LT(distance_to(robot.final_pose, 6, 4), 0.12);
}

TEST(Rollout, SharedDepotDrivesDockDepotRouteDepotAndAnEmptyRouteStaysDocked) {
  // Depot 0 at (4, 1), facing north; robot 0 tours 1, 2 from it; robot 1 has nothing to do.
  const Scenario s = scenario_of(R"({"workspace": {"width": 8, "height": 6},
    "robots": [{"x": 1, "y": 1, "yaw_deg": 0}, {"x": 1, "y": 5, "yaw_deg": 0}],
    "waypoints": [{"x": 4, "y": 1, "heading_deg": 90}, {"x": 4, "y": 4}, {"x": 7, "y": 4}]})");
  const Report r = run_rollout(s, plan_of(R"({"routes": [[1, 2], []], "depot": "0", "open": false})", s));
  const RobotReport& robot = r.robots[0];
  EXPECT_EQ(kinds(robot.legs), (std::vector<LegKind>{LegKind::depot, LegKind::visit, LegKind::visit, LegKind::close}));
  EXPECT_EQ(targets(robot.legs), (std::vector<int>{0, 1, 2, 0}));
  EXPECT_EQ(robot.planned, (std::vector<int>{1, 2}));
  ASSERT_TRUE(r.all_visited);
  EXPECT_EQ(robot.visited, (std::vector<int>{1, 2}));  // the depot is not one of its waypoints
  EXPECT_NEAR(robot.distance_m, 3 + 3 + 3 + std::hypot(3, 3), 0.4);
  EXPECT_LT(distance_to(robot.final_pose, 4, 1), 0.12);
  EXPECT_NEAR(std::remainder(robot.final_pose.yaw - M_PI / 2, 2 * M_PI), 0.0, 0.06);  // the depot's heading
  const RobotReport& idle = r.robots[1];
  EXPECT_TRUE(idle.legs.empty());
  EXPECT_TRUE(idle.completed);
  EXPECT_LT(idle.distance_m, 0.01);
  const auto j = to_json(r);
  EXPECT_EQ(j["robots"][0]["legs"][0], nlohmann::json::parse(R"({"leg": "depot", "waypoint": 0})"));
  EXPECT_EQ(j["robots"][0]["legs"][3], nlohmann::json::parse(R"({"leg": "close", "waypoint": 0})"));
}

TEST(Rollout, PassingOverALaterWaypointIsAVisitOutOfOrder) {
  // Planned 1, 0, 2 with 0 on the straight way to 1: it is visited on the way.
  // Every leg is still driven: to 1, back to 0, then to 2.
  const std::string plan = R"({"routes": [[1, 0, 2]], "depot": "starts", "open": true})";
  {
    const Scenario s = room(R"([{"x": 4, "y": 1}, {"x": 7, "y": 1}, {"x": 7, "y": 4}])");
    const Report r = run_rollout(s, plan_of(plan, s));
    const RobotReport& robot = r.robots[0];
    EXPECT_EQ(robot.visited, (std::vector<int>{0, 1, 2}));
    EXPECT_EQ(robot.out_of_order, (std::vector<int>{0}));
    EXPECT_TRUE(robot.missed.empty());
    EXPECT_TRUE(r.all_visited);
    EXPECT_NEAR(robot.distance_m, 6 + 3 + std::hypot(3, 3), 0.4);
    EXPECT_EQ(to_json(r)["robots"][0]["out_of_order"], nlohmann::json::parse("[0]"));
  }
  {
    // Facing east over a waypoint that must be faced north is not a visit.
    const Scenario s = room(R"([{"x": 4, "y": 1, "heading_deg": 90}, {"x": 7, "y": 1}, {"x": 7, "y": 4}])");
    const Report r = run_rollout(s, plan_of(plan, s));
    EXPECT_EQ(r.robots[0].visited, (std::vector<int>{1, 0, 2}));
    EXPECT_TRUE(r.robots[0].out_of_order.empty());
  }
}

TEST(Rollout, BadPlansAreErrorsNamingThePlan) {
  const Scenario s = scenario_of(corridor(1.4));
  auto error = [&](const std::string& text) { return test::error_of([&] { plan_of(text, s); }); };
  EXPECT_NE(error(R"({"cost": 3})").find("plan.json: missing \"routes\""), std::string::npos);
  EXPECT_NE(error(R"({"routes": [[0]]})").find("one per robot"), std::string::npos);
  EXPECT_NE(error(R"({"routes": [[0], [5]]})").find("routes[1][0] = 5 is outside"), std::string::npos);
  EXPECT_NE(error(R"({"routes": [[0], [0]]})").find("waypoint 0 is on route 0 and again on route 1"), std::string::npos);
  EXPECT_NE(error(R"({"routes": [[0], [1]], "coordinates": [[0, 0], [1, 1]]})").find("coordinates[0]"), std::string::npos);
  EXPECT_EQ(error(R"({"routes": [[0], []], "depot": "1"})"), "(no error)");
  EXPECT_NE(error(R"({"routes": [[0], [1]], "depot": "1"})").find("route 1 lists the shared depot 1"), std::string::npos);
  EXPECT_NE(error(R"({"routes": [[0], []], "depot": "2"})").find("depot 2 is outside the waypoints 0..1"), std::string::npos);
  EXPECT_NE(error(R"({"routes": [[0], [1]], "depot": "dock"})").find("\"depot\" is \"dock\": expected"), std::string::npos);
  EXPECT_NE(error(R"({"routes": [[0], [1]], "depot": 0})").find("\"depot\" is 0: expected"), std::string::npos);
  EXPECT_NE(error(R"({"routes": [[0], [1]], "open": "yes"})").find("\"open\" must be true or false"), std::string::npos);
}

TEST(RolloutCommand, WarehousePlanFromSolveCompletesWithoutTouchingARack) {
  const auto dir = test::scratch_dir("rollout-warehouse");
  const auto solved = run_cli("solve --scenario '" + test::source_file("docs/scenarios/warehouse.json").string() +
                              "' --from-starts --distance grid --objective max --json");
  ASSERT_EQ(solved.exit_code, 0) << solved.err;
  const auto plan_json = nlohmann::json::parse(solved.out);
  EXPECT_EQ(plan_json["distance"], "grid");
  EXPECT_EQ(plan_json["depot"], "starts");
  EXPECT_EQ(plan_json["robots"], 3);
  std::ofstream(dir / "plan.json") << solved.out;

  const auto r = run_cli("rollout --scenario '" + test::source_file("docs/scenarios/warehouse.json").string() + "' --plan '" + (dir / "plan.json").string() +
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
    EXPECT_EQ(robot["legs"].back(), nlohmann::json::parse(R"({"leg": "start", "waypoint": "start"})"));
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
