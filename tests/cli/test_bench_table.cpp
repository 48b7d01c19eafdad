// read_bench_groups and bench_chart: a `mrta bench` table as bar-chart data,
// in the cost view and the gap view (% above search), and bad tables as
// errors naming the file and line.
#include <gtest/gtest.h>

#include <fstream>

#include "cli/bench_table.hpp"
#include "cli/bench_table_testing.hpp"
#include "test_support.hpp"

namespace mrta {

namespace {
using test::bench_header;
using test::bench_row;
using test::bench_row_vs_search;
using test::error_of;
using test::sample_table;
namespace fs = std::filesystem;

void write(const fs::path& path, const std::string& text) { std::ofstream(path) << text; }
bool contains(const std::string& text, const std::string& part) { return text.find(part) != std::string::npos; }
}  // namespace

TEST(BenchChart, ReadBenchGroupsGroupsRowsByInstanceAndRobotsInFileOrder) {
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

TEST(BenchChart, ReadBenchGroupsFindsColumnsByName) {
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

TEST(BenchChart, ReadBenchGroupsSplitsMixedObjectives) {
  const auto dir = test::scratch_dir("bar-objectives");
  write(dir / "t.csv", bench_header + bench_row("kroA100", 3, "kmeans", "measured", "23000", "0") +
                           bench_row("kroA100", 3, "kmeans", "measured", "9000", "0", "", "", "max"));
  const auto groups = cli::read_bench_groups(dir / "t.csv");
  ASSERT_EQ(groups.size(), 2u);
  EXPECT_EQ(groups[0].label, "kroA100 K=3 sum");
  EXPECT_EQ(groups[1].label, "kroA100 K=3 max");
}

TEST(BenchChart, ReadBenchGroupsRejectsBadTablesNamingFileAndLine) {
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

TEST(BenchChart, GapViewIsPercentAboveSearchWithTheReferenceAndDegenerateShare) {
  const auto dir = test::scratch_dir("bench-gap");
  write(dir / "t.csv", bench_header + bench_row_vs_search("kroA100", 3, "search", "measured", 20000, 0, 20000) +
                           bench_row_vs_search("kroA100", 3, "kmeans", "measured", 21000, 200, 20000) +
                           bench_row_vs_search("kroA100", 3, "moe", "measured", 30000, 0, 20000, 1.0) +
                           bench_row("eil51", 2, "kmeans", "measured", "470", "0"));  // no search: no bar
  const auto gap = cli::read_bench_groups(dir / "t.csv", cli::BenchView::gap);
  ASSERT_EQ(gap.size(), 1u);  // eil51 has nothing to compare with
  ASSERT_EQ(gap[0].bars.size(), 3u);
  EXPECT_NEAR(gap[0].bars[0].value, 0.0, 1e-9);
  EXPECT_NEAR(gap[0].bars[1].value, 5.0, 1e-4);
  EXPECT_NEAR(gap[0].bars[1].error, 1.0, 1e-9);  // 200 of 20000
  EXPECT_NEAR(gap[0].bars[2].value, 50.0, 1e-4);
  EXPECT_DOUBLE_EQ(gap[0].bars[2].degenerate_rate, 1.0);
  ASSERT_TRUE(gap[0].reference.has_value());
  EXPECT_NEAR(*gap[0].reference, 100.0 * (20905.0 / 20000.0 - 1.0), 1e-9);  // CPLEX, as % above search
  EXPECT_EQ(gap[0].reference_label, "CPLEX");

  const auto cost = cli::read_bench_groups(dir / "t.csv", cli::BenchView::cost);
  ASSERT_EQ(cost.size(), 2u);
  EXPECT_DOUBLE_EQ(cost[0].bars[1].value, 21000);
  EXPECT_DOUBLE_EQ(*cost[0].reference, 20905);

  const plots::BarChart chart = cli::bench_chart(dir / "t.csv", cli::BenchView::gap);
  EXPECT_EQ(chart.format, plots::ValueFormat::percent);
  EXPECT_TRUE(chart.clip_outliers);
  EXPECT_EQ(cli::bench_chart_title("paper", chart), "paper: mean cost per method, % above search");
}

TEST(BenchChart, GapViewFallsBackToCostsWithoutASearchReference) {
  const auto dir = test::scratch_dir("bench-gap-none");
  write(dir / "t.csv", sample_table);
  const plots::BarChart chart = cli::bench_chart(dir / "t.csv", cli::BenchView::gap);
  EXPECT_EQ(chart.format, plots::ValueFormat::cost);
  ASSERT_EQ(chart.groups.size(), 2u);
  ASSERT_FALSE(chart.notes.empty());
  EXPECT_TRUE(contains(chart.notes.front(), "no search reference"));
  EXPECT_EQ(cli::bench_chart_title("paper", chart), "paper: mean cost per method");
}

TEST(BenchChart, DegenerateRateOutsideZeroToOneIsAnError) {
  const auto dir = test::scratch_dir("bench-degenerate");
  write(dir / "t.csv", bench_header + bench_row_vs_search("x", 2, "a", "measured", 10, 0, 10, 1.5));
  const std::string e = error_of([&] { cli::read_bench_groups(dir / "t.csv"); });
  EXPECT_TRUE(contains(e, "t.csv line 2") && contains(e, "degenerate_rate")) << e;
}

}  // namespace mrta
