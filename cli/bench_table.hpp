// A table written by `mrta bench` (CSV) as bar-chart data (plots/bar_chart.hpp),
// for `mrta plot bench` and the chart `mrta bench` writes beside its table.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "plots/bar_chart.hpp"

namespace mrta::cli {

enum class BenchView {
  gap,   // each method's mean cost as % above the cell's search reference (search_best)
  cost,  // the mean cost itself, in instance units
};

// One group per (instance, robots), in order of first appearance, labelled
// "kroA100 K=3"; one bar per row (method, source == "published",
// degenerate_rate), the group's reference from reference_name / reference_cost.
// When the table mixes objectives, depots or distances, those split groups too
// and join the label ("kroA100 K=3 max").
//   cost: bar = mean_cost ± sd_cost.
//   gap:  bar = gap_to_search_pct (or 100·(mean_cost/search_best − 1)) ± 100·sd_cost/search_best,
//         the reference line likewise; rows and groups without a search_best give no bar.
//
// Columns are found by header name; fields follow RFC 4180 (quotes around
// commas, quotes or line breaks; "" for a quote). Empty fields mean "none"; a row
// with an empty mean_cost gives no bar. Throws mrta::Error naming the file and
// line for a missing file, a missing column (instance, robots, method, mean_cost),
// a row with the wrong number of fields, a field that is not a number, a
// degenerate_rate outside [0, 1], or a table without rows.
std::vector<plots::BarGroup> read_bench_groups(const std::filesystem::path& csv, BenchView view = BenchView::cost);

// The chart of a bench table in `view`, without a title: the gap view falls
// back to the cost view (chart.format says which), with a note saying so, when
// the table has no search reference.
plots::BarChart bench_chart(const std::filesystem::path& csv, BenchView view);

// "<name>: mean cost per method", with ", % above search" for the gap view.
std::string bench_chart_title(const std::string& name, const plots::BarChart& chart);

}  // namespace mrta::cli
