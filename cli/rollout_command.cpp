// `mrta rollout --scenario FILE --plan PLAN.json [--json] [--plot FILE.svg] [--trace FILE.csv]
//   [--time-limit S] [--grid-resolution M]`
#include <fmt/format.h>
#include <fmt/ranges.h>

#include <iostream>

#include "cli/commands.hpp"
#include "env/atomic_file.hpp"
#include "env/error.hpp"
#include "env/json_file.hpp"
#include "env/rollout/rollout.hpp"
#include "plots/rollout_map.hpp"

namespace mrta::cli {

namespace {

struct RolloutArgs {
  std::string scenario;
  std::string plan;
  bool json = false;
  std::string plot;
  std::string trace;
  double time_limit = 0.0;
  double resolution = rollout::RolloutDef{}.grid.resolution;
};

// "waypoint 3", "the shared depot (waypoint 16)", "the loop back to waypoint 3", "its start".
std::string describe(rollout::LegKind kind, int waypoint) {
  switch (kind) {
    case rollout::LegKind::visit: return fmt::format("waypoint {}", waypoint);
    case rollout::LegKind::depot: return fmt::format("the shared depot (waypoint {})", waypoint);
    case rollout::LegKind::close: return fmt::format("the loop back to waypoint {}", waypoint);
    case rollout::LegKind::start: return "its start";
  }
  return "";
}

// The legs in one line: "16 (depot) -> 3 -> 5 -> 16 (close)"; "start" is the dock.
std::string legs_line(const std::vector<rollout::Leg>& legs) {
  std::string line;
  for (const auto& leg : legs) {
    if (!line.empty()) line += " -> ";
    line += leg.kind == rollout::LegKind::start ? "start" : std::to_string(leg.waypoint);
    if (leg.kind == rollout::LegKind::depot || leg.kind == rollout::LegKind::close)
      line += fmt::format(" ({})", rollout::to_string(leg.kind));
  }
  return line.empty() ? "stays at its dock" : line;
}

void print_summary(const rollout::Report& report) {
  std::cout << fmt::format("{}: makespan {:.1f} s, {} contacts, min separation {:.3f} m{}\n", report.scenario,
                           report.makespan_s, report.collisions.size(), report.min_separation_m,
                           report.time_limit_reached ? fmt::format(" (time limit {:.0f} s reached)", report.time_limit_s) : "");
  for (std::size_t k = 0; k < report.robots.size(); ++k) {
    const auto& r = report.robots[k];
    std::cout << fmt::format("  robot {}: {}/{} waypoints, {:.2f} m, {}{}\n", k, r.visited.size(), r.planned.size(),
                             r.distance_m, r.completion_s ? fmt::format("done at {:.1f} s", *r.completion_s) : "not done",
                             r.out_of_order.empty() ? "" : fmt::format(", out of order: {}", fmt::join(r.out_of_order, " ")));
    std::cout << fmt::format("    legs: {}\n", legs_line(r.legs));
  }
  for (const auto& c : report.collisions)
    std::cout << fmt::format("  contact at {:.1f} s: robot {} with {}{}\n", c.time_s, c.robot, c.with,
                             c.other >= 0 ? fmt::format(" {}", c.other) : "");
  for (const auto& s : report.stops)
    std::cout << fmt::format("  robot {} gave up on {} at ({:.2f}, {:.2f}), {:.1f} s: {}\n", s.robot,
                             describe(s.leg, s.waypoint), s.x, s.y, s.time_s, s.reason);
}

}  // namespace

void add_rollout(CLI::App& app) {
  auto args = std::make_shared<RolloutArgs>();
  auto* cmd = app.add_subcommand("rollout", "Drive a plan with simulated robots (Box2D) around a scenario's obstacles");
  cmd->add_option("--scenario", args->scenario, "Scenario file (JSON: workspace, obstacles, robots, waypoints)")->required();
  cmd->add_option("--plan", args->plan, "Plan: the output of `mrta solve --scenario FILE --json`")->required();
  cmd->add_flag("--json", args->json, "Print the report as one JSON object");
  cmd->add_option("--plot", args->plot, "Write an SVG of obstacles, planned paths and driven trajectories");
  cmd->add_option("--trace", args->trace, "Write every control step as CSV: time_s,robot,x,y,yaw,v,omega");
  cmd->add_option("--time-limit", args->time_limit, "Simulated seconds before giving up; 0: from the tours' length")
      ->check(CLI::NonNegativeNumber)
      ->capture_default_str();
  cmd->add_option("--grid-resolution", args->resolution, "Cell side of the global planner's grid, m")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  cmd->callback([args] {
    const rollout::Scenario scenario = rollout::load_scenario(args->scenario);
    const rollout::RolloutPlan plan = rollout::read_plan(args->plan, scenario);
    rollout::RolloutDef def;
    def.time_limit = args->time_limit;
    def.grid.resolution = args->resolution;
    const rollout::Report report = rollout::run_rollout(scenario, plan, def);
    if (!args->plot.empty()) write_file_atomically(args->plot, plots::rollout_svg(scenario, report));
    if (!args->trace.empty()) write_file_atomically(args->trace, rollout::trace_csv(report));
    if (args->json)
      std::cout << dump_json(rollout::to_json(report)) << "\n";
    else
      print_summary(report);
  });
}

}  // namespace mrta::cli
