#include "learners/training_curve.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include "env/svg_text.hpp"

namespace mrta {

namespace {
constexpr double width = 760, height = 420, left = 70, right = 150, top = 40, bottom = 50;

// A "nice" tick step (1, 2 or 5 × 10^k) giving about `count` ticks over `span`.
double tick_step(double span, int count) {
  const double raw = span / count;
  const double power = std::pow(10.0, std::floor(std::log10(raw)));
  for (double m : {1.0, 2.0, 5.0})
    if (raw <= m * power) return m * power;
  return 10.0 * power;
}
}  // namespace

std::string training_curve_svg(const std::vector<MetricsRow>& rows, const std::string& title) {
  std::string svg = fmt::format(
      "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"{0}\" height=\"{1}\" viewBox=\"0 0 {0} {1}\" "
      "font-family=\"sans-serif\" font-size=\"12\">\n<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n"
      "<text x=\"{2}\" y=\"24\" font-size=\"16\">{3}</text>\n",
      width, height, left, svg_escape(title));
  if (rows.empty()) return svg + "<text x=\"70\" y=\"80\">no steps yet</text>\n</svg>\n";

  double lo = std::numeric_limits<double>::infinity(), hi = -lo;
  for (const auto& r : rows) {
    lo = std::min({lo, r.mean_cost, r.kmeans_cost});
    hi = std::max({hi, r.mean_cost, r.kmeans_cost});
    if (r.validation_cost) lo = std::min(lo, *r.validation_cost), hi = std::max(hi, *r.validation_cost);
  }
  if (hi - lo < 1e-9) lo -= 0.5, hi += 0.5;
  const double pad = 0.05 * (hi - lo);
  lo -= pad;
  hi += pad;
  const double first = rows.front().step, last = std::max<double>(rows.back().step, first + 1);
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
  svg += fmt::format("<text x=\"16\" y=\"{}\" transform=\"rotate(-90 16 {})\" text-anchor=\"middle\">"
                     "cost (mean R0, unit square)</text>\n",
                     top + plot_h / 2, top + plot_h / 2);

  auto polyline = [&](auto value_of, const char* colour, const char* extra) {
    std::string points;
    double end_x = 0, end_y = 0;
    for (const auto& r : rows)
      if (auto v = value_of(r)) {
        end_x = x(r.step);
        end_y = y(*v);
        points += fmt::format("{:.1f},{:.1f} ", end_x, end_y);
      }
    if (!points.empty())
      svg += fmt::format("<polyline points=\"{}\" fill=\"none\" stroke=\"{}\" stroke-width=\"2\" {}/>\n", points,
                         colour, extra);
    return std::pair{end_x, end_y};
  };
  const auto train_end = polyline([](const MetricsRow& r) { return std::optional<double>(r.mean_cost); }, "#bab0ac", "");
  const auto val_end = polyline([](const MetricsRow& r) { return r.validation_cost; }, "#4e79a7", "");
  const auto km_end = polyline([](const MetricsRow& r) { return std::optional<double>(r.kmeans_cost); }, "#e15759",
                               "stroke-dasharray=\"6 4\"");
  auto label = [&](std::pair<double, double> at, const char* colour, const std::string& text) {
    svg += fmt::format("<text x=\"{:.1f}\" y=\"{:.1f}\" fill=\"{}\">{}</text>\n", at.first + 6, at.second + 4, colour,
                       text);
  };
  label(train_end, "#7f7f7f", fmt::format("training {:.3f}", rows.back().mean_cost));
  for (auto it = rows.rbegin(); it != rows.rend(); ++it)
    if (it->validation_cost) {
      label(val_end, "#4e79a7", fmt::format("validation {:.3f}", *it->validation_cost));
      break;
    }
  label(km_end, "#e15759", fmt::format("kmeans {:.3f}", rows.back().kmeans_cost));
  return svg + "</svg>\n";
}

}  // namespace mrta
