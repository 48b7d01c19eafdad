#include <gtest/gtest.h>

#include "benchmarks/suite/bench_table.hpp"
#include "benchmarks/suite/published.hpp"

namespace mrta::bench {

namespace {
Solution solution(double cost, double seconds, std::vector<std::size_t> sizes, bool degenerate) {
  Solution s;
  s.plan.cost = cost;
  s.seconds = seconds;
  s.plan.degenerate = degenerate;
  for (std::size_t size : sizes) s.plan.routes.emplace_back(size, 0);
  return s;
}
}  // namespace

TEST(BenchTable, SummariseGivesMeanSampleSdBestSizesAndDegenerateShare) {
  BenchRow row;
  summarise({solution(10, 0.1, {5, 1, 2}, false), solution(14, 0.3, {1, 6, 1}, true)}, row);
  EXPECT_EQ(row.repetitions, 2);
  EXPECT_DOUBLE_EQ(row.mean_cost, 12.0);
  EXPECT_DOUBLE_EQ(row.sd_cost, std::sqrt(8.0));  // sample SD: ((−2)² + 2²) / (2 − 1)
  EXPECT_DOUBLE_EQ(row.best_cost, 10.0);
  EXPECT_DOUBLE_EQ(row.mean_seconds, 0.2);
  EXPECT_EQ(row.mean_route_sizes, "5.5/1.5/1.0");  // largest tour first, then averaged
  EXPECT_DOUBLE_EQ(row.degenerate_rate, 0.5);
}

TEST(BenchTable, GapsAreToTheSearchBestAndTheReference) {
  BenchRow row;
  row.mean_cost = 110.0;
  EXPECT_FALSE(row.gap_to_search_pct());
  row.search_best = 100.0;
  row.reference_cost = 120.0;
  EXPECT_NEAR(*row.gap_to_search_pct(), 10.0, 1e-12);
  EXPECT_NEAR(*row.gap_to_reference_pct(), -100.0 / 12.0, 1e-12);
}

TEST(BenchTable, CsvHasTheDocumentedHeaderAndQuotesCommas) {
  BenchRow row;
  row.instance = "uniform N=50";
  row.method = "agent, tuned";
  row.mean_cost = 1.5;
  const std::string csv = bench_csv({row});
  EXPECT_EQ(csv.substr(0, csv.find('\n')),
            "suite,instance,waypoints,robots,objective,depot,distance,method,source,repetitions,mean_cost,sd_cost,"
            "best_cost,mean_seconds,sd_seconds,mean_route_sizes,degenerate_rate,search_best,gap_to_search_pct,"
            "reference_name,reference_cost,gap_to_reference_pct");
  EXPECT_NE(csv.find(",\"agent, tuned\",measured,"), std::string::npos) << csv;
}

TEST(BenchTable, PublishedRowsAreItalicAndShowNoMeasuredStatistics) {
  BenchRow quoted;
  quoted.instance = "kroA100";
  quoted.robots = 3;
  quoted.method = "CPLEX (paper)";
  quoted.source = "published";
  quoted.mean_cost = 20905;
  const std::string md = bench_markdown({quoted});
  EXPECT_NE(md.find("| kroA100 | 3 | *CPLEX (paper)* | 20905.00 | — | — | — |"), std::string::npos) << md;
}

TEST(Published, QuotesTheIssuesValues) {
  EXPECT_EQ(*paper_cplex("kroA100", 3), 20905);
  EXPECT_FALSE(paper_cplex("kroA150", 4));  // the paper has no CPLEX value there
  EXPECT_DOUBLE_EQ(*paper_ours("kroA200", 5), 33086.35);
  EXPECT_DOUBLE_EQ(*paper_moe_means("kroA100", 4), 24561.65);
  EXPECT_DOUBLE_EQ(*minmax_best_known("berlin52", 7), 2440.92);
  const auto eil = minmax_published("eil51", 5);
  ASSERT_EQ(eil.size(), 4u);
  EXPECT_EQ(eil[2].method, "NCE");
  EXPECT_DOUBLE_EQ(eil[2].cost, 119.9);
  EXPECT_EQ(*classic_lkh3("kroB150", 5), 27616);
}

}  // namespace mrta::bench
