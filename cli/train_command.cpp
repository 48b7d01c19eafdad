// `mrta train --agent NAME [--agent-option k=v ...] --waypoints N --robots K --steps S
//   --batch 32 --lr --lambda --objective sum|max --min-per-robot --seed --out DIR [--resume]
//   [--scenario FILE [--distance euclidean|grid] [--site-spacing M] [--grid-resolution M] [--from-starts]]`
#include <fmt/format.h>

#include <iostream>
#include <optional>

#include "agents/options.hpp"
#include "cli/commands.hpp"
#include "env/error.hpp"
#include "learners/trainer.hpp"
#include "solvers/allocator.hpp"

namespace mrta::cli {

namespace {
struct TrainArgs {
  TrainDef def;
  std::vector<std::string> agent_options;
  std::string objective = "sum";
  std::string out;
  bool resume = false;
  bool quiet = false;
};
}  // namespace

void add_train(CLI::App& app) {
  auto args = std::make_shared<TrainArgs>();
  TrainDef& d = args->def;
  auto* cmd = app.add_subcommand("train", "Train an allocation agent with REINFORCE on seeded uniform instances, or on one map");
  cmd->add_option("--agent", d.agent, "Agent to train (see `mrta agents`)")->capture_default_str();
  cmd->add_option("--agent-option", args->agent_options, "Agent option key=value (repeatable), e.g. hidden=64");
  cmd->add_option("--waypoints,-n", d.waypoints, "Waypoints N per training instance")->capture_default_str();
  cmd->add_option("--robots,-k", d.problem.robots, "Robots K")->capture_default_str();
  cmd->add_option("--steps", d.steps, "Policy updates (on --resume: the new total)")->capture_default_str();
  cmd->add_option("--batch", d.batch, "Instances per update (M)")->capture_default_str();
  cmd->add_option("--lr", d.adam.lr, "Adam learning rate")->capture_default_str();
  cmd->add_option("--clip", d.adam.clip_norm, "Gradient-norm clip, <= 0 for none")->capture_default_str();
  cmd->add_option("--lambda", d.reward.lambda, "Weight λ of the MinCut term, in [0, 1]")->capture_default_str();
  cmd->add_option("--penalty", d.reward.penalty, "R0 of a degenerate allocation (unit-square units)")
      ->capture_default_str();
  cmd->add_flag("--mincut-loss", d.reward.mincut_as_loss,
                "Train λ·Rc as a differentiable loss through the probabilities instead of as a reward");
  cmd->add_option("--objective", args->objective, "sum (total length) or max (makespan)")->capture_default_str();
  cmd->add_option("--min-per-robot", d.problem.min_per_robot, "Fewer waypoints on a robot is degenerate")
      ->capture_default_str();
  cmd->add_option("--planner", d.planner, "TSP planner of the environment")->capture_default_str();
  cmd->add_option("--kappa", d.kappa, "κ of the κ-NN graph behind Rc")->capture_default_str();
  cmd->add_option("--seed", d.seed, "Seeds weights, instances and samples")->capture_default_str();
  cmd->add_option("--validate-every", d.validate_every, "Steps between validations")->capture_default_str();
  cmd->add_option("--validation-size", d.validation_size, "Instances in the fixed validation set")
      ->capture_default_str();
  cmd->add_option("--checkpoint-every", d.checkpoint_every, "Steps between checkpoints")->capture_default_str();
  cmd->add_option("--threads", d.threads, "Planning threads, 0 = all cores (results do not depend on it)")
      ->capture_default_str();
  auto* scenario = cmd->add_option("--scenario", d.scenario,
                                   "Train on one map: waypoints drawn from this rollout scenario's free space");
  cmd->add_option("--distance", d.distance, "euclidean, or grid (with --scenario: path lengths around obstacles)")
      ->capture_default_str();
  cmd->add_option("--site-spacing", d.site_spacing, "With --scenario: metres between the map's candidate sites")
      ->needs(scenario)
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  cmd->add_option("--grid-resolution", d.grid_resolution, "With --distance grid: cell side of the occupancy grid, m")
      ->needs(scenario)
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  cmd->add_flag("--from-starts", d.from_starts,
                "With --scenario: tours leave from and return to the robots' docks (one robot per dock)")
      ->needs(scenario);
  cmd->add_option("--out", args->out, "Run folder: config.json, metrics.csv, curve.svg, checkpoints/")->required();
  cmd->add_flag("--resume", args->resume, "Continue the run in --out from its newest checkpoint");
  cmd->add_flag("--quiet", args->quiet, "No progress output");

  cmd->callback([args] {
    TrainDef def = args->def;
    if (args->resume) {
      // A resumed run keeps its recorded settings; only the length and the threads are new.
      const int steps = def.steps, threads = def.threads;
      def = read_train_def(std::filesystem::path(args->out) / "config.json");
      def.steps = steps;
      def.threads = threads;
    } else {
      def.problem.objective = parse_objective(args->objective);
      // The run folder may be resumed from anywhere.
      if (!def.scenario.empty()) def.scenario = std::filesystem::absolute(def.scenario).string();
      for (const auto& option : args->agent_options)
        for (const auto& [key, value] : parse_agent_options(option)) def.agent_options[key] = value;
    }
    // A map's grid distances take seconds to minutes before the first step: say how far they are.
    std::optional<Progress> distances;
    int sites = 0;
    Trainer trainer(def, [&](int done, int total) {
      if (!distances) distances.emplace("map distances", sites = total, stderr, args->quiet);
      distances->update(done, "");
    });
    if (distances) distances->finish(fmt::format("for {} sites", sites));
    if (const SitePool* sites = trainer.sites(); sites && !args->quiet)
      std::cerr << fmt::format("map {}: {} sites, {} distances\n", sites->name, sites->size(), def.distance);
    Progress progress("train " + def.agent, def.steps, stderr, args->quiet);
    trainer.run(args->out, args->resume, &progress);
    const auto& last = trainer.metrics().back();
    progress.finish(fmt::format("validation {:.4f} vs kmeans {:.4f} (unit square)",
                                last.validation_cost.value_or(0.0), trainer.kmeans().mean_cost));
    auto random = make_allocator("random");
    std::cout << fmt::format("{}: step {}, validation cost {:.4f}, kmeans {:.4f}, random {:.4f}, checkpoint {}\n",
                             args->out, trainer.step(), last.validation_cost.value_or(0.0), trainer.kmeans().mean_cost,
                             trainer.evaluate_allocator(*random).mean_cost, latest_agent_checkpoint(args->out).string());
  });
}

}  // namespace mrta::cli
