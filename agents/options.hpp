// Agent options: a string key=value map, as typed on a command line
// (`hidden=128,layers=3`). Each agent documents its options (key, default,
// description); make_agent fills in the defaults and rejects unknown keys.
#pragma once

#include <map>
#include <span>
#include <string>
#include <string_view>

namespace mrta {

using AgentOptions = std::map<std::string, std::string>;

struct OptionSpec {
  std::string_view key;
  std::string_view default_value;
  std::string_view description;  // one line: meaning, units, valid range
  // For an option added after checkpoints and runs were written without it:
  // the value that means what the agent did before (empty: the default does).
  std::string_view legacy_value = {};
};

// "key=value,key=value" -> map; "" -> {}. Spaces around keys and values are
// trimmed. A missing '=', an empty key or a repeated key: mrta::Error naming it.
AgentOptions parse_agent_options(std::string_view text);

// `given` completed with the defaults of `specs`. A key not in `specs`:
// mrta::Error naming the agent, the key and the known keys.
AgentOptions resolve_options(std::string_view agent, std::span<const OptionSpec> specs, const AgentOptions& given);

// Options read back from a checkpoint header or a run's config.json: a key
// with a legacy value that `written` lacks was written before the option
// existed, so it gets that value rather than today's default.
AgentOptions with_legacy_values(std::span<const OptionSpec> specs, AgentOptions written);

// Options about to be written for a new run: every key with a legacy value is
// spelled out (its default where not given), so reading them back never takes
// them for an earlier build's.
AgentOptions with_pinned_values(std::span<const OptionSpec> specs, AgentOptions given);

// options[key] as an integer in [min, max]. Missing, malformed ("12x", "") or
// out of range: mrta::Error naming the agent, the key and the value.
int int_option(std::string_view agent, const AgentOptions& options, std::string_view key, int min, int max);

}  // namespace mrta
