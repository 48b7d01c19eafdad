// Agents by name. Each agent's .cpp defines one AgentSpec; agents/registry.cpp
// lists them, one line each (docs/adding-an-agent.md).
#pragma once

#include <cstdint>
#include <memory>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "agents/agent.hpp"
#include "agents/options.hpp"

namespace mrta {

struct AgentSpec {
  std::string_view name;     // registry key, e.g. "mlp"
  std::string_view summary;  // one line for `mrta agents`
  std::span<const OptionSpec> options;
  // Builds the agent from checked dims and resolved options (every key present).
  // Every random choice is drawn from `seed`.
  std::unique_ptr<Agent> (*make)(const AgentDims& dims, const AgentOptions& options, std::uint64_t seed);
};

// The `make` of a spec for an agent class constructed as A(dims, options, seed).
template <class A>
std::unique_ptr<Agent> construct_agent(const AgentDims& dims, const AgentOptions& options, std::uint64_t seed) {
  return std::make_unique<A>(dims, options, seed);
}

inline constexpr int max_features = 1024, max_robots = 1024;

// The agent `name` with dims (1 <= F <= max_features, 1 <= K <= max_robots) and options (missing keys take their
// defaults), its weights drawn from `seed`: same arguments, same agent.
// Unknown name: mrta::Error listing the known ones; bad dims or options: mrta::Error naming them.
std::unique_ptr<Agent> make_agent(std::string_view name, const AgentDims& dims, const AgentOptions& options = {},
                                  std::uint64_t seed = 0);

std::vector<std::string> agent_names();             // in registration order
const AgentSpec& agent_spec(std::string_view name);  // unknown name: as make_agent

}  // namespace mrta
