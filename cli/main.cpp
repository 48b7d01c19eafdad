// mrta: multi-robot task allocation. `mrta --help` lists the subcommands.
// Every error is one line on stderr, "mrta: error: <what>", and exit code 2
// (bad input or a mistyped command line); 1 only for a bug ("internal error").
// Started by an MPI launcher (docs/scale-out.md), every rank runs the same
// command; an error on any rank ends every rank with exit code 2, and rank 0
// prints it (distributed/communicator.hpp says how no rank is left waiting).
#include <iostream>
#include <memory>

#if defined(__GLIBC__)
#include <malloc.h>
#endif

#include "cli/one_line.hpp"
#include "cli/run.hpp"
#include "distributed/job.hpp"
#include "env/error.hpp"

namespace {

// glibc serves blocks above 128 KiB (an attention layer's scores at N = 200
// are 320 KiB a head) from fresh pages it maps and unmaps again on free, so
// every pass of a network pays page faults for its activations anew, and on
// a virtual machine a fault is dear. A run of mrta is one process: big blocks
// stay on the heap and freed memory stays for reuse (up to 32 MiB blocks and
// 256 MiB of free heap; larger ones are mapped as before). Measured on the
// 2-core VM (docs/benchmarks.md): a cold `mrta solve --agent minmax-depot`
// plans in 1.4 ms instead of 7.1 at N = 100, K = 5, in 11.7 ms instead of
// 17.4 at N = 200, K = 10; kmeans at N = 20,000 peaks at 63 MB instead of 59.
void keep_freed_memory() {
#if defined(__GLIBC__)
  mallopt(M_MMAP_THRESHOLD, 32 << 20);
  mallopt(M_TRIM_THRESHOLD, 256 << 20);
#endif
}

}  // namespace

int main(int argc, char** argv) {
  keep_freed_memory();
  std::unique_ptr<mrta::distributed::Communicator> job;
  try {
    job = mrta::distributed::join_job(argc, argv);
  } catch (const mrta::Error& e) {
    std::cerr << "mrta: error: " << mrta::cli::one_line(e.what()) << "\n";
    return 2;
  }
  return mrta::cli::run(argc, argv, *job, std::cerr);
}
