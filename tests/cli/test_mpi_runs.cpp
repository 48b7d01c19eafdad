// mrta train and mrta bench under mpirun, as a cluster runs them: the same
// bits as the plain run on 2 and 3 ranks, resume on another rank count, and a
// failing rank ending the job with exit code 2 and its message on rank 0.
// Skipped when mrta was built without MPI (MRTA_MPI) or mpirun is missing.
#include <fmt/format.h>
#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include "test_support.hpp"

namespace mrta {
namespace {

namespace fs = std::filesystem;

std::string mpirun(int ranks) {
  return "mpirun --allow-run-as-root --oversubscribe -np " + std::to_string(ranks) + " " + test::cli_path();
}

// Why these tests cannot run here, or "" when they can.
std::string without_mpi() {
#ifndef MRTA_MPI
  return "mrta was built without MPI (MRTA_MPI=OFF)";
#else
  return std::system("command -v mpirun >/dev/null 2>&1") == 0 ? "" : "mpirun is not installed";
#endif
}


std::string read(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

// A CSV without the columns whose names contain `drop` (wall times).
std::string csv_without(const fs::path& path, const std::string& drop) {
  std::istringstream in(read(path));
  std::string out, line;
  std::vector<bool> keep;
  while (std::getline(in, line)) {
    std::vector<std::string> fields;
    std::string field;
    bool quoted = false;
    for (char c : line) {
      if (c == '"') quoted = !quoted;
      if (c == ',' && !quoted) {
        fields.push_back(field);
        field.clear();
      } else {
        field += c;
      }
    }
    fields.push_back(field);
    if (keep.empty())
      for (const auto& name : fields) keep.push_back(name.find(drop) == std::string::npos);
    for (std::size_t i = 0; i < fields.size(); ++i)
      if (i >= keep.size() || keep[i]) out += fields[i] + ",";
    out += "\n";
  }
  return out;
}

const std::string train_args =
    " train --agent moe --agent-option hidden=16 --waypoints 16 --robots 3 --batch 12 --gradient-chunk 4 "
    "--samples-per-instance 2 --baseline instance --validate-every 2 --validation-size 8 --checkpoint-every 2 "
    "--seed 5 --quiet";
const std::string one_thread = " --threads 1";

TEST(MpiRuns, TrainingOnTwoAndThreeRanksIsThePlainRunBitForBit) {
  if (const std::string why = without_mpi(); !why.empty()) GTEST_SKIP() << why;
  const fs::path dir = test::scratch_dir("mpi-train");
  ASSERT_EQ(test::run_cli(train_args + one_thread + " --steps 4 --out '" + (dir / "plain").string() + "'").exit_code, 0);
  for (int ranks : {2, 3}) {
    const fs::path run = dir / std::to_string(ranks);
    // Threads inside the ranks change nothing either.
    const std::string threads = ranks == 2 ? " --threads 2" : one_thread;
    const auto result = test::run_shell(mpirun(ranks) + train_args + threads + " --steps 4 --out '" + run.string() + "'");
    ASSERT_EQ(result.exit_code, 0) << result.err;
    EXPECT_EQ(read(run / "checkpoints" / "step-0000004.agent"), read(dir / "plain" / "checkpoints" / "step-0000004.agent"));
    EXPECT_EQ(csv_without(run / "metrics.csv", "steps_per_second"), csv_without(dir / "plain" / "metrics.csv", "steps_per_second"));
    EXPECT_EQ(read(run / "validation.csv"), read(dir / "plain" / "validation.csv"));
    EXPECT_NE(read(run / "exchange.json").find("\"ranks\": " + std::to_string(ranks)), std::string::npos);
  }
}

TEST(MpiRuns, AResumeOnAnotherNumberOfRanksContinuesThePlainRun) {
  if (const std::string why = without_mpi(); !why.empty()) GTEST_SKIP() << why;
  const fs::path dir = test::scratch_dir("mpi-resume");
  ASSERT_EQ(test::run_cli(train_args + one_thread + " --steps 4 --out '" + (dir / "plain").string() + "'").exit_code, 0);
  const std::string out = " --out '" + (dir / "run").string() + "'";
  ASSERT_EQ(test::run_shell(mpirun(3) + train_args + one_thread + " --steps 2" + out).exit_code, 0);
  const auto resumed = test::run_shell(mpirun(2) + " train --resume --steps 4 --threads 1 --quiet" + out);
  ASSERT_EQ(resumed.exit_code, 0) << resumed.err;
  EXPECT_EQ(read(dir / "run" / "checkpoints" / "step-0000004.agent"),
            read(dir / "plain" / "checkpoints" / "step-0000004.agent"));
}

TEST(MpiRuns, AQuickBenchOnTwoRanksWritesThePlainRunsTable) {
  if (const std::string why = without_mpi(); !why.empty()) GTEST_SKIP() << why;
  const fs::path dir = test::scratch_dir("mpi-bench");
  const std::string args = " bench dan --quick --threads 1 --quiet --out '";
  ASSERT_EQ(test::run_cli(args + (dir / "plain").string() + "'").exit_code, 0);
  const auto result = test::run_shell(mpirun(2) + args + (dir / "2").string() + "'");
  ASSERT_EQ(result.exit_code, 0) << result.err;
  const std::string plain = csv_without(dir / "plain" / "dan.csv", "seconds");
  EXPECT_GT(std::count(plain.begin(), plain.end(), '\n'), 50);
  EXPECT_EQ(csv_without(dir / "2" / "dan.csv", "seconds"), plain);
}

TEST(MpiRuns, ARankWithABadInputEndsTheJobWithExitCodeTwoAndItsMessage) {
  if (const std::string why = without_mpi(); !why.empty()) GTEST_SKIP() << why;
  const fs::path dir = test::scratch_dir("mpi-fail");
  const std::string good = test::cli_path() + train_args + one_thread + " --steps 2 --out '" + (dir / "run").string() + "'";
  // Rank 1 alone is given a file that is not there (MPMD: one command line per rank).
  const auto result = test::run_shell("mpirun --allow-run-as-root --oversubscribe -np 1 " + good + " : -np 1 " + good +
                                      " --config '" + (dir / "missing.toml").string() + "'");
  EXPECT_EQ(result.exit_code, 2);
  EXPECT_NE(result.err.find("mrta: error: rank 1 of 2: --config"), std::string::npos) << result.err;
  EXPECT_NE(result.err.find("missing.toml"), std::string::npos) << result.err;
  EXPECT_FALSE(fs::exists(dir / "run" / "checkpoints")) << "nothing is written when a rank fails at the start";
}

TEST(MpiRuns, AfterARankIsKilledTheLatestCheckpointResumesToThePlainRun) {
  if (const std::string why = without_mpi(); !why.empty()) GTEST_SKIP() << why;
  const fs::path dir = test::scratch_dir("mpi-kill");
  const fs::path run = dir / "killed-run";
  // Long enough that the job is still running when a rank is killed after its first checkpoint
  // (latest.json, which stays; a step's own files are pruned a few steps later).
  const std::string job = mpirun(2) + train_args + one_thread + " --steps 100000 --out '" + run.string() + "'";
  const auto killed = test::run_shell("tries=0; (" + job + ") & job=$!; until [ -f '" + (run / "checkpoints" / "latest.json").string() +
                                      "' ]; do sleep 0.02; tries=$((tries + 1)); [ $tries -lt 3000 ] || break; done; "
                                      "pkill -KILL -n -f -- '--out " + run.string() + "'; wait $job");
  EXPECT_NE(killed.exit_code, 0) << "mpirun ends the job when a rank dies";
  const std::string latest = read(run / "checkpoints" / "latest.json");
  const auto at = latest.find("\"step\":");
  ASSERT_NE(at, std::string::npos) << latest;
  const int step = std::stoi(latest.substr(at + 7));
  ASSERT_GE(step, 2);
  // Resume on one plain process, two steps past the checkpoint, and compare with a straight run.
  const std::string steps = " --steps " + std::to_string(step + 2);
  const auto resumed = test::run_cli(" train --resume --threads 1 --quiet" + steps + " --out '" + run.string() + "'");
  ASSERT_EQ(resumed.exit_code, 0) << resumed.err;
  ASSERT_EQ(test::run_cli(train_args + one_thread + steps + " --out '" + (dir / "plain").string() + "'").exit_code, 0);
  const std::string name = fmt::format("step-{:07}.agent", step + 2);
  EXPECT_EQ(read(run / "checkpoints" / name), read(dir / "plain" / "checkpoints" / name));
  EXPECT_EQ(csv_without(run / "metrics.csv", "steps_per_second"), csv_without(dir / "plain" / "metrics.csv", "steps_per_second"));
}

TEST(MpiRuns, RanksStartedWithDifferentSettingsAreAnError) {
  if (const std::string why = without_mpi(); !why.empty()) GTEST_SKIP() << why;
  const fs::path dir = test::scratch_dir("mpi-mismatch");
  const std::string good = test::cli_path() + train_args + one_thread + " --steps 2 --out '" + (dir / "run").string() + "'";
  const auto result = test::run_shell("mpirun --allow-run-as-root --oversubscribe -np 1 " + good + " : -np 1 " + good +
                                      " --lr 0.5");
  EXPECT_EQ(result.exit_code, 2);
  EXPECT_NE(result.err.find("rank 1 of 2 runs another job than rank 0"), std::string::npos) << result.err;
}

TEST(MpiRuns, CommandsThatRunOnOneProcessRefuseToSpread) {
  if (const std::string why = without_mpi(); !why.empty()) GTEST_SKIP() << why;
  const auto result = test::run_shell(mpirun(2) + " solve --random 10 --robots 2");
  EXPECT_EQ(result.exit_code, 2);
  EXPECT_NE(result.err.find("mrta solve runs on one process"), std::string::npos) << result.err;
}

}  // namespace
}  // namespace mrta
