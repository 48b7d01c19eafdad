// mrta: multi-robot task allocation. `mrta --help` lists the subcommands.
// Every error is one line on stderr, "mrta: error: <what>", and exit code 2
// (bad input or a mistyped command line); 1 only for a bug ("internal error").
#include <CLI/CLI.hpp>
#include <iostream>

#include "cli/commands.hpp"
#include "cli/parse_errors.hpp"
#include "env/error.hpp"

int main(int argc, char** argv) {
  CLI::App app{"mrta: learning multi-robot task allocation (allocate waypoints to robots, plan their tours)"};
  app.require_subcommand(1);
  app.set_version_flag("--version", "mrta 0.1.0");
  mrta::cli::add_generate(app);
  mrta::cli::add_solve(app);
  mrta::cli::add_train(app);
  mrta::cli::add_list(app);
  mrta::cli::add_plot(app);
  mrta::cli::add_bench(app);
  mrta::cli::add_rollout(app);
  mrta::cli::add_export(app);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    // --help and --version are "errors" with exit code 0.
    if (e.get_exit_code() == 0) return app.exit(e);
    std::cerr << "mrta: error: " << mrta::cli::parse_error_message(app, e) << "\n";
    return 2;
  } catch (const mrta::Error& e) {
    std::cerr << "mrta: error: " << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "mrta: internal error: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
