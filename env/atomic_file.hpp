// Writing a file so that it appears whole or not at all: a crash or a full
// disk never leaves a half-written file where a good one was.
#pragma once

#include <filesystem>
#include <string_view>

namespace mrta {

// Writes `content` to a temporary file beside `path`, then renames it over
// `path`. Throws mrta::Error naming the path if any step fails; `path` is then untouched.
void write_file_atomically(const std::filesystem::path& path, std::string_view content);

}  // namespace mrta
