// The subcommands of `mrta`. Each add_* registers one subcommand (with its
// --help) on the top-level app; its callback runs the command and throws
// mrta::Error on bad input, which main turns into exit code 2.
#pragma once

#include <CLI/CLI.hpp>

namespace mrta::cli {

void add_generate(CLI::App& app);
void add_solve(CLI::App& app);
void add_train(CLI::App& app);
void add_list(CLI::App& app);  // `planners`, `allocators`, `agents`
void add_bench(CLI::App& app);  // `bench paper|timing|generalisation|minmax|classic`
void add_plot(CLI::App& app);   // `plot curve|bench|routes`

}  // namespace mrta::cli
