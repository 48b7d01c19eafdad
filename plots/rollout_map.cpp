#include "plots/rollout_map.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <vector>

#include "plots/svg.hpp"
#include "plots/workspace.hpp"

namespace mrta::plots {

namespace {
constexpr double px_per_m = 40, margin = 10, legend_width = 300, footer = 28;
}  // namespace

std::string rollout_svg(const rollout::Scenario& scenario, const rollout::Report& report) {
  const WorkspaceFrame f{margin, margin, px_per_m, scenario.height};
  const int robots = static_cast<int>(report.robots.size());
  const double map_w = scenario.width * px_per_m, map_h = scenario.height * px_per_m;
  const double legend_x = margin + map_w + 20;
  const double width = legend_x + legend_width;
  const double height = margin + std::max(map_h, 40.0 + 36.0 * robots + 60.0) + footer;
  std::string svg = svg_open(width, height, 12) + obstacles_svg(scenario, f);

  for (int k = 0; k < robots; ++k) {
    const char* colour = robot_colour(k);
    const rollout::RobotReport& r = report.robots[static_cast<std::size_t>(k)];
    svg += fmt::format("<g id=\"robot{}\">\n", k);
    for (const auto& leg : r.paths) {
      std::string points;
      for (const auto& p : leg) points += fmt::format("{:.1f},{:.1f} ", f.x(p.x), f.y(p.y));
      svg += fmt::format("<polyline class=\"planned\" points=\"{}\" fill=\"none\" stroke=\"{}\" "
                         "stroke-dasharray=\"4 3\" opacity=\"0.6\"/>\n",
                         points, colour);
    }
    std::string driven;
    for (const auto& p : r.trajectory) driven += fmt::format("{:.1f},{:.1f} ", f.x(p.x), f.y(p.y));
    svg += fmt::format("<polyline class=\"driven\" points=\"{}\" fill=\"none\" stroke=\"{}\" stroke-width=\"2\"/>\n",
                       driven, colour);
    const rollout::Pose& s = scenario.starts[static_cast<std::size_t>(k)];
    svg += fmt::format("<rect class=\"dock\" x=\"{:.1f}\" y=\"{:.1f}\" width=\"12\" height=\"12\" fill=\"{}\" "
                       "stroke=\"black\"><title>robot {}'s dock</title></rect>\n",
                       f.x(s.x) - 6, f.y(s.y) - 6, colour, k);
    svg += "</g>\n";
  }

  // Waypoints: the colour of the robot planned to visit them (black: none, e.g. a shared depot).
  std::vector<int> robot_of(scenario.waypoints.size(), -1);
  std::vector<char> missed(scenario.waypoints.size(), 0);
  for (int k = 0; k < robots; ++k) {
    for (int w : report.robots[static_cast<std::size_t>(k)].planned) robot_of[static_cast<std::size_t>(w)] = k;
    for (int w : report.robots[static_cast<std::size_t>(k)].missed) missed[static_cast<std::size_t>(w)] = 1;
  }
  svg += "<g id=\"waypoints\">\n";
  for (std::size_t i = 0; i < scenario.waypoints.size(); ++i) {
    const rollout::Waypoint& wp = scenario.waypoints[i];
    const double cx = f.x(wp.x), cy = f.y(wp.y);
    const char* fill = robot_of[i] >= 0 ? robot_colour(robot_of[i]) : "black";
    if (wp.heading)
      svg += fmt::format("<line x1=\"{:.1f}\" y1=\"{:.1f}\" x2=\"{:.1f}\" y2=\"{:.1f}\" stroke=\"black\" "
                         "stroke-width=\"1.5\"/>\n",
                         cx, cy, f.x(wp.x + 0.4 * std::cos(*wp.heading)), f.y(wp.y + 0.4 * std::sin(*wp.heading)));
    svg += fmt::format("<circle cx=\"{:.1f}\" cy=\"{:.1f}\" r=\"5\" fill=\"{}\" stroke=\"black\"><title>waypoint {}{}</title></circle>\n",
                       cx, cy, fill, i, robot_of[i] >= 0 ? fmt::format(" (robot {})", robot_of[i]) : "");
    if (missed[i])
      svg += fmt::format("<circle class=\"missed\" cx=\"{:.1f}\" cy=\"{:.1f}\" r=\"9\" fill=\"none\" stroke=\"red\" "
                         "stroke-width=\"2\"/>\n",
                         cx, cy);
    // The number sits off the heading tick, on the side it does not point to.
    const double away = wp.heading ? *wp.heading + std::numbers::pi : std::numbers::pi / 4;
    const double tx = cx + 13 * std::cos(away), ty = cy - 13 * std::sin(away);
    svg += fmt::format("<text class=\"waypoint-number\" x=\"{:.1f}\" y=\"{:.1f}\" text-anchor=\"middle\" "
                       "font-size=\"11\" font-weight=\"bold\" stroke=\"white\" stroke-width=\"3\" "
                       "paint-order=\"stroke\">{}</text>\n",
                       tx, ty + 4, i);
  }
  svg += "</g>\n";
  for (const auto& c : report.collisions)
    svg += fmt::format("<circle class=\"contact\" cx=\"{:.1f}\" cy=\"{:.1f}\" r=\"7\" fill=\"none\" stroke=\"red\" "
                       "stroke-width=\"2\"/>\n",
                       f.x(c.x), f.y(c.y));

  // The legend: one line per robot in its colour, then what the marks mean.
  double ly = margin + 16;
  svg += fmt::format("<text x=\"{:.0f}\" y=\"{:.0f}\" font-size=\"14\" font-weight=\"bold\">{}</text>\n", legend_x, ly,
                     svg_escape(report.scenario));
  for (int k = 0; k < robots; ++k) {
    const rollout::RobotReport& r = report.robots[static_cast<std::size_t>(k)];
    ly += 36;
    svg += fmt::format("<g class=\"legend\"><rect x=\"{:.0f}\" y=\"{:.0f}\" width=\"14\" height=\"14\" fill=\"{}\"/>"
                       "<text x=\"{:.0f}\" y=\"{:.0f}\" font-size=\"13\">robot {}: {}/{} waypoints, {:.1f} m</text>"
                       "<text x=\"{:.0f}\" y=\"{:.0f}\" font-size=\"11\" fill=\"#555\">{}</text></g>\n",
                       legend_x, ly - 12, robot_colour(k), legend_x + 20, ly, k, r.visited.size(), r.planned.size(),
                       r.distance_m, legend_x + 20, ly + 15,
                       r.completion_s ? fmt::format("done at {:.1f} s", *r.completion_s) : std::string("not done"));
  }
  ly += 34;
  for (const char* line : {"solid: driven; dashed: planned grid paths", "squares: docks; numbers: waypoint indices",
                           "red rings: contacts and missed waypoints"}) {
    svg += fmt::format("<text x=\"{:.0f}\" y=\"{:.0f}\" font-size=\"11\" fill=\"#555\">{}</text>\n", legend_x, ly, line);
    ly += 15;
  }
  svg += fmt::format("<text x=\"{:.0f}\" y=\"{:.0f}\" font-size=\"14\">makespan {:.1f} s, {} contacts, min separation "
                     "{:.2f} m</text>\n",
                     margin, height - 9, report.makespan_s, report.collisions.size(), report.min_separation_m);
  return svg + "</svg>\n";
}

}  // namespace mrta::plots
