// One run of the `mrta` program: build the command line, parse it, run the
// subcommand, and turn what went wrong into an exit code and one line.
// main() calls it once; the fuzz targets (tests/fuzz) call it per input, in
// process, so they drive exactly the code path a user's command line does.
#pragma once

#include <ostream>

#include "distributed/communicator.hpp"

namespace mrta::cli {

// Runs `mrta argv[1] ...` over `job`. Every error goes to `errors` as one line,
// "mrta: error: <what>" (rank 0 only, under a launcher), and the result is the
// exit code: 0, 2 for bad input or a mistyped command line, 1 only for a bug.
int run(int argc, const char* const* argv, distributed::Communicator& job, std::ostream& errors);

}  // namespace mrta::cli
