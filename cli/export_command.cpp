// `mrta export nav2 --plan PLAN.json --scenario FILE --out DIR [--grid-resolution M]`:
// one YAML file per robot (DIR/robot_<k>.yaml) of its ordered poses for a Nav2
// fleet: the legs `mrta rollout` drives (the grid picks a free tour's entry).
#include <fmt/format.h>

#include <filesystem>
#include <iostream>

#include "cli/commands.hpp"
#include "env/atomic_file.hpp"
#include "env/error.hpp"
#include "env/rollout/nav2_export.hpp"
#include "env/rollout/rollout.hpp"

namespace mrta::cli {

namespace {
struct ExportArgs {
  std::string plan;
  std::string scenario;
  std::string out;
  double resolution = rollout::RolloutDef{}.grid.resolution;
};
}  // namespace

void add_export(CLI::App& app) {
  auto* cmd = app.add_subcommand("export", "Hand a plan to a robot fleet");
  cmd->require_subcommand(1);
  auto args = std::make_shared<ExportArgs>();
  auto* nav2 = cmd->add_subcommand("nav2", "Per robot, a YAML of ordered map-frame poses for a Nav2 FollowWaypoints client");
  nav2->add_option("--plan", args->plan, "Plan: the output of `mrta solve --scenario FILE --json`")->required();
  nav2->add_option("--scenario", args->scenario, "The scenario the plan was made for")->required();
  nav2->add_option("--out", args->out, "Folder to write robot_<k>.yaml into (created if absent)")->required();
  nav2->add_option("--grid-resolution", args->resolution,
                   "Cell side of the grid that picks a free tour's entry, m (as `mrta rollout --grid-resolution`)")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  nav2->callback([args] {
    const rollout::Scenario scenario = rollout::load_scenario(args->scenario);
    const rollout::RolloutPlan plan = rollout::read_plan(args->plan, scenario);
    create_folder(args->out);
    rollout::GridDef grid_def = rollout::RolloutDef{}.grid;
    grid_def.resolution = args->resolution;
    const rollout::OccupancyGrid grid(scenario, grid_def);
    for (std::size_t k = 0; k < plan.routes.size(); ++k) {
      const int robot = static_cast<int>(k);
      const rollout::RobotLegs legs = rollout::robot_legs(scenario, plan, grid, robot);
      const std::filesystem::path file = std::filesystem::path(args->out) / fmt::format("robot_{}.yaml", k);
      write_file_atomically(file, rollout::nav2_yaml(scenario, legs, robot));
      std::cout << fmt::format("{}: robot {}, {} waypoints in {} poses\n", file.string(), k, legs.planned.size(),
                               legs.legs.size());
    }
  });
}

}  // namespace mrta::cli
