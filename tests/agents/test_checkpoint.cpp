#include <gtest/gtest.h>

#include <chrono>
#include <fstream>

#include "agent_testing.hpp"
#include "agents/checkpoint.hpp"
#include "agents/registry.hpp"
#include "env/error.hpp"
#include "test_support.hpp"

namespace mrta {

namespace {

std::string slurp(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), {}};
}

void spit(const std::filesystem::path& path, const std::string& bytes) {
  std::ofstream(path, std::ios::binary) << bytes;
}

class AgentCheckpoint : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = test::scratch_dir("checkpoint");
    file_ = dir_ / "mlp.ckpt";
    agent_ = make_agent("mlp", {2, 3}, {{"hidden", "4"}}, 1);
    agent_->save(file_);
    Pcg64 rng(2);
    obs_ = test::random_observation(2, 5, 2, rng);
    logits_ = agent_->forward(obs_).data;
  }
  void TearDown() override { std::filesystem::remove_all(dir_); }

  // Loading `path` into `agent` (or, with no agent, load_agent) fails with an
  // mrta::Error naming the file and containing `detail`; the agent is unchanged.
  void expect_rejected(const std::filesystem::path& path, const std::string& detail, Agent* agent = nullptr) {
    Agent& target = agent ? *agent : *agent_;
    const RowMatrix before = target.forward(obs_).data;
    for (const bool into_agent : {true, false}) {
      if (!into_agent && agent) continue;
      try {
        if (into_agent)
          target.load(path);
        else
          load_agent(path);
        ADD_FAILURE() << path << " loaded";
      } catch (const Error& e) {
        const std::string message = e.what();
        EXPECT_NE(message.find(path.string()), std::string::npos) << message;
        EXPECT_NE(message.find(detail), std::string::npos) << message;
      }
    }
    EXPECT_EQ(target.forward(obs_).data, before);
  }

  std::filesystem::path dir_, file_;
  std::unique_ptr<Agent> agent_;
  Batch obs_;
  RowMatrix logits_;
};

}  // namespace

TEST_F(AgentCheckpoint, StartsWithMagicAndAReadableHeader) {
  const std::string bytes = slurp(file_);
  EXPECT_EQ(bytes.substr(0, 8), "MRTAAGNT");
  EXPECT_NE(bytes.find("\"agent\":\"mlp\""), std::string::npos);
  EXPECT_NE(bytes.find("\"hidden\":\"4\""), std::string::npos);
  EXPECT_NE(bytes.find("mlp.layer1.bias"), std::string::npos);
}

TEST_F(AgentCheckpoint, SameAgentSameBytesAndOverwritesLeaveOneFile) {
  const std::string first = slurp(file_);
  make_agent("mlp", {2, 3}, {{"hidden", "4"}}, 1)->save(file_);
  EXPECT_EQ(slurp(file_), first);
  make_agent("mlp", {2, 3}, {{"hidden", "4"}}, 2)->save(file_);
  EXPECT_NE(slurp(file_), first);
  int entries = 0;
  for ([[maybe_unused]] const auto& entry : std::filesystem::directory_iterator(dir_)) ++entries;
  EXPECT_EQ(entries, 1);
}

TEST_F(AgentCheckpoint, LoadAgentRebuildsNameDimsAndOptions) {
  const auto loaded = load_agent(file_);
  EXPECT_EQ(loaded->name(), "mlp");
  EXPECT_EQ(loaded->dims().robots, 3);
  EXPECT_EQ(loaded->options(), agent_->options());
  EXPECT_EQ(loaded->forward(obs_).data, logits_);
}

TEST_F(AgentCheckpoint, MissingFileOrFolderIsAnError) {
  expect_rejected(dir_ / "absent.ckpt", "no such file");
  expect_rejected(dir_, "folder");
}

TEST_F(AgentCheckpoint, EveryTruncationIsAnError) {
  const std::string bytes = slurp(file_);
  const auto cut = dir_ / "cut.ckpt";
  spit(cut, "");
  expect_rejected(cut, "empty file");
  for (std::size_t length = 1; length < bytes.size(); ++length) {
    spit(cut, bytes.substr(0, length));
    SCOPED_TRACE("length " + std::to_string(length));
    expect_rejected(cut, "truncated");
  }
}

TEST_F(AgentCheckpoint, TrailingBytesAreAnError) {
  const auto longer = dir_ / "longer.ckpt";
  spit(longer, slurp(file_) + "extra");
  expect_rejected(longer, "bytes of parameter values");
}

TEST_F(AgentCheckpoint, ForeignFilesAreErrors) {
  const auto foreign = dir_ / "foreign.bin";
  for (std::uint64_t seed = 1; seed <= 20; ++seed) {
    Pcg64 rng(seed);
    std::string bytes(rng.below(400), '\0');
    for (char& c : bytes) c = static_cast<char>(rng.below(256));
    spit(foreign, bytes);
    expect_rejected(foreign, "not an mrta agent checkpoint");
  }
  const auto json = dir_ / "agent.json";
  spit(json, R"({"agent": "mlp", "features": 2, "robots": 3})");
  expect_rejected(json, "not an mrta agent checkpoint");
}

TEST_F(AgentCheckpoint, DamagedHeaderIsAnError) {
  std::string bytes = slurp(file_);
  const auto bad = dir_ / "bad.ckpt";
  bytes[20] = '[';  // the header's opening brace
  spit(bad, bytes);
  expect_rejected(bad, "bad checkpoint header");

  bytes = slurp(file_);
  bytes[8] = 2;  // format version 2
  spit(bad, bytes);
  expect_rejected(bad, "version 2");

  bytes = slurp(file_);
  bytes.replace(bytes.find("\"robots\""), 8, "\"robot_\"");
  spit(bad, bytes);
  expect_rejected(bad, "robots");
}

TEST_F(AgentCheckpoint, WrongAgentIsAnError) {
  const auto moe = make_agent("moe", {2, 3}, {{"hidden", "4"}}, 1);
  expect_rejected(file_, "holds agent 'mlp', not 'moe'", moe.get());

  std::string bytes = slurp(file_);
  bytes.replace(bytes.find("\"mlp\""), 5, "\"xyz\"");
  const auto unknown = dir_ / "unknown.ckpt";
  spit(unknown, bytes);
  try {
    load_agent(unknown);
    ADD_FAILURE() << "loaded an unknown agent";
  } catch (const Error& e) {
    const std::string message = e.what();
    EXPECT_NE(message.find(unknown.string()), std::string::npos) << message;
    EXPECT_NE(message.find("unknown agent 'xyz'"), std::string::npos) << message;
    EXPECT_NE(message.find("mlp"), std::string::npos) << message;
  }
}

TEST_F(AgentCheckpoint, WrongShapesAreErrors) {
  const auto four_robots = make_agent("mlp", {2, 4}, {{"hidden", "4"}}, 1);
  expect_rejected(file_, "robots=3; this agent has features=2, robots=4", four_robots.get());
  const auto wider = make_agent("mlp", {2, 3}, {{"hidden", "5"}}, 1);
  expect_rejected(file_, "parameter mlp.layer0.weight is 2×4 in the checkpoint, 2×5 in this agent", wider.get());
  const auto deeper = make_agent("mlp", {2, 3}, {{"hidden", "4"}, {"layers", "2"}}, 1);
  expect_rejected(file_, "checkpoint has 4 parameters, this agent 6", deeper.get());

  std::string bytes = slurp(file_);
  bytes.replace(bytes.find("mlp.layer0.bias"), 15, "mlp.layer0.bia_");
  const auto renamed = dir_ / "renamed.ckpt";
  spit(renamed, bytes);
  expect_rejected(renamed, "parameter 1 is mlp.layer0.bia_ in the checkpoint, mlp.layer0.bias in this agent");
}

TEST_F(AgentCheckpoint, NonFiniteValuesAreErrors) {
  std::string bytes = slurp(file_);
  const auto bad = dir_ / "nan.ckpt";
  const double nan = std::numeric_limits<double>::quiet_NaN();
  bytes.replace(bytes.size() - 8, 8, reinterpret_cast<const char*>(&nan), 8);  // the last bias entry
  spit(bad, bytes);
  expect_rejected(bad, "parameter mlp.layer1.bias is not finite");
}

// `bytes` (a checkpoint) with `from` replaced by `to` inside its header, the header length updated.
std::string with_header_edit(std::string bytes, const std::string& from, const std::string& to) {
  std::uint64_t length = 0;
  for (int i = 0; i < 8; ++i) length |= std::uint64_t{static_cast<unsigned char>(bytes[12 + i])} << (8 * i);
  const auto at = bytes.find(from);
  EXPECT_LT(at, 20 + length) << from;
  bytes.replace(at, from.size(), to);
  length += to.size() - from.size();
  for (int i = 0; i < 8; ++i) bytes[12 + i] = static_cast<char>((length >> (8 * i)) & 0xFF);
  return bytes;
}

// A small file whose header asks for a huge agent fails before building it (it once took 54 s and 3.9 GB).
TEST_F(AgentCheckpoint, HeaderOptionsCannotAskForMoreThanTheFileHolds) {
  const auto big = dir_ / "big.ckpt";
  spit(big, with_header_edit(with_header_edit(slurp(file_), "\"hidden\":\"4\"", "\"hidden\":\"4096\""),
                             "\"layers\":\"1\"", "\"layers\":\"16\""));
  const auto start = std::chrono::steady_clock::now();
  try {
    load_agent(big);
    ADD_FAILURE() << "loaded";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find(big.string() + ": the header's options build an agent with more parameters than "
                                                        "the file's"),
              std::string::npos)
        << e.what();
  }
  EXPECT_LT(std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count(), 1.0);

  const auto moe_file = dir_ / "moe.ckpt";
  make_agent("moe", {2, 3}, {{"hidden", "4"}, {"experts", "2"}}, 1)->save(moe_file);
  spit(big, with_header_edit(with_header_edit(slurp(moe_file), "\"hidden\":\"4\"", "\"hidden\":\"4096\""),
                             "\"experts\":\"2\"", "\"experts\":\"64\""));
  EXPECT_NE(test::error_of([&] { load_agent(big); }).find(big.string() + ": the header's options build an agent with more"),
            std::string::npos);
}

// The header's own shapes must account for the file's values before anything is built.
TEST_F(AgentCheckpoint, HeaderShapesMustMatchTheFilesLength) {
  const auto lying = dir_ / "lying.ckpt";
  spit(lying, with_header_edit(slurp(file_), "\"rows\":2}", "\"rows\":2000000000}"));
  expect_rejected(lying, "truncated");
  spit(lying, with_header_edit(slurp(file_), "\"rows\":2}", "\"rows\":-2}"));
  expect_rejected(lying, "bad checkpoint header: a parameter of -2×4");
  spit(lying, with_header_edit(slurp(file_), "\"rows\":2}", "\"rows\":9223372036854775807}"));
  expect_rejected(lying, "bad checkpoint header");
}

// An option added after a file was written (fleet's `centre`) takes its legacy
// value for that file, not today's default: an old model computes what it did.
TEST_F(AgentCheckpoint, AnOptionTheHeaderLacksTakesItsLegacyValue) {
  const auto written = dir_ / "fleet.ckpt", older = dir_ / "older.ckpt";
  auto options = test::small_options("fleet");
  options["centre"] = "0";
  const auto agent = make_agent("fleet", {}, options, 1);
  agent->save(written);
  spit(older, with_header_edit(slurp(written), "\"centre\":\"0\",", ""));
  ASSERT_EQ(slurp(older).find("centre"), std::string::npos);
  const auto loaded = load_agent(older);
  EXPECT_EQ(loaded->options().at("centre"), "0");
  Pcg64 rng(3);
  const auto in = test::random_input(*agent, 2, 6, 3, rng);
  EXPECT_EQ(loaded->forward(in.obs, in.robots).data, agent->forward(in.obs, in.robots).data);
  // Written today, the option is in the header: a fresh agent's default round-trips.
  make_agent("fleet", {}, test::small_options("fleet"), 1)->save(written);
  EXPECT_EQ(load_agent(written)->options().at("centre"), "1");
}

TEST_F(AgentCheckpoint, UnwritablePathIsAnErrorNamingIt) {
  try {
    agent_->save(dir_ / "no-such-folder" / "a.ckpt");
    FAIL() << "saved into a missing folder";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("no-such-folder"), std::string::npos) << e.what();
  }
}

}  // namespace mrta
