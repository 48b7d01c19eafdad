// A grouped bar chart as SVG, made to read without a legend lookup: every bar
// is labelled with its method and its value, each method keeps one colour in
// every group, published results are outlined bars and measured ones filled,
// ± SD whiskers, a labelled reference line per group (e.g. "CPLEX 20905"), and
// bars of degenerate plans hatched with their share written on them.
//
// Scale: one y axis for all groups, unless their largest values differ by more
// than a factor of 3; then each group gets its own axis (small multiples). An
// axis starts at 0 unless all its values are far from 0; then it starts at its
// lowest tick, and says so with a break mark and "axis starts at X". With
// `clip_outliers`, an axis may end below a few far bars (more than 3× the upper
// quartile of its values): they are drawn to the top with a break mark and keep
// their true value as their label, so a +100 % bar cannot flatten 1–10 % ones.
#pragma once

#include <optional>
#include <string>
#include <vector>

namespace mrta::plots {

struct Bar {
  std::string label;             // method name, written under the bar
  double value = 0.0;            // bar height, in the chart's value units
  double error = 0.0;            // ± SD whisker, 0 = none
  bool published = false;        // drawn outlined (a number from a paper), not filled (measured here)
  double degenerate_rate = 0.0;  // share of the method's plans that were degenerate, [0, 1]; > 0: hatched
};

struct BarGroup {
  std::string label;                // e.g. "kroA100 K=3", written under the group
  std::vector<Bar> bars;
  std::optional<double> reference;  // a horizontal line across the group
  std::string reference_label;      // its name ("CPLEX"); the chart appends the value: "CPLEX 20905"
};

enum class ValueFormat {
  cost,     // about four significant digits: 20905, 470.3, 6.66
  percent,  // signed percentages: +8.42 %, -3.16 %, +103 %
};

struct BarChart {
  std::string title;
  std::string value_label;  // titles the y axis, with units ("mean cost (tour length, instance units)")
  ValueFormat format = ValueFormat::cost;
  std::vector<BarGroup> groups;
  std::vector<std::string> notes;  // written under the title, before the chart's own notes
  bool clip_outliers = false;
};

std::string bar_chart_svg(const BarChart& chart);

}  // namespace mrta::plots
