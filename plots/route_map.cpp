#include "plots/route_map.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <vector>

#include "plots/svg.hpp"
#include "plots/workspace.hpp"

namespace mrta::plots {

namespace {
constexpr double map_size = 600, margin = 30, legend_width = 240, header = 40;
constexpr int numbered_up_to = 60;  // more waypoints than this: numbers would clutter the map
}  // namespace

std::string route_map_svg(const Instance& instance, const ProblemDef& problem, const Plan& plan,
                          const std::string& title, const RouteBackdrop& backdrop) {
  const int n = instance.size();
  Points all = instance.waypoints;
  if (problem.depot == DepotKind::starts) {
    all.conservativeResize(n + instance.starts.rows(), 2);
    all.bottomRows(instance.starts.rows()) = instance.starts;
  }
  // Where metres (a scenario) or instance units land: the workspace, or the
  // points' bounding square; SVG's y axis points down, so it is flipped.
  const rollout::Scenario* scenario = backdrop.scenario;
  WorkspaceFrame frame{margin, header + margin, 1.0, 0.0};
  double ox = 0, oy = 0, map_height = map_size;
  if (scenario) {
    frame.scale = map_size / std::max(scenario->width, scenario->height);
    frame.height_m = scenario->height;
    map_height = scenario->height * frame.scale;
  } else {
    const Normalisation norm = Normalisation::fit(all);
    ox = norm.offset(0);
    oy = norm.offset(1);
    frame.scale = map_size / norm.scale;
    frame.height_m = norm.scale;
  }
  auto x_at = [&](double x) { return frame.x(x - ox); };
  auto y_at = [&](double y) { return frame.y(y - oy); };
  auto x_of = [&](int node) { return x_at(all(node, 0)); };
  auto y_of = [&](int node) { return y_at(all(node, 1)); };

  const int robots = static_cast<int>(plan.routes.size());
  const double legend_height = 130.0 + 24.0 * robots;
  const double width = map_size + 2 * margin + legend_width;
  const double height = header + 2 * margin + std::max(map_height, legend_height);
  std::string svg = svg_open(width, height, 12) + fmt::format("<text x=\"{:.0f}\" y=\"28\" font-size=\"18\">{}</text>\n",
                                                             margin, svg_escape(title));
  if (scenario) svg += obstacles_svg(*scenario, frame);

  for (int k = 0; k < robots; ++k) {
    const char* colour = robot_colour(k);
    const auto& route = plan.routes[k];
    const int origin = tour_ends(problem, n, k).origin;
    std::string points;
    const bool driven = k < static_cast<int>(backdrop.paths.size()) && !backdrop.paths[k].empty();
    if (driven) {
      for (const auto& p : backdrop.paths[k]) points += fmt::format("{:.1f},{:.1f} ", x_at(p.x), y_at(p.y));
    } else {
      auto add = [&](int node) { points += fmt::format("{:.1f},{:.1f} ", x_of(node), y_of(node)); };
      if (origin >= 0) add(origin);
      for (int node : route) add(node);
      const bool closed = !problem.open && (origin >= 0 || route.size() > 2);
      if (closed && !route.empty()) add(origin >= 0 ? origin : route.front());
    }
    if (!points.empty())
      svg += fmt::format("<polyline class=\"{}\" points=\"{}\" fill=\"none\" stroke=\"{}\" stroke-width=\"2\"{}/>\n",
                         driven ? "driven-path" : "tour", points, colour,
                         driven ? " stroke-linejoin=\"round\" opacity=\"0.85\"" : " stroke-dasharray=\"6 4\"");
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
  if (n <= numbered_up_to)
    for (int node = 0; node < n; ++node)
      svg += fmt::format("<text class=\"waypoint-number\" x=\"{:.1f}\" y=\"{:.1f}\" font-size=\"10\" fill=\"#222\" "
                         "stroke=\"white\" stroke-width=\"3\" paint-order=\"stroke\">{}</text>\n",
                         x_of(node) + 5, y_of(node) - 5, node);

  const double legend_x = map_size + 2 * margin;
  double legend_y = header + margin;
  svg += fmt::format("<text x=\"{:.0f}\" y=\"{:.0f}\" font-size=\"14\" font-weight=\"bold\">{} {:.2f}</text>\n",
                     legend_x, legend_y, problem.objective == Objective::sum ? "total" : "makespan", plan.cost);
  for (int k = 0; k < robots; ++k) {
    legend_y += 24;
    svg += fmt::format("<rect x=\"{:.0f}\" y=\"{:.0f}\" width=\"14\" height=\"14\" fill=\"{}\"/>"
                       "<text x=\"{:.0f}\" y=\"{:.0f}\" font-size=\"13\">robot {}: {} pts, {:.2f}</text>\n",
                       legend_x, legend_y - 12, robot_colour(k), legend_x + 20, legend_y, k, plan.routes[k].size(),
                       plan.route_lengths[k]);
  }
  // What the marks mean, one line each.
  std::vector<std::string> key;
  if (problem.depot == DepotKind::shared) key.emplace_back("black square: the shared depot");
  if (problem.depot == DepotKind::starts) key.emplace_back("squares: the robots' starts");
  if (scenario) key.emplace_back("grey: obstacles");
  if (!backdrop.paths.empty()) key.emplace_back("lines: the paths driven on the grid");
  legend_y += 14;
  for (const auto& line : key)
    svg += fmt::format("<text x=\"{:.0f}\" y=\"{:.0f}\" font-size=\"11\" fill=\"#555\">{}</text>\n", legend_x,
                       legend_y += 16, svg_escape(line));
  return svg + "</svg>\n";
}

}  // namespace mrta::plots
