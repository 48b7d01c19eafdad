#include "cli/run.hpp"

#include <CLI/CLI.hpp>
#include <string>

#include "cli/commands.hpp"
#include "cli/one_line.hpp"
#include "cli/parse_errors.hpp"
#include "env/error.hpp"

namespace mrta::cli {
namespace {

// This rank failed with `message` (prefix "error" or "internal error"): the
// other ranks hear it at their next exchange, and rank 0 reports every rank's.
int fail(distributed::Communicator& job, std::ostream& errors, const std::string& prefix, const std::string& message,
         int code) {
  const std::string every = job.fail(message);
  if (job.rank() == 0) errors << "mrta: " << prefix << ": " << one_line(every.empty() ? message : every) << "\n";
  return code;
}

// Commands but train and bench run on one process: under a launcher, rank 0 alone would be the user's intent.
void refuse_a_spread_command(const CLI::App& app, const distributed::Communicator& job) {
  if (job.size() == 1) return;
  for (const CLI::App* sub : app.get_subcommands())
    if (sub->get_name() != "train" && sub->get_name() != "bench")
      throw Error("mrta " + sub->get_name() + " runs on one process; only train and bench spread over " +
                  std::to_string(job.size()) + " MPI ranks");
}

}  // namespace

int run(int argc, const char* const* argv, distributed::Communicator& job, std::ostream& errors) {
  CLI::App app{"mrta: learning multi-robot task allocation (allocate waypoints to robots, plan their tours)"};
  app.require_subcommand(1);
  app.set_version_flag("--version", "mrta 0.1.0");
  add_generate(app);
  add_solve(app);
  add_train(app, job);
  add_list(app);
  add_plot(app);
  add_bench(app, job);
  add_rollout(app);
  add_export(app);
  app.parse_complete_callback([&] { refuse_a_spread_command(app, job); });
  try {
    app.parse(argc, argv);
    job.finish();
  } catch (const CLI::ParseError& e) {
    // --help and --version are "errors" with exit code 0.
    if (e.get_exit_code() == 0) return app.exit(e);
    return fail(job, errors, "error", parse_error_message(app, e), 2);
  } catch (const distributed::PeerFailure& e) {
    // Every rank met the failure at the same exchange; rank 0 says what it was.
    if (job.rank() == 0) errors << "mrta: error: " << one_line(e.what()) << "\n";
    return 2;
  } catch (const Error& e) {
    return fail(job, errors, "error", e.what(), 2);
  } catch (const std::exception& e) {
    return fail(job, errors, "internal error", e.what(), 1);
  }
  return 0;
}

}  // namespace mrta::cli
