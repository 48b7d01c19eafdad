// `mrta planners`, `mrta allocators`, `mrta agents`: what is registered.
#include <fmt/format.h>

#include <algorithm>
#include <iostream>

#include "cli/commands.hpp"
#include "agents/registry.hpp"
#include "solvers/allocator.hpp"
#include "solvers/planner.hpp"

namespace mrta::cli {

namespace {
// "name  summary" per line, in name order, names padded to one column, the default marked.
void print_listing(std::vector<std::string> names, std::string_view (*summary)(std::string_view),
                   std::string_view default_name) {
  std::sort(names.begin(), names.end());
  std::size_t width = 0;
  for (const auto& name : names) width = std::max(width, name.size());
  for (const auto& name : names)
    std::cout << fmt::format("{:<{}}  {}{}\n", name, width, name == default_name ? "(default) " : "", summary(name));
}
}  // namespace

void add_list(CLI::App& app) {
  app.add_subcommand("planners", "List the registered TSP planners, what each does (the default is marked)")
      ->callback([] {
        print_listing(planner_names(), planner_summary, default_planner);
      });
  app.add_subcommand("allocators", "List the registered allocation baselines and what each does")->callback([] {
    print_listing(allocator_names(), allocator_summary, {});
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
