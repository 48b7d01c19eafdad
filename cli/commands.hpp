// The subcommands of `mrta`. Each add_* registers one subcommand (with its
// --help) on the top-level app; its callback runs the command and throws
// mrta::Error on bad input, which main turns into exit code 2.
#pragma once

#include <CLI/CLI.hpp>

#include "distributed/communicator.hpp"

namespace mrta::cli {

void add_generate(CLI::App& app);
void add_solve(CLI::App& app);
// train and bench run over every rank of `job` (docs/scale-out.md); the others run on one.
void add_train(CLI::App& app, distributed::Communicator& job);
void add_list(CLI::App& app);  // `planners`, `allocators`, `agents`
void add_bench(CLI::App& app, distributed::Communicator& job);  // `bench paper|generalisation|minmax|classic|dan|shift`
void add_plot(CLI::App& app);   // `plot curve|bench|routes`
void add_rollout(CLI::App& app);  // `rollout`: drive a plan in a Box2D scenario
void add_export(CLI::App& app);   // `export nav2`: per-robot waypoint files for a ROS 2 fleet

}  // namespace mrta::cli
