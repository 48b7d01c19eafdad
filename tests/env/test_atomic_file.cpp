#include <gtest/gtest.h>

#include <fstream>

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
