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
  bool any_robots = false;    // takes any K at call time, from its robot tokens (dims.robots = 0)
  bool robot_tokens = false;  // reads robot tokens (dims.robot_features = robot_feature_count())
};

// The option every agent that can read either waypoint layout declares (env/features.hpp).
inline constexpr OptionSpec features_option{
    "features", "xy", "waypoint features: xy (x, y) or relative (also offset, distance, direction from the depot or dock)"};

// The `make` of a spec for an agent class constructed as A(dims, options, seed).
template <class A>
std::unique_ptr<Agent> construct_agent(const AgentDims& dims, const AgentOptions& options, std::uint64_t seed) {
  return std::make_unique<A>(dims, options, seed);
}

inline constexpr int max_features = 1024, max_robots = 1024;

// The agent `name` with dims (1 <= F <= max_features, 1 <= K <= max_robots) and options (missing keys take their
// defaults), its weights drawn from `seed`: same arguments, same agent. The spec overrides part of dims:
// F is the width of the `features` option's layout when the agent has that option, K is 0 for an
// any_robots agent, G is robot_feature_count() for an agent that reads robot tokens (else 0).
// Unknown name: mrta::Error listing the known ones; bad dims or options: mrta::Error naming them.
std::unique_ptr<Agent> make_agent(std::string_view name, const AgentDims& dims, const AgentOptions& options = {},
                                  std::uint64_t seed = 0);

std::vector<std::string> agent_names();             // in registration order
const AgentSpec& agent_spec(std::string_view name);  // unknown name: as make_agent

// Adds an agent defined outside mrta (a program linking mrta::mrta), after the
// built-in ones; from then on it trains, checkpoints and solves by name like
// them. The spec and what it points to (name, summary, options) must outlive
// every use, e.g. be static. Call before any thread uses the registry. An
// empty or taken name, or a spec without `make`: mrta::Error.
void register_agent(const AgentSpec& spec);

}  // namespace mrta
