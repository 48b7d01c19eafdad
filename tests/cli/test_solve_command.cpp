// `mrta solve` and `mrta generate` end to end: JSON output, plots, and exit
// code 2 with a clear message for every kind of bad input.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <nlohmann/json.hpp>

#include "benchmarks/suite/shift_families.hpp"
#include "env/loaders.hpp"
#include "test_support.hpp"

namespace mrta {

namespace {
using test::run_cli;

void write(const std::filesystem::path& path, const std::string& text) { std::ofstream(path) << text; }

std::string slurp(const std::filesystem::path& path) {
  std::ifstream in(path);
  return {std::istreambuf_iterator<char>(in), {}};
}

void expect_bad_input(const std::string& args, const std::string& message_part) {
  const auto r = run_cli(args);
  EXPECT_EQ(r.exit_code, 2) << args << "\nstderr: " << r.err;
  EXPECT_NE(r.err.find(message_part), std::string::npos) << args << "\nstderr: " << r.err;
}
}  // namespace

TEST(SolveCommand, JsonHasThePlanInInputIndices) {
  const auto r = run_cli("solve --random 30 --seed 4 --robots 3 --json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  for (const char* field : {"instance", "robots", "objective", "cost", "routes", "route_lengths", "seconds"})
    EXPECT_TRUE(j.contains(field)) << field;
  EXPECT_EQ(j["robots"], 3);
  EXPECT_EQ(j["objective"], "sum");
  std::vector<int> seen(30, 0);
  double total = 0;
  for (std::size_t k = 0; k < 3; ++k) {
    for (int node : j["routes"][k]) ++seen.at(node);
    total += j["route_lengths"][k].get<double>();
  }
  EXPECT_EQ(std::count(seen.begin(), seen.end(), 1), 30);
  EXPECT_NEAR(j["cost"].get<double>(), total, 1e-9);
}

TEST(SolveCommand, RefineImprovesThePlanAndSaysSo) {
  const auto plain = nlohmann::json::parse(run_cli("solve --random 40 --seed 2 --robots 3 --json").out);
  const auto r = run_cli("solve --random 40 --seed 2 --robots 3 --refine 30 --json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto refined = nlohmann::json::parse(r.out);
  EXPECT_LT(refined["cost"].get<double>(), plain["cost"].get<double>());
  EXPECT_EQ(refined["refine"], "30");
  EXPECT_TRUE(plain["refine"].is_null());
  EXPECT_EQ(refined["coordinates"].size(), 40u);  // the plan carries its waypoints, for `mrta plot routes`
}

TEST(SolveCommand, PlanningAllocatorsNameThemselvesAsThePlanner) {
  for (const char* allocator : {"search", "exact-mtsp"}) {
    const auto r = run_cli(std::string("solve --random 12 --seed 1 --robots 3 --json --allocator ") + allocator);
    ASSERT_EQ(r.exit_code, 0) << r.err;
    EXPECT_EQ(nlohmann::json::parse(r.out)["planner"], allocator);
  }
  // On 12 waypoints search finds the optimum the exact solver proves.
  const auto search = nlohmann::json::parse(run_cli("solve --random 12 --seed 1 --robots 3 --json --allocator search").out);
  const auto exact = nlohmann::json::parse(run_cli("solve --random 12 --seed 1 --robots 3 --json --allocator exact-mtsp").out);
  EXPECT_NEAR(search["cost"].get<double>(), exact["cost"].get<double>(), 1e-9);
}

TEST(SolveCommand, SameSeedSameOutput) {
  for (const std::string allocator : {"kmeans", "random"}) {
    const auto a = nlohmann::json::parse(run_cli("solve --random 40 --seed 9 --robots 4 --planner ils --json --allocator " + allocator).out);
    const auto b = nlohmann::json::parse(run_cli("solve --random 40 --seed 9 --robots 4 --planner ils --json --allocator " + allocator).out);
    EXPECT_EQ(a["routes"], b["routes"]) << allocator;
    EXPECT_EQ(a["cost"], b["cost"]) << allocator;
  }
}

TEST(SolveCommand, MaxObjectiveIsTheLongestRoute) {
  const auto j = nlohmann::json::parse(run_cli("solve --random 40 --seed 2 --robots 3 --objective max --json").out);
  double longest = 0;
  for (const auto& length : j["route_lengths"]) longest = std::max(longest, length.get<double>());
  EXPECT_DOUBLE_EQ(j["cost"].get<double>(), longest);
}

TEST(SolveCommand, GeneratedFileSolvesLikeTheRandomInstance) {
  const auto dir = test::scratch_dir("generate");
  const auto file = dir / "u.json";
  ASSERT_EQ(run_cli("generate --random 25 --seed 3 --out '" + file.string() + "'").exit_code, 0);
  const auto from_file = nlohmann::json::parse(run_cli("solve --instance '" + file.string() + "' --robots 3 --json").out);
  const auto direct = nlohmann::json::parse(run_cli("solve --random 25 --seed 0 --robots 3 --json").out);
  const auto same_seed = nlohmann::json::parse(run_cli("solve --random 25 --seed 3 --robots 3 --json").out);
  EXPECT_NE(from_file["cost"], direct["cost"]);  // a different instance...
  // ...and the same instance: generated waypoints round-trip exactly through JSON.
  const auto refile = nlohmann::json::parse(
      run_cli("solve --instance '" + file.string() + "' --robots 3 --seed 3 --json").out);
  EXPECT_EQ(refile["cost"], same_seed["cost"]);
  std::filesystem::remove_all(dir);
}

TEST(SolveCommand, GenerateFamilyWritesTheShiftSuitesInstance) {
  const auto dir = test::scratch_dir("generate-family");
  const auto file = dir / "ring.json";
  const auto r = run_cli("generate --random 30 --seed 4 --family ring --out '" + file.string() + "'");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const Instance written = load_json(file), drawn = bench::shift_instance("ring", 30, 4);
  ASSERT_EQ(written.size(), 30);
  EXPECT_EQ(written.name, "ring-n30-s4");
  EXPECT_TRUE(written.waypoints == drawn.waypoints);  // exactly: the JSON round-trips doubles
  const auto bad = dir / "bad.json";
  expect_bad_input("generate --random 30 --family rings --out '" + bad.string() + "'", "unknown instance family 'rings'");
  expect_bad_input("generate --random 1 --family ring --out '" + bad.string() + "'", "got n = 1");
  expect_bad_input("generate --random 30 --family ring --clustered 3 --out '" + bad.string() + "'",
                   "--clustered excludes --family");
  EXPECT_FALSE(std::filesystem::exists(bad));
  std::filesystem::remove_all(dir);
}

TEST(SolveCommand, SharedDepotAndStartsAreNeverListedInRoutes) {
  const auto dir = test::scratch_dir("depots");
  const auto starts = dir / "starts.json";
  write(starts, "[[0, 0], [1, 0], [0.5, 1]]");
  const auto shared = nlohmann::json::parse(run_cli("solve --random 30 --seed 1 --robots 3 --depot 5 --json").out);
  EXPECT_EQ(shared["depot"], "5");
  for (const auto& route : shared["routes"])
    for (int node : route) EXPECT_NE(node, 5);
  const auto docked = run_cli("solve --random 30 --seed 1 --robots 3 --json --open --starts '" + starts.string() + "'");
  ASSERT_EQ(docked.exit_code, 0) << docked.err;
  const auto j = nlohmann::json::parse(docked.out);
  EXPECT_EQ(j["depot"], "starts");
  int listed = 0;
  for (const auto& route : j["routes"]) listed += static_cast<int>(route.size());
  EXPECT_EQ(listed, 30);
  std::filesystem::remove_all(dir);
}

TEST(SolveCommand, ScenarioWithASharedDepotSolvesOnGridDistancesAndRollsOut) {
  // A wall from y = 2 to 5 splits the room; depot 0 is south of it.
  const auto dir = test::scratch_dir("scenario-depot");
  const auto scenario = dir / "room.json";
  write(scenario, R"({"workspace": {"width": 8, "height": 6},
    "obstacles": [{"type": "rectangle", "center": [4, 3.5], "size": [0.4, 3]}],
    "robots": [{"x": 1, "y": 1, "yaw_deg": 0}, {"x": 7, "y": 5, "yaw_deg": 180}],
    "waypoints": [{"x": 4, "y": 1}, {"x": 3, "y": 3.5}, {"x": 5, "y": 3.5}, {"x": 2, "y": 5}, {"x": 6, "y": 5}]})");
  const auto solved = run_cli("solve --scenario '" + scenario.string() + "' --depot 0 --distance grid --json");
  ASSERT_EQ(solved.exit_code, 0) << solved.err;
  const auto plan = nlohmann::json::parse(solved.out);
  EXPECT_EQ(plan["depot"], "0");
  EXPECT_TRUE(plan["starts"].empty());  // grid distances over the waypoints only
  int listed = 0;
  for (std::size_t k = 0; k < 2; ++k) {
    const auto& route = plan["routes"][k];
    listed += static_cast<int>(route.size());
    for (int node : route) EXPECT_NE(node, 0);
    // Around the wall: never shorter than the straight closed tour from the depot.
    auto at = [&](int node) { return plan["coordinates"][static_cast<std::size_t>(node)]; };
    auto dist = [&](int a, int b) {
      return std::hypot(at(a)[0].get<double>() - at(b)[0].get<double>(), at(a)[1].get<double>() - at(b)[1].get<double>());
    };
    double straight = 0;
    int previous = 0;
    for (int node : route) {
      straight += dist(previous, node);
      previous = node;
    }
    straight += dist(previous, 0);
    EXPECT_GE(plan["route_lengths"][k].get<double>(), straight - 1e-9) << k;
  }
  EXPECT_EQ(listed, 4);
  write(dir / "plan.json", solved.out);

  const auto rolled = run_cli("rollout --scenario '" + scenario.string() + "' --plan '" + (dir / "plan.json").string() + "' --json");
  ASSERT_EQ(rolled.exit_code, 0) << rolled.err;
  const auto report = nlohmann::json::parse(rolled.out);
  EXPECT_TRUE(report["all_visited"]) << rolled.out;
  EXPECT_TRUE(report["stops"].empty()) << rolled.out;  // the first robot home leaves the depot free for the next
  for (std::size_t k = 0; k < 2; ++k) {
    const auto& legs = report["robots"][k]["legs"];
    if (plan["routes"][k].empty()) continue;
    EXPECT_EQ(legs.front(), nlohmann::json::parse(R"({"leg": "depot", "waypoint": 0})")) << rolled.out;
    EXPECT_EQ(legs.back(), nlohmann::json::parse(R"({"leg": "close", "waypoint": 0})")) << rolled.out;
    EXPECT_EQ(legs.size(), plan["routes"][k].size() + 2);
  }
  expect_bad_input("solve --scenario '" + scenario.string() + "' --from-starts --depot 0", "excludes --from-starts");
  std::filesystem::remove_all(dir);
}

TEST(SolveCommand, TsplibInstanceWithItsOwnRounding) {
  MRTA_REQUIRE_TSPLIB(path, "kroA100.tsp");
  const auto real = nlohmann::json::parse(run_cli("solve --instance '" + path.string() + "' --robots 3 --json").out);
  const auto rounded = nlohmann::json::parse(
      run_cli("solve --instance '" + path.string() + "' --robots 3 --distance tsplib --json").out);
  EXPECT_EQ(real["instance"], "kroA100");
  for (const auto& length : rounded["route_lengths"]) {
    const double l = length.get<double>();
    EXPECT_EQ(l, std::round(l)) << "TSPLIB EUC_2D lengths are sums of integers";
  }
  // Rounding each leg moves the total by at most half a unit a leg.
  EXPECT_NEAR(real["cost"].get<double>(), rounded["cost"].get<double>(), 50.0);
}

TEST(SolveCommand, PlotWritesAnSvgRouteMap) {
  const auto dir = test::scratch_dir("plot");
  const auto svg = dir / "map.svg";
  const auto r = run_cli("solve --random 20 --seed 1 --robots 2 --plot '" + svg.string() + "'");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const std::string text = slurp(svg);
  EXPECT_EQ(text.rfind("<svg", 0), 0u);
  EXPECT_NE(text.find("stroke-dasharray"), std::string::npos);  // tours are dashed
  EXPECT_NE(text.find("robot 1: "), std::string::npos);          // the legend names each robot's length
  EXPECT_EQ(std::count(text.begin(), text.end(), '\n') > 20, true);
  // A failing run leaves the earlier map alone.
  EXPECT_EQ(run_cli("solve --random 2 --robots 3 --plot '" + svg.string() + "'").exit_code, 2);
  EXPECT_EQ(slurp(svg), text);
  std::filesystem::remove_all(dir);
}

TEST(SolveCommand, BadInputExitsTwoWithAClearMessage) {
  const auto dir = test::scratch_dir("bad");
  const auto bad_tsp = dir / "bad.tsp";
  write(bad_tsp, "NAME: bad\nTYPE: TSP\nDIMENSION: 3\nEDGE_WEIGHT_TYPE: EUC_2D\nNODE_COORD_SECTION\n1 0 0\n2 1\n3 2 2\nEOF\n");
  const auto nan_json = dir / "nan.json";
  write(nan_json, R"({"name": "n", "waypoints": [[0, 0], [1, "x"]]})");
  const auto empty = dir / "empty.csv";
  write(empty, "");
  const auto starts = dir / "starts.json";
  write(starts, "[[0, 0], [1, 1]]");

  expect_bad_input("solve --instance '" + bad_tsp.string() + "' --robots 2", "bad.tsp line 7");
  expect_bad_input("solve --instance '" + nan_json.string() + "' --robots 2", "nan.json");
  expect_bad_input("solve --instance '" + empty.string() + "' --robots 2", "empty.csv");
  expect_bad_input("solve --instance '" + (dir / "missing.tsp").string() + "' --robots 2", "missing.tsp");
  expect_bad_input("solve --random 10 --robots 0", "at least 1");
  expect_bad_input("solve --random 2 --robots 3", "fewer than the 3 robots");
  expect_bad_input("solve --random 10 --robots 3 --allocator magic", "unknown allocator 'magic'");
  expect_bad_input("solve --random 10 --robots 3 --planner concorde", "unknown planner");
  expect_bad_input("solve --random 10 --robots 3 --objective mean", "unknown objective");
  expect_bad_input("solve --random 10 --robots 3 --distance manhattan", "unknown distance");
  expect_bad_input("solve --random 10 --robots 3 --depot 10", "depot index 10");
  expect_bad_input("solve --random 10 --robots 3 --starts '" + starts.string() + "'", "2 start positions given for 3 robots");
  expect_bad_input("solve --random 10 --robots 3 --min-per-robot 4", "min_per_robot 4");
  expect_bad_input("solve --robots 3", "--instance FILE or --random N");
  expect_bad_input("solve --random 10 --robots three", "robots");
  expect_bad_input("solve --random 10 --robots 3 --refine 5x", "search budget '5x'");
  expect_bad_input("solve --random 10 --robots 3 --search-budget 10", "--search-budget is for --allocator search");
  expect_bad_input("solve --random 17 --robots 3 --allocator exact-mtsp", "at most 16");
  expect_bad_input("frobnicate", "subcommand");
  std::filesystem::remove_all(dir);
}

TEST(Cli, EverySubcommandHasHelp) {
  for (const std::string sub : {"", "solve", "generate", "train", "planners", "allocators", "agents", "bench", "plot"}) {
    const auto r = run_cli(sub + " --help");
    EXPECT_EQ(r.exit_code, 0) << sub;
    EXPECT_NE(r.out.find("--help"), std::string::npos) << sub;
  }
  EXPECT_NE(run_cli("planners").out.find("two-opt  (default)"), std::string::npos);
}

TEST(SolveCommand, AShippedModelBringsItsKAndNamesTheRightOneWhenAskedForAnother) {
  const auto own = run_cli("solve --random 40 --seed 1 --agent moe-n50-k5 --json");
  ASSERT_EQ(own.exit_code, 0) << own.err;
  EXPECT_EQ(nlohmann::json::parse(own.out)["robots"], 5);
  const auto other = run_cli("solve --random 40 --seed 1 --robots 4 --agent moe-n100-k3");
  EXPECT_EQ(other.exit_code, 2);
  EXPECT_NE(other.err.find("moe-n100-k3"), std::string::npos) << other.err;
  EXPECT_NE(other.err.find("moe-n50-k4"), std::string::npos) << other.err;  // the model that fits
}

TEST(SolveCommand, AModelsMisfitIsAnErrorUnlessForcedAndASofterOneAWarning) {
  // moe-n100-k3 was trained with free depots, for min-sum, at N = 100.
  const auto depot = run_cli("solve --random 40 --seed 1 --robots 3 --depot 0 --agent moe-n100-k3");
  EXPECT_EQ(depot.exit_code, 2);
  EXPECT_NE(depot.err.find("free depots"), std::string::npos) << depot.err;
  const auto forced = run_cli("solve --random 40 --seed 1 --robots 3 --depot 0 --agent moe-n100-k3 --force");
  EXPECT_EQ(forced.exit_code, 0) << forced.err;
  EXPECT_NE(forced.err.find("mrta: warning:"), std::string::npos) << forced.err;
  const auto soft = run_cli("solve --random 200 --seed 1 --robots 3 --objective max --agent moe-n100-k3");
  EXPECT_EQ(soft.exit_code, 0) << soft.err;
  EXPECT_NE(soft.err.find("objective"), std::string::npos) << soft.err;
  EXPECT_NE(soft.err.find("N = 200"), std::string::npos) << soft.err;
  EXPECT_EQ(run_cli("solve --random 40 --seed 1 --force").exit_code, 2);  // --force is for agents
}

TEST(SolveCommand, AugmentingAnAgentNeverRaisesTheCostAndMinPerRobotHolds) {
  const auto greedy = run_cli("solve --random 100 --seed 3 --agent moe-n100-k3 --json");
  const auto augmented = run_cli("solve --random 100 --seed 3 --agent moe-n100-k3 --augment 8 --json");
  ASSERT_EQ(augmented.exit_code, 0) << augmented.err;
  EXPECT_LE(nlohmann::json::parse(augmented.out)["cost"].get<double>(),
            nlohmann::json::parse(greedy.out)["cost"].get<double>() + 1e-9);
  EXPECT_EQ(run_cli("solve --random 100 --seed 3 --agent moe-n100-k3 --augment 4").exit_code, 2);
  const auto held = run_cli("solve --random 100 --seed 3 --agent moe-n100-k3 --samples 64 --min-per-robot 5 --json");
  ASSERT_EQ(held.exit_code, 0) << held.err;
  // The parsed plan must outlive the loop: a range-for over a member of a temporary dangles.
  const auto plan = nlohmann::json::parse(held.out);
  for (const auto& size : plan["route_sizes"]) EXPECT_GE(size.get<int>(), 5);
}

TEST(SolveCommand, TheSummarySaysWhatProducedThePlan) {
  const auto refined = run_cli("solve --random 30 --seed 1 --robots 3 --refine 20");
  EXPECT_NE(refined.out.find("kmeans + two-opt + refine 20:"), std::string::npos) << refined.out;
  const auto search = run_cli("solve --random 30 --seed 1 --robots 3 --allocator search --search-budget 20");
  EXPECT_NE(search.out.find(", search:"), std::string::npos) << search.out;
  EXPECT_EQ(search.out.find("search + search"), std::string::npos) << search.out;
}

}  // namespace mrta
