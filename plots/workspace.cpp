#include "plots/workspace.hpp"

#include <fmt/format.h>

#include <numbers>

namespace mrta::plots {

std::string obstacles_svg(const rollout::Scenario& scenario, const WorkspaceFrame& f) {
  std::string svg = fmt::format("<rect class=\"workspace\" x=\"{:.1f}\" y=\"{:.1f}\" width=\"{:.1f}\" height=\"{:.1f}\" "
                                "fill=\"none\" stroke=\"#222\" stroke-width=\"2\"/>\n",
                                f.x(0), f.y(scenario.height), scenario.width * f.scale, scenario.height * f.scale);
  svg += "<g id=\"obstacles\" fill=\"#999\">\n";
  for (const auto& o : scenario.obstacles) {
    if (o.shape == rollout::Obstacle::Shape::circle)
      svg += fmt::format("<circle cx=\"{:.1f}\" cy=\"{:.1f}\" r=\"{:.1f}\"/>\n", f.x(o.x), f.y(o.y), o.radius * f.scale);
    else
      // Rotated about its centre; SVG turns clockwise, the scenario counter-clockwise.
      svg += fmt::format("<rect x=\"{:.1f}\" y=\"{:.1f}\" width=\"{:.1f}\" height=\"{:.1f}\" "
                         "transform=\"rotate({:.2f} {:.1f} {:.1f})\"/>\n",
                         f.x(o.x - o.width / 2), f.y(o.y + o.height / 2), o.width * f.scale, o.height * f.scale,
                         -o.angle * 180.0 / std::numbers::pi, f.x(o.x), f.y(o.y));
  }
  return svg + "</g>\n";
}

}  // namespace mrta::plots
