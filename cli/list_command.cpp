// `mrta planners`, `mrta allocators`, `mrta agents`: what is registered; `mrta models`: what is shipped.
#include <fmt/format.h>

#include <algorithm>
#include <iostream>

#include "cli/commands.hpp"
#include "agents/checkpoint.hpp"
#include "agents/registry.hpp"
#include "learners/agent_allocator.hpp"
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
  app.add_subcommand("models", "List the shipped pretrained models and what each was trained for")->callback([] {
    const auto models = shipped_models(default_models_dir());
    if (models.empty()) std::cout << "no shipped models in " << default_models_dir().string() << "\n";
    std::size_t width = 0;
    for (const auto& model : models) width = std::max(width, model.stem().string().size());
    for (const auto& model : models) {
      const auto agent = load_agent(model);
      const std::string trained = agent->trained_for() ? describe(*agent->trained_for()) : "no training record";
      std::cout << fmt::format("{:<{}}  {}{}: {}\n", model.stem().string(), width, agent->name(),
                               agent->any_robots() ? " (any K)" : "", trained);
    }
  });
  app.add_subcommand("agents", "List the registered agents (any K: one model for every number of robots) with their options and defaults")->callback([] {
    for (const auto& name : agent_names()) {
      const AgentSpec& spec = agent_spec(name);
      std::cout << name << (spec.any_robots ? " (any K)" : "") << ": " << spec.summary << "\n";
      for (const auto& option : spec.options)
        std::cout << "  " << option.key << "=" << option.default_value << "  " << option.description << "\n";
    }
  });
}

}  // namespace mrta::cli
