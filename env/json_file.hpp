// Reading a JSON document from a file, with errors that name it: a missing or
// unreadable file, or invalid JSON (with nlohmann's line and column), is an
// mrta::Error "<path>: invalid JSON: ...".
#pragma once

#include <filesystem>
#include <nlohmann/json.hpp>

namespace mrta {

nlohmann::json parse_json_file(const std::filesystem::path& path);

}  // namespace mrta
