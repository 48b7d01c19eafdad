// Reading and writing instances. Every malformed input throws mrta::Error with
// a message naming the file, the line where there is one, and the problem.
//
// Formats:
//   TSPLIB  .tsp   NODE_COORD_SECTION with EDGE_WEIGHT_TYPE EUC_2D, CEIL_2D, ATT or GEO
//   JSON    .json  {"name": "...", "waypoints": [[x, y], ...], "starts": [[x, y], ...]?,
//                   "edge_weight_type": "EUC_2D"|"CEIL_2D"|"ATT"|"GEO"?}
//   CSV     .csv   one "x,y" row per waypoint, optional header row "x,y" or "y,x"
#pragma once

#include <filesystem>
#include <vector>

#include "env/instance.hpp"

namespace mrta {

// Picks the format by extension (.tsp, .json, .csv); anything else is an error.
Instance load_instance(const std::filesystem::path& path);

Instance load_tsplib(const std::filesystem::path& path);
Instance load_json(const std::filesystem::path& path);
Instance load_csv(const std::filesystem::path& path);

// A TSPLIB .tour file (TYPE : TOUR, TOUR_SECTION ending in -1): the node
// order as 0-based indices into the instance's waypoints, DIMENSION of them.
std::vector<int> load_tsplib_tour(const std::filesystem::path& path);

// Robot start positions for `--starts FILE`: a JSON list [[x, y], ...] (or an
// object with "starts"), or CSV rows "x,y".
Points load_starts(const std::filesystem::path& path);

// Writes the JSON format above (starts only when present), atomically: the
// file appears whole or not at all, and an existing file is replaced only on success.
void save_json(const Instance& instance, const std::filesystem::path& path);

}  // namespace mrta
