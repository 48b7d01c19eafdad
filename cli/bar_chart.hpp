// A grouped bar chart as SVG, made to read without a legend lookup: every bar
// is labelled with its method and its value, each method keeps one colour in
// every group, published results are outlined bars and measured ones filled,
// ± SD whiskers, and a labelled reference line per group (e.g. "CPLEX 20905").
//
// Scale: one y axis for all groups, unless their largest values differ by more
// than a factor of 3; then each group gets its own axis (small multiples). An
// axis starts at 0 unless all its values are far from 0; then it starts at its
// lowest tick, and says so with a break mark and "axis starts at X".
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace mrta::cli {

struct Bar {
  std::string label;       // method name, written under the bar
  double value;            // bar height, in the chart's value units
  double error = 0.0;      // ± SD whisker, 0 = none
  bool published = false;  // drawn outlined (a number from a paper), not filled (measured here)
};

struct BarGroup {
  std::string label;                // e.g. "kroA100 K=3", written under the group
  std::vector<Bar> bars;
  std::optional<double> reference;  // a horizontal line across the group
  std::string reference_label;      // its name ("CPLEX"); the chart appends the value: "CPLEX 20905"
};

// `value_label` titles the y axis and should carry units ("mean cost (tour length, instance units)").
std::string bar_chart_svg(const std::string& title, const std::string& value_label, const std::vector<BarGroup>& groups);

// A table written by `mrta bench` -> one group per (instance, robots), in order
// of first appearance, labelled "kroA100 K=3"; one bar per row (method, mean_cost,
// sd_cost, source == "published"), the group's reference from reference_name /
// reference_cost. When the table mixes objectives, depots or distances, those
// split groups too and join the label ("kroA100 K=3 max").
//
// Columns are found by header name; fields follow RFC 4180 (quotes around
// commas, quotes or line breaks; "" for a quote). Empty fields mean "none"; a row
// with an empty mean_cost gives no bar. Throws mrta::Error naming the file and
// line for a missing file, a missing column (instance, robots, method, mean_cost),
// a row with the wrong number of fields, a field that is not a number, or a table
// without rows.
std::vector<BarGroup> read_bench_groups(const std::filesystem::path& csv);


}  // namespace mrta::cli
