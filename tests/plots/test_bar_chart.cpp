// The bar chart: labels on every bar, group and reference, one colour per
// method, axes that start at 0 only when honest, small multiples, rows,
// escaping, and the gap view's signed percentages, outliers and degenerate bars.
#include <gtest/gtest.h>

#include "plots/bar_chart.hpp"
#include "plots/svg_testing.hpp"

namespace mrta {

namespace {
using plots::Bar;
using plots::BarChart;
using plots::BarGroup;
using test::well_formed_svg;

bool contains(const std::string& text, const std::string& part) { return text.find(part) != std::string::npos; }

std::string chart_svg(const std::string& title, const std::string& value_label, const std::vector<BarGroup>& groups) {
  BarChart chart;
  chart.title = title;
  chart.value_label = value_label;
  chart.groups = groups;
  return plots::bar_chart_svg(chart);
}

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

TEST(BarChart, LabelsEveryBarGroupAndReference) {
  const std::vector<BarGroup> groups = {
      {"kroA100 K=3", {{"kmeans", 23000, 120}, {"DAN x64", 21500, 0, true}, {"search", 21200}}, 20905, "CPLEX"},
      {"kroB100 K=3", {{"kmeans", 24000, 0}, {"search", 22000, 50}}, std::nullopt, ""},
  };
  const std::string svg = chart_svg("paper: K=3 & more", "mean cost (instance units)", groups);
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
      chart_svg("t", "cost", {{"g K=2", {{"a", 100}, {"b", 300, 20}}, std::nullopt, ""}});
  EXPECT_TRUE(well_formed_svg(svg));
  EXPECT_FALSE(contains(svg, "axis starts at"));
  EXPECT_FALSE(contains(svg, "axis-break"));
  EXPECT_FALSE(contains(svg, "outlined bars"));  // no published bar: no key for it
}

TEST(BarChart, GroupsOfVeryDifferentScaleGetTheirOwnAxes) {
  const std::vector<BarGroup> groups = {{"eil51 K=2", {{"a", 430}, {"b", 470}}, 426, "optimal"},
                                        {"kroA100 K=3", {{"a", 23000}, {"b", 21500}}, std::nullopt, ""}};
  const std::string svg = chart_svg("t", "cost", groups);
  EXPECT_TRUE(well_formed_svg(svg));
  EXPECT_TRUE(contains(svg, "its own y axis"));
  EXPECT_TRUE(contains(svg, "optimal 426"));
  EXPECT_FALSE(contains(chart_svg("t", "cost", {groups[1]}), "its own y axis"));
}

TEST(BarChart, ManyGroupsWrapIntoRowsOfReadableWidth) {
  // The min-max suite's size: 20 groups of 12 bars, on one scale.
  std::vector<BarGroup> groups;
  for (int g = 0; g < 20; ++g) {
    BarGroup group{"inst" + std::to_string(g) + " K=3", {}, 200.0 + g, "best"};
    for (int b = 0; b < 12; ++b) group.bars.push_back({"method-" + std::to_string(b), 210.0 + g + b});
    groups.push_back(group);
  }
  const std::string svg = chart_svg("minmax", "makespan", groups);
  EXPECT_TRUE(well_formed_svg(svg));
  const double width = std::stod(svg.substr(svg.find("width=\"") + 7));
  EXPECT_LE(width, 1600 + 24 + 20);
  std::size_t rows = 0;
  for (auto at = svg.find(">makespan</text>"); at != std::string::npos; at = svg.find(">makespan</text>", at + 1)) ++rows;
  EXPECT_GE(rows, 3u);  // one y axis title per row
  for (int g = 0; g < 20; ++g) EXPECT_TRUE(contains(svg, ">inst" + std::to_string(g) + " K=3<")) << g;
  EXPECT_FALSE(contains(svg, "its own y axis"));  // wrapping keeps one scale
  // A single group stays on one, narrower row.
  const std::string one_row = chart_svg("minmax", "makespan", {groups[0]});
  EXPECT_LT(std::stod(one_row.substr(one_row.find("width=\"") + 7)), width);
}

TEST(BarChart, EscapesLabelsAndSurvivesNoData) {
  const std::string svg = chart_svg("<t>", "cost", {{"a<b K=1", {{"x&y", 5}}, 4, "\"ref\""}});
  EXPECT_TRUE(well_formed_svg(svg));
  EXPECT_TRUE(contains(svg, "a&lt;b K=1"));
  EXPECT_TRUE(contains(svg, "x&amp;y"));
  EXPECT_TRUE(contains(svg, "&quot;ref&quot; 4.00"));
  const std::string empty = chart_svg("t", "cost", {});
  EXPECT_TRUE(well_formed_svg(empty));
  EXPECT_TRUE(contains(empty, "no data"));
}

// ---------------------------------------------------------------- the gap view

namespace {
// The height attribute of the bar whose tooltip starts "<group>: <method>:".
double height_of(const std::string& svg, const std::string& group, const std::string& method) {
  const auto title = svg.find("><title>" + group + ": " + method + ":");
  if (title == std::string::npos) return -1;
  const auto rect = svg.rfind("<rect class=\"bar", title);
  const auto h = svg.find("height=\"", rect);
  return h < title ? std::stod(svg.substr(h + 8)) : -1;
}

BarChart gap_chart(std::vector<BarGroup> groups) {
  BarChart chart;
  chart.title = "gap";
  chart.value_label = "% above search";
  chart.format = plots::ValueFormat::percent;
  chart.clip_outliers = true;
  chart.groups = std::move(groups);
  return chart;
}
}  // namespace

TEST(BarChart, PercentFormatSignsEveryValueAndTheReference) {
  const std::string svg = plots::bar_chart_svg(
      gap_chart({{"kroA100 K=3", {{"search", 0.0}, {"kmeans", 8.42}, {"refine", -0.5}}, -3.16, "CPLEX"}}));
  EXPECT_TRUE(well_formed_svg(svg));
  for (const char* label : {">0.00 %<", ">+8.42 %<", ">-0.50 %<", "CPLEX -3.16 %"}) EXPECT_TRUE(contains(svg, label)) << label;
  // Across 0: the bar below it hangs from the 0 line, the one above stands on it.
  EXPECT_GT(height_of(svg, "kroA100 K=3", "refine"), 0.0);
  EXPECT_FALSE(contains(svg, "axis starts at"));
}

TEST(BarChart, FarOutliersRunOffTheAxisSoSmallGapsStayReadable) {
  const std::vector<BarGroup> groups = {
      {"kroA100 K=3", {{"search", 0.0}, {"a", 1.0}, {"b", 2.0}, {"c", 4.0}, {"random", 103.0}}, std::nullopt, ""}};
  BarChart clipped = gap_chart(groups);
  const std::string svg = plots::bar_chart_svg(clipped);
  EXPECT_TRUE(well_formed_svg(svg));
  EXPECT_TRUE(contains(svg, "class=\"clipped\""));
  EXPECT_TRUE(contains(svg, ">+103 %<"));  // the cut bar keeps its true value
  EXPECT_TRUE(contains(svg, "runs off the axis"));
  // The 4 % bar fills much of the plot instead of 4 % of a 0-110 axis.
  EXPECT_GT(height_of(svg, "kroA100 K=3", "c"), 150.0);
  EXPECT_NEAR(height_of(svg, "kroA100 K=3", "random"), 300.0, 1.0);  // to the top of the axis

  BarChart whole = clipped;
  whole.clip_outliers = false;
  const std::string unclipped = plots::bar_chart_svg(whole);
  EXPECT_FALSE(contains(unclipped, "class=\"clipped\""));
  EXPECT_LT(height_of(unclipped, "kroA100 K=3", "c"), 20.0);
}

TEST(BarChart, DegenerateBarsAreHatchedAndSayHowOften) {
  const std::string svg = chart_svg(
      "t", "cost", {{"berlin52 K=5", {{"kmeans", 2500}, {"moe", 5114, 93, false, 1.0}, {"mlp", 3000, 0, false, 0.25}},
                     std::nullopt, ""}});
  EXPECT_TRUE(well_formed_svg(svg));
  EXPECT_EQ(test::count_of(svg, "class=\"degenerate\""), 2u);
  EXPECT_TRUE(contains(svg, "url(#degenerate-hatch)"));
  EXPECT_TRUE(contains(svg, "5114 · 100 % degenerate"));
  EXPECT_TRUE(contains(svg, "3000 · 25 % degenerate"));
  EXPECT_TRUE(contains(svg, "hatched: some plans degenerate"));
  EXPECT_FALSE(contains(chart_svg("t", "cost", {{"g K=2", {{"a", 1}}, std::nullopt, ""}}), "class=\"degenerate\""));
}

}  // namespace mrta
