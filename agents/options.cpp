#include "agents/options.hpp"

#include <algorithm>
#include <charconv>
#include <utility>

#include "env/error.hpp"

namespace mrta {

namespace {

std::string_view trim(std::string_view s) {
  const auto first = s.find_first_not_of(" \t");
  if (first == std::string_view::npos) return {};
  return s.substr(first, s.find_last_not_of(" \t") - first + 1);
}

}  // namespace

AgentOptions parse_agent_options(std::string_view text) {
  AgentOptions options;
  if (trim(text).empty()) return options;
  std::size_t start = 0;
  while (start <= text.size()) {
    const std::size_t comma = std::min(text.find(',', start), text.size());
    const std::string_view item = text.substr(start, comma - start);
    const std::size_t eq = item.find('=');
    const std::string_view key = trim(item.substr(0, eq));
    if (eq == std::string_view::npos || key.empty())
      throw Error("agent options '" + std::string(text) + "': '" + std::string(trim(item)) +
                  "' is not key=value");
    if (!options.emplace(std::string(key), std::string(trim(item.substr(eq + 1)))).second)
      throw Error("agent options '" + std::string(text) + "': option '" + std::string(key) + "' given twice");
    start = comma + 1;
  }
  return options;
}

AgentOptions resolve_options(std::string_view agent, std::span<const OptionSpec> specs, const AgentOptions& given) {
  AgentOptions resolved;
  for (const OptionSpec& spec : specs) resolved.emplace(spec.key, spec.default_value);
  for (const auto& [key, value] : given) {
    auto it = resolved.find(key);
    if (it == resolved.end()) {
      std::string known;
      for (const OptionSpec& spec : specs) known += (known.empty() ? "" : ", ") + std::string(spec.key);
      throw Error("agent '" + std::string(agent) + "': unknown option '" + key + "' (" +
                  (known.empty() ? std::string("it takes no options") : "options: " + known) + ")");
    }
    it->second = value;
  }
  return resolved;
}

namespace {
AgentOptions with_values_for_legacy_keys(std::span<const OptionSpec> specs, AgentOptions options, bool legacy) {
  for (const OptionSpec& spec : specs)
    if (!spec.legacy_value.empty())
      options.emplace(spec.key, legacy ? spec.legacy_value : spec.default_value);  // a key already there stays
  return options;
}
}  // namespace

AgentOptions with_legacy_values(std::span<const OptionSpec> specs, AgentOptions written) {
  return with_values_for_legacy_keys(specs, std::move(written), true);
}

AgentOptions with_pinned_values(std::span<const OptionSpec> specs, AgentOptions given) {
  return with_values_for_legacy_keys(specs, std::move(given), false);
}

int int_option(std::string_view agent, const AgentOptions& options, std::string_view key, int min, int max) {
  const std::string prefix = "agent '" + std::string(agent) + "': option " + std::string(key);
  const auto it = options.find(std::string(key));
  if (it == options.end()) throw Error(prefix + " is missing");
  const std::string& text = it->second;
  int value = 0;
  const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), value);
  if (text.empty() || error != std::errc{} || end != text.data() + text.size() || value < min || value > max)
    throw Error(prefix + "='" + text + "': expected an integer in [" + std::to_string(min) + ", " +
                std::to_string(max) + "]");
  return value;
}

}  // namespace mrta
