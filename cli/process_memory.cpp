#include "cli/process_memory.hpp"

#include <cstdint>
#include <cstdlib>
#include <string_view>

#if defined(__GLIBC__)
#include <malloc.h>
#include <sys/mman.h>
#include <unistd.h>
#endif

namespace mrta::cli {

namespace {
// A transparent huge page on x86-64 (and on arm64 with 4 KiB pages).
constexpr std::size_t huge_page = std::size_t{2} << 20;
// A cold N = 200 plan's whole process peaks at 19 MB (docs/benchmarks.md, "Memory: the cold process").
constexpr int reserved_heap = 64 << 20;
constexpr int glibc_default_top_pad = 128 << 10;
}  // namespace

std::size_t tune_process_memory() {
#if defined(__GLIBC__)
  mallopt(M_MMAP_THRESHOLD, 32 << 20);
  mallopt(M_TRIM_THRESHOLD, 256 << 20);
  if (const char* off = std::getenv("MRTA_HUGE_PAGES"); off && std::string_view(off) == "0") return 0;
  // Make the heap grow by the whole reservation now: a block bigger than the
  // top's spare room, with that much padding, then freed (and kept: the trim
  // threshold is above it). volatile keeps the compiler from eliding the pair.
  mallopt(M_TOP_PAD, reserved_heap);
  const auto before = reinterpret_cast<std::uintptr_t>(sbrk(0));
  void* volatile block = std::malloc(std::size_t{1} << 20);
  const auto after = reinterpret_cast<std::uintptr_t>(sbrk(0));
  std::free(block);
  mallopt(M_TOP_PAD, glibc_default_top_pad);
  // Only whole, aligned huge pages inside the new heap can be backed by one.
  const std::uintptr_t from = (before + huge_page - 1) & ~(huge_page - 1), to = after & ~(huge_page - 1);
  if (to <= from || madvise(reinterpret_cast<void*>(from), to - from, MADV_HUGEPAGE) != 0) return 0;
  return to - from;
#else
  return 0;
#endif
}

}  // namespace mrta::cli
