#include "learners/trainer.hpp"

#include <fmt/format.h>

#include <chrono>
#include <fstream>
#include <nlohmann/json.hpp>

#include "agents/registry.hpp"
#include "env/atomic_file.hpp"
#include "env/error.hpp"
#include "env/mincut.hpp"
#include "env/rng.hpp"
#include "env/rollout/map_sites.hpp"
#include "learners/reward.hpp"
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
  require(def.batch >= 2, "--batch must be at least 2, since R0 is normalised over the batch (got " +
                              std::to_string(def.batch) + ")");
  require(def.validate_every >= 1, "validate_every must be at least 1");
  require(def.checkpoint_every >= 1, "checkpoint_every must be at least 1");
  require(def.validation_size >= 1, "validation_size must be at least 1");
  require(def.adam.lr > 0 && std::isfinite(def.adam.lr), "--lr must be a positive number");
  require(def.reward.lambda >= 0 && def.reward.lambda <= 1, "--lambda must be in [0, 1]");
  require(def.problem.depot == DepotKind::none,
          "training uses free depots (the paper's setting), or a map's docks with --from-starts");
  require(!def.from_starts || !def.scenario.empty(), "--from-starts needs --scenario FILE (its robots' docks)");
  require(def.distance == "euclidean" || def.distance == "grid",
          "--distance must be euclidean or grid (got '" + def.distance + "')");
  require(def.distance == "euclidean" || !def.scenario.empty(), "--distance grid needs --scenario FILE (a map)");
  require(def.grid_resolution > 0 && std::isfinite(def.grid_resolution), "--grid-resolution must be positive");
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

EnvDef env_def(const TrainDef& def, int batch, std::shared_ptr<const SitePool> sites) {
  EnvDef env;
  env.sites = std::move(sites);
  env.batch = batch;
  env.waypoints = def.waypoints;
  env.problem = def.problem;
  if (def.from_starts) env.problem.depot = DepotKind::starts;  // the pool's docks, one per robot
  env.planner = def.planner;
  env.kappa = def.kappa;
  env.threads = def.threads;
  return env;
}

// A degenerate plan counts at the penalty, as in training: with free depots a
// robot left idle makes min-sum cheaper, so raw costs would reward degeneracy.
Evaluation evaluate(const StepResult& result, double penalty) {
  Evaluation e;
  for (std::size_t m = 0; m < result.plans.size(); ++m) {
    e.mean_cost += result.plans[m].degenerate ? penalty : result.plans[m].cost;
    e.degenerate_rate += result.plans[m].degenerate ? 1.0 : 0.0;
  }
  e.mean_cost /= static_cast<double>(result.plans.size());
  e.degenerate_rate /= static_cast<double>(result.plans.size());
  return e;
}

json read_json_file(const fs::path& path) {
  std::ifstream in(path);
  if (!in) throw Error(path.string() + ": cannot open");
  try {
    return json::parse(in);
  } catch (const json::exception& e) {
    throw Error(path.string() + ": invalid JSON: " + e.what());
  }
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
            {"from_starts", def.from_starts}};
  return j.dump(2) + "\n";
}

TrainDef read_train_def(const fs::path& path) {
  const json j = read_json_file(path);
  TrainDef def;
  try {
    def.agent = j.at("agent").get<std::string>();
    def.agent_options = j.at("agent_options").get<AgentOptions>();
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
  } catch (const json::exception& e) {
    throw Error(path.string() + ": not an mrta training config: " + e.what());
  } catch (const Error& e) {
    throw Error(path.string() + ": " + e.what());
  }
  return def;
}

fs::path latest_agent_checkpoint(const fs::path& dir) {
  const fs::path latest = dir / "checkpoints" / "latest.json";
  if (!fs::exists(latest)) throw Error(dir.string() + ": no checkpoint (missing checkpoints/latest.json)");
  const json j = read_json_file(latest);
  if (!j.contains("agent") || !j["agent"].is_string()) throw Error(latest.string() + ": no \"agent\" entry");
  return dir / "checkpoints" / j["agent"].get<std::string>();
}

// ---------------------------------------------------------------- training

Trainer::Trainer(TrainDef def, const rollout::DistanceProgress& map_progress)
    : def_((check(def), std::move(def))),
      agent_workers_(def_.threads),
      agent_(make_agent(def_.agent, {2, def_.problem.robots}, def_.agent_options, derive_seed(def_.seed, 0))),
      sites_(site_pool_of(def_, agent_workers_, map_progress)),
      env_(env_def(def_, def_.batch, sites_)),
      validation_env_(env_def(def_, def_.validation_size, sites_)),
      adam_(std::make_unique<Adam>(agent_->parameters(), def_.adam)) {
  agent_->set_workers(&agent_workers_);
  // kmeans on the validation set, once: the bar the learned policy is measured against.
  kmeans_ = evaluate_allocator(*make_allocator("kmeans"));
}

Evaluation Trainer::evaluate_allocator(Allocator& allocator) {
  const Observation& obs = validation_env_.reset(def_.validation_seed);
  Labels labels(obs.waypoints.m, obs.waypoints.n);
  for (int m = 0; m < obs.waypoints.m; ++m) {
    const Points unit = obs.waypoints.instance(m);
    const auto row = allocator.allocate(unit, def_.problem, def_.validation_seed);
    for (int n = 0; n < obs.waypoints.n; ++n) labels(m, n) = row[n];
  }
  return evaluate(validation_env_.step(labels), def_.reward.penalty);
}

MetricsRow Trainer::train_step() {
  const auto start = std::chrono::steady_clock::now();
  const std::uint64_t t = static_cast<std::uint64_t>(step_) + 1;
  const Observation& obs = env_.reset(derive_seed(def_.seed, 2 * t));
  policy_.set_logits(agent_->forward(obs.waypoints));
  policy_.sample(derive_seed(def_.seed, 2 * t + 1), labels_);
  const StepResult& result = env_.step(labels_, &policy_.probabilities());
  const Rewards rewards = combine_rewards(result, def_.reward);

  // loss = -mean_m(R_m · log p_m): d loss / d log p_m = -R_m / M.
  const int batch = def_.batch;
  std::vector<double> weight(batch);
  const std::vector<double> log_p = policy_.log_prob(labels_);
  double loss = 0.0;
  for (int m = 0; m < batch; ++m) {
    weight[m] = -rewards.total[m] / batch;
    loss += weight[m] * log_p[m];
  }
  policy_.log_prob_gradient(labels_, weight, dlogits_);

  double rc_sum = 0.0;
  for (int m = 0; m < batch; ++m) rc_sum += result.rc(m);
  if (def_.reward.mincut_as_loss) {
    // λ·mean_m Rc(P_m), differentiated through the probabilities of the allocatable rows.
    const auto& rows = env_.allocatable_rows();
    if (dprobabilities_.m != batch) dprobabilities_ = Batch(batch, def_.waypoints, def_.problem.robots);
    dprobabilities_.data.setZero();
    Eigen::MatrixXd s(static_cast<Eigen::Index>(rows.size()), def_.problem.robots);
    for (int m = 0; m < batch; ++m) {
      for (std::size_t r = 0; r < rows.size(); ++r) s.row(r) = policy_.probabilities().instance(m).row(rows[r]);
      mincut_loss(env_.graph(m), s, &rc_gradient_);
      for (std::size_t r = 0; r < rows.size(); ++r)
        dprobabilities_.instance(m).row(rows[r]) = (def_.reward.lambda / batch) * rc_gradient_.row(r);
    }
    loss += def_.reward.lambda * rc_sum / batch;
    policy_.add_probability_gradient(dprobabilities_, dlogits_);
  }

  agent_->zero_grad();
  agent_->backward(dlogits_);
  MetricsRow row;
  row.grad_norm = adam_->step();
  step_ = static_cast<int>(t);

  row.step = step_;
  double cost = 0.0, degenerate = 0.0;
  for (int m = 0; m < batch; ++m) {
    cost += rewards.r0[m];
    degenerate += result.degenerate(m) ? 1.0 : 0.0;
  }
  row.mean_cost = cost / batch;
  row.degenerate_rate = degenerate / batch;
  row.mean_rc = rc_sum / batch;
  row.loss = loss;
  row.entropy = policy_.mean_entropy();
  row.kmeans_cost = kmeans_.mean_cost;
  row.steps_per_second = 1.0 / std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return row;
}

Evaluation Trainer::validate() {
  const Observation& obs = validation_env_.reset(def_.validation_seed);
  policy_.set_logits(agent_->forward(obs.waypoints));
  policy_.greedy(labels_);
  return evaluate(validation_env_.step(labels_), def_.reward.penalty);
}

void Trainer::run(const fs::path& dir, bool resume, Progress* progress) {
  if (resume) {
    const TrainDef saved = read_train_def(dir / "config.json");
    TrainDef mine = def_, theirs = saved;
    mine.steps = theirs.steps = 0;
    mine.threads = theirs.threads = 0;
    if (train_def_json(mine) != train_def_json(theirs))
      throw Error((dir / "config.json").string() + ": the run there was configured differently; resume takes its "
                                                   "settings (only --steps and --threads may change)");
    load_checkpoint(dir);
  } else {
    if (fs::exists(dir / "config.json"))
      throw Error(dir.string() + ": already holds a training run (use --resume, or another --out)");
    fs::create_directories(dir / "checkpoints");
  }
  write_file_atomically(dir / "config.json", train_def_json(def_));

  const std::string title = fmt::format("{} N={} K={} ({})", def_.agent, def_.waypoints, def_.problem.robots,
                                        to_string(def_.problem.objective));
  auto write_logs = [&] {
    write_file_atomically(dir / "metrics.csv", metrics_csv(metrics_));
    write_file_atomically(dir / "curve.svg", plots::training_curve_svg(training_curve(metrics_, title)));
  };
  while (step_ < def_.steps) {
    MetricsRow row = train_step();
    const bool last = step_ == def_.steps;
    if (step_ % def_.validate_every == 0 || last) {
      const Evaluation e = validate();
      row.validation_cost = e.mean_cost;
      row.validation_degenerate_rate = e.degenerate_rate;
      // best.agent: the weights with the lowest validation cost so far, the ones to ship.
      if (!best_validation_ || e.mean_cost < *best_validation_) {
        best_validation_ = e.mean_cost;
        agent_->save(dir / "checkpoints" / "best.agent");
      }
    }
    metrics_.push_back(row);
    if (progress) {
      std::string status = fmt::format("cost {:.3f}", row.mean_cost);
      for (auto it = metrics_.rbegin(); it != metrics_.rend(); ++it)
        if (it->validation_cost) {
          status += fmt::format(" val {:.3f} (kmeans {:.3f})", *it->validation_cost, kmeans_.mean_cost);
          break;
        }
      progress->update(step_, status);
    }
    if (step_ % def_.checkpoint_every == 0 || last)
      save_checkpoint(dir);
    else if (row.validation_cost)
      write_logs();
  }
}

// ---------------------------------------------------------------- checkpoints

void Trainer::save_checkpoint(const fs::path& dir) {
  const fs::path folder = dir / "checkpoints";
  fs::create_directories(folder);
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
  write_file_atomically(dir / "curve.svg",
                        plots::training_curve_svg(training_curve(
                            metrics_, fmt::format("{} N={} K={} ({})", def_.agent, def_.waypoints, def_.problem.robots,
                                                  to_string(def_.problem.objective)))));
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
  const fs::path latest = dir / "checkpoints" / "latest.json";
  const fs::path agent_file = latest_agent_checkpoint(dir);
  const json pointer = read_json_file(latest);
  if (!pointer.contains("state") || !pointer["state"].is_string()) throw Error(latest.string() + ": no \"state\" entry");
  const fs::path state_file = dir / "checkpoints" / pointer["state"].get<std::string>();

  std::ifstream in(state_file, std::ios::binary);
  if (!in) throw Error(state_file.string() + ": cannot open");
  const std::vector<std::uint8_t> bytes((std::istreambuf_iterator<char>(in)), {});
  json state;
  try {
    state = json::from_cbor(bytes);
  } catch (const json::exception& e) {
    throw Error(state_file.string() + ": not a training state (truncated or foreign): " + e.what());
  }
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
  if (pointer.value("step", -1) != step) fail("step does not match checkpoints/latest.json");
  std::vector<MetricsRow> rows = fs::exists(dir / "metrics.csv") ? read_metrics_csv(dir / "metrics.csv")
                                                                 : std::vector<MetricsRow>{};
  // Rows logged after the checkpoint are retraced by the resumed run.
  std::erase_if(rows, [&](const MetricsRow& r) { return r.step > step; });
  if (static_cast<int>(rows.size()) != step)
    throw Error((dir / "metrics.csv").string() + ": has " + std::to_string(rows.size()) + " rows up to step " +
                std::to_string(step) + ", expected one per step");

  agent_->load(agent_file);
  adam_->first_moments() = std::move(first);
  adam_->second_moments() = std::move(second);
  adam_->set_steps(adam_steps);
  metrics_ = std::move(rows);
  step_ = step;
  best_validation_.reset();
  for (const auto& r : metrics_)
    if (r.validation_cost && (!best_validation_ || *r.validation_cost < *best_validation_))
      best_validation_ = r.validation_cost;
}

}  // namespace mrta
