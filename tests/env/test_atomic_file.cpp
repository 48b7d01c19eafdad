#include <gtest/gtest.h>

#include <sys/wait.h>
#include <unistd.h>

#include <fstream>
#include <string>
#include <vector>

#include "env/atomic_file.hpp"
#include "env/error.hpp"
#include "test_support.hpp"

namespace mrta {

namespace {
std::string slurp(const std::filesystem::path& path) {
  std::ifstream in(path);
  return {std::istreambuf_iterator<char>(in), {}};
}
}  // namespace

TEST(AtomicFile, WritesThenReplacesWholeAndLeavesNoTemporary) {
  const auto dir = test::scratch_dir("atomic");
  const auto file = dir / "out.txt";
  write_file_atomically(file, "first");
  EXPECT_EQ(slurp(file), "first");
  write_file_atomically(file, "second, longer");
  EXPECT_EQ(slurp(file), "second, longer");
  int entries = 0;
  for ([[maybe_unused]] const auto& entry : std::filesystem::directory_iterator(dir)) ++entries;
  EXPECT_EQ(entries, 1);
  std::filesystem::remove_all(dir);
}

TEST(AtomicFile, FailureNamesThePathAndKeepsTheOldFile) {
  const auto dir = test::scratch_dir("atomic-fail");
  try {
    write_file_atomically(dir / "no-such-folder" / "out.txt", "x");
    FAIL() << "wrote into a missing folder";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("no-such-folder"), std::string::npos) << e.what();
  }
  std::filesystem::create_directories(dir / "sub");
  EXPECT_THROW(write_file_atomically(dir / "sub", "x"), Error);  // a folder is not replaced
  EXPECT_TRUE(std::filesystem::is_directory(dir / "sub"));
  std::filesystem::remove_all(dir);
}

}  // namespace mrta

namespace mrta {

namespace {
// The pid of a process that has exited (and been reaped).
long dead_pid() {
  const pid_t child = ::fork();
  if (child == 0) ::_exit(0);
  ::waitpid(child, nullptr, 0);
  return child;
}
}  // namespace

TEST(AtomicFile, StaleTemporariesOfDeadProcessesAreRemovedOthersKept) {
  const auto dir = test::scratch_dir("atomic-stale");
  const std::string dead = std::to_string(dead_pid()), mine = std::to_string(::getpid());
  const std::vector<std::string> stale = {"metrics.csv.tmp." + dead + ".0", "step-0000010.agent.tmp." + dead + ".17",
                                          "curve.svg.tmp.99999999999.3"};  // no such pid can exist
  const std::vector<std::string> kept = {"metrics.csv.tmp." + mine + ".2", "metrics.csv", "notes.tmp.1.x",
                                         "a.tmp." + dead, "b.tmp..1", "c.tmp.-5.1"};
  for (const auto& name : stale) std::ofstream(dir / name) << "partial";
  for (const auto& name : kept) std::ofstream(dir / name) << "keep";
  remove_stale_temporaries(dir);
  for (const auto& name : stale) EXPECT_FALSE(std::filesystem::exists(dir / name)) << name;
  for (const auto& name : kept) EXPECT_TRUE(std::filesystem::exists(dir / name)) << name;
  remove_stale_temporaries(dir / "absent");  // a missing folder has nothing to clean
  std::filesystem::remove_all(dir);
}

TEST(AtomicFile, AFileWhereTheFolderShouldBeIsNamed) {
  const auto dir = test::scratch_dir("atomic-not-folder");
  std::ofstream(dir / "file") << "x";
  EXPECT_EQ(test::error_of([&] { write_file_atomically(dir / "file" / "out.txt", "y"); }),
            (dir / "file" / "out.txt").string() + ": " + (dir / "file").string() + " is not a folder");
  EXPECT_EQ(test::error_of([&] { write_file_atomically(dir / "none" / "out.txt", "y"); }),
            (dir / "none" / "out.txt").string() + ": folder " + (dir / "none").string() + " does not exist");
  std::filesystem::remove_all(dir);
}

TEST(AtomicFile, CreateFolderFailsAsAnError) {
  const auto dir = test::scratch_dir("atomic-folder");
  std::ofstream(dir / "file") << "x";
  const std::string message = test::error_of([&] { create_folder(dir / "file" / "sub"); });
  EXPECT_EQ(message.rfind((dir / "file" / "sub").string() + ": cannot create the folder (", 0), 0u) << message;
  create_folder(dir / "a" / "b");
  EXPECT_TRUE(std::filesystem::is_directory(dir / "a" / "b"));
  std::filesystem::remove_all(dir);
}

}  // namespace mrta
