// A training run spread over R ranks (threads here, distributed/thread_team.hpp;
// processes under mpirun in tests/cli/test_mpi_runs.cpp) is the plain run, bit for bit.
#include <gtest/gtest.h>

#include <fstream>
#include <sstream>
#include <thread>

#include "distributed/thread_team.hpp"
#include "learners/trainer.hpp"
#include "test_support.hpp"

namespace mrta {

namespace {

namespace fs = std::filesystem;

// Every learner path that touches the batch at once: the instance baseline over
// S samples, entropy, Rc as a loss, and 5 chunks of 2 instances (the last one
// short) that 1..4 ranks share unevenly; validation cells of 3 instances, so
// on 4 ranks one rank validates nothing.
TrainDef ranked_def(const std::string& agent) {
  TrainDef def;
  def.agent = agent;
  def.waypoints = 12;
  def.batch = 9;
  def.gradient_chunk = 2;
  def.samples_per_instance = 2;
  def.reward.baseline = Baseline::instance;
  def.entropy = 0.01;
  def.reward.mincut_as_loss = true;
  def.steps = 4;
  def.validate_every = 2;
  def.validation_size = 3;
  def.checkpoint_every = 2;
  def.threads = 1;
  def.seed = 11;
  if (agent == "fleet") {
    def.agent_options = {{"dim", "16"}, {"heads", "2"}, {"layers", "1"}, {"robot_layers", "1"}, {"ff", "16"}};
    def.problem.robots = 2;
    def.robots_max = 4;
    def.waypoints_max = 14;
    def.problem.objective = Objective::max;
    def.depot = TrainDepot::first;
    def.problem.min_per_robot = 0;
  } else {
    def.agent_options = {{"hidden", "16"}};
  }
  return def;
}

std::string read(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

// metrics.csv without its one wall-time column.
std::string metrics_but_time(const fs::path& dir) {
  std::istringstream in(read(dir / "metrics.csv"));
  std::string out;
  int time_column = -1;
  for (std::string line; std::getline(in, line);) {
    std::vector<std::string> fields;
    std::stringstream split(line);
    for (std::string f; std::getline(split, f, ',');) fields.push_back(f);
    if (time_column < 0)
      for (std::size_t i = 0; i < fields.size(); ++i)
        if (fields[i] == "steps_per_second") time_column = static_cast<int>(i);
    for (std::size_t i = 0; i < fields.size(); ++i)
      if (static_cast<int>(i) != time_column) out += fields[i] + ",";
    out += "\n";
  }
  EXPECT_GE(time_column, 0);
  return out;
}

void train_on_ranks(int ranks, const TrainDef& def, const fs::path& dir, bool resume = false) {
  const auto outcomes = test::run_ranks(ranks, [&](distributed::Communicator& job) {
    Trainer trainer(def, {}, &job);
    trainer.run(dir, resume, nullptr);
  });
  for (const auto& o : outcomes) ASSERT_EQ(o, "");
}

class TrainerOnRanks : public ::testing::TestWithParam<std::string> {};

TEST_P(TrainerOnRanks, WeightsAndMetricsAreThePlainRunsOnOneToFourRanks) {
  const TrainDef def = ranked_def(GetParam());
  const fs::path base = test::scratch_dir("ranks-" + GetParam());
  Trainer plain(def);
  plain.run(base / "plain", false, nullptr);
  const std::string weights = read(base / "plain" / "checkpoints" / "step-0000004.agent");
  ASSERT_FALSE(weights.empty());
  for (int ranks = 1; ranks <= 4; ++ranks) {
    const fs::path dir = base / std::to_string(ranks);
    train_on_ranks(ranks, def, dir);
    EXPECT_EQ(read(dir / "checkpoints" / "step-0000004.agent"), weights) << ranks << " ranks";
    EXPECT_EQ(read(dir / "checkpoints" / "best.agent"), read(base / "plain" / "checkpoints" / "best.agent"));
    EXPECT_EQ(metrics_but_time(dir), metrics_but_time(base / "plain")) << ranks << " ranks";
    EXPECT_EQ(read(dir / "validation.csv"), read(base / "plain" / "validation.csv")) << ranks << " ranks";
  }
}

TEST_P(TrainerOnRanks, AResumeOnAnotherNumberOfRanksRetracesThePlainRun) {
  TrainDef def = ranked_def(GetParam());
  const fs::path base = test::scratch_dir("ranks-resume-" + GetParam());
  Trainer plain(def);
  plain.run(base / "plain", false, nullptr);
  def.steps = 2;
  train_on_ranks(3, def, base / "resumed");
  def.steps = 4;
  train_on_ranks(2, def, base / "resumed", true);
  EXPECT_EQ(read(base / "resumed" / "checkpoints" / "step-0000004.agent"),
            read(base / "plain" / "checkpoints" / "step-0000004.agent"));
  EXPECT_EQ(metrics_but_time(base / "resumed"), metrics_but_time(base / "plain"));
}

INSTANTIATE_TEST_SUITE_P(Agents, TrainerOnRanks, ::testing::Values("mlp", "fleet"));

TEST(TrainerOnRanks, EveryRankCountsItsStepsAndWhatTheyExchanged) {
  const TrainDef def = ranked_def("mlp");
  const fs::path dir = test::scratch_dir("ranks-traffic") / "run";
  const auto outcomes = test::run_ranks(2, [&](distributed::Communicator& job) {
    Trainer trainer(def, {}, &job);
    trainer.run(dir, false, nullptr);
    EXPECT_EQ(trainer.step_traffic().steps, 4);
    EXPECT_GT(trainer.step_traffic().exchange.bytes_received, 0);
  });
  EXPECT_EQ(outcomes, (std::vector<std::string>{"", ""}));
  EXPECT_TRUE(fs::exists(dir / "checkpoints" / "latest.json"));
}

TEST(TrainerOnRanks, PlainTrainersOnTwoThreadsAtOnceEachTrainTheirOwnRun) {
  // Without a job each trainer exchanges with itself only: two at once share no buffers.
  const fs::path base = test::scratch_dir("plain-threads");
  TrainDef first = ranked_def("mlp"), second = ranked_def("mlp");
  second.seed = 12;
  {
    std::jthread a([&] { Trainer(first).run(base / "a", false, nullptr); });
    std::jthread b([&] { Trainer(second).run(base / "b", false, nullptr); });
  }
  Trainer(first).run(base / "a-alone", false, nullptr);
  Trainer(second).run(base / "b-alone", false, nullptr);
  EXPECT_EQ(read(base / "a" / "checkpoints" / "step-0000004.agent"), read(base / "a-alone" / "checkpoints" / "step-0000004.agent"));
  EXPECT_EQ(read(base / "b" / "checkpoints" / "step-0000004.agent"), read(base / "b-alone" / "checkpoints" / "step-0000004.agent"));
}

TEST(TrainerOnRanks, MoreRanksThanGradientChunksIsAnErrorOnEveryRank) {
  TrainDef def = ranked_def("mlp");
  def.gradient_chunk = 8;  // 2 chunks of the batch of 9
  const auto outcomes = test::run_ranks(3, [&](distributed::Communicator& job) { Trainer trainer(def, {}, &job); });
  for (const auto& o : outcomes) EXPECT_NE(o.find("3 ranks for 2 gradient chunks"), std::string::npos) << o;
}

TEST(TrainerOnRanks, RanksGivenDifferentSettingsAreAnErrorNamingTheSetting) {
  const auto outcomes = test::run_ranks(2, [&](distributed::Communicator& job) {
    TrainDef def = ranked_def("mlp");
    if (job.rank() == 1) def.adam.lr = 0.5;
    Trainer trainer(def, {}, &job);
  });
  for (const auto& o : outcomes) EXPECT_NE(o.find("\"lr\": 0.5"), std::string::npos) << o;
}

TEST(TrainerOnRanks, ABadInputOnOneRankEndsEveryRankWithItsMessage) {
  const auto outcomes = test::run_ranks(2, [&](distributed::Communicator& job) {
    TrainDef def = ranked_def("mlp");
    if (job.rank() == 1) def.scenario = "/nonexistent/map.json";
    Trainer trainer(def, {}, &job);
  });
  for (const auto& o : outcomes) {
    EXPECT_NE(o.find("rank 1 of 2"), std::string::npos) << o;
    EXPECT_NE(o.find("/nonexistent/map.json"), std::string::npos) << o;
  }
}

}  // namespace
}  // namespace mrta
