// mrta: multi-robot task allocation. `mrta --help` lists the subcommands.
// Every error is one line on stderr, "mrta: error: <what>", and exit code 2
// (bad input or a mistyped command line); 1 only for a bug ("internal error").
#include <CLI/CLI.hpp>
#include <iostream>
#include <string>

#include "cli/commands.hpp"
#include "cli/parse_errors.hpp"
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
}  // namespace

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
    std::cerr << "mrta: error: " << one_line(mrta::cli::parse_error_message(app, e)) << "\n";
    return 2;
  } catch (const mrta::Error& e) {
    std::cerr << "mrta: error: " << one_line(e.what()) << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "mrta: internal error: " << one_line(e.what()) << "\n";
    return 1;
  }
  return 0;
}
