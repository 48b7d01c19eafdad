#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <tuple>
#include <vector>

#include "test_support.hpp"

namespace mrta {

namespace {
std::string read(const std::filesystem::path& path) {
  std::ifstream in(path);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

// A bench CSV's rows keyed by (waypoints, robots, method), each row's fields by column name.
using CsvRow = std::map<std::string, std::string>;
std::map<std::tuple<int, int, std::string>, CsvRow> bench_rows(const std::string& csv) {
  auto split = [](const std::string& line) {
    std::vector<std::string> fields;
    std::stringstream in(line);
    for (std::string field; std::getline(in, field, ',');) fields.push_back(field);
    return fields;
  };
  std::stringstream lines(csv);
  std::string line;
  std::getline(lines, line);
  const auto header = split(line);
  std::map<std::tuple<int, int, std::string>, CsvRow> rows;
  while (std::getline(lines, line)) {
    const auto fields = split(line);
    CsvRow row;
    for (std::size_t c = 0; c < header.size() && c < fields.size(); ++c) row[header[c]] = fields[c];
    rows[{std::stoi(row["waypoints"]), std::stoi(row["robots"]), row["method"]}] = row;
  }
  return rows;
}

// A tiny min-max model from a shared depot, trained here for `steps` steps
// (validated and checkpointed at the last) into `out`.
test::CliResult train_depot_model(const std::string& agent, const std::string& robots, int batch, int steps,
                                  const std::filesystem::path& out) {
  const std::string b = std::to_string(batch), t = std::to_string(steps);
  return test::run_cli("train " + agent + " --waypoints 20 --robots " + robots + " --batch " + b +
                       " --objective max --depot first --validation-size " + b + " --validate-every " + t +
                       " --checkpoint-every " + t + " --steps " + t + " --quiet --out '" + out.string() + "'");
}

// `mrta ARGS` fails with exit code 2 and gives `reason` on stderr.
void expect_bad_input(const std::string& args, const std::string& reason) {
  const auto r = test::run_cli(args);
  EXPECT_EQ(r.exit_code, 2) << args;
  EXPECT_NE(r.err.find(reason), std::string::npos) << args << ": " << r.err;
}
}  // namespace

// Every suite end to end in --quick mode: the whole path from TSPLIB files to
// the written table, with every allocator and the shipped models.
class BenchQuick : public ::testing::TestWithParam<std::string> {};

TEST_P(BenchQuick, WritesItsTableAsCsvAndMarkdown) {
  MRTA_REQUIRE_TSPLIB(path, "kroA100.tsp");
  const auto out = test::scratch_dir("bench-" + GetParam());
  const auto r = test::run_cli("bench " + GetParam() + " --quick --quiet --tsplib " + path.parent_path().string() +
                               " --out " + out.string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const std::string csv = read(out / (GetParam() + ".csv")), md = read(out / (GetParam() + ".md"));
  EXPECT_EQ(csv.rfind("suite,instance,", 0), 0u);
  for (const char* method : {"kmeans", "search"})
    EXPECT_NE(csv.find(std::string(",") + method + ","), std::string::npos) << method << " missing:\n" << csv;
  EXPECT_NE(md.find("- command: `mrta bench " + GetParam()), std::string::npos) << md;
  EXPECT_NE(r.out.find("| instance | K | method |"), std::string::npos);
  EXPECT_EQ(read(out / (GetParam() + ".svg")).rfind("<svg", 0), 0u);
}

INSTANTIATE_TEST_SUITE_P(Suites, BenchQuick, ::testing::Values("paper", "generalisation", "minmax", "classic"));

TEST(BenchCommand, ReadsItsFlagsFromAConfigFile) {
  const auto dir = test::scratch_dir("bench-config");
  std::ofstream(dir / "quick.toml") << "quick = true\nquiet = true\nno-shipped = true\nout = \"" << (dir / "out").string()
                                    << "\"\n";
  const auto r = test::run_cli("bench generalisation --config " + (dir / "quick.toml").string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(std::filesystem::exists(dir / "out" / "generalisation.csv"));
  EXPECT_EQ(read(dir / "out" / "generalisation.csv").find("moe-"), std::string::npos);  // no-shipped held
  std::ofstream(dir / "bad.toml") << "repetition = 3\n";
  const auto bad = test::run_cli("bench generalisation --quick --config " + (dir / "bad.toml").string());
  EXPECT_EQ(bad.exit_code, 2);
  EXPECT_NE(bad.err.find("'repetition'"), std::string::npos) << bad.err;
  std::filesystem::remove_all(dir);
}

TEST(BenchCommand, PaperQuickHasEveryAllocatorRefinedAndThePapersValues) {
  MRTA_REQUIRE_TSPLIB(path, "kroA100.tsp");
  const auto out = test::scratch_dir("bench-paper-rows");
  const auto r = test::run_cli("bench paper --quick --quiet --tsplib " + path.parent_path().string() + " --out " +
                               out.string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const std::string csv = read(out / "paper.csv");
  for (const char* method : {"spectral", "mincut", "moe-n100-k3", "kmeans+refine", "moe-n100-k3+refine",
                             "CPLEX (paper)", "Ours (paper Table I)", "MoE (paper Table III)", "Ours (paper Table II)"})
    EXPECT_NE(csv.find(std::string(",") + method + ","), std::string::npos) << method << " missing:\n" << csv;
}

// DAN's test set needs no data files: every cell of its Table 1, every
// allocator alone and refined, search, the published rows, and the rows of an
// agent of K=5 (trained here for five steps) in the K=5 cells only.
TEST(BenchCommand, DanQuickHasEveryCellMethodAgentAndPublishedRow) {
  const auto dir = test::scratch_dir("bench-dan");
  // An agent joins the cells its training fits: min-max from a shared depot, K = 5.
  const auto trained = train_depot_model("--agent mlp --agent-option hidden=16", "5", 8, 5, dir / "k5");
  ASSERT_EQ(trained.exit_code, 0) << trained.err;
  const auto out = dir / "results";
  const auto r = test::run_cli("bench dan --quick --quiet --no-shipped --agent '" + (dir / "k5").string() +
                               "' --out '" + out.string() + "'");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const std::string csv = read(out / "dan.csv"), md = read(out / "dan.md");
  const auto rows = bench_rows(csv);
  const std::vector<std::string> measured = {"search",   "random",          "random+refine", "kmeans",
                                             "kmeans+refine", "spectral", "spectral+refine", "mincut",
                                             "mincut+refine"};
  const std::vector<std::string> agent = {"k5 (greedy)", "k5 (best of 64)", "k5 (8 views x 8)", "k5 (greedy)+refine"};
  for (auto [n, m] : std::vector<std::pair<int, int>>{{50, 5}, {50, 10}, {100, 5}, {100, 10}, {200, 10}, {200, 20}}) {
    std::vector<std::string> expected = measured;
    if (m == 5) expected.insert(expected.end(), agent.begin(), agent.end());
    for (const auto& method : expected) {
      const auto it = rows.find({n, m, method});
      ASSERT_NE(it, rows.end()) << "n=" << n << " m=" << m << " " << method << " missing:\n" << csv;
      const CsvRow& row = it->second;
      EXPECT_EQ(row.at("instance"), "DAN n=" + std::to_string(n));
      EXPECT_EQ(row.at("objective"), "max");
      EXPECT_EQ(row.at("depot"), "0");  // shared, at waypoint 0
      EXPECT_EQ(row.at("repetitions"), "2") << method;  // --quick: two test instances
      EXPECT_GT(std::stod(row.at("mean_cost")), 0.5) << method;
      EXPECT_FALSE(row.at("gap_to_search_pct").empty()) << method;
      EXPECT_EQ(row.at("reference_name"), "best published learned");
    }
    if (m != 5) {
      for (const auto& method : agent) EXPECT_EQ(rows.count({n, m, method}), 0u) << "n=" << n << " m=" << m;
    }
    for (const char* method : {"OR-Tools", "DAN greedy", "DAN s.64", "ScheduleNet"})
      EXPECT_EQ(rows.count({n, m, method}), 1u) << "n=" << n << " m=" << m << " " << method;
    EXPECT_EQ(rows.count({n, m, "Hu et al. 2020"}), n == 200 ? 0u : 1u) << "n=" << n << " m=" << m;
    EXPECT_EQ(rows.count({n, m, "exact-mtsp"}), 0u);
  }
  // Each repetition is another test instance, so the two costs differ.
  const CsvRow& kmeans = rows.at({50, 5, "kmeans"});
  EXPECT_LT(std::stod(kmeans.at("best_cost")), std::stod(kmeans.at("mean_cost")));
  EXPECT_EQ(rows.at({50, 5, "DAN s.64"}).at("mean_cost"), "2.120000");
  EXPECT_EQ(rows.at({200, 20, "ScheduleNet"}).at("mean_cost"), "2.440000");
  EXPECT_EQ(rows.at({100, 5, "kmeans"}).at("reference_cost"), "2.480000");  // Hu et al. below DAN s.64
  EXPECT_NE(md.find("- command: `mrta bench dan --instances 500 --refine 50ms "), std::string::npos) << md;
  EXPECT_NE(md.find("`exact-mtsp` is left out"), std::string::npos) << md;
  EXPECT_EQ(read(out / "dan.svg").rfind("<svg", 0), 0u);
  std::filesystem::remove_all(dir);
}

// The shift suite needs no data files: its families are generated. In quick
// mode two families at K = 5, each with kmeans alone and refined, search, and
// the shipped min-max model's four rows, every row measured against kmeans' mean.
TEST(BenchCommand, ShiftQuickMeasuresTheMinMaxModelAgainstKmeansOnEachFamily) {
  const auto out = test::scratch_dir("bench-shift");
  const auto r = test::run_cli("bench shift --quick --quiet --out '" + out.string() + "'");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const std::string csv = read(out / "shift.csv"), md = read(out / "shift.md");
  std::map<std::string, double> kmeans_cost;
  for (const std::string instance : {"uniform N=100", "ring N=100"}) {
    // The rows of this instance only: both families share N and K.
    std::stringstream lines(csv);
    std::string line, kept;
    std::getline(lines, kept);
    kept += "\n";
    while (std::getline(lines, line))
      if (line.find("," + instance + ",") != std::string::npos) kept += line + "\n";
    const auto rows = bench_rows(kept);
    ASSERT_EQ(rows.size(), 7u) << instance << ":\n" << csv;
    for (const std::string method : {"search", "kmeans", "kmeans+refine", "minmax-depot (greedy)",
                                     "minmax-depot (best of 64)", "minmax-depot (8 views x 8)",
                                     "minmax-depot (greedy)+refine"}) {
      const auto it = rows.find({100, 5, method});
      ASSERT_NE(it, rows.end()) << instance << " " << method << " missing:\n" << csv;
      const CsvRow& row = it->second;
      EXPECT_EQ(row.at("objective"), "max");
      EXPECT_EQ(row.at("depot"), "0");
      EXPECT_EQ(row.at("repetitions"), "2") << method;
      EXPECT_EQ(row.at("reference_name"), "kmeans");
      EXPECT_EQ(row.at("reference_cost"), rows.at({100, 5, "kmeans"}).at("mean_cost")) << method;
      EXPECT_FALSE(row.at("gap_to_search_pct").empty()) << method;
    }
    EXPECT_EQ(rows.at({100, 5, "kmeans"}).at("gap_to_reference_pct"), "0.000");
    kmeans_cost[instance] = std::stod(rows.at({100, 5, "kmeans"}).at("mean_cost"));
  }
  EXPECT_NE(kmeans_cost["uniform N=100"], kmeans_cost["ring N=100"]);  // two families, two sets of instances
  EXPECT_NE(md.find("- command: `mrta bench shift --repetitions 0 --refine 50ms "), std::string::npos) << md;
  EXPECT_NE(md.find("Reference: kmeans' mean in the same cell."), std::string::npos) << md;
  EXPECT_EQ(read(out / "shift.svg").rfind("<svg", 0), 0u);
  std::filesystem::remove_all(out);
}

// --cells runs only the cells named; --force adds an agent outside its
// training record (a K=5 model on K=10 cannot run: its K is fixed; an any-K
// model trained for K 2..3 can), its rows marked.
TEST(BenchCommand, DanCellsAndForceChooseWhatRuns) {
  const auto dir = test::scratch_dir("bench-dan-cells");
  const auto trained =
      train_depot_model("--agent fleet --agent-option dim=8,heads=2,ff=8,layers=1,robot_layers=1", "2:3", 4, 2, dir / "k23");
  ASSERT_EQ(trained.exit_code, 0) << trained.err;
  const std::string agent = " --quick --quiet --no-shipped --agent '" + (dir / "k23").string() + "'";
  const auto plain = dir / "plain", forced = dir / "forced";
  ASSERT_EQ(test::run_cli("bench dan --cells 50x10 " + agent + " --out '" + plain.string() + "'").exit_code, 0);
  const auto r = test::run_cli("bench dan --cells 50x10,100x10 --force" + agent + " --out '" + forced.string() + "'");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto plain_rows = bench_rows(read(plain / "dan.csv")), forced_rows = bench_rows(read(forced / "dan.csv"));
  for (const auto& [key, row] : plain_rows) {
    EXPECT_EQ(std::get<0>(key), 50);
    EXPECT_EQ(std::get<1>(key), 10);
    EXPECT_EQ(std::get<2>(key).find("k23"), std::string::npos) << "K=10 is outside its record: " << std::get<2>(key);
  }
  EXPECT_EQ(plain_rows.count({50, 10, "kmeans"}), 1u);
  EXPECT_EQ(forced_rows.count({50, 5, "kmeans"}), 0u);
  for (auto [n, m] : std::vector<std::pair<int, int>>{{50, 10}, {100, 10}}) {
    for (const char* method : {"k23 [outside training] (greedy)", "k23 [outside training] (best of 64)",
                               "k23 [outside training] (greedy)+refine"}) {
      const auto it = forced_rows.find({n, m, method});
      ASSERT_NE(it, forced_rows.end()) << n << "x" << m << " " << method;
      EXPECT_GT(std::stod(it->second.at("mean_cost")), 0.5);
    }
  }
  EXPECT_NE(read(forced / "dan.md").find("--cells 50x10,100x10 --agent"), std::string::npos);
  EXPECT_NE(read(forced / "dan.md").find("--force"), std::string::npos);
  std::filesystem::remove_all(dir);
}

TEST(BenchCommand, DanCountsInstancesNotRepetitions) {
  const auto out = test::scratch_dir("bench-dan-bad");
  const std::string to = " --quiet --out " + out.string();
  expect_bad_input("bench dan --repetitions 5" + to, "--instances, not --repetitions");
  expect_bad_input("bench dan --instances 501" + to, "--instances must be 1..500 (DAN's test set), got 501");
  expect_bad_input("bench dan --instances -1" + to, "got -1");
  expect_bad_input("bench generalisation --instances 5" + to, "--instances is for the dan suite");
  expect_bad_input("bench dan --quick --agent no-such-model" + to, "no-such-model");
  expect_bad_input("bench dan --quick --cells 50x7" + to, "--cells 50x7 is not a cell of DAN's Table 1 (50x5, 50x10");
  expect_bad_input("bench dan --quick --cells 50by5" + to, "--cells '50by5': expected n x m");
  expect_bad_input("bench paper --quick --cells 50x5" + to, "--cells is for the dan suite");
  expect_bad_input("bench shift --quick --instances 5" + to, "--instances is for the dan suite");
  expect_bad_input("bench shift --quick --agent no-such-model" + to, "no-such-model");
  EXPECT_FALSE(std::filesystem::exists(out / "dan.csv"));
  EXPECT_FALSE(std::filesystem::exists(out / "shift.csv"));
}

TEST(BenchCommand, BadInputIsExitCode2WithTheReason) {
  const auto out = test::scratch_dir("bench-bad");
  expect_bad_input("bench nosuch --quiet --out " + out.string(), "unknown suite 'nosuch'");
  expect_bad_input("bench paper --quick --quiet --tsplib " + (out / "missing").string() + " --out " + out.string(),
                   "kroA100.tsp not found");
  expect_bad_input("bench paper --refine 0 --quiet --out " + out.string(), "search budget '0'");
  EXPECT_FALSE(std::filesystem::exists(out / "paper.csv"));
}

}  // namespace mrta
