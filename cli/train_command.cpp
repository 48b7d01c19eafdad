// `mrta train --agent NAME [--init-from SPEC] [--agent-option k=v ...] --waypoints N|MIN:MAX --robots K|MIN:MAX --steps S
//   --batch 32 --lr --lr-schedule constant|cosine --lambda --entropy --baseline batch|instance
//   [--samples-per-instance S] [--scale-advantage] --objective sum|max --min-per-robot --open
//   --depot none|first --starts none|random --distribution uniform|clustered|mixed|apart|varied --seed
//   --out DIR [--resume]
//   [--scenario FILE [--distance euclidean|grid] [--site-spacing M] [--grid-resolution M] [--from-starts]]
//   [--config FILE]`
// A run folder records its flags as config.toml, which --config reads back.
#include <fmt/format.h>

#include <charconv>
#include <iostream>
#include <nlohmann/json.hpp>
#include <optional>

#include "agents/options.hpp"
#include "cli/commands.hpp"
#include "cli/config_file.hpp"
#include "distributed/job.hpp"
#include "env/atomic_file.hpp"
#include "env/error.hpp"
#include "env/json_file.hpp"
#include "learners/trainer.hpp"
#include "solvers/allocator.hpp"

namespace mrta::cli {

namespace {

struct TrainArgs {
  TrainDef def;
  std::vector<std::string> agent_options;
  std::string waypoints = std::to_string(TrainDef{}.waypoints);
  std::string robots = std::to_string(TrainDef{}.problem.robots);
  std::string objective = "sum";
  std::string depot = "none";
  std::string starts = "none";
  std::string distribution = "uniform";
  std::string baseline = "batch";
  std::string out;
  std::string config;
  bool resume = false;
  bool quiet = false;
};

// "K" or "MIN:MAX" into min and max (max 0 for a single value).
void parse_range(const std::string& flag, const std::string& text, int& min, int& max) {
  auto number = [&](std::string_view part) {
    int value = 0;
    const auto [end, error] = std::from_chars(part.data(), part.data() + part.size(), value);
    if (part.empty() || error != std::errc() || end != part.data() + part.size() || value < 1)
      throw Error(flag + " " + text.substr(0, 40) + ": expected a positive integer or MIN:MAX");
    return value;
  };
  const auto colon = text.find(':');
  if (colon == std::string::npos) {
    min = number(text);
    max = 0;
    return;
  }
  min = number(std::string_view(text).substr(0, colon));
  max = number(std::string_view(text).substr(colon + 1));
  if (max < min) throw Error(flag + " " + text + ": MIN is larger than MAX");
  if (max == min) max = 0;
}

TrainDef def_from_flags(const TrainArgs& args) {
  TrainDef def = args.def;
  parse_range("--waypoints", args.waypoints, def.waypoints, def.waypoints_max);
  parse_range("--robots", args.robots, def.problem.robots, def.robots_max);
  def.problem.objective = parse_objective(args.objective);
  def.depot = parse_train_depot(args.depot);
  def.starts = parse_train_starts(args.starts);
  def.distribution = parse_distribution(args.distribution);
  def.reward.baseline = parse_baseline(args.baseline);
  // The run folder may be resumed from anywhere.
  if (!def.scenario.empty()) def.scenario = std::filesystem::absolute(def.scenario).string();
  // A checkpoint or run folder by its absolute path; a shipped model's name stays a name.
  if (!def.init_from.empty() && std::filesystem::exists(def.init_from))
    def.init_from = std::filesystem::absolute(def.init_from).string();
  for (const auto& option : args.agent_options)
    for (const auto& [key, value] : parse_agent_options(option)) def.agent_options[key] = value;
  return def;
}

// exchange.json of a run spread over ranks: what one training step cost and
// exchanged, per step of this invocation, as rank 0 saw it (docs/scale-out.md).
void write_exchange_record(const std::filesystem::path& out, const distributed::Communicator& job, const Trainer& trainer) {
  const StepTraffic& traffic = trainer.step_traffic();
  const double steps = std::max(1, traffic.steps);
  const nlohmann::json record = {
      {"ranks", job.size()},
      {"threads_per_rank", trainer.def().threads},
      {"gradient_chunk", trainer.def().gradient_chunk},
      {"parameters", trainer.agent().parameter_count()},
      {"steps", traffic.steps},
      {"seconds_per_step", traffic.seconds / steps},
      {"exchanges_per_step", static_cast<double>(traffic.exchange.exchanges) / steps},
      {"bytes_sent_per_step", static_cast<double>(traffic.exchange.bytes_sent) / steps},
      {"bytes_received_per_step", static_cast<double>(traffic.exchange.bytes_received) / steps},
      {"exchange_seconds_per_step", traffic.exchange.seconds / steps},
  };
  write_file_atomically(out / "exchange.json", record.dump(2) + "\n");
}

// The config.json keys each flag sets: a resumed run may not be given another value for any of them.
struct FlagKeys {
  const char* flag;
  std::vector<const char*> keys;
};
const std::vector<FlagKeys>& recorded_flags() {
  static const std::vector<FlagKeys> table = {
      {"--agent", {"agent"}},
      {"--init-from", {"init_from"}},
      {"--waypoints", {"waypoints", "waypoints_max"}},
      {"--robots", {"robots", "robots_max"}},
      {"--batch", {"batch"}},
      {"--lr", {"lr"}},
      {"--lr-schedule", {"lr_schedule"}},
      {"--clip", {"clip_norm"}},
      {"--lambda", {"lambda"}},
      {"--penalty", {"penalty"}},
      {"--mincut-loss", {"mincut_as_loss"}},
      {"--entropy", {"entropy"}},
      {"--baseline", {"baseline"}},
      {"--samples-per-instance", {"samples_per_instance"}},
      {"--scale-advantage", {"scale_advantage"}},
      {"--objective", {"objective"}},
      {"--min-per-robot", {"min_per_robot"}},
      {"--open", {"open"}},
      {"--depot", {"depot"}},
      {"--starts", {"starts"}},
      {"--distribution", {"distribution"}},
      {"--planner", {"planner"}},
      {"--kappa", {"kappa"}},
      {"--seed", {"seed"}},
      {"--validate-every", {"validate_every"}},
      {"--validation-size", {"validation_size"}},
      {"--checkpoint-every", {"checkpoint_every"}},
      {"--scenario", {"scenario"}},
      {"--distance", {"distance"}},
      {"--site-spacing", {"site_spacing"}},
      {"--grid-resolution", {"grid_resolution"}},
      {"--from-starts", {"from_starts"}},
      {"--gradient-chunk", {"gradient_chunk"}},
  };
  return table;
}

// On --resume: every flag given on the command line must agree with the run's recorded settings.
void check_resume_flags(const CLI::App& cmd, const TrainArgs& args, const TrainDef& saved, const std::string& config) {
  const TrainDef given = def_from_flags(args);
  const auto mine = parse_json_text(train_def_json(given), "--flags"), theirs = parse_json_text(train_def_json(saved), config);
  auto refuse = [&](const std::string& flag, const std::string& value, const std::string& recorded) {
    throw Error(fmt::format("{} {}: the run in {} was trained with {}; a resumed run keeps its settings (only --steps "
                            "and --threads may change)",
                            flag, value, args.out, recorded.empty() ? config : recorded));
  };
  for (const auto& [flag, keys] : recorded_flags()) {
    if (cmd.count(flag) == 0) continue;
    for (const char* key : keys)
      if (mine.at(key) != theirs.at(key)) {
        std::string recorded;
        for (const char* k : keys) recorded += (recorded.empty() ? "" : ", ") + std::string(k) + " " + json_excerpt(theirs.at(k));
        refuse(flag, cmd.get_option(flag)->as<std::string>(), recorded);
      }
  }
  for (const auto& [key, value] : given.agent_options) {
    const auto it = saved.agent_options.find(key);
    if (it == saved.agent_options.end() || it->second != value)
      refuse("--agent-option", key + "=" + value,
             "agent option " + key + (it == saved.agent_options.end() ? " at its default" : "=" + it->second));
  }
}

}  // namespace

void add_train(CLI::App& app, distributed::Communicator& job) {
  auto args = std::make_shared<TrainArgs>();
  TrainDef& d = args->def;
  auto* cmd = app.add_subcommand("train", "Train an allocation agent with REINFORCE on seeded instances, or on one map");
  add_config_option(*cmd, args->config);  // a run folder's config.toml repeats its run
  cmd->add_option("--agent", d.agent, "Agent to train (see `mrta agents`)")->capture_default_str();
  cmd->add_option("--init-from", d.init_from,
                  "Start from these weights (checkpoint, run folder or shipped model of the same agent): parameters "
                  "it lacks keep their init, a weight with more inputs gets zeros for the new ones");
  cmd->add_option("--agent-option", args->agent_options, "Agent option key=value (repeatable), e.g. hidden=64");
  cmd->add_option("--waypoints,-n", args->waypoints, "Waypoints N per training instance, or MIN:MAX drawn per step")
      ->capture_default_str();
  cmd->add_option("--robots,-k", args->robots, "Robots K, or MIN:MAX drawn per step (an agent that takes any K)")
      ->capture_default_str();
  cmd->add_option("--steps", d.steps, "Policy updates (on --resume: the new total)")->capture_default_str();
  cmd->add_option("--batch", d.batch, "Instances per update (M)")->capture_default_str();
  cmd->add_option("--lr", d.adam.lr, "Adam learning rate")->capture_default_str();
  cmd->add_option("--lr-schedule", d.lr_schedule, "constant, or cosine (decays to 0 at --steps)")->capture_default_str();
  cmd->add_option("--clip", d.adam.clip_norm, "Gradient-norm clip, <= 0 for none")->capture_default_str();
  cmd->add_option("--lambda", d.reward.lambda, "Weight λ of the MinCut term, in [0, 1]")->capture_default_str();
  cmd->add_option("--penalty", d.reward.penalty, "R0 of a degenerate allocation (unit-square units)")
      ->capture_default_str();
  cmd->add_flag("--mincut-loss", d.reward.mincut_as_loss,
                "Train λ·Rc as a differentiable loss through the probabilities instead of as a reward");
  cmd->add_option("--entropy", d.entropy, "Entropy bonus β: the loss subtracts β·mean per-waypoint entropy")
      ->capture_default_str();
  cmd->add_option("--baseline", args->baseline,
                  "batch (the paper's z-score over the batch) or instance (each sample against the mean of its "
                  "instance's samples, POMO's shared baseline)")
      ->capture_default_str();
  cmd->add_option("--samples-per-instance", d.samples_per_instance, "Allocations S sampled from each instance per step")
      ->capture_default_str();
  cmd->add_flag("--scale-advantage", d.reward.scale_advantage,
                "With --baseline instance: divide each advantage by the spread of its instance's samples");
  cmd->add_option("--objective", args->objective, "sum (total length) or max (makespan)")->capture_default_str();
  cmd->add_option("--min-per-robot", d.problem.min_per_robot, "Fewer waypoints on a robot is degenerate")
      ->capture_default_str();
  cmd->add_flag("--open", d.problem.open, "Tours end at their last waypoint instead of returning");
  cmd->add_option("--depot", args->depot, "none (free depots, the paper's) or first (waypoint 0 is the shared depot)")
      ->capture_default_str();
  cmd->add_option("--starts", args->starts, "none, or random: K docks uniform per instance, tours leave from and return to them")
      ->capture_default_str();
  cmd->add_option("--distribution", args->distribution,
                  "Instances for training and validation: uniform, clustered (2-8 Gaussian blobs), mixed (half each), "
                  "apart (clustered, waypoint 0 uniform: a depot apart from the blobs) or varied (a third each of "
                  "uniform, clustered and apart)")
      ->capture_default_str();
  cmd->add_option("--planner", d.planner, "TSP planner of the environment")->capture_default_str();
  cmd->add_option("--kappa", d.kappa, "κ of the κ-NN graph behind Rc")->capture_default_str();
  cmd->add_option("--seed", d.seed, "Seeds weights, instances and samples")->capture_default_str();
  cmd->add_option("--validate-every", d.validate_every, "Steps between validations")->capture_default_str();
  cmd->add_option("--validation-size", d.validation_size, "Instances per validation cell (distribution × K × N)")
      ->capture_default_str();
  cmd->add_option("--checkpoint-every", d.checkpoint_every, "Steps between checkpoints")->capture_default_str();
  cmd->add_option("--threads", d.threads,
                  "Threads (per rank under MPI), 0 = all cores, or this node's share of them per rank (results do not "
                  "depend on it)")
      ->capture_default_str();
  cmd->add_option("--gradient-chunk", d.gradient_chunk,
                  "Instances per gradient chunk: the unit of work of the agent and of MPI ranks (at most one rank per "
                  "chunk); the same weights on any number of ranks")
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
  cmd->add_option("--out", args->out, "Run folder: config.json, config.toml, metrics.csv, validation.csv, curve.svg, checkpoints/");
  cmd->add_flag("--resume", args->resume, "Continue the run in --out from its newest checkpoint");
  cmd->add_flag("--quiet", args->quiet, "No progress output");

  cmd->callback([args, cmd, &job] {
    apply_config_file(*cmd, args->config);
    if (args->out.empty()) throw Error("train: --out DIR is required (the run folder)");
    TrainDef def;
    if (args->resume) {
      // A resumed run keeps its recorded settings; only the length and the threads are new.
      const auto config = std::filesystem::path(args->out) / "config.json";
      def = read_train_def(config);
      check_resume_flags(*cmd, *args, def, config.string());
      def.steps = args->def.steps;
      def.threads = args->def.threads;
    } else {
      def = def_from_flags(*args);
    }
    if (def.threads == 0) def.threads = distributed::threads_per_rank();
    // Rank 0 speaks for the job.
    const bool quiet = args->quiet || job.rank() != 0;
    // A map's grid distances take seconds to minutes before the first step: say how far they are.
    std::optional<Progress> distances;
    int sites = 0;
    Trainer trainer(
        def,
        [&](int done, int total) {
          if (!distances) distances.emplace("map distances", sites = total, stderr, quiet);
          distances->update(done, "");
        },
        &job);
    if (distances) distances->finish(fmt::format("for {} sites", sites));
    if (const auto& warm = trainer.warm_start_counts(); warm && !quiet)
      std::cerr << fmt::format("init from {}: {} parameters copied, {} grown, {} fresh\n", def.init_from, warm->copied,
                               warm->grown, warm->fresh);
    if (const SitePool* sites = trainer.sites(); sites && !quiet)
      std::cerr << fmt::format("map {}: {} sites, {} distances\n", sites->name, sites->size(), def.distance);
    Progress progress("train " + def.agent, def.steps, stderr, quiet);
    trainer.run(args->out, args->resume, &progress);
    const auto& last = trainer.metrics().back();
    progress.finish(fmt::format("validation {:.4f} vs kmeans {:.4f} (unit square)",
                                last.validation_cost.value_or(0.0), trainer.kmeans().mean_cost));
    auto random = make_allocator("random");
    const double random_cost = trainer.evaluate_allocator(*random).mean_cost;  // collective
    if (job.rank() != 0) return;
    if (job.size() > 1) write_exchange_record(args->out, job, trainer);
    std::cout << fmt::format("{}: step {}, validation cost {:.4f}, kmeans {:.4f}, random {:.4f}, checkpoint {}\n",
                             args->out, trainer.step(), last.validation_cost.value_or(0.0), trainer.kmeans().mean_cost,
                             random_cost, latest_agent_checkpoint(args->out).string());
  });
}

}  // namespace mrta::cli
