// The mrta program's memory policy (cli/process_memory.hpp): the heap it
// reserves at start is advised as huge pages, unless MRTA_HUGE_PAGES=0.
#include <gtest/gtest.h>

#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

#include "cli/process_memory.hpp"

#if defined(__SANITIZE_ADDRESS__)
#define MRTA_OWN_MALLOC 1
#elif defined(__has_feature)
#if __has_feature(address_sanitizer) || __has_feature(memory_sanitizer) || __has_feature(thread_sanitizer)
#define MRTA_OWN_MALLOC 1
#endif
#endif

namespace mrta::cli {

#if !defined(MRTA_OWN_MALLOC) && defined(__GLIBC__)
namespace {
// Bytes of this process's mappings that carry madvise(MADV_HUGEPAGE) ("hg" in smaps' VmFlags).
std::size_t advised_bytes() {
  std::ifstream smaps("/proc/self/smaps");
  std::size_t total = 0, size = 0;
  for (std::string line; std::getline(smaps, line);) {
    if (const auto dash = line.find('-'); dash != std::string::npos && line.find(' ') > dash &&
                                          line.find_first_not_of("0123456789abcdef") == dash) {
      const auto space = line.find(' ');
      size = std::stoull(line.substr(dash + 1, space - dash - 1), nullptr, 16) -
             std::stoull(line.substr(0, dash), nullptr, 16);
    } else if (line.rfind("VmFlags:", 0) == 0 && (line + " ").find(" hg ") != std::string::npos) {
      total += size;
    }
  }
  return total;
}
}  // namespace
#endif

TEST(ProcessMemory, AdvisesTheReservedHeapAsHugePagesUnlessTurnedOff) {
#if defined(MRTA_OWN_MALLOC) || !defined(__GLIBC__)
  GTEST_SKIP() << "malloc here is not glibc's (a sanitizer's allocator): nothing is advised";
#else
  if (!std::filesystem::exists("/sys/kernel/mm/transparent_hugepage/enabled"))
    GTEST_SKIP() << "this kernel has no transparent huge pages";
  const std::size_t advised_before = advised_bytes();
  ::setenv("MRTA_HUGE_PAGES", "0", 1);
  EXPECT_EQ(tune_process_memory(), 0u);
  EXPECT_EQ(advised_bytes(), advised_before);
  ::unsetenv("MRTA_HUGE_PAGES");

  const std::size_t bytes = tune_process_memory();
  // 64 MiB reserved, less what rounding to whole 2 MiB pages at both ends cuts off.
  EXPECT_GE(bytes, std::size_t{60} << 20);
  EXPECT_LE(bytes, std::size_t{66} << 20);
  EXPECT_GE(advised_bytes(), advised_before + bytes);
#endif
}

}  // namespace mrta::cli
