// Every family of hostile input the fuzzers found, end to end: exit code 2 and
// one line "mrta: error: <input>: <problem>", never a crash, exit 1 or a
// silently wrong answer (docs/input-limits.md).
#include <gtest/gtest.h>

#include <unistd.h>

#include <fstream>
#include <nlohmann/json.hpp>

#include "learners/run_lock.hpp"
#include "test_support.hpp"

namespace mrta {

namespace {
using test::run_cli;
namespace fs = std::filesystem;

void write(const fs::path& path, const std::string& text) { std::ofstream(path, std::ios::binary) << text; }

// Exit 2 with exactly one line on stderr, "mrta: error: ...", containing `part`.
void expect_exit_2(const std::string& args, const std::string& part) {
  const auto r = run_cli(args);
  EXPECT_EQ(r.exit_code, 2) << args << "\nstderr: " << r.err;
  EXPECT_EQ(r.err.rfind("mrta: error: ", 0), 0u) << args << "\nstderr: " << r.err;
  EXPECT_EQ(r.err.find('\n'), r.err.size() - 1) << args << "\nstderr: " << r.err;
  EXPECT_NE(r.err.find(part), std::string::npos) << args << "\nstderr: " << r.err;
}

class InputLimits : public ::testing::Test {
 protected:
  fs::path dir = test::scratch_dir("input-limits");
  void TearDown() override { fs::remove_all(dir); }
  std::string file(const std::string& name, const std::string& content) {
    write(dir / name, content);
    return "'" + (dir / name).string() + "'";
  }
};

TEST_F(InputLimits, HugeOrTinyCoordinatesInEveryInstanceFormat) {
  expect_exit_2("solve --robots 2 --json --instance " + file("c.csv", "x,y\n1e308,0\n1,1\n2,0\n3,5\n"),
                "c.csv line 2: x 1e+308 is out of range (|value| <= 1e+150)");
  expect_exit_2("solve --robots 2 --json --instance " + file("c.json", R"({"waypoints": [[0, 0], [1, 1], [1e155, 0]]})"),
                "c.json: waypoints[2] x 1e+155 is out of range");
  expect_exit_2("solve --robots 2 --json --instance " +
                    file("c.tsp", "NAME: c\nTYPE: TSP\nDIMENSION: 3\nEDGE_WEIGHT_TYPE: EUC_2D\nNODE_COORD_SECTION\n"
                                  "1 0 0\n2 1 1\n3 -1e300 0\nEOF\n"),
                "c.tsp line 8: x coordinate -1e+300 is out of range");
  expect_exit_2("solve --robots 2 --json --instance " + file("tiny.csv", "0,0\n1e-300,0\n0,1e-300\n1e-300,1e-300\n"),
                "tiny.csv: the points span only 1e-300");
  expect_exit_2("solve --robots 2 --instance " + file("h.csv", "x,yy\n1,2\n3,4\n"), "h.csv line 1: header 'x,yy' is not x,y");
}

// However long a quoted field or a file name, the message stays one line of at most 1000 bytes.
TEST_F(InputLimits, EveryMessageIsOneShortLine) {
  const std::string long_type(100'000, 'E');
  expect_exit_2("solve --robots 2 --instance " +
                    file("t.tsp", "NAME: t\nTYPE: TSP\nDIMENSION: 3\nEDGE_WEIGHT_TYPE: " + long_type + "\n"),
                "t.tsp line 4: EDGE_WEIGHT_TYPE 'EEEE");
  const auto r = run_cli("solve --robots 2 --instance " +
                         file("u.tsp", "NAME: t\nTYPE: TSP\nDIMENSION: 3\nEDGE_WEIGHT_TYPE: " + long_type + "\n"));
  EXPECT_LE(r.err.size(), std::string("mrta: error: \n").size() + 1000) << r.err.size();
  expect_exit_2("solve --robots 2 --instance '" + (dir / "line\nbreak.csv").string() + "'", "line break.csv: cannot open");
}

TEST_F(InputLimits, StartsFilesAreCheckedBeforeAnyPlanner) {
  expect_exit_2("solve --random 30 --seed 1 --robots 3 --starts " + file("s.csv", "0,0\n1,1e308\n2,2\n"),
                "s.csv line 2: y 1e+308 is out of range");
  expect_exit_2("solve --random 30 --seed 1 --robots 3 --starts " + file("s.json", "[[0, 0], [1, 1], [2, 1e200]]"),
                "s.json: starts[2] y 1e+200 is out of range");
  expect_exit_2("solve --random 30 --seed 1 --robots 3 --starts " + file("k.json", "[[0, 0], [1, 1], [2, 2], [3, 3]]"),
                "4 start positions given for 3 robots");
  expect_exit_2("solve --random 30 --seed 1 --robots 3 --starts " + file("d.json", std::string(5000, '[')),
                "d.json: JSON nested deeper than 64 levels");
}

TEST_F(InputLimits, AnInvalidUtf8NameIsReplacedInJsonOutput) {
  // A JSON file's own invalid UTF-8 is refused by the parser: a clear error, not exit 1.
  expect_exit_2("solve --robots 2 --json --instance " +
                    file("latin1.json", "{\"name\": \"caf\xE9\", \"waypoints\": [[0, 0], [1, 1], [2, 0]]}"),
                "latin1.json: invalid JSON");
  // A TSPLIB NAME is taken as it is, and replaced (U+FFFD) in the JSON printed.
  const auto t = run_cli("solve --robots 2 --json --instance " +
                         file("latin1.tsp", "NAME: caf\xE9\nTYPE: TSP\nDIMENSION: 3\nEDGE_WEIGHT_TYPE: EUC_2D\n"
                                            "NODE_COORD_SECTION\n1 0 0\n2 1 1\n3 2 0\nEOF\n"));
  ASSERT_EQ(t.exit_code, 0) << t.err;
  EXPECT_EQ(nlohmann::json::parse(t.out)["instance"], "caf\xEF\xBF\xBD");
}

TEST_F(InputLimits, SizesFromTheCommandLine) {
  expect_exit_2("train --agent mlp --waypoints 2147483647 --steps 1 --quiet --out '" + (dir / "a").string() + "'",
                "--waypoints must be in 1..5000 (got 2147483647)");
  expect_exit_2("train --agent mlp --batch 2147483647 --steps 1 --quiet --out '" + (dir / "b").string() + "'",
                "--batch must be at most 4096 (got 2147483647)");
  EXPECT_FALSE(fs::exists(dir / "a"));
  EXPECT_FALSE(fs::exists(dir / "b"));
  expect_exit_2("solve --random 2147483647 --robots 3", "2147483647 is more than 10000000");
  expect_exit_2("generate --random 2147483647 --out '" + (dir / "g.json").string() + "'", "is more than 10000000");
  // Distances have no cap (computed on the fly beyond DistanceMatrix::dense_limit), a dense eigensolver has.
  expect_exit_2("solve --random 40000 --robots 3 --allocator spectral", "40000 waypoints exceed the limit of 3000");
  expect_exit_2("solve --random 50 --robots 3 --samples 2147483647", "--samples 2147483647: at most 100000");
  expect_exit_2("train --agent mlp --threads 2147483647 --steps 1 --quiet --out '" + (dir / "c").string() + "'",
                "--threads 2147483647: at most 1024 threads");
  EXPECT_FALSE(fs::exists(dir / "c"));
}

TEST_F(InputLimits, AnUnwritableOutIsExitTwo) {
  write(dir / "file", "x");
  const std::string under_file = "'" + (dir / "file" / "run").string() + "'";
  expect_exit_2("train --agent mlp --agent-option hidden=4 --waypoints 10 --batch 4 --validation-size 4 --steps 1 --quiet --out " +
                    under_file,
                "cannot create the folder");
  expect_exit_2("generate --random 10 --out " + under_file, "file/run");
}

TEST_F(InputLimits, RunFoldersAreLockedAndTheirFilesChecked) {
  const std::string run = "train --agent mlp --agent-option hidden=4 --waypoints 10 --batch 4 --validation-size 4 "
                          "--checkpoint-every 2 --quiet --out '" + (dir / "run").string() + "'";
  {
    const RunLock holder(dir / "run");  // a training run in progress
    expect_exit_2(run + " --steps 2", (dir / "run").string() + ": in use by another training run (pid " +
                                          std::to_string(::getpid()) + ")");
  }
  ASSERT_EQ(run_cli(run + " --steps 2").exit_code, 0);
  write(dir / "run" / "checkpoints" / "latest.json",
        R"({"step": "2", "agent": "step-0000002.agent", "state": "step-0000002.state"})");
  expect_exit_2("train --resume --steps 4 --quiet --out '" + (dir / "run").string() + "'",
                "latest.json: \"step\" is \"2\", expected a step number");
  write(dir / "run" / "checkpoints" / "latest.json",
        R"({"step": 2, "agent": "step-0000002.agent", "state": "step-0000002.state"})");
  std::ifstream in(dir / "run" / "config.json");
  nlohmann::json config = nlohmann::json::parse(in);
  config["waypoints"] = 2147483647;  // a hand-edited config's size is bounded like the flag's
  write(dir / "run" / "config.json", config.dump());
  expect_exit_2("train --resume --steps 4 --quiet --out '" + (dir / "run").string() + "'",
                "--waypoints must be in 1..5000 (got 2147483647)");
  write(dir / "run" / "config.json", "{\"agent\": \"mlp\", \"waypoints\": \"ten\"}");
  expect_exit_2("train --resume --steps 4 --quiet --out '" + (dir / "run").string() + "'", "config.json");
  // A fresh start never writes into a checkpointed run, not even its lock file.
  fs::remove(dir / "run" / ".lock");
  expect_exit_2(run + " --steps 2", "already holds a training run");
  EXPECT_FALSE(fs::exists(dir / "run" / ".lock"));
}

TEST_F(InputLimits, PlansForTheFleetAreCheckedIndexByIndex) {
  const std::string scenario = file("room.json", R"({"workspace": {"width": 6, "height": 3},
    "robots": [{"x": 1, "y": 1}, {"x": 1, "y": 2}], "waypoints": [{"x": 3, "y": 1.5}, {"x": 5, "y": 1.5}]})");
  const std::string out = " --out '" + (dir / "nav2").string() + "'";
  expect_exit_2("export nav2 --scenario " + scenario + " --plan " + file("twice.json", R"({"routes": [[0, 1], [1]]})") + out,
                "twice.json: waypoint 1 is on route 0 and again on route 1");
  expect_exit_2("export nav2 --scenario " + scenario + " --plan " + file("far.json", R"({"routes": [[0], [1e30]]})") + out,
                "far.json: routes[1][0] is not a whole number");
  expect_exit_2("export nav2 --scenario " + scenario + " --plan " + file("big.json", R"({"routes": [[0], [4000000000]]})") + out,
                "big.json: routes[1][0] = 4000000000 is outside the waypoints 0..1");
  EXPECT_FALSE(fs::exists(dir / "nav2"));
}

// A yaw of 1e41 degrees once aborted the rollout in a Box2D assertion.
TEST_F(InputLimits, ScenarioAnglesAreBoundedAndReduced) {
  const std::string scenario = file("yaw.json", R"({"workspace": {"width": 6, "height": 3},
    "robots": [{"x": 1, "y": 1.5, "yaw_deg": 99990}], "waypoints": [{"x": 3, "y": 1.5}, {"x": 5, "y": 1.5}]})");
  const auto plan = run_cli("solve --scenario " + scenario + " --from-starts --json");
  ASSERT_EQ(plan.exit_code, 0) << plan.err;
  write(dir / "plan.json", plan.out);
  const auto r = run_cli("rollout --scenario " + scenario + " --plan '" + (dir / "plan.json").string() + "' --json");
  EXPECT_EQ(r.exit_code, 0) << r.err;
  const std::string huge = file("huge.json", R"({"workspace": {"width": 6, "height": 3},
    "robots": [{"x": 1, "y": 1.5, "yaw_deg": 1e41}], "waypoints": [{"x": 3, "y": 1.5}]})");
  expect_exit_2("solve --scenario " + huge, "huge.json: robots[0]: \"yaw_deg\" is 1e+41, outside ±1e+06");
  expect_exit_2("rollout --scenario " + huge + " --plan '" + (dir / "plan.json").string() + "'",
                "huge.json: robots[0]: \"yaw_deg\" is 1e+41, outside ±1e+06");
}

}  // namespace
}  // namespace mrta
