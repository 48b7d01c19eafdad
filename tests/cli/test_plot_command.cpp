// `mrta plot curve|bench|routes` end to end: each writes a well-formed SVG with its labels, and every bad input exits 2
// naming the file and leaves an existing --out untouched.
#include <gtest/gtest.h>

#include <fstream>
#include <map>
#include <nlohmann/json.hpp>

#include "cli/bench_table_testing.hpp"
#include "learners/metrics.hpp"
#include "plots/svg_testing.hpp"
#include "test_support.hpp"

namespace mrta {

namespace {
using test::bench_header;
using test::bench_row;
using test::run_cli;
using test::sample_table;
using test::well_formed_svg;
namespace fs = std::filesystem;

void write(const fs::path& path, const std::string& text) { std::ofstream(path) << text; }

std::string slurp(const fs::path& path) {
  std::ifstream in(path);
  return {std::istreambuf_iterator<char>(in), {}};
}

std::string quoted(const fs::path& path) { return "'" + path.string() + "'"; }

bool contains(const std::string& text, const std::string& part) { return text.find(part) != std::string::npos; }

}  // namespace

// ---------------------------------------------------------------- mrta plot bench

TEST(PlotBench, WritesAGroupedBarChart) {
  const auto dir = test::scratch_dir("plot-bench");
  write(dir / "bench.csv", sample_table);
  const auto r = run_cli("plot bench --table " + quoted(dir / "bench.csv") + " --out " + quoted(dir / "b.svg"));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const std::string svg = slurp(dir / "b.svg");
  EXPECT_TRUE(well_formed_svg(svg));
  for (const char* label : {"kroA100 K=3", "eil51 K=2", "kmeans", "DAN x64", "moe, &quot;n100&quot;", "CPLEX 20905",
                            "bench: mean cost per method", "instance units"})
    EXPECT_TRUE(contains(svg, label)) << label;
  const auto titled = run_cli("plot bench --table " + quoted(dir / "bench.csv") + " --out " + quoted(dir / "c.svg") +
                              " --title 'Table 2 <paper>'");
  ASSERT_EQ(titled.exit_code, 0) << titled.err;
  EXPECT_TRUE(contains(slurp(dir / "c.svg"), "Table 2 &lt;paper&gt;"));
}

TEST(PlotBench, DefaultsToPercentAboveSearchAndDrawsCostsOnRequest) {
  const auto dir = test::scratch_dir("plot-bench-gap");
  write(dir / "paper.csv", bench_header + test::bench_row_vs_search("kroA100", 3, "search", "measured", 20000, 0, 20000) +
                               test::bench_row_vs_search("kroA100", 3, "kmeans", "measured", 21684, 300, 20000) +
                               test::bench_row_vs_search("kroA100", 3, "moe", "measured", 23000, 0, 20000, 1.0));
  auto r = run_cli("plot bench --table " + quoted(dir / "paper.csv") + " --out " + quoted(dir / "gap.svg"));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  std::string svg = slurp(dir / "gap.svg");
  EXPECT_TRUE(well_formed_svg(svg));
  for (const char* label : {"paper: mean cost per method, % above search", "+8.42 %", "+15.0 % · 100 % degenerate",
                            "CPLEX +4.5", "% above search (the reference solver)", "class=\"degenerate\""})
    EXPECT_TRUE(contains(svg, label)) << label;
  r = run_cli("plot bench --table " + quoted(dir / "paper.csv") + " --out " + quoted(dir / "cost.svg") + " --view cost");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  svg = slurp(dir / "cost.svg");
  EXPECT_TRUE(contains(svg, ">21684<"));
  EXPECT_TRUE(contains(svg, "instance units"));
  EXPECT_FALSE(contains(svg, "% above search"));
}

TEST(PlotBench, BadTableExitsTwoNamingTheFileAndKeepsTheOutput) {
  const auto dir = test::scratch_dir("plot-bench-bad");
  const auto out = dir / "keep.svg";
  write(out, "OLD");
  write(dir / "line.csv", bench_header + bench_row("x", 2, "a", "measured", "1", "0") + "paper,x,100\n");
  write(dir / "column.csv", "instance,method,mean_cost\nx,a,1\n");
  for (const auto& [file, message] : std::vector<std::pair<std::string, std::string>>{
           {"missing.csv", "missing.csv: cannot open"},
           {"line.csv", "line.csv line 3: expected 22 fields"},
           {"column.csv", "column.csv line 1: no \"robots\" column"}}) {
    const auto r = run_cli("plot bench --table " + quoted(dir / file) + " --out " + quoted(out));
    EXPECT_EQ(r.exit_code, 2) << file << ": " << r.err;
    EXPECT_TRUE(contains(r.err, message)) << r.err;
    EXPECT_EQ(slurp(out), "OLD") << file;
  }
}

// ---------------------------------------------------------------- mrta plot curve

TEST(PlotCurve, DrawsARunsMetricsFromTheFileOrItsFolder) {
  const auto dir = test::scratch_dir("plot-curve");
  std::vector<MetricsRow> rows;
  for (int step = 1; step <= 10; ++step) {
    MetricsRow row;
    row.step = step;
    row.mean_cost = 2.0 - 0.05 * step;
    row.kmeans_cost = 1.6;
    if (step % 5 == 0) row.validation_cost = 1.9 - 0.04 * step;
    rows.push_back(row);
  }
  write(dir / "metrics.csv", metrics_csv(rows));
  const auto from_folder = run_cli("plot curve --metrics " + quoted(dir) + " --out " + quoted(dir / "a.svg"));
  ASSERT_EQ(from_folder.exit_code, 0) << from_folder.err;
  const std::string svg = slurp(dir / "a.svg");
  EXPECT_TRUE(well_formed_svg(svg));
  for (const char* label : {"training", "validation 1.500", "kmeans 1.600", "step", "cost (mean R0"})
    EXPECT_TRUE(contains(svg, label)) << label;
  const auto from_file = run_cli("plot curve --metrics " + quoted(dir / "metrics.csv") + " --out " +
                                 quoted(dir / "b.svg") + " --title 'run & co'");
  ASSERT_EQ(from_file.exit_code, 0) << from_file.err;
  EXPECT_TRUE(contains(slurp(dir / "b.svg"), "run &amp; co"));
  EXPECT_TRUE(well_formed_svg(slurp(dir / "b.svg")));
}

TEST(PlotCurve, BadMetricsExitTwoNamingTheFileAndKeepTheOutput) {
  const auto dir = test::scratch_dir("plot-curve-bad");
  const auto out = dir / "keep.svg";
  write(out, "OLD");
  MetricsRow row;
  row.step = 1;
  write(dir / "bad.csv", metrics_csv({row}) + "2,x,0,0,0,0,0,,,1,1\n");
  // Found by tests/fuzz (plot_metrics): a count beyond an int was converted to one.
  write(dir / "huge.csv", metrics_csv({row}) + "2,1,0,0,0,0,0,,,1,1,10,77777777763,0.1\n");
  write(dir / "nan.csv", metrics_csv({row}) + "2,nan,0,0,0,0,0,,,1,1,10,20,0.1\n");
  for (const auto& [path, message] : std::vector<std::pair<fs::path, std::string>>{
           {dir / "missing.csv", "missing.csv"},
           {dir / "empty-run", "metrics.csv"},
           {dir / "bad.csv", "bad.csv line 3"},
           {dir / "huge.csv", "huge.csv line 3: waypoints '77777777763' is not a whole number in 0..2147483647"},
           {dir / "nan.csv", "nan.csv line 3: mean_cost 'nan' is not finite"}}) {
    if (path.filename() == "empty-run") fs::create_directories(path);
    const auto r = run_cli("plot curve --metrics " + quoted(path) + " --out " + quoted(out));
    EXPECT_EQ(r.exit_code, 2) << path << ": " << r.err;
    EXPECT_TRUE(contains(r.err, message)) << r.err;
    EXPECT_EQ(slurp(out), "OLD") << path;
  }
}

// ---------------------------------------------------------------- mrta plot routes

TEST(PlotRoutes, DrawsAPlanFromItsOwnCoordinatesOrTheInstance) {
  const auto dir = test::scratch_dir("plot-routes");
  for (const std::string extra : {"", " --depot 0"}) {
    const auto solved = run_cli("solve --random 30 --seed 3 --robots 3 --json" + extra);
    ASSERT_EQ(solved.exit_code, 0) << solved.err;
    write(dir / "plan.json", solved.out);
    const auto r = run_cli("plot routes --plan " + quoted(dir / "plan.json") + " --out " + quoted(dir / "r.svg"));
    ASSERT_EQ(r.exit_code, 0) << extra << ": " << r.err;
    const std::string svg = slurp(dir / "r.svg");
    EXPECT_TRUE(well_formed_svg(svg)) << extra;
    for (const char* label : {"robot 0:", "robot 2:", "kmeans", "<polyline", "K=3"})
      EXPECT_TRUE(contains(svg, label)) << extra << ": " << label;
    EXPECT_EQ(contains(svg, "depot (waypoint 0)"), !extra.empty());
  }

  // Starts: the plan carries the docks.
  write(dir / "starts.json", "[[0.1,0.1],[0.9,0.9]]");
  const auto solved = run_cli("solve --random 20 --seed 1 --robots 2 --json --starts " + quoted(dir / "starts.json"));
  ASSERT_EQ(solved.exit_code, 0) << solved.err;
  write(dir / "plan.json", solved.out);
  auto r = run_cli("plot routes --plan " + quoted(dir / "plan.json") + " --out " + quoted(dir / "s.svg"));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(contains(slurp(dir / "s.svg"), "start of robot 1"));

  // --instance: the waypoints from the file, which must match the plan's count.
  const auto plan = nlohmann::json::parse(solved.out);
  write(dir / "inst.json", nlohmann::json{{"name", "mine"}, {"waypoints", plan["coordinates"]}}.dump());
  r = run_cli("plot routes --plan " + quoted(dir / "plan.json") + " --instance " + quoted(dir / "inst.json") +
              " --out " + quoted(dir / "i.svg"));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(well_formed_svg(slurp(dir / "i.svg")));
  auto fewer = plan["coordinates"];
  fewer.erase(fewer.size() - 1);
  write(dir / "fewer.json", nlohmann::json{{"waypoints", fewer}}.dump());
  r = run_cli("plot routes --plan " + quoted(dir / "plan.json") + " --instance " + quoted(dir / "fewer.json") +
              " --out " + quoted(dir / "i.svg"));
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_TRUE(contains(r.err, "plan.json: the plan has 20 waypoints but") && contains(r.err, "fewer.json has 19"))
      << r.err;
}

TEST(PlotRoutes, AGridPlanOfAScenarioIsDrawnOnItsMapAlongTheGridPaths) {
  const auto dir = test::scratch_dir("plot-routes-grid");
  const std::string warehouse = test::source_file("docs/scenarios/warehouse.json").string();
  const auto solved = run_cli("solve --scenario '" + warehouse + "' --from-starts --distance grid --json --plot " +
                              quoted(dir / "solve.svg"));
  ASSERT_EQ(solved.exit_code, 0) << solved.err;
  const auto plan = nlohmann::json::parse(solved.out);
  EXPECT_EQ(plan["scenario"], warehouse);
  EXPECT_EQ(plan["grid_resolution"], 0.1);
  write(dir / "plan.json", solved.out);
  const auto r = run_cli("plot routes --plan " + quoted(dir / "plan.json") + " --out " + quoted(dir / "r.svg"));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const std::string svg = slurp(dir / "r.svg");
  EXPECT_TRUE(well_formed_svg(svg));
  EXPECT_TRUE(contains(svg, "id=\"obstacles\""));
  EXPECT_EQ(test::count_of(svg, "class=\"driven-path\""), 3u);
  EXPECT_EQ(slurp(dir / "solve.svg"), svg);  // solve --plot draws the same picture
  // A driven path bends round the racks: more corners than the tour has stops.
  const auto at = svg.find("class=\"driven-path\" points=\"");
  const std::string points = svg.substr(at, svg.find('"', at + 30) - at);
  const std::size_t corners = test::count_of(points, ",");
  std::size_t stops = plan["routes"][0].size() + 2;  // dock, route, dock
  EXPECT_GT(corners, stops);

  // Euclidean plans of a scenario: the map, with the straight legs the plan's lengths are made of.
  const auto straight = run_cli("solve --scenario '" + warehouse + "' --json");
  ASSERT_EQ(straight.exit_code, 0) << straight.err;
  write(dir / "straight.json", straight.out);
  ASSERT_EQ(run_cli("plot routes --plan " + quoted(dir / "straight.json") + " --out " + quoted(dir / "s.svg")).exit_code, 0);
  EXPECT_TRUE(contains(slurp(dir / "s.svg"), "id=\"obstacles\""));
  EXPECT_EQ(test::count_of(slurp(dir / "s.svg"), "class=\"driven-path\""), 0u);

  // Another map's scenario is refused; a moved scenario asks for --scenario.
  auto moved = plan;
  moved["scenario"] = (dir / "gone.json").string();
  write(dir / "moved.json", moved.dump());
  const auto gone = run_cli("plot routes --plan " + quoted(dir / "moved.json") + " --out " + quoted(dir / "x.svg"));
  EXPECT_EQ(gone.exit_code, 2);
  EXPECT_TRUE(contains(gone.err, "gone.json is not there from here (pass --scenario FILE)")) << gone.err;
  write(dir / "room.json", R"({"workspace": {"width": 8, "height": 6}, "robots": [{"x": 1, "y": 1}], "waypoints": [{"x": 2, "y": 2}]})");
  const auto wrong = run_cli("plot routes --plan " + quoted(dir / "plan.json") + " --scenario " +
                             quoted(dir / "room.json") + " --out " + quoted(dir / "x.svg"));
  EXPECT_EQ(wrong.exit_code, 2);
  EXPECT_TRUE(contains(wrong.err, "are not those of scenario")) << wrong.err;
}

TEST(PlotRoutes, MalformedPlanExitsTwoNamingTheFileAndKeepsTheOutput) {
  const auto dir = test::scratch_dir("plot-routes-bad");
  const auto solved = run_cli("solve --random 12 --seed 2 --robots 2 --json");
  ASSERT_EQ(solved.exit_code, 0) << solved.err;
  const auto good = nlohmann::json::parse(solved.out);
  const auto out = dir / "keep.svg";
  write(out, "OLD");

  std::vector<std::pair<nlohmann::json, std::string>> cases;
  auto out_of_range = good;
  out_of_range["routes"][0][0] = 12;
  cases.emplace_back(out_of_range, "routes[0][0] = 12 is outside the waypoints 0..11");
  auto twice = good;
  twice["routes"][1].push_back(good["routes"][0][0]);
  cases.emplace_back(twice, "is on route 0 and again on route 1");
  auto dropped = good;
  dropped["routes"][0].erase(0);
  cases.emplace_back(dropped, "is on no route");
  auto no_routes = good;
  no_routes.erase("routes");
  cases.emplace_back(no_routes, "missing \"routes\"");
  auto no_coordinates = good;
  no_coordinates.erase("coordinates");
  cases.emplace_back(no_coordinates, "missing \"coordinates\"");
  // Found by tests/fuzz (plan): a missing objective once read past the JSON object.
  auto no_objective = good;
  no_objective.erase("objective");
  cases.emplace_back(no_objective, "missing \"objective\"");
  auto bad_objective = good;
  bad_objective["objective"] = "fastest";
  cases.emplace_back(bad_objective, "\"objective\" is \"fastest\" (known: sum, max)");
  auto wrong_robots = good;
  wrong_robots["robots"] = 3;
  cases.emplace_back(wrong_robots, "list of 3 routes");
  for (std::size_t i = 0; i < cases.size(); ++i) {
    const auto plan = dir / ("plan" + std::to_string(i) + ".json");
    write(plan, cases[i].first.dump());
    const auto r = run_cli("plot routes --plan " + quoted(plan) + " --out " + quoted(out));
    EXPECT_EQ(r.exit_code, 2) << cases[i].second << ": " << r.err;
    EXPECT_TRUE(contains(r.err, plan.filename().string() + ": ") && contains(r.err, cases[i].second))
        << cases[i].second << ": " << r.err;
    EXPECT_EQ(slurp(out), "OLD") << cases[i].second;
  }
  write(dir / "broken.json", "{\"routes\": [");
  for (const auto& [file, message] : std::vector<std::pair<std::string, std::string>>{
           {"broken.json", "broken.json: invalid JSON"}, {"missing.json", "missing.json: cannot open"}}) {
    const auto r = run_cli("plot routes --plan " + quoted(dir / file) + " --out " + quoted(out));
    EXPECT_EQ(r.exit_code, 2) << r.err;
    EXPECT_TRUE(contains(r.err, message)) << r.err;
  }
  EXPECT_EQ(slurp(out), "OLD");
}

TEST(PlotCommand, NeedsASubcommandAndHasHelp) {
  EXPECT_EQ(run_cli("plot").exit_code, 2);
  for (const char* sub : {"curve", "bench", "routes"}) {
    const auto r = run_cli(std::string("plot ") + sub + " --help");
    EXPECT_EQ(r.exit_code, 0) << sub;
    EXPECT_TRUE(contains(r.out, "--out")) << sub;
  }
}

}  // namespace mrta
