#include <gtest/gtest.h>

#include <unistd.h>

#include <chrono>
#include <cmath>
#include <fstream>
#include <set>
#include <nlohmann/json.hpp>

#include "env/error.hpp"
#include "agents/checkpoint.hpp"
#include "learners/frozen_run.hpp"
#include "learners/run_lock.hpp"
#include "learners/trainer.hpp"
#include "test_support.hpp"

namespace mrta {

namespace {
TrainDef small_def() {
  TrainDef def;
  def.agent = "mlp";
  def.agent_options = {{"hidden", "32"}};
  def.waypoints = 20;
  def.batch = 16;
  def.steps = 20;
  def.validate_every = 5;
  def.validation_size = 16;
  def.checkpoint_every = 10;
  def.threads = 1;
  def.seed = 3;
  return def;
}

// Two 5 x 6 m rooms joined by a 1.2 m door at the top of the wall between them.
std::filesystem::path two_rooms(const std::filesystem::path& dir) {
  const auto path = dir / "two-rooms.json";
  std::ofstream(path) << R"({"name": "two-rooms", "workspace": {"width": 10, "height": 6},
    "obstacles": [{"type": "rectangle", "center": [5, 2.4], "size": [0.2, 4.8]}],
    "robots": [{"x": 1, "y": 1}, {"x": 9, "y": 1}],
    "waypoints": [{"x": 2, "y": 3}, {"x": 8, "y": 3}]})";
  return path;
}

TrainDef map_def(const std::filesystem::path& scenario, const std::string& distance) {
  TrainDef def = small_def();
  def.scenario = scenario.string();
  def.distance = distance;
  def.site_spacing = 1.0;
  def.waypoints = 16;
  def.problem.robots = 2;
  return def;
}

std::vector<RowMatrix> weights(Agent& agent) {
  std::vector<RowMatrix> out;
  for (const auto& p : agent.parameters()) out.push_back(*p.value);
  return out;
}

// Every column but the wall-clock one.
void expect_same_metrics(const std::vector<MetricsRow>& a, const std::vector<MetricsRow>& b) {
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t i = 0; i < a.size(); ++i) {
    EXPECT_EQ(a[i].step, b[i].step);
    EXPECT_EQ(a[i].mean_cost, b[i].mean_cost) << "step " << a[i].step;
    EXPECT_EQ(a[i].loss, b[i].loss) << "step " << a[i].step;
    EXPECT_EQ(a[i].entropy, b[i].entropy) << "step " << a[i].step;
    EXPECT_EQ(a[i].grad_norm, b[i].grad_norm) << "step " << a[i].step;
    EXPECT_EQ(a[i].validation_cost, b[i].validation_cost) << "step " << a[i].step;
  }
}
}  // namespace

TEST(Trainer, ResumingRetracesAStraightRun) {
  const auto dir = test::scratch_dir("trainer-resume");
  Trainer straight(small_def());
  straight.run(dir / "straight", false, nullptr);

  TrainDef half = small_def();
  half.steps = 10;
  Trainer first(half);
  first.run(dir / "resumed", false, nullptr);
  Trainer second(small_def());
  second.run(dir / "resumed", true, nullptr);

  EXPECT_EQ(second.step(), 20);
  EXPECT_EQ(weights(straight.agent()), weights(second.agent()));
  expect_same_metrics(straight.metrics(), second.metrics());
  // And the files agree too: metrics.csv read back equals the in-memory rows.
  expect_same_metrics(read_metrics_csv(dir / "resumed" / "metrics.csv"), straight.metrics());
  std::filesystem::remove_all(dir);
}

TEST(Trainer, BestAgentHoldsTheLowestValidationCost) {
  const auto dir = test::scratch_dir("trainer-best");
  TrainDef def = small_def();
  def.checkpoint_every = 4;  // five step checkpoints: the oldest two are pruned, best.agent stays
  Trainer trainer(def);
  trainer.run(dir, false, nullptr);
  EXPECT_FALSE(std::filesystem::exists(dir / "checkpoints" / "step-0000008.agent"));
  EXPECT_TRUE(std::filesystem::exists(dir / "checkpoints" / "step-0000012.agent"));
  double best = 1e300;
  for (const auto& row : trainer.metrics())
    if (row.validation_cost) best = std::min(best, *row.validation_cost);
  Trainer fresh(small_def());
  fresh.agent().load(dir / "checkpoints" / "best.agent");
  EXPECT_EQ(fresh.validate().mean_cost, best);
  std::filesystem::remove_all(dir);
}

TEST(Trainer, ARunStuckAtTheUniformPolicyIsWarnedAboutOnceAndAHealthyOneNot) {
  const auto dir = test::scratch_dir("trainer-frozen");
  // An entropy bonus 10⁴ times the reward drives the policy to uniform and holds it there
  // (the cosine schedule damps Adam's jitter around it): a run that does not learn, made on purpose.
  TrainDef frozen = small_def();
  frozen.waypoints = 10;
  frozen.batch = 4;
  frozen.entropy = 1e4;
  frozen.adam.lr = 0.003;
  frozen.lr_schedule = "cosine";
  frozen.steps = 400;
  frozen.validate_every = frozen.checkpoint_every = 400;
  frozen.validation_size = 4;
  Trainer stuck(frozen);
  Progress quiet("train", frozen.steps, stderr, true);
  testing::internal::CaptureStderr();
  stuck.run(dir / "stuck", false, &quiet);
  const std::string told = testing::internal::GetCapturedStderr();
  ASSERT_EQ(stuck.warnings().size(), 1u) << told;
  EXPECT_NE(stuck.warnings()[0].find("of the last 200 steps"), std::string::npos) << stuck.warnings()[0];
  EXPECT_NE(stuck.warnings()[0].find("--entropy 10000"), std::string::npos) << stuck.warnings()[0];
  EXPECT_NE(told.find("mrta: warning: " + stuck.warnings()[0]), std::string::npos) << told;
  EXPECT_GE(uniform_steps_in_window(stuck.metrics()), frozen_run_uniform_steps);
  EXPECT_EQ(stuck.warnings()[0].find("centre"), std::string::npos);  // an mlp run: fleet's cure is not offered

  // Resumed while still uniform, it is told again (once a session), on its first step.
  TrainDef longer = frozen;
  longer.steps = frozen.steps + 10;
  Trainer resumed(longer);
  resumed.run(dir / "stuck", true, nullptr);
  ASSERT_EQ(resumed.warnings().size(), 1u);
  EXPECT_NE(resumed.warnings()[0].find("step 401: the policy was uniform in"), std::string::npos)
      << resumed.warnings()[0];

  TrainDef healthy = frozen;
  healthy.entropy = 0.0;
  healthy.lr_schedule = "constant";
  Trainer learning(healthy);
  learning.run(dir / "learning", false, nullptr);
  EXPECT_TRUE(learning.warnings().empty()) << learning.warnings()[0];
  std::filesystem::remove_all(dir);
}

TEST(Trainer, SameResultOnOneOrTwoThreads) {
  TrainDef one = small_def(), two = small_def();
  one.steps = two.steps = 6;
  two.threads = 2;
  Trainer a(one), b(two);
  for (int i = 0; i < 6; ++i) {
    const MetricsRow ra = a.train_step(), rb = b.train_step();
    EXPECT_EQ(ra.loss, rb.loss);
  }
  EXPECT_EQ(weights(a.agent()), weights(b.agent()));
}

TEST(Trainer, ShortRunLowersTheValidationCost) {
  TrainDef def = small_def();
  def.agent_options = {{"hidden", "64"}};
  def.waypoints = 30;
  def.batch = 32;
  def.validation_size = 64;
  Trainer trainer(def);
  const Evaluation untrained = trainer.validate();
  for (int i = 0; i < 150; ++i) trainer.train_step();
  const Evaluation trained = trainer.validate();
  // An untrained per-waypoint MLP sends nearly everything to one robot:
  // degenerate plans counted at the penalty (10). Training must fix that.
  EXPECT_LT(trained.mean_cost, untrained.mean_cost - 1.0)
      << "untrained " << untrained.mean_cost << " trained " << trained.mean_cost << " kmeans "
      << trainer.kmeans().mean_cost;
  EXPECT_LT(trained.degenerate_rate, untrained.degenerate_rate);
}

TEST(Trainer, MinCutAsLossLowersRcAlongItsGradient) {
  TrainDef def = small_def();
  def.reward.mincut_as_loss = true;
  def.reward.lambda = 1.0;  // the loss is λ·Rc alone: every step must lower it on average
  def.adam.lr = 0.003;
  Trainer trainer(def);
  double first = 0, last = 0;
  for (int i = 0; i < 40; ++i) {
    const double rc = trainer.train_step().mean_rc;
    if (i < 5) first += rc;
    if (i >= 35) last += rc;
  }
  EXPECT_LT(last, first);
}

TEST(Trainer, RefusesToOverwriteARunAndRejectsBadCheckpoints) {
  const auto dir = test::scratch_dir("trainer-bad");
  TrainDef def = small_def();
  def.steps = 10;
  Trainer(def).run(dir, false, nullptr);
  EXPECT_THROW(Trainer(def).run(dir, false, nullptr), Error);

  // A different configuration cannot resume this run.
  TrainDef other = def;
  other.seed = 99;
  EXPECT_THROW(Trainer(other).run(dir, true, nullptr), Error);

  // A truncated optimiser state is an error naming the file, not a crash.
  const auto state = dir / "checkpoints" / "step-0000010.state";
  const auto size = std::filesystem::file_size(state);
  std::filesystem::resize_file(state, size / 2);
  TrainDef more = def;
  more.steps = 20;
  try {
    Trainer(more).run(dir, true, nullptr);
    FAIL() << "resumed from a truncated state";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("step-0000010.state"), std::string::npos) << e.what();
  }
  // A foreign file in its place.
  std::ofstream(state) << "{\"not\": \"a state\"}";
  EXPECT_THROW(Trainer(more).run(dir, true, nullptr), Error);
  // Resuming a folder without a run.
  EXPECT_THROW(Trainer(more).run(dir / "empty", true, nullptr), Error);
  std::filesystem::remove_all(dir);
}

TEST(Trainer, RejectsBadConfiguration) {
  TrainDef def = small_def();
  def.batch = 1;
  EXPECT_THROW(Trainer{def}, Error);
  def = small_def();
  def.agent = "transformer-xl";
  EXPECT_THROW(Trainer{def}, Error);
  def = small_def();
  def.reward.lambda = 1.5;
  EXPECT_THROW(Trainer{def}, Error);
  def = small_def();
  def.problem.robots = 21;
  EXPECT_THROW(Trainer{def}, Error);
}

TEST(Trainer, OnAMapWithGridDistancesTheWallCountsAndResumeRetraces) {
  const auto dir = test::scratch_dir("trainer-map");
  const auto scenario = two_rooms(dir);
  {
    // One robot's tour must cross from room to room: through the door on the
    // floor, through the wall as the crow flies. The same validation sites.
    TrainDef one_grid = map_def(scenario, "grid"), one_straight = map_def(scenario, "euclidean");
    one_grid.problem.robots = one_straight.problem.robots = 1;
    Trainer grid(one_grid), straight(one_straight);
    EXPECT_GT(grid.kmeans().mean_cost, 1.1 * straight.kmeans().mean_cost)
        << "grid " << grid.kmeans().mean_cost << " euclidean " << straight.kmeans().mean_cost;
  }

  TrainDef whole = map_def(scenario, "grid");
  whole.steps = 10;
  Trainer run(whole);
  run.run(dir / "straight", false, nullptr);
  TrainDef half = whole;
  half.steps = 5;
  Trainer first(half);
  first.run(dir / "resumed", false, nullptr);
  Trainer second(read_train_def(dir / "resumed" / "config.json"));  // the map comes back from config.json
  EXPECT_EQ(second.def().scenario, scenario.string());
  EXPECT_EQ(second.def().distance, "grid");
  TrainDef rest = second.def();
  rest.steps = 10;
  Trainer resumed(rest);
  resumed.run(dir / "resumed", true, nullptr);
  EXPECT_EQ(weights(run.agent()), weights(resumed.agent()));
  expect_same_metrics(run.metrics(), resumed.metrics());
  std::filesystem::remove_all(dir);
}

TEST(Trainer, FromTheMapsDocksToursIncludeTheLegsFromAndBackToThem) {
  const auto dir = test::scratch_dir("trainer-docks");
  const auto scenario = two_rooms(dir);
  TrainDef docked = map_def(scenario, "grid");
  docked.from_starts = true;
  Trainer with_docks(docked), free(map_def(scenario, "grid"));
  // Docks (1, 1) and (9, 1) are in the rooms' lower corners, away from most sites.
  EXPECT_GT(with_docks.kmeans().mean_cost, free.kmeans().mean_cost + 0.05)
      << "docks " << with_docks.kmeans().mean_cost << " free " << free.kmeans().mean_cost;
  ASSERT_NE(with_docks.sites(), nullptr);
  EXPECT_EQ(with_docks.sites()->starts.rows(), 2);
  for (int i = 0; i < 3; ++i) with_docks.train_step();

  docked.problem.robots = 3;
  EXPECT_NE(test::error_of([&] { Trainer{docked}; }).find("one robot per dock: the map has 2 docks, --robots is 3"),
            std::string::npos);
  TrainDef uniform = small_def();
  uniform.from_starts = true;
  EXPECT_NE(test::error_of([&] { Trainer{uniform}; }).find("--from-starts needs --scenario FILE"), std::string::npos);
  std::filesystem::remove_all(dir);
}

TEST(Trainer, MapSettingsAreCheckedAndOldConfigsReadAsUniform) {
  const auto dir = test::scratch_dir("trainer-map-bad");
  TrainDef def = small_def();
  def.distance = "grid";  // no scenario
  EXPECT_NE(test::error_of([&] { Trainer{def}; }).find("--distance grid needs --scenario FILE"), std::string::npos);
  def = map_def(two_rooms(dir), "manhattan");
  EXPECT_NE(test::error_of([&] { Trainer{def}; }).find("--distance must be euclidean or grid"), std::string::npos);
  def = map_def(dir / "missing.json", "grid");
  EXPECT_NE(test::error_of([&] { Trainer{def}; }).find("missing.json"), std::string::npos);
  def = map_def(two_rooms(dir), "grid");
  def.waypoints = 500;
  EXPECT_NE(test::error_of([&] { Trainer{def}; }).find("500 waypoints per instance, but map two-rooms has only"),
            std::string::npos);

  // A config.json written before map training has none of the map keys.
  nlohmann::json old = nlohmann::json::parse(train_def_json(small_def()));
  for (const char* key : {"scenario", "distance", "site_spacing", "grid_resolution", "from_starts"}) old.erase(key);
  std::ofstream(dir / "old.json") << old.dump();
  const TrainDef read = read_train_def(dir / "old.json");
  EXPECT_TRUE(read.scenario.empty());
  EXPECT_EQ(read.distance, "euclidean");
  EXPECT_FALSE(read.from_starts);
  std::filesystem::remove_all(dir);
}

TEST(TrainDefJson, RoundTrips) {
  TrainDef def = small_def();
  def.reward.mincut_as_loss = true;
  def.problem.objective = Objective::max;
  def.scenario = "/maps/hall.json";
  def.distance = "grid";
  def.site_spacing = 0.75;
  def.grid_resolution = 0.05;
  def.from_starts = true;
  const auto dir = test::scratch_dir("traindef");
  std::ofstream(dir / "config.json") << train_def_json(def);
  EXPECT_EQ(train_def_json(read_train_def(dir / "config.json")), train_def_json(def));
  std::ofstream(dir / "bad.json") << "{\"agent\": \"mlp\"}";
  EXPECT_THROW(read_train_def(dir / "bad.json"), Error);
  std::filesystem::remove_all(dir);
}

namespace {
// The any-K agent on a shared depot, min-max, with every learner option off its default.
TrainDef fleet_def() {
  TrainDef def = small_def();
  def.agent = "fleet";
  def.agent_options = {{"dim", "8"}, {"heads", "2"}, {"layers", "1"}, {"robot_layers", "1"}, {"ff", "8"}};
  def.waypoints = 10;
  def.waypoints_max = 14;
  def.problem.robots = 2;
  def.robots_max = 4;
  def.problem.objective = Objective::max;
  def.depot = TrainDepot::first;
  def.batch = 4;
  def.samples_per_instance = 4;
  def.reward.baseline = Baseline::instance;
  def.reward.lambda = 0;
  def.entropy = 0.01;
  def.lr_schedule = "cosine";
  def.adam.lr = 1e-3;
  def.validation_size = 4;
  return def;
}

std::string file_text(const std::filesystem::path& path) {
  std::ifstream in(path);
  return {std::istreambuf_iterator<char>(in), {}};
}
}  // namespace

TEST(Trainer, AnyKRunWithEveryLearnerOptionResumesExactly) {
  const auto dir = test::scratch_dir("trainer-fleet");
  TrainDef def = fleet_def();
  def.checkpoint_every = 5;
  Trainer straight(def);
  straight.run(dir, false, nullptr);
  const std::string final_agent = file_text(dir / "checkpoints" / "step-0000020.agent");
  const std::string validation = file_text(dir / "validation.csv");
  // As if killed after the checkpoint of step 10: the cosine schedule spans the run's 20 steps either way.
  std::ofstream(dir / "checkpoints" / "latest.json")
      << R"({"step": 10, "agent": "step-0000010.agent", "state": "step-0000010.state"})";
  Trainer resumed(def);
  resumed.run(dir, true, nullptr);
  EXPECT_EQ(weights(straight.agent()), weights(resumed.agent()));
  expect_same_metrics(straight.metrics(), resumed.metrics());
  EXPECT_EQ(file_text(dir / "checkpoints" / "step-0000020.agent"), final_agent);
  EXPECT_EQ(file_text(dir / "validation.csv"), validation);
  // K and N were drawn per step from their ranges, and the learning rate decayed.
  std::set<int> ks, ns;
  for (const auto& row : straight.metrics()) {
    ks.insert(row.robots);
    ns.insert(row.waypoints);
  }
  EXPECT_EQ(ks, (std::set<int>{2, 3, 4}));
  EXPECT_GT(ns.size(), 2u);
  EXPECT_DOUBLE_EQ(straight.metrics().front().lr, 1e-3);
  EXPECT_LT(straight.metrics().back().lr, 1e-5);
  // Every saved agent says what it was trained for.
  const auto best = load_agent(dir / "checkpoints" / "best.agent");
  ASSERT_TRUE(best->trained_for());
  EXPECT_EQ(describe(*best->trained_for()), "max, a shared depot, K 2..4, N 10..14, uniform");
  std::filesystem::remove_all(dir);
}

TEST(Trainer, AFrozenUncentredFleetRunIsOfferedCentring) {
  const auto dir = test::scratch_dir("trainer-frozen-fleet");
  // Uncentred keys and a rate 30 times the shipped models': the logits saturate at the clip
  // together within 50 steps and the gradient vanishes, as the N ≤ 200 run of docs/agents.md did.
  TrainDef def = fleet_def();
  def.agent_options["centre"] = "0";
  def.entropy = 0.0;
  def.adam.lr = 0.03;
  def.lr_schedule = "constant";
  def.steps = 400;
  def.validate_every = def.checkpoint_every = 400;
  Trainer trainer(def);
  trainer.run(dir, false, nullptr);
  EXPECT_LT(trainer.metrics().back().grad_norm, 1e-3);
  ASSERT_EQ(trainer.warnings().size(), 1u);
  EXPECT_NE(trainer.warnings()[0].find("fleet's option centre=1"), std::string::npos) << trainer.warnings()[0];
  EXPECT_NE(trainer.warnings()[0].find("key_init=small"), std::string::npos) << trainer.warnings()[0];
  EXPECT_EQ(trainer.warnings()[0].find("--entropy"), std::string::npos) << trainer.warnings()[0];
  std::filesystem::remove_all(dir);
}

// A new run spells out `centre` (an option added later) in its config, so a
// resume rebuilds the agent it trained; a config written before the option
// existed reads as the raw keys that run trained with.
TEST(Trainer, AnOptionAddedLaterIsRecordedByNewRunsAndLegacyInOlderConfigs) {
  const auto dir = test::scratch_dir("trainer-legacy-option");
  TrainDef def = fleet_def();
  def.steps = 2;
  def.validate_every = 2;
  Trainer(def).run(dir, false, nullptr);
  auto j = nlohmann::json::parse(file_text(dir / "config.json"));
  EXPECT_EQ(j.at("agent_options").at("centre"), "1");
  EXPECT_EQ(read_train_def(dir / "config.json").agent_options.at("centre"), "1");
  j["agent_options"].erase("centre");
  std::ofstream(dir / "config.json") << j.dump();
  EXPECT_EQ(read_train_def(dir / "config.json").agent_options.at("centre"), "0");
  std::filesystem::remove_all(dir);
}

TEST(Trainer, ValidationCoversEveryDistributionAndTheEndsOfEachRange) {
  TrainDef def = fleet_def();
  def.distribution = Distribution::mixed;
  def.robots_max = 10;
  def.waypoints = 20;
  def.waypoints_max = 100;
  Trainer trainer(def);
  const auto& cells = trainer.validation_cells();
  ASSERT_EQ(cells.size(), 2u * 5u * 3u);
  std::set<int> ks, ns;
  std::set<std::string> distributions;
  for (const auto& cell : cells) {
    ks.insert(cell.robots);
    ns.insert(cell.waypoints);
    distributions.insert(cell.distribution);
  }
  EXPECT_EQ(ks, (std::set<int>{2, 4, 6, 8, 10}));
  EXPECT_EQ(ns, (std::set<int>{20, 60, 100}));
  EXPECT_EQ(distributions, (std::set<std::string>{"uniform", "clustered"}));
  trainer.validate();
  ASSERT_EQ(trainer.last_validation().size(), cells.size());
  // kmeans is the bar per cell, and its mean is the run's kmeans line.
  double mean = 0;
  for (const auto& cell : trainer.last_validation()) mean += cell.kmeans.mean_cost / cells.size();
  EXPECT_NEAR(mean, trainer.kmeans().mean_cost, 1e-12);
}

// varied validates on each of its three sides, so a depot apart from the blobs has cells of its own.
TEST(Trainer, VariedValidatesOnUniformClusteredAndApart) {
  TrainDef def = fleet_def();
  def.distribution = Distribution::varied;
  def.robots_max = 4;
  Trainer trainer(def);
  std::set<std::string> distributions;
  for (const auto& cell : trainer.validation_cells()) distributions.insert(cell.distribution);
  EXPECT_EQ(distributions, (std::set<std::string>{"uniform", "clustered", "apart"}));
}

TEST(Trainer, ProblemSettingsAreChecked) {
  TrainDef fixed = small_def();
  fixed.robots_max = 5;  // mlp is built for one K
  EXPECT_NE(test::error_of([&] { Trainer{fixed}; }).find("any K"), std::string::npos);
  TrainDef both = fleet_def();
  both.starts = TrainStarts::random;
  EXPECT_NE(test::error_of([&] { Trainer{both}; }).find("exclude"), std::string::npos);
  TrainDef lonely = fleet_def();
  lonely.samples_per_instance = 1;
  EXPECT_NE(test::error_of([&] { Trainer{lonely}; }).find("--samples-per-instance"), std::string::npos);
  TrainDef schedule = fleet_def();
  schedule.lr_schedule = "linear";
  EXPECT_NE(test::error_of([&] { Trainer{schedule}; }).find("--lr-schedule"), std::string::npos);
}

TEST(Trainer, RandomDocksReachTheAgentAsRobotTokens) {
  TrainDef def = fleet_def();
  def.depot = TrainDepot::none;
  def.starts = TrainStarts::random;
  def.problem.objective = Objective::sum;
  def.steps = 3;
  Trainer trainer(def);
  for (int i = 0; i < 3; ++i) EXPECT_TRUE(std::isfinite(trainer.train_step().loss));
  EXPECT_EQ(trainer.trained_for().depot, DepotKind::starts);
  EXPECT_TRUE(std::isfinite(trainer.validate().mean_cost));
}

TEST(Trainer, ConfigsFromBeforeTheNewSettingsReadAsThePapersRun) {
  const auto dir = test::scratch_dir("trainer-old-config");
  auto j = nlohmann::json::parse(train_def_json(small_def()));
  for (const char* key : {"waypoints_max", "robots_max", "open", "depot", "starts", "distribution", "baseline",
                          "samples_per_instance", "scale_advantage", "entropy", "lr_schedule"})
    j.erase(key);
  std::ofstream(dir / "config.json") << j.dump();
  const TrainDef read = read_train_def(dir / "config.json");
  EXPECT_EQ(train_def_json(read), train_def_json(small_def()));
  std::filesystem::remove_all(dir);
}

}  // namespace mrta

namespace mrta {

// Killed before its first checkpoint, a run leaves its settings and no checkpoint:
// --resume starts it from step 0 (retracing a straight run), and a fresh start may take the folder.
TEST(Trainer, ARunKilledBeforeItsFirstCheckpointResumesFromStepZero) {
  const auto dir = test::scratch_dir("trainer-precheckpoint");
  Trainer straight(small_def());
  straight.run(dir / "straight", false, nullptr);

  // What a kill -9 during step 1 leaves: the config files, a temporary of the dead process, no checkpoints/latest.json.
  std::filesystem::create_directories(dir / "killed" / "checkpoints");
  std::ofstream(dir / "killed" / "config.json") << train_def_json(small_def());
  std::ofstream(dir / "killed" / "metrics.csv.tmp.99999999999.0") << "step,mean";
  Trainer resumed(small_def());
  resumed.run(dir / "killed", true, nullptr);
  EXPECT_EQ(resumed.step(), 20);
  EXPECT_EQ(weights(straight.agent()), weights(resumed.agent()));
  expect_same_metrics(read_metrics_csv(dir / "killed" / "metrics.csv"), straight.metrics());
  EXPECT_FALSE(std::filesystem::exists(dir / "killed" / "metrics.csv.tmp.99999999999.0"));

  std::filesystem::create_directories(dir / "fresh" / "checkpoints");
  std::ofstream(dir / "fresh" / "config.json") << train_def_json(small_def());
  Trainer fresh(small_def());
  fresh.run(dir / "fresh", false, nullptr);
  EXPECT_EQ(weights(straight.agent()), weights(fresh.agent()));
  // Once checkpointed, the folder is a run: a fresh start is refused, as before.
  EXPECT_NE(test::error_of([&] { Trainer(small_def()).run(dir / "fresh", false, nullptr); }).find("already holds a training run"),
            std::string::npos);
  std::filesystem::remove_all(dir);
}

TEST(Trainer, ASecondTrainerIntoTheSameFolderIsRefusedAndWritesNothing) {
  const auto dir = test::scratch_dir("trainer-locked");
  TrainDef def = small_def();
  def.steps = 2;
  const RunLock holder(dir / "run");  // another `mrta train` holding the folder
  EXPECT_EQ(test::error_of([&] { Trainer(def).run(dir / "run", false, nullptr); }),
            (dir / "run").string() + ": in use by another training run (pid " + std::to_string(::getpid()) + ")");
  EXPECT_FALSE(std::filesystem::exists(dir / "run" / "config.json"));
  EXPECT_FALSE(std::filesystem::exists(dir / "run" / "checkpoints"));
  std::filesystem::remove_all(dir);
}

TEST(Trainer, AMalformedLatestJsonIsAnErrorNamingIt) {
  const auto dir = test::scratch_dir("trainer-latest");
  TrainDef def = small_def();
  def.steps = 10;
  Trainer(def).run(dir, false, nullptr);
  const auto latest = dir / "checkpoints" / "latest.json";
  TrainDef more = def;
  more.steps = 12;
  auto resume_error = [&](const std::string& content) {
    std::ofstream(latest) << content;
    return test::error_of([&] { Trainer(more).run(dir, true, nullptr); });
  };
  EXPECT_EQ(resume_error(R"({"step": "10", "agent": "step-0000010.agent", "state": "step-0000010.state"})"),
            latest.string() + ": \"step\" is \"10\", expected a step number");
  EXPECT_EQ(resume_error(R"({"step": -1, "agent": "step-0000010.agent", "state": "step-0000010.state"})"),
            latest.string() + ": \"step\" is -1, expected a step number");
  EXPECT_EQ(resume_error(R"({"step": 10, "agent": "../../config.json", "state": "step-0000010.state"})"),
            latest.string() + ": \"agent\" is \"../../config.json\", not a file name in checkpoints/");
  EXPECT_EQ(resume_error(R"({"step": 10, "agent": 5, "state": "step-0000010.state"})"), latest.string() + ": no \"agent\" entry");
  EXPECT_EQ(resume_error("[1, 2]"), latest.string() + ": expected an object {\"step\", \"agent\", \"state\"}");
  EXPECT_NE(resume_error(std::string(200, '[')).find("nested deeper than 64"), std::string::npos);
  std::filesystem::remove_all(dir);
}

TEST(Trainer, AMutatedStateFileIsAnErrorNotACrash) {
  const auto dir = test::scratch_dir("trainer-state");
  TrainDef def = small_def();
  def.steps = 10;
  Trainer(def).run(dir, false, nullptr);
  const auto state = dir / "checkpoints" / "step-0000010.state";
  TrainDef more = def;
  more.steps = 12;
  {
    std::ofstream out(state, std::ios::binary);
    out << std::string(500'000, '\x81') << '\x01';  // CBOR arrays nested half a million deep
  }
  EXPECT_NE(test::error_of([&] { Trainer(more).run(dir, true, nullptr); }).find("nested deeper than 64"), std::string::npos);
  std::filesystem::remove_all(dir);
}

TEST(Trainer, SizesAreBoundedBeforeAnythingIsAllocated) {
  TrainDef def = small_def();
  def.waypoints = 2147483647;
  EXPECT_EQ(test::error_of([&] { Trainer{def}; }), "train: --waypoints must be in 1..5000 (got 2147483647)");
  def = small_def();
  def.waypoints_max = 1'000'000;
  EXPECT_EQ(test::error_of([&] { Trainer{def}; }), "train: --waypoints must be in 1..5000 (got 1000000)");
  def = small_def();
  def.batch = 2147483647;
  EXPECT_EQ(test::error_of([&] { Trainer{def}; }), "train: --batch must be at most 4096 (got 2147483647)");
  def = small_def();
  def.samples_per_instance = 100000;
  EXPECT_NE(test::error_of([&] { Trainer{def}; }).find("--samples-per-instance must be at most 256"), std::string::npos);
  def = small_def();
  def.validation_size = 1 << 30;
  EXPECT_NE(test::error_of([&] { Trainer{def}; }).find("validation_size must be at most 4096"), std::string::npos);
  // A config.json's agent options are bounded too: this mlp would hold 268M parameters.
  def = small_def();
  def.agent_options = {{"hidden", "4096"}, {"layers", "16"}};
  const auto start = std::chrono::steady_clock::now();
  EXPECT_EQ(test::error_of([&] { Trainer{def}; }), "train: the agent options build an agent of more than 10000000 parameters");
  EXPECT_LT(std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count(), 2.0);
}

}  // namespace mrta
