// `mrta plot curve|bench|routes` end to end, and the bar chart behind `plot bench`:
// each writes a well-formed SVG with its labels, and every bad input exits 2
// naming the file and leaves an existing --out untouched.
#include <gtest/gtest.h>

#include <cstring>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>

#include "cli/bar_chart.hpp"
#include "learners/metrics.hpp"
#include "test_support.hpp"

namespace mrta {

namespace {
using cli::Bar;
using cli::BarGroup;
using test::error_of;
using test::run_cli;
namespace fs = std::filesystem;

void write(const fs::path& path, const std::string& text) { std::ofstream(path) << text; }

std::string slurp(const fs::path& path) {
  std::ifstream in(path);
  return {std::istreambuf_iterator<char>(in), {}};
}

std::string quoted(const fs::path& path) { return "'" + path.string() + "'"; }

bool contains(const std::string& text, const std::string& part) { return text.find(part) != std::string::npos; }

// True when every element opened is closed in order: enough to catch a broken
// writer (an unescaped '<' or a missing end tag) without an XML library.
::testing::AssertionResult well_formed_svg(const std::string& svg) {
  if (!svg.starts_with("<svg ")) return ::testing::AssertionFailure() << "does not start with <svg";
  std::vector<std::string> open;
  for (std::size_t i = svg.find('<'); i != std::string::npos; i = svg.find('<', i + 1)) {
    const std::size_t end = svg.find('>', i);
    if (end == std::string::npos) return ::testing::AssertionFailure() << "unclosed tag at " << i;
    const std::string tag = svg.substr(i + 1, end - i - 1);
    if (tag.empty()) return ::testing::AssertionFailure() << "empty tag at " << i;
    if (tag.back() == '/') continue;
    if (tag.front() == '/') {
      if (open.empty() || open.back() != tag.substr(1))
        return ::testing::AssertionFailure() << "</" << tag.substr(1) << "> does not close <"
                                             << (open.empty() ? "" : open.back()) << "> at " << i;
      open.pop_back();
    } else {
      const std::string name = tag.substr(0, tag.find_first_of(" \n"));
      if (name.find_first_of("<&\"") != std::string::npos) return ::testing::AssertionFailure() << "bad tag " << name;
      open.push_back(name);
    }
  }
  if (!open.empty()) return ::testing::AssertionFailure() << "<" << open.back() << "> never closed";
  // Text between tags holds no raw '&' other than entities.
  for (auto at = svg.find('&'); at != std::string::npos; at = svg.find('&', at + 1)) {
    bool entity = false;
    for (const char* name : {"amp;", "lt;", "gt;", "quot;"}) entity |= svg.compare(at + 1, std::strlen(name), name) == 0;
    if (!entity) return ::testing::AssertionFailure() << "unescaped & at " << at;
  }
  return ::testing::AssertionSuccess();
}

// Bench tables as `mrta bench` writes them: every column, in order.
const std::string bench_header =
    "suite,instance,waypoints,robots,objective,depot,distance,method,source,repetitions,mean_cost,sd_cost,best_cost,"
    "mean_seconds,sd_seconds,mean_route_sizes,degenerate_rate,search_best,gap_to_search_pct,reference_name,"
    "reference_cost,gap_to_reference_pct\n";

std::string bench_row(const std::string& instance, int robots, const std::string& method, const std::string& source,
                      const std::string& mean, const std::string& sd, const std::string& reference_name = "",
                      const std::string& reference_cost = "", const std::string& objective = "sum") {
  return "paper," + instance + ",100," + std::to_string(robots) + "," + objective + ",none,euclidean," + method + "," +
         source + ",5," + mean + "," + sd + "," + mean + ",0.01,0.001,33.3/33.3/33.4,0,," + "," + reference_name +
         "," + reference_cost + ",\n";
}

const std::string sample_table =
    bench_header + bench_row("kroA100", 3, "kmeans", "measured", "23000.5", "120.5", "CPLEX", "20905") +
    bench_row("kroA100", 3, "\"DAN x64\"", "published", "21500", "", "CPLEX", "20905") +
    bench_row("eil51", 2, "kmeans", "measured", "470.25", "0") +
    bench_row("kroA100", 3, "\"moe, \"\"n100\"\"\"", "measured", "22100", "80");  // a quoted, comma'd method

// The fill of the bar for `method` in `group`: the <rect class="bar" ...> tag right before its tooltip.
std::string fill_of(const std::string& svg, const std::string& group, const std::string& method) {
  const auto title = svg.find("><title>" + group + ": " + method + ":");
  if (title == std::string::npos) return "";
  const auto rect = svg.rfind("<rect class=\"bar\"", title);
  if (rect == std::string::npos || svg.find('>', rect) != title) return "";
  const auto fill = svg.find("fill=\"#", rect);
  return fill < title ? svg.substr(fill + 6, 7) : "";
}

// Some <rect class="bar published" ...> tag holds `attributes`.
bool published_bar_has(const std::string& svg, const std::string& attributes) {
  for (auto at = svg.find("<rect class=\"bar published\""); at != std::string::npos;
       at = svg.find("<rect class=\"bar published\"", at + 1))
    if (svg.substr(at, svg.find('>', at) - at).find(attributes) != std::string::npos) return true;
  return false;
}
}  // namespace

// ---------------------------------------------------------------- read_bench_groups

TEST(BarChart, ReadBenchGroupsGroupsRowsByInstanceAndRobotsInFileOrder) {
  const auto dir = test::scratch_dir("bar-read");
  write(dir / "bench.csv", sample_table);
  const auto groups = cli::read_bench_groups(dir / "bench.csv");
  ASSERT_EQ(groups.size(), 2u);
  EXPECT_EQ(groups[0].label, "kroA100 K=3");
  EXPECT_EQ(groups[1].label, "eil51 K=2");
  // The later kroA100 row joins its group; quoted fields keep their commas and quotes.
  ASSERT_EQ(groups[0].bars.size(), 3u);
  EXPECT_EQ(groups[0].bars[0].label, "kmeans");
  EXPECT_DOUBLE_EQ(groups[0].bars[0].value, 23000.5);
  EXPECT_DOUBLE_EQ(groups[0].bars[0].error, 120.5);
  EXPECT_FALSE(groups[0].bars[0].published);
  EXPECT_EQ(groups[0].bars[1].label, "DAN x64");
  EXPECT_TRUE(groups[0].bars[1].published);
  EXPECT_DOUBLE_EQ(groups[0].bars[1].error, 0.0);  // empty sd_cost: none
  EXPECT_EQ(groups[0].bars[2].label, "moe, \"n100\"");
  ASSERT_TRUE(groups[0].reference.has_value());
  EXPECT_DOUBLE_EQ(*groups[0].reference, 20905);
  EXPECT_EQ(groups[0].reference_label, "CPLEX");
  ASSERT_EQ(groups[1].bars.size(), 1u);
  EXPECT_DOUBLE_EQ(groups[1].bars[0].value, 470.25);
  EXPECT_FALSE(groups[1].reference.has_value());
}

TEST(BarChart, ReadBenchGroupsFindsColumnsByName) {
  const auto dir = test::scratch_dir("bar-columns");
  write(dir / "t.csv", "mean_cost,method,robots,instance\r\n10.5,a,2,x\r\n\r\n12,b,2,x\r\n7,a,4,x\r\n");
  const auto groups = cli::read_bench_groups(dir / "t.csv");
  ASSERT_EQ(groups.size(), 2u);
  EXPECT_EQ(groups[0].label, "x K=2");
  ASSERT_EQ(groups[0].bars.size(), 2u);
  EXPECT_EQ(groups[0].bars[1].label, "b");
  EXPECT_DOUBLE_EQ(groups[0].bars[1].value, 12);
  EXPECT_EQ(groups[1].label, "x K=4");
}

TEST(BarChart, ReadBenchGroupsSplitsMixedObjectives) {
  const auto dir = test::scratch_dir("bar-objectives");
  write(dir / "t.csv", bench_header + bench_row("kroA100", 3, "kmeans", "measured", "23000", "0") +
                           bench_row("kroA100", 3, "kmeans", "measured", "9000", "0", "", "", "max"));
  const auto groups = cli::read_bench_groups(dir / "t.csv");
  ASSERT_EQ(groups.size(), 2u);
  EXPECT_EQ(groups[0].label, "kroA100 K=3 sum");
  EXPECT_EQ(groups[1].label, "kroA100 K=3 max");
}

TEST(BarChart, ReadBenchGroupsRejectsBadTablesNamingFileAndLine) {
  const auto dir = test::scratch_dir("bar-bad");
  auto error_for = [&](const std::string& name, const std::string& content) {
    write(dir / name, content);
    return error_of([&] { cli::read_bench_groups(dir / name); });
  };
  std::string e = error_for("nocol.csv", "instance,robots,method\nx,2,a\n");
  EXPECT_TRUE(contains(e, "nocol.csv line 1") && contains(e, "mean_cost")) << e;
  e = error_for("nan.csv", bench_header + bench_row("x", 2, "a", "measured", "1", "0") +
                               bench_row("x", 2, "b", "measured", "12.5abc", "0"));
  EXPECT_TRUE(contains(e, "nan.csv line 3") && contains(e, "12.5abc")) << e;
  e = error_for("robots.csv", "instance,robots,method,mean_cost\nx,three,a,1\n");
  EXPECT_TRUE(contains(e, "robots.csv line 2") && contains(e, "three")) << e;
  e = error_for("short.csv", "instance,robots,method,mean_cost\nx,2,a\n");
  EXPECT_TRUE(contains(e, "short.csv line 2") && contains(e, "expected 4 fields")) << e;
  e = error_for("quote.csv", "instance,robots,method,mean_cost\nx,2,\"a,1\n");
  EXPECT_TRUE(contains(e, "quote.csv line 2") && contains(e, "never closed")) << e;
  e = error_for("header.csv", bench_header);
  EXPECT_TRUE(contains(e, "header.csv") && contains(e, "no rows")) << e;
  e = error_for("empty.csv", "");
  EXPECT_TRUE(contains(e, "empty.csv") && contains(e, "empty")) << e;
  e = error_of([&] { cli::read_bench_groups(dir / "missing.csv"); });
  EXPECT_TRUE(contains(e, "missing.csv") && contains(e, "cannot open")) << e;
}

// ---------------------------------------------------------------- bar_chart_svg

TEST(BarChart, LabelsEveryBarGroupAndReference) {
  const std::vector<BarGroup> groups = {
      {"kroA100 K=3", {{"kmeans", 23000, 120}, {"DAN x64", 21500, 0, true}, {"search", 21200}}, 20905, "CPLEX"},
      {"kroB100 K=3", {{"kmeans", 24000, 0}, {"search", 22000, 50}}, std::nullopt, ""},
  };
  const std::string svg = cli::bar_chart_svg("paper: K=3 & more", "mean cost (instance units)", groups);
  EXPECT_TRUE(well_formed_svg(svg));
  for (const char* label : {"kmeans", "DAN x64", "search", "kroA100 K=3", "kroB100 K=3", "CPLEX 20905",
                            "mean cost (instance units)", "paper: K=3 &amp; more", ">23000<", ">21500<"})
    EXPECT_TRUE(contains(svg, label)) << label;
  // One colour per method across groups, different methods differ.
  EXPECT_EQ(fill_of(svg, "kroA100 K=3", "kmeans"), fill_of(svg, "kroB100 K=3", "kmeans"));
  EXPECT_EQ(fill_of(svg, "kroA100 K=3", "search"), fill_of(svg, "kroB100 K=3", "search"));
  EXPECT_NE(fill_of(svg, "kroA100 K=3", "kmeans"), "");
  EXPECT_NE(fill_of(svg, "kroA100 K=3", "kmeans"), fill_of(svg, "kroA100 K=3", "search"));
  // The published bar is outlined, and the key says so; whiskers only where sd > 0.
  EXPECT_TRUE(published_bar_has(svg, "fill=\"white\" stroke=\"#"));
  EXPECT_TRUE(contains(svg, "outlined bars"));
  std::size_t whiskers = 0;
  for (auto at = svg.find("class=\"whisker\""); at != std::string::npos; at = svg.find("class=\"whisker\"", at + 1))
    ++whiskers;
  EXPECT_EQ(whiskers, 2u);
  // All values are far from 0: the axis starts above it and says so.
  EXPECT_TRUE(contains(svg, "axis starts at"));
  EXPECT_TRUE(contains(svg, "axis-break"));
}

TEST(BarChart, AxisFromZeroWhenValuesAreNotFarFromIt) {
  const std::string svg =
      cli::bar_chart_svg("t", "cost", {{"g K=2", {{"a", 100}, {"b", 300, 20}}, std::nullopt, ""}});
  EXPECT_TRUE(well_formed_svg(svg));
  EXPECT_FALSE(contains(svg, "axis starts at"));
  EXPECT_FALSE(contains(svg, "axis-break"));
  EXPECT_FALSE(contains(svg, "outlined bars"));  // no published bar: no key for it
}

TEST(BarChart, GroupsOfVeryDifferentScaleGetTheirOwnAxes) {
  const std::vector<BarGroup> groups = {{"eil51 K=2", {{"a", 430}, {"b", 470}}, 426, "optimal"},
                                        {"kroA100 K=3", {{"a", 23000}, {"b", 21500}}, std::nullopt, ""}};
  const std::string svg = cli::bar_chart_svg("t", "cost", groups);
  EXPECT_TRUE(well_formed_svg(svg));
  EXPECT_TRUE(contains(svg, "its own y axis"));
  EXPECT_TRUE(contains(svg, "optimal 426"));
  EXPECT_FALSE(contains(cli::bar_chart_svg("t", "cost", {groups[1]}), "its own y axis"));
}

TEST(BarChart, ManyGroupsWrapIntoRowsOfReadableWidth) {
  // The min-max suite's size: 20 groups of 12 bars, on one scale.
  std::vector<BarGroup> groups;
  for (int g = 0; g < 20; ++g) {
    BarGroup group{"inst" + std::to_string(g) + " K=3", {}, 200.0 + g, "best"};
    for (int b = 0; b < 12; ++b) group.bars.push_back({"method-" + std::to_string(b), 210.0 + g + b});
    groups.push_back(group);
  }
  const std::string svg = cli::bar_chart_svg("minmax", "makespan", groups);
  EXPECT_TRUE(well_formed_svg(svg));
  const double width = std::stod(svg.substr(svg.find("width=\"") + 7));
  EXPECT_LE(width, 1600 + 24 + 20);
  std::size_t rows = 0;
  for (auto at = svg.find(">makespan</text>"); at != std::string::npos; at = svg.find(">makespan</text>", at + 1)) ++rows;
  EXPECT_GE(rows, 3u);  // one y axis title per row
  for (int g = 0; g < 20; ++g) EXPECT_TRUE(contains(svg, ">inst" + std::to_string(g) + " K=3<")) << g;
  EXPECT_FALSE(contains(svg, "its own y axis"));  // wrapping keeps one scale
  // A single group stays on one, narrower row.
  const std::string one_row = cli::bar_chart_svg("minmax", "makespan", {groups[0]});
  EXPECT_LT(std::stod(one_row.substr(one_row.find("width=\"") + 7)), width);
}

TEST(BarChart, EscapesLabelsAndSurvivesNoData) {
  const std::string svg = cli::bar_chart_svg("<t>", "cost", {{"a<b K=1", {{"x&y", 5}}, 4, "\"ref\""}});
  EXPECT_TRUE(well_formed_svg(svg));
  EXPECT_TRUE(contains(svg, "a&lt;b K=1"));
  EXPECT_TRUE(contains(svg, "x&amp;y"));
  EXPECT_TRUE(contains(svg, "&quot;ref&quot; 4.00"));
  const std::string empty = cli::bar_chart_svg("t", "cost", {});
  EXPECT_TRUE(well_formed_svg(empty));
  EXPECT_TRUE(contains(empty, "no data"));
}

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
  for (const auto& [path, message] : std::vector<std::pair<fs::path, std::string>>{
           {dir / "missing.csv", "missing.csv"}, {dir / "empty-run", "metrics.csv"}, {dir / "bad.csv", "bad.csv line 3"}}) {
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
