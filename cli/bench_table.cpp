#include "cli/bench_table.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <map>
#include <optional>

#include "env/text_parse.hpp"

namespace mrta::cli {

namespace {
struct Record {
  int line = 0;  // where the record starts
  std::vector<std::string> fields;
};

// RFC 4180: fields split on commas; a quoted field may hold commas, line breaks
// and "" for a quote. Unquoted fields are trimmed; blank lines are skipped.
std::vector<Record> parse_csv(std::string_view text, const std::string& source) {
  if (text.starts_with("\xEF\xBB\xBF")) text.remove_prefix(3);
  std::vector<Record> records;
  std::size_t i = 0;
  int line = 1;
  while (i < text.size()) {
    Record record;
    record.line = line;
    bool blank = true;
    for (;;) {  // one field per pass
      std::string field;
      // Leading spaces before an opening quote are tolerated.
      std::size_t start = i;
      while (start < text.size() && (text[start] == ' ' || text[start] == '\t')) ++start;
      if (start < text.size() && text[start] == '"') {
        blank = false;
        const int opened = line;
        i = start + 1;
        for (;;) {
          if (i >= text.size()) text::fail(source, opened, "a quoted field is never closed");
          const char c = text[i++];
          if (c == '"') {
            if (i < text.size() && text[i] == '"') {
              field += '"';
              ++i;
            } else {
              break;
            }
          } else {
            if (c == '\n') ++line;
            field += c;
          }
        }
        while (i < text.size() && (text[i] == ' ' || text[i] == '\t')) ++i;
        if (i < text.size() && text[i] != ',' && text[i] != '\n' && text[i] != '\r')
          text::fail(source, line, "unexpected text after a closing quote");
      } else {
        const std::size_t end = text.find_first_of(",\n", i);
        std::string_view raw = text.substr(i, end == std::string_view::npos ? std::string_view::npos : end - i);
        if (raw.find('"') != std::string_view::npos)
          text::fail(source, line, "a quote inside an unquoted field (quote the whole field, doubling its quotes)");
        raw = text::trim(raw);
        if (!raw.empty()) blank = false;
        field = std::string(raw);
        i = end == std::string_view::npos ? text.size() : end;
      }
      record.fields.push_back(std::move(field));
      if (i < text.size() && text[i] == '\r') ++i;
      if (i >= text.size()) break;
      if (text[i] == ',') {
        blank = false;
        ++i;
        continue;
      }
      ++i;  // '\n'
      ++line;
      break;
    }
    if (!blank) records.push_back(std::move(record));
  }
  return records;
}

struct BenchRow {
  int line = 0;
  std::string instance, method, objective, depot, distance, reference_name;
  long long robots = 0;
  std::optional<double> mean_cost, reference_cost, search_best, gap_to_search_pct;
  double sd_cost = 0.0;
  double degenerate_rate = 0.0;
  bool published = false;
};

// A cost as a percentage above the search reference `search`.
double percent_above(double cost, double search) { return 100.0 * (cost / search - 1.0); }

// The row's bar in `view`, or none (no cost, or no search to compare with).
std::optional<plots::Bar> bar_of(const BenchRow& r, BenchView view) {
  if (!r.mean_cost) return std::nullopt;
  plots::Bar bar{r.method, *r.mean_cost, r.sd_cost, r.published, r.degenerate_rate};
  if (view == BenchView::gap) {
    if (!r.search_best || !(*r.search_best > 0)) return std::nullopt;
    bar.value = r.gap_to_search_pct.value_or(percent_above(*r.mean_cost, *r.search_best));
    bar.error = 100.0 * r.sd_cost / *r.search_best;
  }
  return bar;
}
}  // namespace

std::vector<plots::BarGroup> read_bench_groups(const std::filesystem::path& csv, BenchView view) {
  const std::string source = csv.string();
  const std::vector<Record> records = parse_csv(text::read_file(csv), source);
  if (records.empty()) text::fail(source, 0, "the file is empty");
  const Record& header = records.front();
  std::map<std::string, std::size_t> column;
  for (std::size_t c = 0; c < header.fields.size(); ++c) column.emplace(header.fields[c], c);
  for (const char* required : {"instance", "robots", "method", "mean_cost"})
    if (!column.contains(required))
      text::fail(source, header.line, std::string("no \"") + required + "\" column in the header (is this a table from `mrta bench`?)");
  if (records.size() == 1) text::fail(source, 0, "the table has a header but no rows");

  std::vector<BenchRow> rows;
  for (std::size_t r = 1; r < records.size(); ++r) {
    const Record& record = records[r];
    const int line = record.line;
    if (record.fields.size() != header.fields.size())
      text::fail(source, line, fmt::format("expected {} fields (as in the header), got {}", header.fields.size(),
                                           record.fields.size()));
    auto field = [&](const char* name) -> std::string {
      const auto it = column.find(name);
      return it == column.end() ? std::string() : record.fields[it->second];
    };
    auto number = [&](const char* name) -> std::optional<double> {
      const std::string text = field(name);
      if (text.empty()) return std::nullopt;
      return text::require_double(text, source, line, name);
    };
    BenchRow row;
    row.line = line;
    row.instance = field("instance");
    row.method = field("method");
    if (row.instance.empty()) text::fail(source, line, "instance is empty");
    if (row.method.empty()) text::fail(source, line, "method is empty");
    const std::string robots = field("robots");
    if (text::parse_integer(robots, row.robots) != text::NumberStatus::ok || row.robots < 1)
      text::fail(source, line, "robots '" + robots + "' is not a whole number >= 1");
    row.mean_cost = number("mean_cost");
    row.sd_cost = number("sd_cost").value_or(0.0);
    if (row.sd_cost < 0) text::fail(source, line, "sd_cost '" + field("sd_cost") + "' is negative");
    row.reference_cost = number("reference_cost");
    row.search_best = number("search_best");
    row.gap_to_search_pct = number("gap_to_search_pct");
    row.degenerate_rate = number("degenerate_rate").value_or(0.0);
    if (!(row.degenerate_rate >= 0 && row.degenerate_rate <= 1))
      text::fail(source, line, "degenerate_rate '" + field("degenerate_rate") + "' is not a share in [0, 1]");
    row.reference_name = field("reference_name");
    row.published = field("source") == "published";
    row.objective = field("objective");
    row.depot = field("depot");
    row.distance = field("distance");
    rows.push_back(std::move(row));
  }

  // Objective, depot and distance split groups only when the table mixes them.
  auto varies = [&](auto member) {
    return std::any_of(rows.begin(), rows.end(), [&](const BenchRow& r) { return r.*member != rows.front().*member; });
  };
  const bool by_objective = varies(&BenchRow::objective), by_depot = varies(&BenchRow::depot),
             by_distance = varies(&BenchRow::distance);
  auto label_of = [&](const BenchRow& r) {
    std::string label = fmt::format("{} K={}", r.instance, r.robots);
    if (by_objective) label += " " + (r.objective.empty() ? std::string("sum") : r.objective);
    if (by_depot) label += " depot " + (r.depot.empty() ? std::string("none") : r.depot);
    if (by_distance && !r.distance.empty()) label += " " + r.distance;
    return label;
  };

  std::vector<plots::BarGroup> groups;
  std::map<std::string, std::size_t> index;  // label -> group, so groups keep the order of first appearance
  for (const BenchRow& r : rows) {
    const std::string label = label_of(r);
    auto [it, added] = index.emplace(label, groups.size());
    if (added) groups.push_back({label, {}, std::nullopt, ""});
    plots::BarGroup& group = groups[it->second];
    if (auto bar = bar_of(r, view)) group.bars.push_back(std::move(*bar));
    if (r.reference_cost && !group.reference) {
      if (view == BenchView::cost)
        group.reference = r.reference_cost;
      else if (r.search_best && *r.search_best > 0)
        group.reference = percent_above(*r.reference_cost, *r.search_best);
      if (group.reference) group.reference_label = r.reference_name;
    }
  }
  // In the gap view, a group without a search reference has nothing to draw.
  if (view == BenchView::gap) std::erase_if(groups, [](const plots::BarGroup& g) { return g.bars.empty(); });
  return groups;
}

plots::BarChart bench_chart(const std::filesystem::path& csv, BenchView view) {
  plots::BarChart chart;
  if (view == BenchView::gap) {
    chart.groups = read_bench_groups(csv, BenchView::gap);
    if (!chart.groups.empty()) {
      chart.value_label = "mean cost, % above search (the reference solver)";
      chart.format = plots::ValueFormat::percent;
      chart.clip_outliers = true;
      chart.notes.emplace_back("0 % is the best of the search runs in each group; lower is better");
      return chart;
    }
    chart.notes.emplace_back("no search reference in the table: mean cost shown");
  }
  chart.groups = read_bench_groups(csv, BenchView::cost);
  chart.value_label = "mean cost (tour length, instance units)";
  return chart;
}

std::string bench_chart_title(const std::string& name, const plots::BarChart& chart) {
  return name + ": mean cost per method" + (chart.format == plots::ValueFormat::percent ? ", % above search" : "");
}

}  // namespace mrta::cli
