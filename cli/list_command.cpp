// `mrta planners`, `mrta allocators`, `mrta agents`: what is registered.
#include <iostream>

#include "cli/commands.hpp"
#include "agents/registry.hpp"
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
  app.add_subcommand("agents", "List the registered agents with their options and defaults")->callback([] {
    for (const auto& name : agent_names()) {
      const AgentSpec& spec = agent_spec(name);
      std::cout << name << ": " << spec.summary << "\n";
      for (const auto& option : spec.options)
        std::cout << "  " << option.key << "=" << option.default_value << "  " << option.description << "\n";
    }
  });
}

}  // namespace mrta::cli
