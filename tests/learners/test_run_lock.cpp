// The run folder's lock (learners/run_lock.hpp): one holder at a time, named
// by pid to the second; released when the holder goes.
#include <gtest/gtest.h>

#include <unistd.h>

#include <fstream>

#include "learners/run_lock.hpp"
#include "test_support.hpp"

namespace mrta {
namespace {

TEST(RunLock, ASecondHolderIsRefusedNamingTheFolderAndThePid) {
  const auto dir = test::scratch_dir("run-lock") / "run";
  {
    const RunLock first(dir);  // creates the folder
    EXPECT_TRUE(std::filesystem::exists(dir / ".lock"));
    EXPECT_EQ(test::error_of([&] { const RunLock second(dir); }),
              dir.string() + ": in use by another training run (pid " + std::to_string(::getpid()) + ")");
  }
  EXPECT_EQ(test::error_of([&] { const RunLock again(dir); }), "(no error)");  // released with its holder
  std::filesystem::remove_all(dir.parent_path());
}

TEST(RunLock, AFolderThatCannotBeCreatedIsAnError) {
  const auto dir = test::scratch_dir("run-lock-file");
  std::ofstream(dir / "file") << "x";
  const std::string message = test::error_of([&] { const RunLock lock(dir / "file" / "run"); });
  EXPECT_EQ(message.rfind((dir / "file" / "run").string() + ": cannot create the folder", 0), 0u) << message;
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace mrta
