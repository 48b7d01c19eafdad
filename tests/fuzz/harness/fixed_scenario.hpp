// A small valid scenario (6 x 4 m, one obstacle, two robots, four waypoints)
// for the targets whose input is something else that names a scenario: plans.
#pragma once

#include <filesystem>

namespace mrta::fuzz {

// Written once into scratch(); the same file for every input.
const std::filesystem::path& fixed_scenario();

}  // namespace mrta::fuzz
