// `mrta planners` and `mrta allocators`: what is registered, one name a line.
#include <iostream>

#include "cli/commands.hpp"
#include "solvers/allocator.hpp"
#include "solvers/planner.hpp"

namespace mrta::cli {

void add_list(CLI::App& app) {
  app.add_subcommand("planners", "List the registered TSP planners (the default is marked)")->callback([] {
    for (const auto& name : planner_names())
      std::cout << name << (name == default_planner ? "  (default)" : "") << "\n";
  });
  app.add_subcommand("allocators", "List the registered allocation baselines")->callback([] {
    for (const auto& name : allocator_names()) std::cout << name << "\n";
  });
}

}  // namespace mrta::cli
