#include "plots/training_curve.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include "plots/svg.hpp"

namespace mrta::plots {

namespace {
constexpr double width = 800, height = 440, left = 70, right = 190, top = 40, bottom = 50;
constexpr double label_font = 12, label_gap = 15;  // px between label baselines

struct EndLabel {
  double y;  // where the line ends, px
  const char* colour;
  std::string text;
};

// Spreads labels apart vertically, in the order of their lines' ends, so that
// two never come closer than label_gap; then keeps them inside [lo, hi].
void spread(std::vector<EndLabel>& labels, double lo, double hi) {
  std::sort(labels.begin(), labels.end(), [](const EndLabel& a, const EndLabel& b) { return a.y < b.y; });
  for (std::size_t i = 1; i < labels.size(); ++i) labels[i].y = std::max(labels[i].y, labels[i - 1].y + label_gap);
  if (!labels.empty() && labels.back().y > hi) {
    labels.back().y = hi;
    for (std::size_t i = labels.size() - 1; i-- > 0;) labels[i].y = std::min(labels[i].y, labels[i + 1].y - label_gap);
  }
  if (!labels.empty() && labels.front().y < lo) {
    labels.front().y = lo;
    for (std::size_t i = 1; i < labels.size(); ++i) labels[i].y = std::max(labels[i].y, labels[i - 1].y + label_gap);
  }
}
// Steps per point of the trend line: 1 (no smoothing) below 200 steps, else a hundredth of the run.
std::size_t smoothing_window(std::size_t steps) { return steps < 200 ? 1 : steps / 100; }

// trend[i] = mean training cost of points (i - window, i].
std::vector<double> trailing_mean(const std::vector<CurvePoint>& rows, std::size_t window) {
  std::vector<double> trend(rows.size());
  double sum = 0;
  for (std::size_t i = 0; i < rows.size(); ++i) {
    sum += rows[i].training;
    if (i >= window) sum -= rows[i - window].training;
    trend[i] = sum / static_cast<double>(std::min(i + 1, window));
  }
  return trend;
}
}  // namespace

std::string training_curve_svg(const TrainingCurve& curve) {
  const auto& rows = curve.points;
  std::string svg = svg_open(width, height) +
                    fmt::format("<text x=\"{}\" y=\"24\" font-size=\"16\">{}</text>\n", left, svg_escape(curve.title));
  if (rows.empty()) return svg + "<text x=\"70\" y=\"80\">no steps yet</text>\n</svg>\n";

  // A long run's per-step cost is noisy (more so when N and K are drawn per
  // step): its trailing mean is the line to read, and the y range follows it,
  // so a few spikes do not flatten the validation line; the raw steps stay,
  // faint and clipped to the plot.
  const std::size_t window = smoothing_window(rows.size());
  const std::vector<double> trend = trailing_mean(rows, window);
  double lo = std::numeric_limits<double>::infinity(), hi = -lo;
  for (std::size_t i = 0; i < rows.size(); ++i) {
    const CurvePoint& r = rows[i];
    const double training = window > 1 ? trend[i] : r.training;
    lo = std::min({lo, training, r.kmeans});
    hi = std::max({hi, training, r.kmeans});
    if (r.validation) lo = std::min(lo, *r.validation), hi = std::max(hi, *r.validation);
  }
  if (hi - lo < 1e-9) lo -= 0.5, hi += 0.5;
  const double pad = 0.05 * (hi - lo);
  lo -= pad;
  hi += pad;
  const double first = rows.front().step, last = std::max(rows.back().step, first + 1);
  const double plot_w = width - left - right, plot_h = height - top - bottom;
  auto x = [&](double step) { return left + (step - first) / (last - first) * plot_w; };
  auto y = [&](double cost) { return top + (hi - cost) / (hi - lo) * plot_h; };

  // Axes, grid and ticks.
  svg += fmt::format("<rect x=\"{}\" y=\"{}\" width=\"{}\" height=\"{}\" fill=\"none\" stroke=\"#888\"/>\n", left, top,
                     plot_w, plot_h);
  const double ystep = tick_step(hi - lo, 5);
  for (double v = std::ceil(lo / ystep) * ystep; v <= hi; v += ystep)
    svg += fmt::format("<line x1=\"{0}\" x2=\"{1}\" y1=\"{2:.1f}\" y2=\"{2:.1f}\" stroke=\"#eee\"/>"
                       "<text x=\"{3}\" y=\"{4:.1f}\" text-anchor=\"end\">{5:g}</text>\n",
                       left, left + plot_w, y(v), left - 6, y(v) + 4, v);
  const double xstep = std::max(1.0, tick_step(last - first, 6));
  for (double s = std::ceil(first / xstep) * xstep; s <= last; s += xstep)
    svg += fmt::format("<text x=\"{:.1f}\" y=\"{}\" text-anchor=\"middle\">{:g}</text>\n", x(s), top + plot_h + 18, s);
  svg += fmt::format("<text x=\"{}\" y=\"{}\" text-anchor=\"middle\">step</text>\n", left + plot_w / 2, height - 10);
  svg += fmt::format("<text x=\"16\" y=\"{0}\" transform=\"rotate(-90 16 {0})\" text-anchor=\"middle\">{1}</text>\n",
                     top + plot_h / 2, svg_escape(curve.cost_label));

  // Each line, and where it ends.
  auto polyline = [&](auto value_of, const char* colour, const char* css_class, const char* extra, int stroke = 2) {
    std::string points;
    std::optional<double> end;
    for (const auto& r : rows)
      if (auto v = value_of(r)) {
        end = y(*v);
        points += fmt::format("{:.1f},{:.1f} ", x(r.step), *end);
      }
    if (!points.empty())
      svg += fmt::format("<polyline class=\"{}\" points=\"{}\" fill=\"none\" stroke=\"{}\" stroke-width=\"{}\" {}/>\n",
                         css_class, points, colour, stroke, extra);
    return end;
  };
  std::optional<double> train_end;
  if (window > 1) {
    svg += fmt::format("<clipPath id=\"plot-area\"><rect x=\"{}\" y=\"{}\" width=\"{}\" height=\"{}\"/></clipPath>\n",
                       left, top, plot_w, plot_h);
    polyline([](const CurvePoint& r) { return std::optional<double>(r.training); }, "#e3dedb", "training-steps",
             "clip-path=\"url(#plot-area)\"", 1);
    std::size_t i = 0;
    train_end = polyline([&](const CurvePoint&) { return std::optional<double>(trend[i++]); }, "#7f7f7f", "training",
                         "");
  } else {
    train_end = polyline([](const CurvePoint& r) { return std::optional<double>(r.training); }, "#bab0ac", "training",
                         "");
  }
  const auto val_end = polyline([](const CurvePoint& r) { return r.validation; }, "#4e79a7", "validation", "");
  const auto km_end = polyline([](const CurvePoint& r) { return std::optional<double>(r.kmeans); }, "#e15759",
                               "kmeans", "stroke-dasharray=\"6 4\"");

  std::vector<EndLabel> labels;
  labels.push_back({*train_end, "#7f7f7f",
                    window > 1 ? fmt::format("training {:.3f} (mean of {})", trend.back(), window)
                               : fmt::format("training {:.3f}", rows.back().training)});
  for (auto it = rows.rbegin(); it != rows.rend(); ++it)
    if (it->validation) {
      labels.push_back({*val_end, "#4e79a7", fmt::format("validation {:.3f}", *it->validation)});
      break;
    }
  labels.push_back({*km_end, "#e15759", fmt::format("kmeans {:.3f}", rows.back().kmeans)});
  spread(labels, top + 4, top + plot_h);
  for (const auto& l : labels)
    svg += fmt::format("<text class=\"end-label\" x=\"{:.1f}\" y=\"{:.1f}\" fill=\"{}\" font-size=\"{}\">{}</text>\n",
                       left + plot_w + 6, l.y + 4, l.colour, label_font, l.text);

  // The best checkpoint: a ring on its validation point, named as the run folder names it.
  if (curve.best && *curve.best < rows.size() && rows[*curve.best].validation) {
    const CurvePoint& b = rows[*curve.best];
    const double bx = x(b.step), by = y(*b.validation);
    const std::string text = fmt::format("best.agent: step {:g}, {:.3f}", b.step, *b.validation);
    // Below the point, unless that leaves the plot; kept inside it left and right.
    const double ty = by + 22 <= top + plot_h - 4 ? by + 22 : by - 12;
    const double tw = text_width(text, 11);
    const double tx = std::clamp(bx - tw / 2, left + 4, left + plot_w - tw - 4);
    svg += fmt::format("<g class=\"best\"><circle cx=\"{:.1f}\" cy=\"{:.1f}\" r=\"6\" fill=\"none\" stroke=\"#222\" "
                       "stroke-width=\"2\"/><text x=\"{:.1f}\" y=\"{:.1f}\" font-size=\"11\" fill=\"#222\" "
                       "stroke=\"white\" stroke-width=\"3\" paint-order=\"stroke\">{}</text></g>\n",
                       bx, by, tx, ty, text);
  }
  return svg + "</svg>\n";
}

}  // namespace mrta::plots
