// The one bounded JSON reader of mrta: every JSON (and CBOR) input, from files
// or from a checkpoint's header, is parsed here. Nesting deeper than
// max_json_depth is refused while parsing, so nothing later (a dump, a
// destructor) can recurse out of stack; messages quote values through
// json_excerpt, never whole. Every problem is an mrta::Error naming the source:
// a missing or unreadable file, "invalid JSON: ..." with nlohmann's line and
// column, or "nested deeper than 64 levels".
#pragma once

#include <cstdint>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <span>
#include <string>
#include <string_view>

namespace mrta {

inline constexpr int max_json_depth = 64;

nlohmann::json parse_json_text(std::string_view text, const std::string& source);
nlohmann::json parse_json_file(const std::filesystem::path& path);
// Binary JSON (a training state); "invalid CBOR: ..." when malformed or truncated.
nlohmann::json parse_cbor(std::span<const std::uint8_t> bytes, const std::string& source);

// A value as a message may show it: a scalar as JSON, at most 40 characters;
// an array or object by its kind and size ("an array of 3"). Never throws.
std::string json_excerpt(const nlohmann::json& value);

// value.dump(indent), with invalid UTF-8 in strings replaced by U+FFFD instead
// of throwing: for output that echoes names read from files.
std::string dump_json(const nlohmann::json& value, int indent = -1);

}  // namespace mrta
