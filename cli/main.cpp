// mrta: multi-robot task allocation. `mrta --help` lists the subcommands.
// Every error is one line on stderr, "mrta: error: <what>", and exit code 2
// (bad input or a mistyped command line); 1 only for a bug ("internal error").
// Started by an MPI launcher (docs/scale-out.md), every rank runs the same
// command; an error on any rank ends every rank with exit code 2, and rank 0
// prints it (distributed/communicator.hpp says how no rank is left waiting).
#include <iostream>
#include <memory>

#include "cli/one_line.hpp"
#include "cli/process_memory.hpp"
#include "cli/run.hpp"
#include "distributed/job.hpp"
#include "env/error.hpp"

int main(int argc, char** argv) {
  mrta::cli::tune_process_memory();
  std::unique_ptr<mrta::distributed::Communicator> job;
  try {
    job = mrta::distributed::join_job(argc, argv);
  } catch (const mrta::Error& e) {
    std::cerr << "mrta: error: " << mrta::cli::one_line(e.what()) << "\n";
    return 2;
  }
  return mrta::cli::run(argc, argv, *job, std::cerr);
}
