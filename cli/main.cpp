// mrta: multi-robot task allocation. `mrta --help` lists the subcommands.
// Every error is one line on stderr, "mrta: error: <what>", and exit code 2
// (bad input or a mistyped command line); 1 only for a bug ("internal error").
// Started by an MPI launcher (docs/scale-out.md), every rank runs the same
// command; an error on any rank ends every rank with exit code 2, and rank 0
// prints it (distributed/communicator.hpp says how no rank is left waiting).
#include <CLI/CLI.hpp>
#include <iostream>
#include <memory>
#include <string>

#include "cli/commands.hpp"
#include "cli/parse_errors.hpp"
#include "distributed/job.hpp"
#include "env/error.hpp"

namespace {
// A message as one line of at most 1000 bytes: control characters (a newline in
// a file name or a quoted field) become spaces, and a longer message is cut at a
// UTF-8 character boundary. Every quoted input is already short; this is the last guarantee.
std::string one_line(std::string message) {
  for (char& c : message)
    if (static_cast<unsigned char>(c) < 0x20 || c == 0x7F) c = ' ';
  constexpr std::size_t most = 1000;
  if (message.size() > most) {
    std::size_t cut = most - 3;
    while (cut > 0 && (static_cast<unsigned char>(message[cut]) & 0xC0) == 0x80) --cut;
    message = message.substr(0, cut) + "...";
  }
  return message;
}

// This rank failed with `message` (prefix "error" or "internal error"): the
// other ranks hear it at their next exchange, and rank 0 reports every rank's.
int fail(mrta::distributed::Communicator& job, const std::string& prefix, const std::string& message, int code) {
  const std::string every = job.fail(message);
  if (job.rank() == 0) std::cerr << "mrta: " << prefix << ": " << one_line(every.empty() ? message : every) << "\n";
  return code;
}

// Commands but train and bench run on one process: under a launcher, rank 0 alone would be the user's intent.
void refuse_a_spread_command(const CLI::App& app, const mrta::distributed::Communicator& job) {
  if (job.size() == 1) return;
  for (const CLI::App* sub : app.get_subcommands())
    if (sub->get_name() != "train" && sub->get_name() != "bench")
      throw mrta::Error("mrta " + sub->get_name() + " runs on one process; only train and bench spread over " +
                        std::to_string(job.size()) + " MPI ranks");
}
}  // namespace

int main(int argc, char** argv) {
  std::unique_ptr<mrta::distributed::Communicator> job;
  try {
    job = mrta::distributed::join_job(argc, argv);
  } catch (const mrta::Error& e) {
    std::cerr << "mrta: error: " << one_line(e.what()) << "\n";
    return 2;
  }
  CLI::App app{"mrta: learning multi-robot task allocation (allocate waypoints to robots, plan their tours)"};
  app.require_subcommand(1);
  app.set_version_flag("--version", "mrta 0.1.0");
  mrta::cli::add_generate(app);
  mrta::cli::add_solve(app);
  mrta::cli::add_train(app, *job);
  mrta::cli::add_list(app);
  mrta::cli::add_plot(app);
  mrta::cli::add_bench(app, *job);
  mrta::cli::add_rollout(app);
  mrta::cli::add_export(app);
  app.parse_complete_callback([&] { refuse_a_spread_command(app, *job); });
  try {
    app.parse(argc, argv);
    job->finish();
  } catch (const CLI::ParseError& e) {
    // --help and --version are "errors" with exit code 0.
    if (e.get_exit_code() == 0) return app.exit(e);
    return fail(*job, "error", mrta::cli::parse_error_message(app, e), 2);
  } catch (const mrta::distributed::PeerFailure& e) {
    // Every rank met the failure at the same exchange; rank 0 says what it was.
    if (job->rank() == 0) std::cerr << "mrta: error: " << one_line(e.what()) << "\n";
    return 2;
  } catch (const mrta::Error& e) {
    return fail(*job, "error", e.what(), 2);
  } catch (const std::exception& e) {
    return fail(*job, "internal error", e.what(), 1);
  }
  return 0;
}
