#include "cli/route_map.hpp"

#include <array>
#include <fmt/format.h>

#include "env/svg_text.hpp"

namespace mrta::cli {

namespace {
// Tableau 10: distinguishable, and readable on white.
constexpr std::array<const char*, 10> palette = {"#4e79a7", "#f28e2b", "#e15759", "#76b7b2", "#59a14f",
                                                 "#edc948", "#b07aa1", "#ff9da7", "#9c755f", "#bab0ac"};

}  // namespace

std::string route_map_svg(const Instance& instance, const ProblemDef& problem, const Plan& plan,
                          const std::string& title) {
  constexpr double map_size = 600, margin = 30, legend_width = 220, header = 40;
  const int n = instance.size();
  Points all = instance.waypoints;
  if (problem.depot == DepotKind::starts) {
    all.conservativeResize(n + instance.starts.rows(), 2);
    all.bottomRows(instance.starts.rows()) = instance.starts;
  }
  const Normalisation norm = Normalisation::fit(all);
  // SVG's y axis points down; flip it so the map reads like a plot.
  auto x_of = [&](int node) { return margin + (all(node, 0) - norm.offset(0)) / norm.scale * map_size; };
  auto y_of = [&](int node) { return header + margin + (1.0 - (all(node, 1) - norm.offset(1)) / norm.scale) * map_size; };
  auto origin_of = [&](int robot) {
    return tour_ends(problem, n, robot).origin;
  };

  const double width = map_size + 2 * margin + legend_width, height = map_size + 2 * margin + header;
  std::string svg = fmt::format(
      "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"{:.0f}\" height=\"{:.0f}\" viewBox=\"0 0 {:.0f} {:.0f}\" "
      "font-family=\"sans-serif\">\n<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n"
      "<text x=\"{:.0f}\" y=\"28\" font-size=\"18\">{}</text>\n",
      width, height, width, height, margin, svg_escape(title));

  const int robots = static_cast<int>(plan.routes.size());
  for (int k = 0; k < robots; ++k) {
    const char* colour = palette[k % palette.size()];
    const auto& route = plan.routes[k];
    const int origin = origin_of(k);
    std::string points;
    auto add = [&](int node) { points += fmt::format("{:.1f},{:.1f} ", x_of(node), y_of(node)); };
    if (origin >= 0) add(origin);
    for (int node : route) add(node);
    const bool closed = !problem.open && (origin >= 0 || route.size() > 2);
    if (closed && !route.empty()) add(origin >= 0 ? origin : route.front());
    if (!points.empty())
      svg += fmt::format("<polyline points=\"{}\" fill=\"none\" stroke=\"{}\" stroke-width=\"2\" "
                         "stroke-dasharray=\"6 4\"/>\n",
                         points, colour);
    for (int node : route)
      svg += fmt::format("<circle cx=\"{:.1f}\" cy=\"{:.1f}\" r=\"4\" fill=\"{}\"><title>waypoint {} (robot {})</title></circle>\n",
                         x_of(node), y_of(node), colour, node, k);
    if (problem.depot == DepotKind::starts)
      svg += fmt::format("<rect x=\"{:.1f}\" y=\"{:.1f}\" width=\"12\" height=\"12\" fill=\"{}\" stroke=\"black\">"
                         "<title>start of robot {}</title></rect>\n",
                         x_of(origin) - 6, y_of(origin) - 6, colour, k);
  }
  if (problem.depot == DepotKind::shared)
    svg += fmt::format("<rect x=\"{:.1f}\" y=\"{:.1f}\" width=\"14\" height=\"14\" fill=\"black\">"
                       "<title>depot (waypoint {})</title></rect>\n",
                       x_of(problem.depot_index) - 7, y_of(problem.depot_index) - 7, problem.depot_index);

  const double legend_x = map_size + 2 * margin;
  double legend_y = header + margin;
  svg += fmt::format("<text x=\"{:.0f}\" y=\"{:.0f}\" font-size=\"14\" font-weight=\"bold\">{} {:.2f}</text>\n",
                     legend_x, legend_y, problem.objective == Objective::sum ? "total" : "makespan", plan.cost);
  for (int k = 0; k < robots; ++k) {
    legend_y += 24;
    svg += fmt::format("<rect x=\"{:.0f}\" y=\"{:.0f}\" width=\"14\" height=\"14\" fill=\"{}\"/>"
                       "<text x=\"{:.0f}\" y=\"{:.0f}\" font-size=\"13\">robot {}: {} pts, {:.2f}</text>\n",
                       legend_x, legend_y - 12, palette[k % palette.size()], legend_x + 20, legend_y, k,
                       plan.routes[k].size(), plan.route_lengths[k]);
  }
  svg += "</svg>\n";
  return svg;
}

}  // namespace mrta::cli
