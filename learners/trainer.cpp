#include "learners/trainer.hpp"

#include <fmt/format.h>

#include <charconv>
#include <chrono>
#include <cmath>
#include <numbers>
#include <fstream>
#include <limits>
#include <nlohmann/json.hpp>

#include "agents/parameter_budget.hpp"
#include "agents/registry.hpp"
#include "distributed/same_job.hpp"
#include "env/atomic_file.hpp"
#include "env/error.hpp"
#include "env/json_file.hpp"
#include "env/mincut.hpp"
#include "env/rng.hpp"
#include "env/rollout/map_sites.hpp"
#include "learners/agent_allocator.hpp"
#include "learners/frozen_run.hpp"
#include "learners/reward.hpp"
#include "learners/run_lock.hpp"
#include "solvers/allocator.hpp"

namespace mrta {

namespace {

namespace fs = std::filesystem;
using nlohmann::json;

constexpr const char* state_format = "mrta-train-state";
constexpr int state_version = 1;
constexpr int kept_checkpoints = 3;

void check(const TrainDef& def) {
  auto require = [](bool ok, const std::string& what) {
    if (!ok) throw Error("train: " + what);
  };
  require(def.steps >= 1, "--steps must be at least 1 (got " + std::to_string(def.steps) + ")");
  require(def.batch >= 2 || (def.batch >= 1 && def.samples_per_instance >= 2),
          "--batch must be at least 2, since R0 is normalised over the batch (got " + std::to_string(def.batch) + ")");
  require(def.samples_per_instance >= 1, "--samples-per-instance must be at least 1");
  // Sizes are bounded before anything is allocated (docs/input-limits.md).
  require(def.waypoints >= 1 && std::max(def.waypoints, def.waypoints_max) <= max_train_waypoints,
          fmt::format("--waypoints must be in 1..{} (got {})", max_train_waypoints, std::max(def.waypoints, def.waypoints_max)));
  require(def.batch <= max_train_batch, fmt::format("--batch must be at most {} (got {})", max_train_batch, def.batch));
  require(def.samples_per_instance <= max_train_samples,
          fmt::format("--samples-per-instance must be at most {} (got {})", max_train_samples, def.samples_per_instance));
  require(def.validation_size <= max_train_batch,
          fmt::format("validation_size must be at most {} (got {})", max_train_batch, def.validation_size));
  require(def.reward.baseline == Baseline::batch || def.samples_per_instance >= 2,
          "--baseline instance compares samples of one instance: give --samples-per-instance 2 or more");
  require(def.validate_every >= 1, "validate_every must be at least 1");
  require(def.gradient_chunk >= 0 && def.gradient_chunk <= max_train_batch,
          fmt::format("--gradient-chunk must be in 0..{} instances (got {})", max_train_batch, def.gradient_chunk));
  require(def.checkpoint_every >= 1, "checkpoint_every must be at least 1");
  require(def.validation_size >= 1, "validation_size must be at least 1");
  require(def.adam.lr > 0 && std::isfinite(def.adam.lr), "--lr must be a positive number");
  require(def.lr_schedule == "constant" || def.lr_schedule == "cosine",
          "--lr-schedule must be constant or cosine (got '" + def.lr_schedule + "')");
  require(def.entropy >= 0 && std::isfinite(def.entropy), "--entropy must be a number >= 0");
  require(def.reward.lambda >= 0 && def.reward.lambda <= 1, "--lambda must be in [0, 1]");
  require(def.problem.depot == DepotKind::none, "the depot kind is set by --depot and --starts");
  require(def.robots_max == 0 || def.robots_max >= def.problem.robots, "--robots MIN:MAX needs MIN <= MAX");
  require(def.waypoints_max == 0 || def.waypoints_max >= def.waypoints, "--waypoints MIN:MAX needs MIN <= MAX");
  require(!def.from_starts || !def.scenario.empty(), "--from-starts needs --scenario FILE (its robots' docks)");
  require(def.scenario.empty() || (def.depot == TrainDepot::none && def.starts == TrainStarts::none),
          "on a map the robots leave from its docks (--from-starts); --depot and --starts are for generated instances");
  require(def.scenario.empty() || def.distribution == Distribution::uniform,
          "on a map the waypoints are its sites; --distribution is for generated instances");
  require(def.depot == TrainDepot::none || def.starts == TrainStarts::none, "--depot first and --starts random exclude each other");
  require(def.distance == "euclidean" || def.distance == "grid",
          "--distance must be euclidean or grid (got '" + def.distance + "')");
  require(def.distance == "euclidean" || !def.scenario.empty(), "--distance grid needs --scenario FILE (a map)");
  require(def.grid_resolution > 0 && std::isfinite(def.grid_resolution), "--grid-resolution must be positive");
}

int robots_max(const TrainDef& def) { return std::max(def.problem.robots, def.robots_max); }
int waypoints_max(const TrainDef& def) { return std::max(def.waypoints, def.waypoints_max); }

// The problem every instance poses, but for K: the depot kind from --depot, --starts or --from-starts.
ProblemDef training_problem(const TrainDef& def) {
  ProblemDef problem = def.problem;
  if (def.depot == TrainDepot::first) {
    problem.depot = DepotKind::shared;
    problem.depot_index = 0;
  }
  if (def.starts == TrainStarts::random || def.from_starts) problem.depot = DepotKind::starts;
  return problem;
}

// The agent; K is fixed for an agent built for one K, so a K range needs one that takes any.
std::unique_ptr<Agent> build_agent(const TrainDef& def) {
  const AgentSpec& spec = agent_spec(def.agent);
  if (!spec.any_robots && robots_max(def) != def.problem.robots)
    throw Error("train: agent '" + def.agent + "' is built for one number of robots; --robots " +
                std::to_string(def.problem.robots) + ":" + std::to_string(robots_max(def)) +
                " needs an agent that takes any K (see `mrta agents`)");
  const ParameterBudget budget(max_train_parameters, fmt::format("train: the agent options build an agent of more than {} "
                                                                 "parameters",
                                                                 max_train_parameters));
  return make_agent(def.agent, {2, def.problem.robots}, def.agent_options, derive_seed(def.seed, 0));
}

// --init-from's model (null without one).
std::unique_ptr<Agent> warm_source_of(const TrainDef& def) {
  return def.init_from.empty() ? nullptr : resolve_agent(def.init_from, default_models_dir());
}

// The run's agent options as its config records them. With --init-from, the
// options the user left out follow the source model's, and are written like
// given ones, so resume rebuilds the same agent; every option with a legacy
// value is spelled out, so a resume never takes the run for an older one.
TrainDef with_settled_options(TrainDef def, const Agent* source) {
  if (source) def.agent_options = warm_start_options(def.agent, def.agent_options, *source);
  def.agent_options = with_pinned_values(agent_spec(def.agent).options, std::move(def.agent_options));
  return def;
}

TrainedFor record_of(const TrainDef& def) {
  TrainedFor r;
  const ProblemDef problem = training_problem(def);
  r.objective = problem.objective;
  r.depot = problem.depot;
  r.open = problem.open;
  r.min_per_robot = problem.min_per_robot;
  r.robots_min = def.problem.robots;
  r.robots_max = robots_max(def);
  r.waypoints_min = def.waypoints;
  r.waypoints_max = waypoints_max(def);
  r.distribution = def.scenario.empty() ? std::string(to_string(def.distribution))
                                        : "map:" + std::filesystem::path(def.scenario).filename().string();
  return r;
}

// Up to `most` values from lo to hi, both ends included, evenly spread.
std::vector<int> spread(int lo, int hi, int most) {
  std::vector<int> values;
  if (hi - lo + 1 <= most) {
    for (int v = lo; v <= hi; ++v) values.push_back(v);
    return values;
  }
  for (int i = 0; i < most; ++i) {
    const int v = lo + static_cast<int>(std::lround(static_cast<double>(i) * (hi - lo) / (most - 1)));
    if (values.empty() || values.back() != v) values.push_back(v);
  }
  return values;
}

// The map's sites and their distances, once for both environments; none without a scenario.
std::shared_ptr<const SitePool> site_pool_of(const TrainDef& def, WorkerPool& workers,
                                             const rollout::DistanceProgress& progress) {
  if (def.scenario.empty()) return nullptr;
  rollout::MapSitesDef sites;
  sites.spacing = def.site_spacing;
  sites.grid.resolution = def.grid_resolution;
  sites.grid_distances = def.distance == "grid";
  sites.with_starts = def.from_starts;
  sites.progress = progress;
  auto pool = std::make_shared<const SitePool>(
      rollout::map_site_pool(rollout::load_scenario(def.scenario), sites, def.scenario, &workers));
  if (def.from_starts && pool->starts.rows() != def.problem.robots)
    throw Error(fmt::format("{}: --from-starts needs one robot per dock: the map has {} docks, --robots is {}",
                            def.scenario, pool->starts.rows(), def.problem.robots));
  return pool;
}

EnvDef env_def(const TrainDef& def, int batch, std::shared_ptr<const SitePool> sites, WaypointLayout features,
              Distribution distribution) {
  EnvDef env;
  env.sites = std::move(sites);
  env.batch = batch;
  env.waypoints = def.waypoints;
  env.problem = training_problem(def);
  env.random_starts = def.starts == TrainStarts::random;
  env.distribution = distribution;
  env.features = features;
  env.planner = def.planner;
  env.kappa = def.kappa;
  env.threads = def.threads;
  return env;
}

// A degenerate plan counts at the penalty, as in training: with free depots a
// robot left idle makes min-sum cheaper, so raw costs would reward degeneracy.
// outcomes: (cost, degenerate 0/1) per instance, every rank's, in instance order.
Evaluation evaluate(const std::vector<double>& outcomes, double penalty) {
  Evaluation e;
  const std::size_t instances = outcomes.size() / 2;
  for (std::size_t m = 0; m < instances; ++m) {
    const bool degenerate = outcomes[2 * m + 1] != 0.0;
    e.mean_cost += degenerate ? penalty : outcomes[2 * m];
    e.degenerate_rate += degenerate ? 1.0 : 0.0;
  }
  e.mean_cost /= static_cast<double>(instances);
  e.degenerate_rate /= static_cast<double>(instances);
  return e;
}

// What the ranks of a job must agree on: the build and every setting but the threads.
std::string job_description(const TrainDef& def) {
  TrainDef shared = def;
  shared.threads = 0;
  return "build " + distributed::build_fingerprint() + "\n" + train_def_json(shared);
}

constexpr const char* validation_header = "step,distribution,robots,waypoints,cost,degenerate_rate,kmeans_cost";

// One row of validation.csv; numbers in their shortest exact form, as metrics.csv.
std::string validation_line(int step, const CellEvaluation& r) {
  return fmt::format("{},{},{},{},{},{},{}", step, r.cell.distribution, r.cell.robots, r.cell.waypoints,
                     r.agent.mean_cost, r.agent.degenerate_rate, r.kmeans.mean_cost);
}

// validation.csv's rows up to `step` (a resumed run retraces the later ones); none without the file.
std::vector<std::string> validation_lines_until(const fs::path& path, int step) {
  std::vector<std::string> lines;
  std::ifstream in(path);
  if (!in) return lines;
  std::string line;
  if (!std::getline(in, line) || line != validation_header)
    throw Error(path.string() + " line 1: not an mrta validation.csv header");
  for (int number = 2; std::getline(in, line); ++number) {
    int row_step = 0;
    const auto [end, error] = std::from_chars(line.data(), line.data() + line.size(), row_step);
    if (error != std::errc() || end == line.data() + line.size() || *end != ',')
      throw Error(path.string() + " line " + std::to_string(number) + ": expected a step number first");
    if (row_step <= step) lines.push_back(line);
  }
  return lines;
}

// checkpoints/latest.json: {"step": N, "agent": "step-N.agent", "state": "step-N.state"}, each
// file a plain name inside checkpoints/. Anything else is an mrta::Error naming the file.
struct LatestPointer {
  int step = 0;
  fs::path agent, state;
};

LatestPointer read_latest(const fs::path& dir) {
  const fs::path latest = dir / "checkpoints" / "latest.json";
  if (!fs::exists(latest)) throw Error(dir.string() + ": no checkpoint (missing checkpoints/latest.json)");
  const json j = parse_json_file(latest);
  auto fail = [&](const std::string& why) { throw Error(latest.string() + ": " + why); };
  if (!j.is_object()) fail("expected an object {\"step\", \"agent\", \"state\"}");
  auto file = [&](const char* key) {
    if (!j.contains(key) || !j[key].is_string()) fail(std::string("no \"") + key + "\" entry");
    const fs::path name = j[key].get<std::string>();
    if (name.empty() || name != name.filename() || name == "." || name == "..")
      fail(std::string("\"") + key + "\" is " + json_excerpt(j[key]) + ", not a file name in checkpoints/");
    return dir / "checkpoints" / name;
  };
  LatestPointer pointer;
  pointer.agent = file("agent");
  pointer.state = file("state");
  if (!j.contains("step") || !j["step"].is_number_integer() || j["step"].get<long long>() < 0 ||
      j["step"].get<long long>() > std::numeric_limits<int>::max())
    fail("\"step\" is " + (j.contains("step") ? json_excerpt(j["step"]) : std::string("missing")) +
         ", expected a step number");
  pointer.step = j["step"].get<int>();
  return pointer;
}

}  // namespace

// ---------------------------------------------------------------- configuration files

std::string train_def_json(const TrainDef& def) {
  json j = {{"agent", def.agent},
            {"agent_options", def.agent_options},
            {"waypoints", def.waypoints},
            {"robots", def.problem.robots},
            {"objective", std::string(to_string(def.problem.objective))},
            {"min_per_robot", def.problem.min_per_robot},
            {"steps", def.steps},
            {"batch", def.batch},
            {"planner", def.planner},
            {"kappa", def.kappa},
            {"lr", def.adam.lr},
            {"beta1", def.adam.beta1},
            {"beta2", def.adam.beta2},
            {"clip_norm", def.adam.clip_norm},
            {"lambda", def.reward.lambda},
            {"penalty", def.reward.penalty},
            {"mincut_as_loss", def.reward.mincut_as_loss},
            {"seed", def.seed},
            {"validate_every", def.validate_every},
            {"validation_size", def.validation_size},
            {"validation_seed", def.validation_seed},
            {"checkpoint_every", def.checkpoint_every},
            {"threads", def.threads},
            {"scenario", def.scenario},
            {"distance", def.distance},
            {"site_spacing", def.site_spacing},
            {"grid_resolution", def.grid_resolution},
            {"from_starts", def.from_starts},
            {"waypoints_max", def.waypoints_max},
            {"robots_max", def.robots_max},
            {"open", def.problem.open},
            {"depot", def.depot == TrainDepot::first ? "first" : "none"},
            {"starts", def.starts == TrainStarts::random ? "random" : "none"},
            {"distribution", std::string(to_string(def.distribution))},
            {"baseline", std::string(to_string(def.reward.baseline))},
            {"samples_per_instance", def.samples_per_instance},
            {"scale_advantage", def.reward.scale_advantage},
            {"entropy", def.entropy},
            {"lr_schedule", def.lr_schedule},
            {"gradient_chunk", def.gradient_chunk},
            {"init_from", def.init_from}};
  return j.dump(2) + "\n";
}

std::string train_def_toml(const TrainDef& def) {
  auto quoted = [](const std::string& text) { return json(text).dump(); };  // a JSON string is a TOML basic string
  auto range = [](int lo, int hi) { return hi > lo ? fmt::format("\"{}:{}\"", lo, hi) : fmt::format("\"{}\"", lo); };
  std::string out = "# mrta train --config: the flags of this run (flags on the command line override them)\n";
  auto line = [&](const std::string& key, const std::string& value) { out += key + " = " + value + "\n"; };
  auto flag = [&](const std::string& key, bool on) {
    if (on) line(key, "true");  // a flag left off stays off
  };
  line("agent", quoted(def.agent));
  if (!def.init_from.empty()) line("init-from", quoted(def.init_from));
  if (!def.agent_options.empty()) {
    std::string list;
    for (const auto& [key, value] : def.agent_options) list += (list.empty() ? "" : ", ") + quoted(key + "=" + value);
    line("agent-option", "[" + list + "]");
  }
  line("waypoints", range(def.waypoints, def.waypoints_max));
  line("robots", range(def.problem.robots, def.robots_max));
  line("steps", std::to_string(def.steps));
  line("batch", std::to_string(def.batch));
  line("lr", fmt::format("{}", def.adam.lr));
  line("lr-schedule", quoted(def.lr_schedule));
  line("clip", fmt::format("{}", def.adam.clip_norm));
  line("lambda", fmt::format("{}", def.reward.lambda));
  line("penalty", fmt::format("{}", def.reward.penalty));
  flag("mincut-loss", def.reward.mincut_as_loss);
  line("entropy", fmt::format("{}", def.entropy));
  line("baseline", quoted(std::string(to_string(def.reward.baseline))));
  line("samples-per-instance", std::to_string(def.samples_per_instance));
  flag("scale-advantage", def.reward.scale_advantage);
  line("objective", quoted(std::string(to_string(def.problem.objective))));
  line("min-per-robot", std::to_string(def.problem.min_per_robot));
  flag("open", def.problem.open);
  line("depot", quoted(def.depot == TrainDepot::first ? "first" : "none"));
  line("starts", quoted(def.starts == TrainStarts::random ? "random" : "none"));
  line("distribution", quoted(std::string(to_string(def.distribution))));
  line("planner", quoted(def.planner));
  line("kappa", std::to_string(def.kappa));
  line("seed", std::to_string(def.seed));
  line("validate-every", std::to_string(def.validate_every));
  line("validation-size", std::to_string(def.validation_size));
  line("checkpoint-every", std::to_string(def.checkpoint_every));
  line("threads", std::to_string(def.threads));
  line("gradient-chunk", std::to_string(def.gradient_chunk));
  line("distance", quoted(def.distance));
  if (!def.scenario.empty()) {  // the map's flags need --scenario
    line("scenario", quoted(def.scenario));
    line("site-spacing", fmt::format("{}", def.site_spacing));
    line("grid-resolution", fmt::format("{}", def.grid_resolution));
    flag("from-starts", def.from_starts);
  }
  return out;
}

TrainDef read_train_def(const fs::path& path) {
  const json j = parse_json_file(path);
  TrainDef def;
  try {
    def.agent = j.at("agent").get<std::string>();
    // A run recorded before an option existed keeps what that option's legacy value means.
    def.agent_options = with_legacy_values(agent_spec(def.agent).options, j.at("agent_options").get<AgentOptions>());
    def.waypoints = j.at("waypoints").get<int>();
    def.problem.robots = j.at("robots").get<int>();
    def.problem.objective = parse_objective(j.at("objective").get<std::string>());
    def.problem.min_per_robot = j.at("min_per_robot").get<int>();
    def.steps = j.at("steps").get<int>();
    def.batch = j.at("batch").get<int>();
    def.planner = j.at("planner").get<std::string>();
    def.kappa = j.at("kappa").get<int>();
    def.adam.lr = j.at("lr").get<double>();
    def.adam.beta1 = j.at("beta1").get<double>();
    def.adam.beta2 = j.at("beta2").get<double>();
    def.adam.clip_norm = j.at("clip_norm").get<double>();
    def.reward.lambda = j.at("lambda").get<double>();
    def.reward.penalty = j.at("penalty").get<double>();
    def.reward.mincut_as_loss = j.at("mincut_as_loss").get<bool>();
    def.seed = j.at("seed").get<std::uint64_t>();
    def.validate_every = j.at("validate_every").get<int>();
    def.validation_size = j.at("validation_size").get<int>();
    def.validation_seed = j.at("validation_seed").get<std::uint64_t>();
    def.checkpoint_every = j.at("checkpoint_every").get<int>();
    def.threads = j.at("threads").get<int>();
    // Runs from before map training have none of these: they trained on uniform instances.
    def.scenario = j.value("scenario", def.scenario);
    def.distance = j.value("distance", def.distance);
    def.site_spacing = j.value("site_spacing", def.site_spacing);
    def.grid_resolution = j.value("grid_resolution", def.grid_resolution);
    def.from_starts = j.value("from_starts", def.from_starts);
    // Runs from before depots, ranges and baselines trained the paper's way.
    def.waypoints_max = j.value("waypoints_max", def.waypoints_max);
    def.robots_max = j.value("robots_max", def.robots_max);
    def.problem.open = j.value("open", def.problem.open);
    def.depot = parse_train_depot(j.value("depot", std::string("none")));
    def.starts = parse_train_starts(j.value("starts", std::string("none")));
    def.distribution = parse_distribution(j.value("distribution", std::string("uniform")));
    def.reward.baseline = parse_baseline(j.value("baseline", std::string("batch")));
    def.samples_per_instance = j.value("samples_per_instance", def.samples_per_instance);
    def.reward.scale_advantage = j.value("scale_advantage", def.reward.scale_advantage);
    def.entropy = j.value("entropy", def.entropy);
    def.lr_schedule = j.value("lr_schedule", def.lr_schedule);
    // Runs from before gradient chunks took the whole batch at once.
    def.gradient_chunk = j.value("gradient_chunk", 0);
    def.init_from = j.value("init_from", def.init_from);
  } catch (const json::exception& e) {
    throw Error(path.string() + ": not an mrta training config: " + e.what());
  } catch (const Error& e) {
    throw Error(path.string() + ": " + e.what());
  }
  return def;
}

fs::path latest_agent_checkpoint(const fs::path& dir) { return read_latest(dir).agent; }

// ---------------------------------------------------------------- training

Trainer::Trainer(TrainDef def, const rollout::DistanceProgress& map_progress, distributed::Communicator* job)
    : warm_source_((check(def), warm_source_of(def))),
      def_(with_settled_options(std::move(def), warm_source_.get())),
      job_(job ? *job : own_job_),
      agent_workers_(def_.threads),
      agent_(build_agent(def_)),
      trained_for_(record_of(def_)),
      sites_(site_pool_of(def_, agent_workers_, map_progress)),
      env_(env_def(def_, def_.batch, sites_, agent_->waypoint_layout(), def_.distribution)),
      pass_(*agent_, def_.gradient_chunk > 0 ? def_.gradient_chunk : def_.batch, job_, &agent_workers_) {
  // The job's first exchange: a rank that failed above is heard here, and ranks set up differently are an error.
  if (job_.size() > 1) {
    distributed::check_same_job(job_, "build and training config", job_description(def_));
    const int chunks = pass_.chunks(def_.batch);
    if (job_.size() > chunks)
      throw Error(fmt::format("train: {} ranks for {} gradient chunks (--batch {} in chunks of {}): give at most {} "
                              "ranks, or a smaller --gradient-chunk",
                              job_.size(), chunks, def_.batch, pass_.chunk(), chunks));
  }
  // A warm start replaces the seeded init before anything reads the weights
  // (again on resume: a run killed before its first checkpoint restarts from it).
  if (warm_source_) {
    warm_start_ = warm_start(*agent_, *warm_source_, def_.init_from);
    warm_source_.reset();
  }
  agent_->set_workers(&agent_workers_);
  agent_->set_trained_for(trained_for_);
  // The validation cells, one environment per distribution they draw from.
  std::vector<std::string> distributions;
  if (sites_) distributions = {"map"};
  else if (def_.distribution == Distribution::mixed) distributions = {"uniform", "clustered"};
  else if (def_.distribution == Distribution::varied) distributions = {"uniform", "clustered", "apart"};
  else distributions = {std::string(to_string(def_.distribution))};
  for (const auto& name : distributions) {
    const Distribution drawn = name == "map" ? Distribution::uniform : parse_distribution(name);
    validation_envs_.push_back(std::make_unique<TaskAllocationEnv>(
        env_def(def_, def_.validation_size, sites_, agent_->waypoint_layout(), drawn)));
    for (int k : spread(def_.problem.robots, robots_max(def_), 5))
      for (int n : spread(def_.waypoints, waypoints_max(def_), 3)) {
        cells_.push_back({name == "map" ? sites_->name : name, k, n});
        cell_env_.push_back(static_cast<int>(validation_envs_.size()) - 1);
      }
  }
  adam_ = std::make_unique<Adam>(agent_->parameters(), def_.adam);
  // kmeans on the validation set, once: the bar the learned policy is measured against.
  auto kmeans = make_allocator("kmeans");
  kmeans_ = evaluate_cells(
      [&](TaskAllocationEnv& env, const Observation& obs, Labels& labels, distributed::Share mine) {
        for (int m = mine.begin; m < mine.end(); ++m) {
          const auto row = kmeans->allocate(obs.waypoints.instance(m), env.problem(), def_.validation_seed);
          for (int n = 0; n < obs.waypoints.n; ++n) labels(m, n) = row[n];
        }
      },
      &kmeans_cells_);
}

ResetOptions Trainer::step_shape(std::uint64_t t) const {
  ResetOptions shape;
  const int k_max = robots_max(def_), n_max = waypoints_max(def_);
  if (k_max == def_.problem.robots && n_max == def_.waypoints) return shape;
  Pcg64 rng(derive_seed(derive_seed(def_.seed, 2 * t), 1));
  shape.robots = def_.problem.robots + static_cast<int>(rng.below(static_cast<std::uint64_t>(k_max - def_.problem.robots + 1)));
  shape.waypoints = def_.waypoints + static_cast<int>(rng.below(static_cast<std::uint64_t>(n_max - def_.waypoints + 1)));
  return shape;
}

Evaluation Trainer::evaluate_cells(const Allocate& allocate, std::vector<Evaluation>* per_cell) {
  Evaluation mean;
  if (per_cell) per_cell->clear();
  Labels labels;
  for (std::size_t c = 0; c < cells_.size(); ++c) {
    TaskAllocationEnv& env = *validation_envs_[static_cast<std::size_t>(cell_env_[c])];
    const Observation& obs = env.reset(def_.validation_seed, {cells_[c].robots, cells_[c].waypoints});
    // Each rank allocates and plans the instances of its chunks; the costs are gathered in instance order.
    const distributed::Share mine = pass_.owned_instances(obs.waypoints.m);
    labels.setZero(obs.waypoints.m, obs.waypoints.n);
    allocate(env, obs, labels, mine);
    const StepResult& result = env.step(labels, nullptr, {mine.begin, mine.count});
    std::vector<double> outcomes;
    for (int m = mine.begin; m < mine.end(); ++m) {
      outcomes.push_back(result.plans[m].cost);
      outcomes.push_back(result.plans[m].degenerate ? 1.0 : 0.0);
    }
    const Evaluation e = evaluate(job_.allgather(outcomes), def_.reward.penalty);
    if (per_cell) per_cell->push_back(e);
    mean.mean_cost += e.mean_cost / static_cast<double>(cells_.size());
    mean.degenerate_rate += e.degenerate_rate / static_cast<double>(cells_.size());
  }
  return mean;
}

Evaluation Trainer::evaluate_allocator(Allocator& allocator) {
  return evaluate_cells(
      [&](TaskAllocationEnv& env, const Observation& obs, Labels& labels, distributed::Share mine) {
        for (int m = mine.begin; m < mine.end(); ++m) {
          allocator.set_docks(obs.docks[m]);
          const auto row = allocator.allocate(obs.waypoints.instance(m), env.problem(), def_.validation_seed);
          for (int n = 0; n < obs.waypoints.n; ++n) labels(m, n) = row[n];
        }
      },
      nullptr);
}

MetricsRow Trainer::train_step() {
  const auto start = std::chrono::steady_clock::now();
  const distributed::ExchangeStats exchanged_before = job_.stats();
  const std::uint64_t t = static_cast<std::uint64_t>(step_) + 1;
  const Observation& obs = env_.reset(derive_seed(def_.seed, 2 * t), step_shape(t));
  const int samples = def_.samples_per_instance, k = env_.robots(), n = env_.waypoints();
  const int batch = def_.batch, rows = batch * samples;
  // This rank forwards, samples and plans the instances of its gradient chunks.
  const distributed::Share mine = pass_.owned_instances(batch);
  policy_.set_logits(pass_.forward(obs.features, obs.robots));
  policy_.sample(derive_seed(def_.seed, 2 * t + 1), labels_, samples);  // row r from its own stream: any rank, same draw
  const StepResult& result = env_.step(labels_, &policy_.probabilities(), {mine.begin, mine.count});
  const std::vector<double> log_p = policy_.log_prob(labels_);

  // λ·Rc(P_m) as a loss, differentiated through the probabilities of the allocatable rows of this rank's instances.
  std::vector<double> rc_loss(static_cast<std::size_t>(mine.count), 0.0);
  if (def_.reward.mincut_as_loss) {
    const auto& allocatable = env_.allocatable_rows();
    if (dprobabilities_.m != batch || dprobabilities_.n != n || dprobabilities_.c != k)
      dprobabilities_ = Batch(batch, n, k);
    dprobabilities_.data.setZero();
    Eigen::MatrixXd s(static_cast<Eigen::Index>(allocatable.size()), k);
    for (int m = mine.begin; m < mine.end(); ++m) {
      for (std::size_t a = 0; a < allocatable.size(); ++a) s.row(a) = policy_.probabilities().instance(m).row(allocatable[a]);
      rc_loss[m - mine.begin] = mincut_loss(env_.graph(m), s, &rc_gradient_).total();
      for (std::size_t a = 0; a < allocatable.size(); ++a)
        dprobabilities_.instance(m).row(allocatable[a]) = (def_.reward.lambda / batch) * rc_gradient_.row(a);
    }
  }

  // Every rank's rows (R0, degenerate, Rc, log p) and instances (entropy, Rc loss), in instance order.
  std::vector<double> my_rows, my_instances;
  for (int r = mine.begin * samples; r < mine.end() * samples; ++r)
    my_rows.insert(my_rows.end(), {result.plans[r].cost, result.degenerate(r) ? 1.0 : 0.0, result.rc(r), log_p[r]});
  for (int m = mine.begin; m < mine.end(); ++m)
    my_instances.insert(my_instances.end(), {policy_.entropy_sum(m), rc_loss[m - mine.begin]});
  const std::vector<double> all_rows = job_.allgather(my_rows), all_instances = job_.allgather(my_instances);
  std::vector<RowOutcome> outcomes(static_cast<std::size_t>(rows));
  for (int r = 0; r < rows; ++r) outcomes[r] = {all_rows[4 * r], all_rows[4 * r + 1] != 0.0, all_rows[4 * r + 2]};
  const Rewards rewards = combine_rewards(outcomes, def_.reward, samples);

  // loss = -mean_r(R_r · log p_r) over the M·S rows: d loss / d log p_r = -R_r / (M·S).
  std::vector<double> weight(static_cast<std::size_t>(rows));
  double loss = 0.0;
  for (int r = 0; r < rows; ++r) {
    weight[r] = -rewards.total[r] / rows;
    loss += weight[r] * all_rows[4 * r + 3];
  }
  policy_.log_prob_gradient(labels_, weight, dlogits_);
  double entropy = 0.0, rc_loss_sum = 0.0;
  for (int m = 0; m < batch; ++m) {
    entropy += all_instances[2 * m];
    rc_loss_sum += all_instances[2 * m + 1];
  }
  entropy /= static_cast<double>(batch) * n;
  if (def_.entropy > 0) {
    loss -= def_.entropy * entropy;
    policy_.add_entropy_gradient(-def_.entropy, dlogits_);
  }
  if (def_.reward.mincut_as_loss) {
    loss += def_.reward.lambda * rc_loss_sum / batch;
    policy_.add_probability_gradient(dprobabilities_, dlogits_);
  }

  pass_.backward(dlogits_);  // the whole batch's gradient, summed in chunk order on every rank
  if (def_.lr_schedule == "cosine")
    adam_->set_learning_rate(def_.adam.lr * 0.5 * (1.0 + std::cos(std::numbers::pi * static_cast<double>(t - 1) / def_.steps)));
  MetricsRow row;
  row.lr = adam_->learning_rate();
  row.grad_norm = adam_->step();
  step_ = static_cast<int>(t);

  row.step = step_;
  row.robots = k;
  row.waypoints = n;
  double cost = 0.0, degenerate = 0.0, rc_sum = 0.0;
  for (int r = 0; r < rows; ++r) {
    cost += rewards.r0[r];
    degenerate += outcomes[r].degenerate ? 1.0 : 0.0;
    rc_sum += outcomes[r].rc;
  }
  row.mean_cost = cost / rows;
  row.degenerate_rate = degenerate / rows;
  row.mean_rc = rc_sum / rows;
  row.loss = loss;
  row.entropy = entropy;
  row.kmeans_cost = kmeans_.mean_cost;
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  row.steps_per_second = 1.0 / seconds;
  const distributed::ExchangeStats& exchanged = job_.stats();
  ++traffic_.steps;
  traffic_.seconds += seconds;
  traffic_.exchange.exchanges += exchanged.exchanges - exchanged_before.exchanges;
  traffic_.exchange.bytes_sent += exchanged.bytes_sent - exchanged_before.bytes_sent;
  traffic_.exchange.bytes_received += exchanged.bytes_received - exchanged_before.bytes_received;
  traffic_.exchange.seconds += exchanged.seconds - exchanged_before.seconds;
  return row;
}

Evaluation Trainer::validate() {
  std::vector<Evaluation> per_cell;
  const Evaluation mean = evaluate_cells(
      [&](TaskAllocationEnv&, const Observation& obs, Labels& labels, distributed::Share) {
        policy_.set_logits(pass_.forward(obs.features, obs.robots, false));
        policy_.greedy(labels);  // the other ranks' rows are argmaxes of zero logits, and not planned here
      },
      &per_cell);
  last_validation_.clear();
  for (std::size_t c = 0; c < cells_.size(); ++c) last_validation_.push_back({cells_[c], per_cell[c], kmeans_cells_[c]});
  return mean;
}

std::string curve_title(const TrainDef& def) {
  auto range = [](int lo, int hi) { return hi > lo ? fmt::format("{}..{}", lo, hi) : std::to_string(lo); };
  return fmt::format("{} N={} K={} ({}{})", def.agent, range(def.waypoints, waypoints_max(def)),
                     range(def.problem.robots, robots_max(def)), to_string(def.problem.objective),
                     def.depot == TrainDepot::first ? ", shared depot" : "");
}

void Trainer::write_validation_csv(const fs::path& dir) const {
  std::string csv = std::string(validation_header) + "\n";
  for (const auto& line : validation_log_) csv += line + "\n";
  write_file_atomically(dir / "validation.csv", csv);
}

void Trainer::run(const fs::path& dir, bool resume, Progress* progress) {
  if (resume && !fs::exists(dir / "config.json"))
    throw Error(dir.string() + ": no training run to resume (missing config.json)");
  const auto checkpointed = [&] { return fs::exists(dir / "checkpoints" / "latest.json"); };
  auto refuse_a_run = [&] { throw Error(dir.string() + ": already holds a training run (use --resume, or another --out)"); };
  if (!resume && checkpointed()) refuse_a_run();  // before the lock file is written into it
  // Rank 0 is the folder's one writer; the other ranks only read a checkpoint to resume from.
  std::optional<RunLock> lock;
  if (writes()) {
    lock.emplace(dir);  // before anything is read or written: one writer per folder
    remove_stale_temporaries(dir);
    remove_stale_temporaries(dir / "checkpoints");
  }
  // A run killed before its first checkpoint left only its settings: it resumes from step 0,
  // and a fresh start may take its folder.
  if (resume) {
    const TrainDef saved = read_train_def(dir / "config.json");
    TrainDef mine = def_, theirs = saved;
    mine.steps = theirs.steps = 0;
    mine.threads = theirs.threads = 0;
    if (train_def_json(mine) != train_def_json(theirs))
      throw Error((dir / "config.json").string() + ": the run there was configured differently; resume takes its "
                                                   "settings (only --steps and --threads may change)");
    if (checkpointed()) load_checkpoint(dir);
  } else if (checkpointed()) {
    refuse_a_run();  // checkpointed since the check above
  }
  if (job_.size() > 1) {
    // Every rank resumes from the same state (a rank that failed above is heard here too).
    std::string weights;
    for (const ParamRef& p : agent_->parameters())
      weights.append(reinterpret_cast<const char*>(p.value->data()), static_cast<std::size_t>(p.value->size()) * sizeof(double));
    distributed::check_same_job(job_, "starting point",
                                fmt::format("step {}\nweights {}\n", step_, distributed::fnv1a_hex(weights)));
  }
  if (writes()) {
    create_folder(dir / "checkpoints");
    write_file_atomically(dir / "config.json", train_def_json(def_));
    write_file_atomically(dir / "config.toml", train_def_toml(def_));
  }

  auto write_logs = [&] {
    write_file_atomically(dir / "metrics.csv", metrics_csv(metrics_));
    write_validation_csv(dir);
    write_file_atomically(dir / "curve.svg", plots::training_curve_svg(training_curve(metrics_, curve_title(def_))));
  };
  // What a warning about a run stuck at the uniform policy may name as its causes.
  auto option_is = [&](const char* key, const char* value) {
    const auto it = def_.agent_options.find(key);
    return it != def_.agent_options.end() && it->second == value;
  };
  const FrozenRunCauses frozen_causes{def_.entropy, def_.agent == "fleet" && option_is("centre", "0"),
                                      option_is("key_init", "small")};
  bool told_frozen = false;  // once per session: a resumed run that is still frozen is told again
  while (step_ < def_.steps) {
    MetricsRow row = train_step();
    const bool last = step_ == def_.steps;
    if (step_ % def_.validate_every == 0 || last) {
      const Evaluation e = validate();
      for (const auto& cell : last_validation_) validation_log_.push_back(validation_line(step_, cell));
      row.validation_cost = e.mean_cost;
      row.validation_degenerate_rate = e.degenerate_rate;
      // best.agent: the weights with the lowest validation cost so far, the ones to ship.
      if (!best_validation_ || e.mean_cost < *best_validation_) {
        best_validation_ = e.mean_cost;
        if (writes()) agent_->save(dir / "checkpoints" / "best.agent");
      }
    }
    metrics_.push_back(row);
    if (writes() && !told_frozen) {
      if (auto frozen = frozen_run_warning(metrics_, frozen_causes)) {
        told_frozen = true;
        warnings_.push_back(*frozen);
        if (progress) progress->warn(*frozen);
      }
    }
    if (progress && writes()) {
      std::string status = fmt::format("cost {:.3f}", row.mean_cost);
      for (auto it = metrics_.rbegin(); it != metrics_.rend(); ++it)
        if (it->validation_cost) {
          status += fmt::format(" val {:.3f} (kmeans {:.3f})", *it->validation_cost, kmeans_.mean_cost);
          break;
        }
      progress->update(step_, status);
    }
    if (!writes()) continue;
    if (step_ % def_.checkpoint_every == 0 || last)
      save_checkpoint(dir);
    else if (row.validation_cost)
      write_logs();
  }
}

// ---------------------------------------------------------------- checkpoints

void Trainer::save_checkpoint(const fs::path& dir) {
  const fs::path folder = dir / "checkpoints";
  create_folder(folder);
  const std::string name = fmt::format("step-{:07}", step_);
  agent_->save(folder / (name + ".agent"));

  json moments = json::array();
  const auto params = agent_->parameters();
  for (std::size_t i = 0; i < params.size(); ++i) {
    const RowMatrix& m = adam_->first_moments()[i];
    const RowMatrix& v = adam_->second_moments()[i];
    moments.push_back({{"name", params[i].name},
                       {"rows", m.rows()},
                       {"cols", m.cols()},
                       {"m", std::vector<double>(m.data(), m.data() + m.size())},
                       {"v", std::vector<double>(v.data(), v.data() + v.size())}});
  }
  const json state = {{"format", state_format}, {"version", state_version}, {"step", step_},
                      {"adam_steps", adam_->steps()}, {"moments", moments}};
  const std::vector<std::uint8_t> bytes = json::to_cbor(state);  // exact doubles, compact
  write_file_atomically(folder / (name + ".state"), std::string_view(reinterpret_cast<const char*>(bytes.data()), bytes.size()));

  write_file_atomically(dir / "metrics.csv", metrics_csv(metrics_));
  write_validation_csv(dir);
  write_file_atomically(dir / "curve.svg", plots::training_curve_svg(training_curve(metrics_, curve_title(def_))));
  // latest.json moves only once both files are whole: a crash before this line keeps the previous checkpoint.
  write_file_atomically(folder / "latest.json",
                        json{{"step", step_}, {"agent", name + ".agent"}, {"state", name + ".state"}}.dump() + "\n");

  // Keep the newest few step checkpoints (best.agent is not one of them).
  std::vector<fs::path> agents;
  for (const auto& entry : fs::directory_iterator(folder))
    if (entry.path().extension() == ".agent" && entry.path().stem().string().starts_with("step-"))
      agents.push_back(entry.path());
  std::sort(agents.begin(), agents.end());
  for (std::size_t i = 0; i + kept_checkpoints < agents.size(); ++i) {
    fs::remove(agents[i]);
    fs::remove(fs::path(agents[i]).replace_extension(".state"));
  }
}

void Trainer::load_checkpoint(const fs::path& dir) {
  const LatestPointer pointer = read_latest(dir);
  const fs::path& agent_file = pointer.agent;
  const fs::path& state_file = pointer.state;

  std::ifstream in(state_file, std::ios::binary);
  if (!in) throw Error(state_file.string() + ": cannot open");
  const std::vector<std::uint8_t> bytes((std::istreambuf_iterator<char>(in)), {});
  const json state = parse_cbor(bytes, state_file.string() + ": not a training state (truncated or foreign)");
  auto fail = [&](const std::string& why) -> void { throw Error(state_file.string() + ": " + why); };
  if (!state.is_object() || state.value("format", "") != state_format) fail("not an mrta training state");
  if (state.value("version", 0) != state_version) fail("unsupported training state version");

  // Read and check everything before changing anything.
  const auto params = agent_->parameters();
  std::vector<RowMatrix> first, second;
  int step = 0;
  std::int64_t adam_steps = 0;
  try {
    step = state.at("step").get<int>();
    adam_steps = state.at("adam_steps").get<std::int64_t>();
    const json& moments = state.at("moments");
    if (moments.size() != params.size()) fail("holds moments for " + std::to_string(moments.size()) + " parameters, the agent has " + std::to_string(params.size()));
    for (std::size_t i = 0; i < params.size(); ++i) {
      const json& entry = moments[i];
      const auto rows = entry.at("rows").get<Eigen::Index>(), cols = entry.at("cols").get<Eigen::Index>();
      if (entry.at("name").get<std::string>() != params[i].name || rows != params[i].value->rows() ||
          cols != params[i].value->cols())
        fail("moments of parameter " + std::to_string(i) + " do not match the agent's " + params[i].name);
      const auto m = entry.at("m").get<std::vector<double>>(), v = entry.at("v").get<std::vector<double>>();
      if (static_cast<Eigen::Index>(m.size()) != rows * cols || static_cast<Eigen::Index>(v.size()) != rows * cols)
        fail("moments of " + params[i].name + " have the wrong length");
      first.push_back(Eigen::Map<const RowMatrix>(m.data(), rows, cols));
      second.push_back(Eigen::Map<const RowMatrix>(v.data(), rows, cols));
    }
  } catch (const json::exception& e) {
    fail(std::string("malformed training state: ") + e.what());
  }
  if (pointer.step != step) fail("step does not match checkpoints/latest.json");
  std::vector<MetricsRow> rows = fs::exists(dir / "metrics.csv") ? read_metrics_csv(dir / "metrics.csv")
                                                                 : std::vector<MetricsRow>{};
  // Rows logged after the checkpoint are retraced by the resumed run.
  std::erase_if(rows, [&](const MetricsRow& r) { return r.step > step; });
  if (static_cast<int>(rows.size()) != step)
    throw Error((dir / "metrics.csv").string() + ": has " + std::to_string(rows.size()) + " rows up to step " +
                std::to_string(step) + ", expected one per step");

  std::vector<std::string> validation_lines = validation_lines_until(dir / "validation.csv", step);

  agent_->load(agent_file);
  adam_->first_moments() = std::move(first);
  adam_->second_moments() = std::move(second);
  adam_->set_steps(adam_steps);
  validation_log_ = std::move(validation_lines);
  metrics_ = std::move(rows);
  step_ = step;
  best_validation_.reset();
  for (const auto& r : metrics_)
    if (r.validation_cost && (!best_validation_ || *r.validation_cost < *best_validation_))
      best_validation_ = r.validation_cost;
}

}  // namespace mrta
