// Point-list readers behind load_starts (internal to env/). Each returns P×2
// points in the file's units and throws mrta::Error naming the file, the line
// where there is one, and the problem.
#pragma once

#include <filesystem>

#include "env/instance.hpp"

namespace mrta {

// A JSON list [[x, y], ...], or an object holding one under "starts".
Points load_json_starts(const std::filesystem::path& path);

// CSV rows "x,y", blank lines skipped; an optional header row first, "x,y" or
// "y,x" (the columns by name), anything else an error.
Points load_csv_points(const std::filesystem::path& path);

}  // namespace mrta
