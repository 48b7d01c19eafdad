// The agent registry. Agents are listed here rather than registering
// themselves from static initialisers: the linker drops an object file of a
// static library that nothing references, and with it such a registration.
#include "agents/registry.hpp"

#include <vector>

#include "env/error.hpp"
#include "env/features.hpp"

namespace mrta {

// One line per agent: X(spec) names the AgentSpec its own .cpp defines.
#define MRTA_AGENTS(X) \
  X(linear_agent)      \
  X(mlp_agent)         \
  X(moe_agent)         \
  X(attention_agent)   \
  X(fleet_agent)

#define MRTA_DECLARE_AGENT(spec) extern const AgentSpec spec;
MRTA_AGENTS(MRTA_DECLARE_AGENT)

namespace {

#define MRTA_AGENT_ADDRESS(spec) &spec,
// The built-in agents, then the ones registered at run time.
std::vector<const AgentSpec*>& registry() {
  static std::vector<const AgentSpec*> specs{MRTA_AGENTS(MRTA_AGENT_ADDRESS)};
  return specs;
}

const AgentSpec* find_spec(std::string_view name) {
  for (const AgentSpec* spec : registry())
    if (spec->name == name) return spec;
  return nullptr;
}

}  // namespace

const AgentSpec& agent_spec(std::string_view name) {
  if (const AgentSpec* spec = find_spec(name)) return *spec;
  std::string known;
  for (const AgentSpec* spec : registry()) known += (known.empty() ? "" : ", ") + std::string(spec->name);
  throw Error("unknown agent '" + std::string(name) + "' (known: " + known + ")");
}

std::vector<std::string> agent_names() {
  std::vector<std::string> names;
  for (const AgentSpec* spec : registry()) names.emplace_back(spec->name);
  return names;
}

void register_agent(const AgentSpec& spec) {
  if (spec.name.empty()) throw Error("register_agent: an agent needs a name");
  if (spec.make == nullptr) throw Error("register_agent: agent '" + std::string(spec.name) + "' has no make function");
  if (find_spec(spec.name)) throw Error("register_agent: an agent named '" + std::string(spec.name) + "' exists already");
  registry().push_back(&spec);
}

std::unique_ptr<Agent> make_agent(std::string_view name, const AgentDims& dims, const AgentOptions& options,
                                  std::uint64_t seed) {
  const AgentSpec& spec = agent_spec(name);
  const AgentOptions resolved = resolve_options(spec.name, spec.options, options);
  AgentDims actual = dims;
  if (const auto it = resolved.find(std::string(features_option.key)); it != resolved.end())
    actual.features = feature_count(parse_waypoint_layout(it->second));
  if (spec.any_robots) actual.robots = 0;
  actual.robot_features = spec.robot_tokens ? robot_feature_count() : 0;
  // Bounded above too, so a mistyped (or crafted checkpoint) size cannot exhaust memory.
  if (actual.features < 1 || actual.features > max_features ||
      (!spec.any_robots && (actual.robots < 1 || actual.robots > max_robots)))
    throw Error("agent '" + std::string(name) + "': needs features in [1, " + std::to_string(max_features) +
                "] and robots in [1, " + std::to_string(max_robots) + "], got features=" +
                std::to_string(actual.features) + ", robots=" + std::to_string(actual.robots));
  return spec.make(actual, resolved, seed);
}

}  // namespace mrta
