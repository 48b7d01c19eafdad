#include "cli/bar_chart.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <map>
#include <string_view>

#include "env/svg_text.hpp"
#include "env/text_parse.hpp"

namespace mrta::cli {

// ---------------------------------------------------------------- the chart

namespace {
// Tableau 10, as in the route map and the training curve, then Tableau 20's light shades.
constexpr std::array<const char*, 20> palette = {
    "#4e79a7", "#f28e2b", "#e15759", "#76b7b2", "#59a14f", "#edc948", "#b07aa1", "#ff9da7", "#9c755f", "#bab0ac",
    "#a0cbe8", "#ffbe7d", "#ff9d9a", "#86bcb6", "#8cd17d", "#f1ce63", "#d4a6c8", "#fabfd2", "#d7b5a6", "#79706e"};

// Geometry, px. Text widths are estimated at 0.6 em per character (sans-serif digits and lower case).
constexpr double bar_width = 20, bar_gap = 3, group_pad = 10, group_gap = 16;
constexpr double title_column = 24;  // far left: the y axis title
constexpr double axis_room = 62;     // per axis: its "axis starts at" note and tick labels
constexpr double plot_height = 300, right_margin = 20;
// Wider than this, the groups wrap onto further rows (each row the same axes as before the wrap).
constexpr double max_row_width = 1600;
constexpr double value_font = 10, method_font = 11, group_font = 12, reference_font = 10;
// Groups share one y axis unless their largest values differ by more than this factor.
constexpr double shared_axis_ratio = 3.0;
// An axis starts at 0 unless its smallest value is above this share of its largest.
constexpr double zero_share = 0.6;

double text_width(std::string_view text, double font_size) {
  const auto characters = std::count_if(text.begin(), text.end(), [](char c) { return (c & 0xC0) != 0x80; });
  return 0.6 * font_size * static_cast<double>(characters);
}

// A "nice" tick step (1, 2 or 5 × 10^k) giving about `count` ticks over `span`.
double tick_step(double span, int count) {
  if (!(span > 0)) return 1.0;
  const double raw = span / count;
  const double power = std::pow(10.0, std::floor(std::log10(raw)));
  for (double m : {1.0, 2.0, 5.0})
    if (raw <= m * power) return m * power;
  return 10.0 * power;
}

// A bar's value as written on it: about four significant digits, no exponent for costs.
std::string value_text(double v) {
  const double a = std::abs(v);
  if (a >= 100) return fmt::format("{:.0f}", v);
  if (a >= 10) return fmt::format("{:.1f}", v);
  if (a >= 1) return fmt::format("{:.2f}", v);
  return fmt::format("{:.3g}", v);
}

// Tick labels: the step's precision, so 0.05 steps read 0.05, 0.10, ...
std::string tick_text(double v, double step) {
  const int decimals = step >= 1 ? 0 : static_cast<int>(std::ceil(-std::log10(step) - 1e-9));
  if (std::abs(v) < step * 1e-6) v = 0;  // no "-0"
  return fmt::format("{:.{}f}", v, decimals);
}

struct Axis {
  double lo = 0, hi = 1, step = 0.2;
  bool broken = false;  // starts above 0
  double baseline = 0;  // where bars start: 0, or lo when broken
};

// The extent of what a set of groups draws: bar ends, whisker ends, references.
struct Extent {
  double lo = std::numeric_limits<double>::infinity();
  double hi = -std::numeric_limits<double>::infinity();
  void add(double v) { lo = std::min(lo, v), hi = std::max(hi, v); }
  bool empty() const { return lo > hi; }
};

Extent extent_of(const BarGroup& group) {
  Extent e;
  for (const Bar& bar : group.bars) {
    e.add(bar.value);
    e.add(bar.value - bar.error);
    e.add(bar.value + bar.error);
  }
  if (group.reference) e.add(*group.reference);
  return e;
}

Axis axis_for(Extent e) {
  if (e.empty()) e.add(0), e.add(1);
  Axis axis;
  const double span = e.hi - e.lo;
  const bool flat = span <= 1e-12 * std::max(1.0, std::abs(e.hi));  // nothing to compare: show from 0
  if (e.lo >= 0 && !flat && e.lo > zero_share * e.hi) {
    axis.step = tick_step(1.25 * span, 5);
    axis.lo = std::floor((e.lo - 0.15 * span) / axis.step) * axis.step;
    axis.hi = std::ceil((e.hi + 0.05 * span) / axis.step) * axis.step;
    axis.broken = axis.lo > 0;
    if (!axis.broken) axis.lo = 0;
  } else {
    // From 0 (or across it): bar lengths are honest.
    const double lo = std::min(0.0, e.lo), hi = std::max(0.0, e.hi);
    const double range = hi - lo > 0 ? hi - lo : 1.0;
    axis.step = tick_step(1.05 * range, 5);
    axis.lo = lo < 0 ? std::floor((lo - 0.05 * range) / axis.step) * axis.step : 0.0;
    axis.hi = std::ceil((hi + 0.05 * range) / axis.step) * axis.step;
    if (axis.hi <= axis.lo) axis.hi = axis.lo + axis.step;
  }
  axis.baseline = axis.broken ? axis.lo : 0.0;
  return axis;
}

// Each method keeps its colour in every group: colours go by first appearance.
std::map<std::string, const char*> method_colours(const std::vector<BarGroup>& groups) {
  std::map<std::string, const char*> colours;
  for (const auto& group : groups)
    for (const auto& bar : group.bars)
      if (!colours.contains(bar.label)) colours.emplace(bar.label, palette[colours.size() % palette.size()]);
  return colours;
}

std::string reference_text(const BarGroup& group) {
  return (group.reference_label.empty() ? std::string("reference") : group.reference_label) + " " +
         value_text(*group.reference);
}

double inner_width(const BarGroup& group) {
  const double n = static_cast<double>(group.bars.size());
  return n > 0 ? n * bar_width + (n - 1) * bar_gap : bar_width;
}

// Bars, then (with a reference) its label right of them, where no bar or value label can hide it.
double content_width(const BarGroup& group) {
  return inner_width(group) + (group.reference ? 8 + text_width(reference_text(group), reference_font) : 0.0);
}

double group_width(const BarGroup& group) {
  return std::max(content_width(group), text_width(group.label, group_font)) + 2 * group_pad;
}

double panel_width(const std::vector<const BarGroup*>& groups) {
  double width = axis_room + 6;
  for (std::size_t i = 0; i < groups.size(); ++i) width += group_width(*groups[i]) + (i ? group_gap : 0.0);
  return width;
}

struct Layout {
  double plot_top = 0, axis_y = 0;  // y of the axis' top and of its bottom (the x axis)
  double method_label_y = 0, group_label_y = 0;
};

Axis axis_of(const std::vector<const BarGroup*>& groups) {
  Extent extent;
  for (const BarGroup* g : groups) {
    const Extent e = extent_of(*g);
    if (!e.empty()) extent.add(e.lo), extent.add(e.hi);
  }
  return axis_for(extent);
}

// One y axis and the groups it serves, drawn from x = `left`. Returns the panel's width.
double draw_panel(std::string& svg, const std::vector<const BarGroup*>& groups, const Axis& axis, double left,
                  const Layout& layout, const std::map<std::string, const char*>& colours) {
  auto y = [&](double v) {
    v = std::clamp(v, axis.lo, axis.hi);
    return layout.axis_y - (v - axis.lo) / (axis.hi - axis.lo) * plot_height;
  };

  const double width = panel_width(groups);
  const double axis_x = left + axis_room, right = left + width;

  // Grid, ticks, the axis line and, if it starts above 0, its break mark and note.
  for (double v = axis.lo; v <= axis.hi + axis.step * 1e-6; v += axis.step)
    svg += fmt::format("<line x1=\"{0:.1f}\" x2=\"{1:.1f}\" y1=\"{2:.1f}\" y2=\"{2:.1f}\" stroke=\"#e6e6e6\"/>"
                       "<text x=\"{3:.1f}\" y=\"{4:.1f}\" text-anchor=\"end\">{5}</text>\n",
                       axis_x, right, y(v), axis_x - 5, y(v) + 4, tick_text(v, axis.step));
  svg += fmt::format("<line x1=\"{0:.1f}\" x2=\"{0:.1f}\" y1=\"{1:.1f}\" y2=\"{2:.1f}\" stroke=\"#555\"/>"
                     "<line x1=\"{0:.1f}\" x2=\"{3:.1f}\" y1=\"{2:.1f}\" y2=\"{2:.1f}\" stroke=\"#555\"/>\n",
                     axis_x, layout.plot_top, layout.axis_y, right);
  if (axis.broken) {
    const double by = layout.axis_y - 12;
    svg += fmt::format(
        "<g class=\"axis-break\"><rect x=\"{0:.1f}\" y=\"{1:.1f}\" width=\"12\" height=\"6\" fill=\"white\"/>"
        "<line x1=\"{0:.1f}\" x2=\"{2:.1f}\" y1=\"{3:.1f}\" y2=\"{1:.1f}\" stroke=\"#555\"/>"
        "<line x1=\"{0:.1f}\" x2=\"{2:.1f}\" y1=\"{4:.1f}\" y2=\"{5:.1f}\" stroke=\"#555\"/></g>\n",
        axis_x - 6, by, axis_x + 6, by + 3, by + 9, by + 3 + 3);
    const double nx = left + 12, ny = layout.plot_top + plot_height / 2;
    svg += fmt::format("<text x=\"{0:.1f}\" y=\"{1:.1f}\" transform=\"rotate(-90 {0:.1f} {1:.1f})\" "
                       "text-anchor=\"middle\" font-size=\"10\" fill=\"#555\">axis starts at {2}, not 0</text>\n",
                       nx, ny, tick_text(axis.lo, axis.step));
  }

  double x = axis_x;
  for (std::size_t i = 0; i < groups.size(); ++i) {
    const BarGroup& group = *groups[i];
    if (i) x += group_gap;
    const double w = group_width(group);
    const double content_left = x + (w - content_width(group)) / 2;
    double bx = content_left;
    for (const Bar& bar : group.bars) {
      const char* colour = colours.at(bar.label);
      const double cx = bx + bar_width / 2;
      const double top = y(std::max(bar.value, axis.baseline)), bottom = y(std::min(bar.value, axis.baseline));
      const std::string tip = fmt::format("{}: {}: {}{}{}", group.label, bar.label, value_text(bar.value),
                                          bar.error > 0 ? " ± " + value_text(bar.error) : "",
                                          bar.published ? " (published)" : "");
      if (bar.published)
        svg += fmt::format("<rect class=\"bar published\" x=\"{:.1f}\" y=\"{:.1f}\" width=\"{:.1f}\" height=\"{:.1f}\" "
                           "fill=\"white\" stroke=\"{}\" stroke-width=\"2\"><title>{}</title></rect>\n",
                           bx + 1, top, bar_width - 2, std::max(bottom - top, 0.0), colour, svg_escape(tip));
      else
        svg += fmt::format("<rect class=\"bar\" x=\"{:.1f}\" y=\"{:.1f}\" width=\"{:.1f}\" height=\"{:.1f}\" "
                           "fill=\"{}\"><title>{}</title></rect>\n",
                           bx, top, bar_width, std::max(bottom - top, 0.0), colour, svg_escape(tip));
      double label_end = y(bar.value);  // where the value label starts, above the bar or its whisker
      if (bar.error > 0) {
        const double y1 = y(bar.value + bar.error), y2 = y(bar.value - bar.error);
        svg += fmt::format("<g class=\"whisker\" stroke=\"#222\"><line x1=\"{0:.1f}\" x2=\"{0:.1f}\" y1=\"{1:.1f}\" "
                           "y2=\"{2:.1f}\"/><line x1=\"{3:.1f}\" x2=\"{4:.1f}\" y1=\"{1:.1f}\" y2=\"{1:.1f}\"/>"
                           "<line x1=\"{3:.1f}\" x2=\"{4:.1f}\" y1=\"{2:.1f}\" y2=\"{2:.1f}\"/></g>\n",
                           cx, y1, y2, cx - 4, cx + 4);
        label_end = std::min(label_end, y1);
      }
      // The value above the bar and the method under the axis, both turned upright so bars can be narrow.
      const double vx = cx + 0.35 * value_font, vy = label_end - 4;
      svg += fmt::format("<text x=\"{0:.1f}\" y=\"{1:.1f}\" transform=\"rotate(-90 {0:.1f} {1:.1f})\" "
                         "font-size=\"{2}\">{3}</text>\n",
                         vx, vy, value_font, value_text(bar.value));
      const double mx = cx + 0.35 * method_font, my = layout.method_label_y;
      svg += fmt::format("<text class=\"method\" x=\"{0:.1f}\" y=\"{1:.1f}\" transform=\"rotate(-90 {0:.1f} {1:.1f})\" "
                         "text-anchor=\"end\" font-size=\"{2}\"{3}>{4}</text>\n",
                         mx, my, method_font, bar.published ? " font-style=\"italic\"" : "", svg_escape(bar.label));
      bx += bar_width + bar_gap;
    }
    if (group.reference) {
      const double ry = y(*group.reference);
      svg += fmt::format("<g class=\"reference\"><line x1=\"{0:.1f}\" x2=\"{1:.1f}\" y1=\"{2:.1f}\" y2=\"{2:.1f}\" "
                         "stroke=\"#222\" stroke-width=\"1.5\" stroke-dasharray=\"5 3\"/>"
                         "<text x=\"{3:.1f}\" y=\"{4:.1f}\" font-size=\"{5}\" fill=\"#222\" stroke=\"white\" "
                         "stroke-width=\"3\" paint-order=\"stroke\">{6}</text></g>\n",
                         x + 2, x + w - 2, ry, content_left + inner_width(group) + 8, ry - 4, reference_font,
                         svg_escape(reference_text(group)));
    }
    // The group's label under its methods, with a bracket spanning the group.
    const double gy = layout.group_label_y;
    svg += fmt::format("<path d=\"M{0:.1f} {1:.1f} v4 h{2:.1f} v-4\" fill=\"none\" stroke=\"#999\"/>"
                       "<text class=\"group\" x=\"{3:.1f}\" y=\"{4:.1f}\" text-anchor=\"middle\" font-size=\"{5}\" "
                       "font-weight=\"bold\">{6}</text>\n",
                       x + 4, gy - 18, w - 8, x + w / 2, gy, group_font, svg_escape(group.label));
    x += w;
  }
  return width;
}
}  // namespace

std::string bar_chart_svg(const std::string& title, const std::string& value_label, const std::vector<BarGroup>& groups) {
  const auto colours = method_colours(groups);
  bool any_published = false, any_error = false;
  double longest_method = 0, longest_value = 0;
  for (const auto& group : groups)
    for (const auto& bar : group.bars) {
      any_published |= bar.published;
      any_error |= bar.error > 0;
      longest_method = std::max(longest_method, 0.92 * text_width(bar.label, method_font));  // turned text packs tighter
      longest_value = std::max(longest_value, text_width(value_text(bar.value), value_font));
    }

  // Small multiples when one axis would flatten the small groups.
  double smallest = std::numeric_limits<double>::infinity(), largest = 0;
  for (const auto& group : groups) {
    const Extent e = extent_of(group);
    if (e.empty()) continue;
    const double size = std::max(std::abs(e.lo), std::abs(e.hi));
    smallest = std::min(smallest, size);
    largest = std::max(largest, size);
  }
  const bool own_axes = groups.size() > 1 && smallest > 0 && largest > shared_axis_ratio * smallest;

  std::vector<std::string> notes;
  if (any_published) notes.emplace_back("outlined bars (italic names): published results; filled: measured here");
  if (any_error) notes.emplace_back("whiskers: ± 1 SD");
  if (own_axes) notes.emplace_back("each group has its own y axis (their values differ by more than 3×)");

  // Panels: one for all groups, or one per group; then rows of panels no
  // wider than max_row_width. A shared axis split over rows keeps its range,
  // so bars compare across rows too.
  struct Panel {
    std::vector<const BarGroup*> groups;
    Axis axis;
  };
  std::vector<const BarGroup*> all;
  for (const auto& group : groups) all.push_back(&group);
  const Axis shared = axis_of(all);
  const double panel_gap = own_axes ? 10.0 : 0.0;
  std::vector<std::vector<Panel>> rows;
  double row_width = 0;  // own axes: the last row's panels and gaps
  for (const auto& group : groups) {
    if (own_axes) {
      const double w = panel_width({&group});
      if (rows.empty() || row_width + panel_gap + w > max_row_width) {
        rows.emplace_back();
        row_width = -panel_gap;
      }
      rows.back().push_back({{&group}, axis_of({&group})});
      row_width += panel_gap + w;
    } else {
      std::vector<const BarGroup*> grown = rows.empty() ? std::vector<const BarGroup*>{} : rows.back().back().groups;
      grown.push_back(&group);
      if (rows.empty() || panel_width(grown) > max_row_width) rows.push_back({Panel{{}, shared}});
      rows.back().back().groups.push_back(&group);
    }
  }
  double content = title_column + (groups.empty() ? axis_room + 200 : 0.0);
  for (const auto& row : rows) {
    double w = title_column;
    for (const auto& panel : row) w += panel_width(panel.groups) + panel_gap;
    content = std::max(content, w);
  }
  const double width = std::max(content + right_margin, title_column + text_width(title, 16) + right_margin);

  // The notes under the title, wrapped to the picture's width.
  std::vector<std::string> note_lines;
  for (const auto& note : notes) {
    if (!note_lines.empty() && title_column + text_width(note_lines.back() + "; " + note, 11) <= width - right_margin)
      note_lines.back() += "; " + note;
    else
      note_lines.push_back(note);
  }

  // Every row has the same layout, shifted down by one row's height.
  const double first_plot_top = 36.0 + 15.0 * static_cast<double>(note_lines.size()) + longest_value + 10;
  auto layout_of_row = [&](std::size_t r) {
    Layout layout;
    layout.plot_top = first_plot_top;
    layout.axis_y = layout.plot_top + plot_height;
    layout.method_label_y = layout.axis_y + 8;
    layout.group_label_y = layout.method_label_y + longest_method + 22;
    const double row_height = layout.group_label_y + 16 - (first_plot_top - longest_value - 10);
    for (double* y : {&layout.plot_top, &layout.axis_y, &layout.method_label_y, &layout.group_label_y})
      *y += static_cast<double>(r) * row_height;
    return layout;
  };
  const double height = layout_of_row(std::max<std::size_t>(rows.size(), 1) - 1).group_label_y + 16;

  std::string svg = fmt::format(
      "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"{0:.0f}\" height=\"{1:.0f}\" viewBox=\"0 0 {0:.0f} {1:.0f}\" "
      "font-family=\"sans-serif\" font-size=\"12\">\n<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n"
      "<text x=\"{2}\" y=\"24\" font-size=\"16\">{3}</text>\n",
      width, height, title_column, svg_escape(title));
  for (std::size_t i = 0; i < note_lines.size(); ++i)
    svg += fmt::format("<text x=\"{}\" y=\"{}\" font-size=\"11\" fill=\"#555\">{}</text>\n", title_column,
                       42 + 15 * i, svg_escape(note_lines[i]));
  for (std::size_t r = 0; r < std::max<std::size_t>(rows.size(), 1); ++r)
    svg += fmt::format(
        "<text x=\"14\" y=\"{0:.1f}\" transform=\"rotate(-90 14 {0:.1f})\" text-anchor=\"middle\">{1}</text>\n",
        layout_of_row(r).plot_top + plot_height / 2, svg_escape(value_label));
  if (groups.empty())
    svg += fmt::format("<text x=\"{}\" y=\"{}\">no data</text>\n", title_column + axis_room, first_plot_top + 20);
  for (std::size_t r = 0; r < rows.size(); ++r) {
    double x = title_column;
    for (const auto& panel : rows[r]) x += draw_panel(svg, panel.groups, panel.axis, x, layout_of_row(r), colours) + panel_gap;
  }
  return svg + "</svg>\n";
}

// ---------------------------------------------------------------- the bench table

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
  std::optional<double> mean_cost, reference_cost;
  double sd_cost = 0.0;
  bool published = false;
};
}  // namespace

std::vector<BarGroup> read_bench_groups(const std::filesystem::path& csv) {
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

  std::vector<BarGroup> groups;
  std::map<std::string, std::size_t> index;  // label -> group, so groups keep the order of first appearance
  for (const BenchRow& r : rows) {
    const std::string label = label_of(r);
    auto [it, added] = index.emplace(label, groups.size());
    if (added) groups.push_back({label, {}, std::nullopt, ""});
    BarGroup& group = groups[it->second];
    if (r.mean_cost) group.bars.push_back({r.method, *r.mean_cost, r.sd_cost, r.published});
    if (r.reference_cost && !group.reference) {
      group.reference = r.reference_cost;
      group.reference_label = r.reference_name;
    }
  }
  return groups;
}

}  // namespace mrta::cli
