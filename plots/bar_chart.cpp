#include "plots/bar_chart.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <map>
#include <string_view>

#include "plots/svg.hpp"

namespace mrta::plots {

namespace {
// Tableau 10, as in the route map and the training curve, then Tableau 20's light shades.
constexpr std::array<const char*, 10> light_shades = {"#a0cbe8", "#ffbe7d", "#ff9d9a", "#86bcb6", "#8cd17d",
                                                      "#f1ce63", "#d4a6c8", "#fabfd2", "#d7b5a6", "#79706e"};

const char* method_colour(std::size_t index) {
  index %= tableau10.size() + light_shades.size();
  return index < tableau10.size() ? tableau10[index] : light_shades[index - tableau10.size()];
}

// Geometry, px. Text widths are estimated by text_width (plots/svg.hpp).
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
// With clip_outliers: values above this multiple of the upper quartile may run off the axis.
constexpr double outlier_factor = 3.0;

// A value as written on a bar or a reference line.
std::string value_text(double v, ValueFormat format) {
  const double a = std::abs(v);
  if (format == ValueFormat::percent) {
    if (a < 0.005) return "0.00 %";
    if (a >= 100) return fmt::format("{:+.0f} %", v);
    if (a >= 10) return fmt::format("{:+.1f} %", v);
    return fmt::format("{:+.2f} %", v);
  }
  // About four significant digits, no exponent for costs.
  if (a >= 100) return fmt::format("{:.0f}", v);
  if (a >= 10) return fmt::format("{:.1f}", v);
  if (a >= 1) return fmt::format("{:.2f}", v);
  return fmt::format("{:.3g}", v);
}

// What is written above a bar: its value, and the share of degenerate plans.
std::string bar_text(const Bar& bar, ValueFormat format) {
  std::string text = value_text(bar.value, format);
  if (bar.degenerate_rate > 0) text += fmt::format(" · {:.0f} % degenerate", 100.0 * bar.degenerate_rate);
  return text;
}

// Tick labels: the step's precision, so 0.05 steps read 0.05, 0.10, ...
std::string tick_text(double v, double step) {
  const int decimals = step >= 1 ? 0 : static_cast<int>(std::ceil(-std::log10(step) - 1e-9));
  if (std::abs(v) < step * 1e-6) v = 0;  // no "-0"
  return fmt::format("{:.{}f}", v, decimals);
}

struct Axis {
  double lo = 0, hi = 1, step = 0.2;
  bool broken = false;   // starts above 0
  double baseline = 0;   // where bars start: 0, or lo when broken
  bool clipped = false;  // some bar runs beyond hi
};

// The extent of what a set of groups draws: bar ends, whisker ends, references.
struct Extent {
  double lo = std::numeric_limits<double>::infinity();
  double hi = -std::numeric_limits<double>::infinity();
  void add(double v) { lo = std::min(lo, v), hi = std::max(hi, v); }
  bool empty() const { return lo > hi; }
};

// The largest value an axis over `groups` must show: with clipping, values
// above outlier_factor × the upper quartile of the bars' tops are left out.
double axis_limit(const std::vector<const BarGroup*>& groups, bool clip) {
  std::vector<double> tops;
  for (const BarGroup* g : groups)
    for (const Bar& bar : g->bars) tops.push_back(bar.value + bar.error);
  if (!clip || tops.size() < 4) return std::numeric_limits<double>::infinity();
  std::sort(tops.begin(), tops.end());
  const double upper_quartile = tops[(3 * tops.size()) / 4];
  if (!(upper_quartile > 0)) return std::numeric_limits<double>::infinity();
  return outlier_factor * upper_quartile;
}

Extent extent_of(const BarGroup& group, double limit) {
  Extent e;
  for (const Bar& bar : group.bars) {
    if (bar.value > limit) continue;
    e.add(bar.value);
    e.add(bar.value - bar.error);
    e.add(std::min(bar.value + bar.error, limit));
  }
  if (group.reference && *group.reference <= limit) e.add(*group.reference);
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
    // Below 0 the axis ends just past the lowest value, not at a whole tick:
    // a -3 % reference must not buy a -20 % stretch of empty axis.
    axis.lo = lo < 0 ? lo - 0.05 * range : 0.0;
    axis.hi = std::ceil((hi + 0.05 * range) / axis.step) * axis.step;
    if (axis.hi <= axis.lo) axis.hi = axis.lo + axis.step;
  }
  axis.baseline = axis.broken ? axis.lo : 0.0;
  return axis;
}

Axis axis_of(const std::vector<const BarGroup*>& groups, bool clip) {
  const double limit = axis_limit(groups, clip);
  Extent extent;
  bool clipped = false;
  for (const BarGroup* g : groups) {
    const Extent e = extent_of(*g, limit);
    if (!e.empty()) extent.add(e.lo), extent.add(e.hi);
    for (const Bar& bar : g->bars) clipped |= bar.value > limit;
  }
  Axis axis = axis_for(extent);
  axis.clipped = clipped;
  return axis;
}

// Each method keeps its colour in every group: colours go by first appearance.
std::map<std::string, const char*> method_colours(const std::vector<BarGroup>& groups) {
  std::map<std::string, const char*> colours;
  for (const auto& group : groups)
    for (const auto& bar : group.bars)
      if (!colours.contains(bar.label)) colours.emplace(bar.label, method_colour(colours.size()));
  return colours;
}

std::string reference_text(const BarGroup& group, ValueFormat format) {
  return (group.reference_label.empty() ? std::string("reference") : group.reference_label) + " " +
         value_text(*group.reference, format);
}

double inner_width(const BarGroup& group) {
  const double n = static_cast<double>(group.bars.size());
  return n > 0 ? n * bar_width + (n - 1) * bar_gap : bar_width;
}

struct Layout {
  double plot_top = 0, axis_y = 0;  // y of the axis' top and of its bottom (the x axis)
  double method_label_y = 0, group_label_y = 0;
};

// Draws one chart: its panels (one y axis each and the groups it serves), rows of them.
class ChartWriter {
 public:
  explicit ChartWriter(const BarChart& chart) : chart_(chart), colours_(method_colours(chart.groups)) {}

  std::string svg();

 private:
  // Bars, then (with a reference) its label right of them, where no bar or value label can hide it.
  double content_width(const BarGroup& group) const {
    return inner_width(group) +
           (group.reference ? 8 + text_width(reference_text(group, chart_.format), reference_font) : 0.0);
  }
  double group_width(const BarGroup& group) const {
    return std::max(content_width(group), text_width(group.label, group_font)) + 2 * group_pad;
  }
  double panel_width(const std::vector<const BarGroup*>& groups) const {
    double width = axis_room + 6;
    for (std::size_t i = 0; i < groups.size(); ++i) width += group_width(*groups[i]) + (i ? group_gap : 0.0);
    return width;
  }
  // Draws from x = `left`; returns the panel's width.
  double draw_panel(const std::vector<const BarGroup*>& groups, const Axis& axis, double left, const Layout& layout);
  void draw_axis(const Axis& axis, double left, double right, const Layout& layout);
  void draw_bar(const BarGroup& group, const Bar& bar, double bx, const Axis& axis, const Layout& layout);

  double y_of(double v, const Axis& axis, const Layout& layout) const {
    v = std::clamp(v, axis.lo, axis.hi);
    return layout.axis_y - (v - axis.lo) / (axis.hi - axis.lo) * plot_height;
  }

  const BarChart& chart_;
  std::map<std::string, const char*> colours_;
  std::string out_;
};

void ChartWriter::draw_axis(const Axis& axis, double left, double right, const Layout& layout) {
  const double axis_x = left + axis_room;
  // Grid, ticks, the axis line and, if it starts above 0, its break mark and note.
  for (double v = std::ceil(axis.lo / axis.step - 1e-6) * axis.step; v <= axis.hi + axis.step * 1e-6; v += axis.step)
    out_ += fmt::format("<line x1=\"{0:.1f}\" x2=\"{1:.1f}\" y1=\"{2:.1f}\" y2=\"{2:.1f}\" stroke=\"{6}\"/>"
                        "<text x=\"{3:.1f}\" y=\"{4:.1f}\" text-anchor=\"end\">{5}</text>\n",
                        axis_x, right, y_of(v, axis, layout), axis_x - 5, y_of(v, axis, layout) + 4,
                        tick_text(v, axis.step), std::abs(v) < axis.step * 1e-6 ? "#999" : "#e6e6e6");
  out_ += fmt::format("<line x1=\"{0:.1f}\" x2=\"{0:.1f}\" y1=\"{1:.1f}\" y2=\"{2:.1f}\" stroke=\"#555\"/>"
                      "<line x1=\"{0:.1f}\" x2=\"{3:.1f}\" y1=\"{2:.1f}\" y2=\"{2:.1f}\" stroke=\"#555\"/>\n",
                      axis_x, layout.plot_top, layout.axis_y, right);
  if (axis.broken) {
    const double by = layout.axis_y - 12;
    out_ += fmt::format(
        "<g class=\"axis-break\"><rect x=\"{0:.1f}\" y=\"{1:.1f}\" width=\"12\" height=\"6\" fill=\"white\"/>"
        "<line x1=\"{0:.1f}\" x2=\"{2:.1f}\" y1=\"{3:.1f}\" y2=\"{1:.1f}\" stroke=\"#555\"/>"
        "<line x1=\"{0:.1f}\" x2=\"{2:.1f}\" y1=\"{4:.1f}\" y2=\"{5:.1f}\" stroke=\"#555\"/></g>\n",
        axis_x - 6, by, axis_x + 6, by + 3, by + 9, by + 3 + 3);
    const double nx = left + 12, ny = layout.plot_top + plot_height / 2;
    out_ += fmt::format("<text x=\"{0:.1f}\" y=\"{1:.1f}\" transform=\"rotate(-90 {0:.1f} {1:.1f})\" "
                        "text-anchor=\"middle\" font-size=\"10\" fill=\"#555\">axis starts at {2}, not 0</text>\n",
                        nx, ny, tick_text(axis.lo, axis.step));
  }
}

void ChartWriter::draw_bar(const BarGroup& group, const Bar& bar, double bx, const Axis& axis, const Layout& layout) {
  const ValueFormat format = chart_.format;
  const char* colour = colours_.at(bar.label);
  const double cx = bx + bar_width / 2;
  const double top = y_of(std::max(bar.value, axis.baseline), axis, layout);
  const double bottom = y_of(std::min(bar.value, axis.baseline), axis, layout);
  const double height = std::max(bottom - top, 0.0);
  const std::string tip = fmt::format("{}: {}: {}{}{}{}", group.label, bar.label, value_text(bar.value, format),
                                      bar.error > 0 ? " ± " + value_text(bar.error, ValueFormat::cost) : "",
                                      bar.published ? " (published)" : "",
                                      bar.degenerate_rate > 0
                                          ? fmt::format(", {:.0f} % of plans degenerate", 100 * bar.degenerate_rate)
                                          : "");
  if (bar.published)
    out_ += fmt::format("<rect class=\"bar published\" x=\"{:.1f}\" y=\"{:.1f}\" width=\"{:.1f}\" height=\"{:.1f}\" "
                        "fill=\"white\" stroke=\"{}\" stroke-width=\"2\"><title>{}</title></rect>\n",
                        bx + 1, top, bar_width - 2, height, colour, svg_escape(tip));
  else
    out_ += fmt::format("<rect class=\"bar\" x=\"{:.1f}\" y=\"{:.1f}\" width=\"{:.1f}\" height=\"{:.1f}\" "
                        "fill=\"{}\"><title>{}</title></rect>\n",
                        bx, top, bar_width, height, colour, svg_escape(tip));
  if (bar.degenerate_rate > 0)
    out_ += fmt::format("<rect class=\"degenerate\" x=\"{:.1f}\" y=\"{:.1f}\" width=\"{:.1f}\" height=\"{:.1f}\" "
                        "fill=\"url(#degenerate-hatch)\" stroke=\"#222\" stroke-width=\"1\"/>\n",
                        bx, top, bar_width, height);
  double label_end = y_of(bar.value, axis, layout);  // where the value label starts, above the bar or its whisker
  if (bar.value > axis.hi) {
    // Runs off the axis: a white zigzag across its top says the bar is cut.
    const double zy = top + 10;
    out_ += fmt::format("<path class=\"clipped\" d=\"M{:.1f} {:.1f} l5 -4 l5 4 l5 -4 l5 4\" fill=\"none\" "
                        "stroke=\"white\" stroke-width=\"3\"/>\n",
                        bx, zy);
  } else if (bar.error > 0) {
    const double y1 = y_of(bar.value + bar.error, axis, layout), y2 = y_of(bar.value - bar.error, axis, layout);
    out_ += fmt::format("<g class=\"whisker\" stroke=\"#222\"><line x1=\"{0:.1f}\" x2=\"{0:.1f}\" y1=\"{1:.1f}\" "
                        "y2=\"{2:.1f}\"/><line x1=\"{3:.1f}\" x2=\"{4:.1f}\" y1=\"{1:.1f}\" y2=\"{1:.1f}\"/>"
                        "<line x1=\"{3:.1f}\" x2=\"{4:.1f}\" y1=\"{2:.1f}\" y2=\"{2:.1f}\"/></g>\n",
                        cx, y1, y2, cx - 4, cx + 4);
    label_end = std::min(label_end, y1);
  }
  // A bar below 0 has its value under the axis' 0 line: above its top, which is 0.
  label_end = std::min(label_end, top);
  // The value above the bar and the method under the axis, both turned upright so bars can be narrow.
  const double vx = cx + 0.35 * value_font, vy = label_end - 4;
  out_ += fmt::format("<text x=\"{0:.1f}\" y=\"{1:.1f}\" transform=\"rotate(-90 {0:.1f} {1:.1f})\" "
                      "font-size=\"{2}\"{3}>{4}</text>\n",
                      vx, vy, value_font, bar.degenerate_rate > 0 ? " font-weight=\"bold\"" : "",
                      svg_escape(bar_text(bar, format)));
  const double mx = cx + 0.35 * method_font, my = layout.method_label_y;
  out_ += fmt::format("<text class=\"method\" x=\"{0:.1f}\" y=\"{1:.1f}\" transform=\"rotate(-90 {0:.1f} {1:.1f})\" "
                      "text-anchor=\"end\" font-size=\"{2}\"{3}>{4}</text>\n",
                      mx, my, method_font, bar.published ? " font-style=\"italic\"" : "", svg_escape(bar.label));
}

double ChartWriter::draw_panel(const std::vector<const BarGroup*>& groups, const Axis& axis, double left,
                               const Layout& layout) {
  const double width = panel_width(groups);
  draw_axis(axis, left, left + width, layout);
  double x = left + axis_room;
  for (std::size_t i = 0; i < groups.size(); ++i) {
    const BarGroup& group = *groups[i];
    if (i) x += group_gap;
    const double w = group_width(group);
    const double content_left = x + (w - content_width(group)) / 2;
    double bx = content_left;
    for (const Bar& bar : group.bars) {
      draw_bar(group, bar, bx, axis, layout);
      bx += bar_width + bar_gap;
    }
    if (group.reference && *group.reference >= axis.lo && *group.reference <= axis.hi) {
      const double ry = y_of(*group.reference, axis, layout);
      out_ += fmt::format("<g class=\"reference\"><line x1=\"{0:.1f}\" x2=\"{1:.1f}\" y1=\"{2:.1f}\" y2=\"{2:.1f}\" "
                          "stroke=\"#222\" stroke-width=\"1.5\" stroke-dasharray=\"5 3\"/>"
                          "<text x=\"{3:.1f}\" y=\"{4:.1f}\" font-size=\"{5}\" fill=\"#222\" stroke=\"white\" "
                          "stroke-width=\"3\" paint-order=\"stroke\">{6}</text></g>\n",
                          x + 2, x + w - 2, ry, content_left + inner_width(group) + 8, ry - 4, reference_font,
                          svg_escape(reference_text(group, chart_.format)));
    }
    // The group's label under its methods, with a bracket spanning the group.
    const double gy = layout.group_label_y;
    out_ += fmt::format("<path d=\"M{0:.1f} {1:.1f} v4 h{2:.1f} v-4\" fill=\"none\" stroke=\"#999\"/>"
                        "<text class=\"group\" x=\"{3:.1f}\" y=\"{4:.1f}\" text-anchor=\"middle\" font-size=\"{5}\" "
                        "font-weight=\"bold\">{6}</text>\n",
                        x + 4, gy - 18, w - 8, x + w / 2, gy, group_font, svg_escape(group.label));
    x += w;
  }
  return width;
}

std::string ChartWriter::svg() {
  const auto& groups = chart_.groups;
  bool any_published = false, any_error = false, any_degenerate = false;
  double longest_method = 0, longest_value = 0;
  for (const auto& group : groups)
    for (const auto& bar : group.bars) {
      any_published |= bar.published;
      any_error |= bar.error > 0;
      any_degenerate |= bar.degenerate_rate > 0;
      longest_method = std::max(longest_method, 0.92 * text_width(bar.label, method_font));  // turned text packs tighter
      longest_value = std::max(longest_value, text_width(bar_text(bar, chart_.format), value_font));
    }

  std::vector<const BarGroup*> all;
  for (const auto& group : groups) all.push_back(&group);
  const double limit = axis_limit(all, chart_.clip_outliers);
  // Small multiples when one axis would flatten the small groups.
  double smallest = std::numeric_limits<double>::infinity(), largest = 0;
  for (const auto& group : groups) {
    const Extent e = extent_of(group, limit);
    if (e.empty()) continue;
    const double size = std::max(std::abs(e.lo), std::abs(e.hi));
    smallest = std::min(smallest, size);
    largest = std::max(largest, size);
  }
  const bool own_axes = groups.size() > 1 && smallest > 0 && largest > shared_axis_ratio * smallest;

  // Panels: one for all groups, or one per group; then rows of panels no
  // wider than max_row_width. A shared axis split over rows keeps its range,
  // so bars compare across rows too.
  struct Panel {
    std::vector<const BarGroup*> groups;
    Axis axis;
  };
  const Axis shared = axis_of(all, chart_.clip_outliers);
  const double panel_gap = own_axes ? 10.0 : 0.0;
  std::vector<std::vector<Panel>> rows;
  bool any_clipped = false;
  double row_width = 0;  // own axes: the last row's panels and gaps
  for (const auto& group : groups) {
    if (own_axes) {
      const double w = panel_width({&group});
      if (rows.empty() || row_width + panel_gap + w > max_row_width) {
        rows.emplace_back();
        row_width = -panel_gap;
      }
      rows.back().push_back({{&group}, axis_of({&group}, chart_.clip_outliers)});
      any_clipped |= rows.back().back().axis.clipped;
      row_width += panel_gap + w;
    } else {
      std::vector<const BarGroup*> grown = rows.empty() ? std::vector<const BarGroup*>{} : rows.back().back().groups;
      grown.push_back(&group);
      if (rows.empty() || panel_width(grown) > max_row_width) rows.push_back({Panel{{}, shared}});
      rows.back().back().groups.push_back(&group);
      any_clipped |= shared.clipped;
    }
  }

  std::vector<std::string> notes = chart_.notes;
  if (any_published) notes.emplace_back("outlined bars (italic names): published results; filled: measured here");
  if (any_error) notes.emplace_back("whiskers: ± 1 SD");
  if (any_degenerate) notes.emplace_back("hatched: some plans degenerate (a robot below min_per_robot; share on the bar)");
  if (any_clipped) notes.emplace_back("a bar cut by a white zigzag runs off the axis (its value is on it)");
  if (own_axes) notes.emplace_back("each group has its own y axis (their values differ by more than 3×)");

  double content = title_column + (groups.empty() ? axis_room + 200 : 0.0);
  for (const auto& row : rows) {
    double w = title_column;
    for (const auto& panel : row) w += panel_width(panel.groups) + panel_gap;
    content = std::max(content, w);
  }
  const double width = std::max(content + right_margin, title_column + text_width(chart_.title, 16) + right_margin);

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

  out_ = svg_open(width, height);
  out_ += "<defs><pattern id=\"degenerate-hatch\" width=\"6\" height=\"6\" patternUnits=\"userSpaceOnUse\" "
          "patternTransform=\"rotate(45)\"><line x1=\"0\" y1=\"0\" x2=\"0\" y2=\"6\" stroke=\"#222\" "
          "stroke-width=\"2\"/></pattern></defs>\n";
  out_ += fmt::format("<text x=\"{}\" y=\"24\" font-size=\"16\">{}</text>\n", title_column, svg_escape(chart_.title));
  for (std::size_t i = 0; i < note_lines.size(); ++i)
    out_ += fmt::format("<text x=\"{}\" y=\"{}\" font-size=\"11\" fill=\"#555\">{}</text>\n", title_column,
                        42 + 15 * i, svg_escape(note_lines[i]));
  for (std::size_t r = 0; r < std::max<std::size_t>(rows.size(), 1); ++r)
    out_ += fmt::format(
        "<text x=\"14\" y=\"{0:.1f}\" transform=\"rotate(-90 14 {0:.1f})\" text-anchor=\"middle\">{1}</text>\n",
        layout_of_row(r).plot_top + plot_height / 2, svg_escape(chart_.value_label));
  if (groups.empty())
    out_ += fmt::format("<text x=\"{}\" y=\"{}\">no data</text>\n", title_column + axis_room, first_plot_top + 20);
  for (std::size_t r = 0; r < rows.size(); ++r) {
    double x = title_column;
    for (const auto& panel : rows[r]) x += draw_panel(panel.groups, panel.axis, x, layout_of_row(r)) + panel_gap;
  }
  return out_ + "</svg>\n";
}
}  // namespace

std::string bar_chart_svg(const BarChart& chart) { return ChartWriter(chart).svg(); }

}  // namespace mrta::plots
