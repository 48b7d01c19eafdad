// `mrta train`, `mrta agents` and `mrta solve --agent` end to end.
#include <gtest/gtest.h>

#include <fcntl.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <thread>

#include <fstream>
#include <sstream>
#include <vector>
#include <nlohmann/json.hpp>

#include "test_support.hpp"

namespace mrta {

namespace {
using test::run_cli;
// Waypoints a `mrta solve --json` plan shares out, over all its routes.
int routed(const nlohmann::json& plan) {
  int listed = 0;
  for (const auto& route : plan["routes"]) listed += static_cast<int>(route.size());
  return listed;
}

const std::string small_run = "train --agent mlp --agent-option hidden=16 --waypoints 15 --robots 3 --batch 8 "
                              "--validation-size 8 --validate-every 5 --checkpoint-every 5 --quiet ";
}  // namespace

TEST(TrainCommand, WritesARunFolderAndResumes) {
  const auto dir = test::scratch_dir("train-cli") / "run";
  const auto first = run_cli(small_run + "--steps 10 --out '" + dir.string() + "'");
  ASSERT_EQ(first.exit_code, 0) << first.err;
  for (const char* file : {"config.json", "metrics.csv", "curve.svg", "checkpoints/latest.json"})
    EXPECT_TRUE(std::filesystem::exists(dir / file)) << file;
  std::ifstream metrics(dir / "metrics.csv");
  const std::string csv{std::istreambuf_iterator<char>(metrics), {}};
  EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 11);  // header + one row per step
  EXPECT_EQ(csv.rfind("step,mean_cost,", 0), 0u);

  // Without --resume the run is not overwritten.
  const auto again = run_cli(small_run + "--steps 10 --out '" + dir.string() + "'");
  EXPECT_EQ(again.exit_code, 2);
  EXPECT_NE(again.err.find("already holds a training run"), std::string::npos) << again.err;

  const auto resumed = run_cli("train --resume --steps 15 --quiet --out '" + dir.string() + "'");
  ASSERT_EQ(resumed.exit_code, 0) << resumed.err;
  EXPECT_NE(resumed.out.find("step 15"), std::string::npos) << resumed.out;

  // The run folder is an allocator for solve.
  const auto solved = run_cli("solve --random 15 --seed 2 --robots 3 --json --agent '" + dir.string() + "'");
  ASSERT_EQ(solved.exit_code, 0) << solved.err;
  const auto j = nlohmann::json::parse(solved.out);
  EXPECT_EQ(routed(j), 15);
  const auto sampled = run_cli("solve --random 15 --seed 2 --robots 3 --json --samples 8 --agent '" + dir.string() + "'");
  ASSERT_EQ(sampled.exit_code, 0) << sampled.err;
  EXPECT_LE(nlohmann::json::parse(sampled.out)["cost"].get<double>(), j["cost"].get<double>() * 1.5);
  std::filesystem::remove_all(dir.parent_path());
}

TEST(TrainCommand, OnTheWarehouseMapWithGridDistancesThenSolvesItsScenario) {
  const auto dir = test::scratch_dir("train-map") / "run";
  const std::string warehouse = test::source_file("docs/scenarios/warehouse.json").string();
  const auto trained = run_cli("train --agent mlp --agent-option hidden=16 --waypoints 17 --batch 8 --validation-size 8 "
                               "--validate-every 5 --checkpoint-every 5 --quiet --steps 5 --scenario '" + warehouse +
                               "' --distance grid --site-spacing 2 --out '" + dir.string() + "'");
  ASSERT_EQ(trained.exit_code, 0) << trained.err;
  std::ifstream config(dir / "config.json");
  const auto c = nlohmann::json::parse(config);
  EXPECT_EQ(c["distance"], "grid");
  EXPECT_EQ(c["site_spacing"], 2.0);
  EXPECT_EQ(c["scenario"], warehouse);  // absolute, so the run resumes from anywhere

  const auto solved = run_cli("solve --scenario '" + warehouse + "' --distance grid --json --agent '" + dir.string() + "'");
  ASSERT_EQ(solved.exit_code, 0) << solved.err;
  EXPECT_EQ(routed(nlohmann::json::parse(solved.out)), 17);

  const auto resumed = run_cli("train --resume --steps 6 --quiet --out '" + dir.string() + "'");
  ASSERT_EQ(resumed.exit_code, 0) << resumed.err;

  // From the docks: trained with them, solved and rolled out with them.
  const auto docked = dir.parent_path() / "docked";
  const auto from_docks = run_cli("train --agent mlp --agent-option hidden=16 --waypoints 17 --batch 8 "
                                  "--validation-size 8 --steps 3 --scenario '" + warehouse +
                                  "' --distance grid --site-spacing 2 --from-starts --out '" + docked.string() + "'");
  ASSERT_EQ(from_docks.exit_code, 0) << from_docks.err;
  // Not quiet: the map's distances show progress (plain lines in a log) before the first step.
  const auto distances = from_docks.err.find("map distances");
  ASSERT_NE(distances, std::string::npos) << from_docks.err;
  EXPECT_NE(from_docks.err.find("map distances done in"), std::string::npos) << from_docks.err;
  EXPECT_LT(distances, from_docks.err.find("train mlp")) << from_docks.err;
  const auto plan_file = dir.parent_path() / "plan.json";
  const auto docked_plan = run_cli("solve --scenario '" + warehouse + "' --from-starts --distance grid --json --agent '" +
                                   docked.string() + "'");
  ASSERT_EQ(docked_plan.exit_code, 0) << docked_plan.err;
  std::ofstream(plan_file) << docked_plan.out;
  const auto rolled = run_cli("rollout --scenario '" + warehouse + "' --plan '" + plan_file.string() + "' --json");
  ASSERT_EQ(rolled.exit_code, 0) << rolled.err;
  EXPECT_TRUE(nlohmann::json::parse(rolled.out)["all_visited"].get<bool>());
  std::filesystem::remove_all(dir.parent_path());
}

TEST(TrainCommand, BadMapSettingsExitTwoNamingTheProblem) {
  const auto dir = test::scratch_dir("train-map-bad");
  const std::string warehouse = test::source_file("docs/scenarios/warehouse.json").string();
  const auto no_map = run_cli(small_run + "--steps 5 --distance grid --out '" + (dir / "a").string() + "'");
  EXPECT_EQ(no_map.exit_code, 2);
  EXPECT_NE(no_map.err.find("--distance grid needs --scenario FILE"), std::string::npos) << no_map.err;
  const auto unknown = run_cli(small_run + "--steps 5 --scenario '" + warehouse + "' --distance manhattan --out '" +
                               (dir / "b").string() + "'");
  EXPECT_EQ(unknown.exit_code, 2);
  EXPECT_NE(unknown.err.find("--distance must be euclidean or grid"), std::string::npos) << unknown.err;
  EXPECT_EQ(run_cli(small_run + "--steps 5 --site-spacing 2 --out '" + (dir / "c").string() + "'").exit_code, 2);
  EXPECT_EQ(run_cli(small_run + "--steps 5 --from-starts --out '" + (dir / "e").string() + "'").exit_code, 2);
  const auto wrong_k = run_cli("train --agent mlp --steps 5 --robots 2 --quiet --from-starts --scenario '" + warehouse +
                               "' --site-spacing 2 --out '" + (dir / "f").string() + "'");
  EXPECT_EQ(wrong_k.exit_code, 2);
  EXPECT_NE(wrong_k.err.find("the map has 3 docks, --robots is 2"), std::string::npos) << wrong_k.err;
  const auto missing = run_cli(small_run + "--steps 5 --scenario '" + (dir / "nope.json").string() + "' --out '" +
                               (dir / "d").string() + "'");
  EXPECT_EQ(missing.exit_code, 2);
  EXPECT_NE(missing.err.find("nope.json"), std::string::npos) << missing.err;
  EXPECT_FALSE(std::filesystem::exists(dir / "d" / "config.json"));
  std::filesystem::remove_all(dir);
}

TEST(TrainCommand, BadInputExitsTwo) {
  const auto dir = test::scratch_dir("train-bad");
  EXPECT_EQ(run_cli(small_run + "--steps 0 --out '" + (dir / "a").string() + "'").exit_code, 2);
  EXPECT_EQ(run_cli("train --agent nope --steps 5 --quiet --out '" + (dir / "b").string() + "'").exit_code, 2);
  EXPECT_EQ(run_cli(small_run + "--agent-option width=3 --steps 5 --out '" + (dir / "c").string() + "'").exit_code, 2);
  EXPECT_EQ(run_cli("train --resume --steps 5 --quiet --out '" + (dir / "missing").string() + "'").exit_code, 2);
  const auto agent = run_cli("solve --random 10 --robots 3 --agent no-such-model");
  EXPECT_EQ(agent.exit_code, 2);
  EXPECT_NE(agent.err.find("no-such-model"), std::string::npos) << agent.err;
  // A checkpoint for K=3 cannot allocate to 4 robots.
  ASSERT_EQ(run_cli(small_run + "--steps 5 --out '" + (dir / "k3").string() + "'").exit_code, 0);
  const auto wrong_k = run_cli("solve --random 10 --robots 4 --agent '" + (dir / "k3").string() + "'");
  EXPECT_EQ(wrong_k.exit_code, 2);
  EXPECT_NE(wrong_k.err.find("3 robots"), std::string::npos) << wrong_k.err;
  // A truncated agent checkpoint file.
  const auto ckpt = dir / "k3" / "checkpoints" / "step-0000005.agent";
  std::filesystem::resize_file(ckpt, 100);
  EXPECT_EQ(run_cli("solve --random 10 --robots 3 --agent '" + ckpt.string() + "'").exit_code, 2);
  std::filesystem::remove_all(dir);
}

TEST(AgentsCommand, ListsAgentsWithTheirOptions) {
  const auto r = run_cli("agents");
  EXPECT_EQ(r.exit_code, 0);
  for (const char* text : {"mlp", "moe", "hidden=128", "experts=3"})
    EXPECT_NE(r.out.find(text), std::string::npos) << text;
}

TEST(TrainCommand, ResumeRefusesAnotherValueForARecordedFlag) {
  const auto dir = test::scratch_dir("train-resume-flags") / "run";
  ASSERT_EQ(run_cli(small_run + "--steps 5 --lr 0.002 --out '" + dir.string() + "'").exit_code, 0);
  for (const std::string flag : {"--lr 0.01", "--robots 4", "--agent moe", "--waypoints 20", "--agent-option hidden=8"}) {
    const auto r = run_cli("train --resume --steps 10 --quiet " + flag + " --out '" + dir.string() + "'");
    EXPECT_EQ(r.exit_code, 2) << flag;
    EXPECT_NE(r.err.find(flag.substr(0, flag.find(' '))), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("only --steps and --threads may change"), std::string::npos) << r.err;
  }
  // The same values, or the two that may change, are fine.
  const auto same = run_cli("train --resume --steps 10 --threads 2 --quiet --lr 0.002 --robots 3 --out '" + dir.string() + "'");
  EXPECT_EQ(same.exit_code, 0) << same.err;
  std::filesystem::remove_all(dir.parent_path());
}

// --init-from: a run starts from another run's weights (the same agent, here
// with more inputs), records where they came from, resumes with them, and a
// source that does not fit is exit 2 before any run folder is made.
TEST(TrainCommand, InitFromStartsFromAnotherRunsWeights) {
  const auto dir = test::scratch_dir("train-init-from");
  const std::string fleet = "train --agent fleet --agent-option dim=8,heads=2,ff=8,layers=1,robot_layers=1 "
                            "--waypoints 12 --robots 2:3 --batch 4 --validation-size 4 --validate-every 2 "
                            "--checkpoint-every 2 --quiet ";
  ASSERT_EQ(run_cli(fleet + "--steps 2 --out '" + (dir / "source").string() + "'").exit_code, 0);
  const auto warm = run_cli(fleet + "--agent-option seeds=kmeans --steps 2 --init-from '" + (dir / "source").string() +
                            "' --out '" + (dir / "warm").string() + "'");
  ASSERT_EQ(warm.exit_code, 0) << warm.err;
  const auto config = nlohmann::json::parse(std::ifstream(dir / "warm" / "config.json"));
  EXPECT_EQ(config.at("init_from"), std::filesystem::absolute(dir / "source").string());
  std::ifstream toml(dir / "warm" / "config.toml");
  EXPECT_NE(std::string(std::istreambuf_iterator<char>(toml), {}).find("init-from = "), std::string::npos);
  const auto resumed = run_cli("train --resume --steps 4 --quiet --out '" + (dir / "warm").string() + "'");
  EXPECT_EQ(resumed.exit_code, 0) << resumed.err;
  const auto other = run_cli("train --resume --steps 6 --quiet --init-from minsum --out '" + (dir / "warm").string() + "'");
  EXPECT_EQ(other.exit_code, 2);
  EXPECT_NE(other.err.find("--init-from"), std::string::npos) << other.err;

  // Wider weights, another agent, or nothing there: exit 2 and no run folder.
  for (const std::string& source : {"'" + (dir / "source").string() + "' --agent-option dim=16",
                                    std::string("moe-n50-k3"), std::string("no-such-model")}) {
    const auto bad = run_cli(fleet + "--steps 2 --init-from " + source + " --out '" + (dir / "bad").string() + "'");
    EXPECT_EQ(bad.exit_code, 2) << source;
    EXPECT_NE(bad.err.find("mrta: error:"), std::string::npos) << bad.err;
    EXPECT_FALSE(std::filesystem::exists(dir / "bad")) << source;
  }
  std::filesystem::remove_all(dir);
}

// --init-from MODEL without --agent-option builds MODEL's architecture (here
// not the defaults), records it in config.json, and resumes with it.
TEST(TrainCommand, InitFromBuildsTheSourcesArchitectureWithoutItsOptions) {
  const auto dir = test::scratch_dir("train-init-from-options");
  const std::string run = "train --agent fleet --waypoints 12 --robots 2:3 --batch 4 --validation-size 4 "
                          "--validate-every 2 --checkpoint-every 2 --steps 2 --quiet ";
  ASSERT_EQ(run_cli(run + "--agent-option dim=8,heads=2,ff=8,layers=1,robot_layers=1 --out '" +
                    (dir / "source").string() + "'")
                .exit_code,
            0);
  const auto warm = run_cli(run + "--init-from '" + (dir / "source").string() + "' --out '" + (dir / "warm").string() + "'");
  ASSERT_EQ(warm.exit_code, 0) << warm.err;
  const auto options = nlohmann::json::parse(std::ifstream(dir / "warm" / "config.json")).at("agent_options");
  EXPECT_EQ(options.at("dim"), "8");
  EXPECT_EQ(options.at("layers"), "1");
  const auto resumed = run_cli("train --resume --steps 4 --quiet --out '" + (dir / "warm").string() + "'");
  EXPECT_EQ(resumed.exit_code, 0) << resumed.err;
  std::filesystem::remove_all(dir);
}

TEST(TrainCommand, ARunFoldersConfigTomlRepeatsTheRun) {
  const auto dir = test::scratch_dir("train-config");
  ASSERT_EQ(run_cli("train --agent fleet --agent-option dim=8 --agent-option heads=2 --agent-option ff=8 --waypoints 10:12 "
                    "--robots 2:3 --objective max --depot first --baseline instance --samples-per-instance 2 --batch 4 "
                    "--lr-schedule cosine --validation-size 4 --validate-every 3 --steps 6 --quiet --out '" +
                    (dir / "a").string() + "'")
                .exit_code,
            0);
  const auto again = run_cli("train --config '" + (dir / "a" / "config.toml").string() + "' --quiet --out '" +
                             (dir / "b").string() + "'");
  ASSERT_EQ(again.exit_code, 0) << again.err;
  auto without_time = [](const std::filesystem::path& csv) {
    std::ifstream in(csv);
    std::string line, kept;
    while (std::getline(in, line)) {
      // Drop steps_per_second, the 11th column: everything else must repeat.
      std::vector<std::string> fields;
      std::stringstream split(line);
      for (std::string f; std::getline(split, f, ',');) fields.push_back(f);
      if (fields.size() > 10) fields.erase(fields.begin() + 10);
      for (const auto& f : fields) kept += f + ",";
      kept += "\n";
    }
    return kept;
  };
  EXPECT_EQ(without_time(dir / "a" / "metrics.csv"), without_time(dir / "b" / "metrics.csv"));
  // A flag on the command line overrides the file; an unknown key is an error naming it.
  const auto longer = run_cli("train --config '" + (dir / "a" / "config.toml").string() + "' --steps 7 --quiet --out '" +
                              (dir / "c").string() + "'");
  ASSERT_EQ(longer.exit_code, 0) << longer.err;
  EXPECT_NE(longer.out.find("step 7"), std::string::npos);
  std::ofstream(dir / "bad.toml") << "agent = \"mlp\"\nlearning-rate = 0.1\n";
  const auto bad = run_cli("train --config '" + (dir / "bad.toml").string() + "' --quiet --out '" + (dir / "d").string() + "'");
  EXPECT_EQ(bad.exit_code, 2);
  EXPECT_NE(bad.err.find("learning-rate"), std::string::npos) << bad.err;
  EXPECT_FALSE(std::filesystem::exists(dir / "d"));
  std::filesystem::remove_all(dir);
}

TEST(TrainCommand, AnAgentFolderAllocatesWithItsBestWeightsAndSaysSo) {
  const auto dir = test::scratch_dir("train-best") / "run";
  ASSERT_EQ(run_cli(small_run + "--steps 5 --out '" + dir.string() + "'").exit_code, 0);
  const auto solved = run_cli("solve --random 15 --seed 2 --robots 3 --agent '" + dir.string() + "'");
  ASSERT_EQ(solved.exit_code, 0) << solved.err;
  EXPECT_NE(solved.err.find("best.agent"), std::string::npos) << solved.err;
  const auto step = run_cli("solve --random 15 --seed 2 --robots 3 --agent '" +
                            (dir / "checkpoints" / "step-0000005.agent").string() + "'");
  EXPECT_EQ(step.exit_code, 0) << step.err;
  std::filesystem::remove_all(dir.parent_path());
}

}  // namespace mrta

namespace mrta {

namespace {
// Starts `mrta train ...` (the built binary, output discarded) in a child process; returns its pid.
pid_t start_training(const std::vector<std::string>& args) {
  const pid_t child = ::fork();
  if (child == 0) {
    const int null = ::open("/dev/null", O_WRONLY);
    ::dup2(null, 1);
    ::dup2(null, 2);
    std::vector<char*> argv = {const_cast<char*>(MRTA_CLI_PATH), const_cast<char*>("train")};
    for (const auto& a : args) argv.push_back(const_cast<char*>(a.c_str()));
    argv.push_back(nullptr);
    ::execv(MRTA_CLI_PATH, argv.data());
    ::_exit(127);
  }
  return child;
}

// metrics.csv without its wall-clock column (steps_per_second), line by line.
std::vector<std::string> metrics_without_clock(const std::filesystem::path& path) {
  std::ifstream in(path);
  std::string header, line;
  std::getline(in, header);
  std::vector<std::string> columns;
  std::stringstream names(header);
  for (std::string name; std::getline(names, name, ',');) columns.push_back(name);
  std::vector<std::string> rows;
  while (std::getline(in, line)) {
    std::stringstream fields(line);
    std::string row, field;
    for (std::size_t c = 0; std::getline(fields, field, ','); ++c)
      if (columns[c] != "steps_per_second") row += field + ",";
    rows.push_back(row);
  }
  return rows;
}
}  // namespace

// A real kill -9 while the first steps run: a second `mrta train` into the folder is refused while
// the first lives; after the kill, --resume starts from step 0 and retraces a straight run exactly.
TEST(TrainCommand, KilledBeforeItsFirstCheckpointTheRunResumesFromStepZero) {
  const auto dir = test::scratch_dir("train-killed");
  const std::string out = (dir / "run").string();
  const std::vector<std::string> args = {"--agent", "mlp", "--agent-option", "hidden=16", "--waypoints", "15",
                                         "--batch", "8", "--validation-size", "8", "--validate-every", "5",
                                         "--checkpoint-every", "100000", "--steps", "100000", "--quiet",
                                         "--threads", "1", "--out", out};
  const pid_t child = start_training(args);
  const auto until = std::chrono::steady_clock::now() + std::chrono::seconds(60);
  while (!std::filesystem::exists(dir / "run" / "config.json") && std::chrono::steady_clock::now() < until)
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  ASSERT_TRUE(std::filesystem::exists(dir / "run" / "config.json"));
  const auto second = run_cli(small_run + "--steps 5 --out '" + out + "'");
  EXPECT_EQ(second.exit_code, 2);
  EXPECT_NE(second.err.find(out + ": in use by another training run (pid " + std::to_string(child) + ")"), std::string::npos)
      << second.err;
  ::kill(child, SIGKILL);
  ::waitpid(child, nullptr, 0);
  EXPECT_FALSE(std::filesystem::exists(dir / "run" / "checkpoints" / "latest.json"));
  std::ofstream(dir / "run" / ("metrics.csv.tmp." + std::to_string(child) + ".7")) << "half a file";  // as a kill mid-write leaves

  const auto resumed = run_cli("train --resume --steps 12 --quiet --out '" + out + "'");
  ASSERT_EQ(resumed.exit_code, 0) << resumed.err;
  EXPECT_FALSE(std::filesystem::exists(dir / "run" / ("metrics.csv.tmp." + std::to_string(child) + ".7")));
  std::string straight = "train";  // the same run, 12 steps without a kill
  for (std::size_t i = 0; i < args.size(); ++i)
    straight += " '" + (i > 0 && args[i - 1] == "--steps" ? std::string("12")
                        : args[i] == out                  ? (dir / "straight").string()
                                                          : args[i]) +
                "'";
  ASSERT_EQ(run_cli(straight).exit_code, 0);
  EXPECT_EQ(metrics_without_clock(dir / "run" / "metrics.csv"), metrics_without_clock(dir / "straight" / "metrics.csv"));
  EXPECT_EQ(metrics_without_clock(dir / "run" / "metrics.csv").size(), 12u);
  std::filesystem::remove_all(dir);
}

}  // namespace mrta
