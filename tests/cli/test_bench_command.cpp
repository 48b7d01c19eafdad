#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "test_support.hpp"

namespace mrta {

namespace {
std::string read(const std::filesystem::path& path) {
  std::ifstream in(path);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}
}  // namespace

// Every suite end to end in --quick mode: the whole path from TSPLIB files to
// the written table, with every allocator and the shipped models.
class BenchQuick : public ::testing::TestWithParam<std::string> {};

TEST_P(BenchQuick, WritesItsTableAsCsvAndMarkdown) {
  MRTA_REQUIRE_TSPLIB(path, "kroA100.tsp");
  const auto out = test::scratch_dir("bench-" + GetParam());
  const auto r = test::run_cli("bench " + GetParam() + " --quick --quiet --tsplib " + path.parent_path().string() +
                               " --out " + out.string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const std::string csv = read(out / (GetParam() + ".csv")), md = read(out / (GetParam() + ".md"));
  EXPECT_EQ(csv.rfind("suite,instance,", 0), 0u);
  for (const char* method : {"kmeans", "search"})
    EXPECT_NE(csv.find(std::string(",") + method + ","), std::string::npos) << method << " missing:\n" << csv;
  EXPECT_NE(md.find("- command: `mrta bench " + GetParam()), std::string::npos) << md;
  EXPECT_NE(r.out.find("| instance | K | method |"), std::string::npos);
  EXPECT_EQ(read(out / (GetParam() + ".svg")).rfind("<svg", 0), 0u);
}

INSTANTIATE_TEST_SUITE_P(Suites, BenchQuick, ::testing::Values("paper", "generalisation", "minmax", "classic"));

TEST(BenchCommand, ReadsItsFlagsFromAConfigFile) {
  const auto dir = test::scratch_dir("bench-config");
  std::ofstream(dir / "quick.toml") << "quick = true\nquiet = true\nno-shipped = true\nout = \"" << (dir / "out").string()
                                    << "\"\n";
  const auto r = test::run_cli("bench generalisation --config " + (dir / "quick.toml").string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(std::filesystem::exists(dir / "out" / "generalisation.csv"));
  EXPECT_EQ(read(dir / "out" / "generalisation.csv").find("moe-"), std::string::npos);  // no-shipped held
  std::ofstream(dir / "bad.toml") << "repetition = 3\n";
  const auto bad = test::run_cli("bench generalisation --quick --config " + (dir / "bad.toml").string());
  EXPECT_EQ(bad.exit_code, 2);
  EXPECT_NE(bad.err.find("'repetition'"), std::string::npos) << bad.err;
  std::filesystem::remove_all(dir);
}

TEST(BenchCommand, PaperQuickHasEveryAllocatorRefinedAndThePapersValues) {
  MRTA_REQUIRE_TSPLIB(path, "kroA100.tsp");
  const auto out = test::scratch_dir("bench-paper-rows");
  const auto r = test::run_cli("bench paper --quick --quiet --tsplib " + path.parent_path().string() + " --out " +
                               out.string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const std::string csv = read(out / "paper.csv");
  for (const char* method : {"spectral", "mincut", "moe-n100-k3", "kmeans+refine", "moe-n100-k3+refine",
                             "CPLEX (paper)", "Ours (paper Table I)", "MoE (paper Table III)", "Ours (paper Table II)"})
    EXPECT_NE(csv.find(std::string(",") + method + ","), std::string::npos) << method << " missing:\n" << csv;
}

TEST(BenchCommand, BadInputIsExitCode2WithTheReason) {
  const auto out = test::scratch_dir("bench-bad");
  auto r = test::run_cli("bench nosuch --quiet --out " + out.string());
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("unknown suite 'nosuch'"), std::string::npos) << r.err;
  r = test::run_cli("bench paper --quick --quiet --tsplib " + (out / "missing").string() + " --out " + out.string());
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("kroA100.tsp not found"), std::string::npos) << r.err;
  r = test::run_cli("bench paper --refine 0 --quiet --out " + out.string());
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("search budget '0'"), std::string::npos) << r.err;
  EXPECT_FALSE(std::filesystem::exists(out / "paper.csv"));
}

}  // namespace mrta
