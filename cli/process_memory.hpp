// The mrta program's memory policy, set once at the start of main(): the
// library leaves a host program's (Python's, a user's) allocator alone.
//
// A run of mrta is one process that allocates the same working memory over
// and over (a network's activations, a search's tours), and on a virtual
// machine every first touch of a 4 KiB page is dear (8-12 µs measured here,
// docs/benchmarks.md, "Memory: the cold process"). So:
//   - blocks up to 32 MiB come from the heap, not from fresh mappings that
//     glibc would unmap again on free, and up to 256 MiB of freed heap is kept
//     for reuse;
//   - the first 64 MiB of the heap are reserved at once and advised as
//     transparent huge pages (2 MiB a fault instead of 4 KiB), what glibc's
//     GLIBC_TUNABLES=glibc.malloc.hugetlb=1 does, which a program cannot set
//     for itself. Only address space is reserved: memory is used as touched.
// MRTA_HUGE_PAGES=0 in the environment turns the advice off (freed memory is
// still kept). Without glibc, or where malloc does not use the program break (a
// sanitizer's allocator), nothing is advised.
#pragma once

#include <cstddef>

namespace mrta::cli {

// Returns the bytes of heap advised as huge pages (0: none).
std::size_t tune_process_memory();

}  // namespace mrta::cli
