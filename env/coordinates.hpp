// The range of coordinates mrta accepts, checked in one place for every input
// that carries them: instance files (TSPLIB, JSON, CSV), starts/docks files,
// plan files and scenario files. Inside this range no normalisation, squared
// distance or tour length can overflow or underflow to a wrong answer.
//
//   - every coordinate is finite and |value| <= max_coordinate (1e150);
//   - the points of one instance (waypoints and starts) either all coincide or
//     span at least min_extent (1e-150) along some axis.
#pragma once

#include <string>

#include "env/instance.hpp"

namespace mrta {

inline constexpr double max_coordinate = 1e150;
inline constexpr double min_extent = 1e-150;

// Throws mrta::Error "<source> line <line>: <what> <value> is ..." (no line
// when line is 0) unless `value` is a finite number within ±max_coordinate.
void check_coordinate(double value, const std::string& source, int line, const std::string& what);

// check_coordinate on every entry of `points`, named "<what> <row> x" or "... y".
void check_coordinates(const Points& points, const std::string& source, const std::string& what);

// Throws mrta::Error naming `source` when `waypoints` and `starts` together
// span more than 0 but less than min_extent: their distances would underflow to 0.
void check_extent(const Points& waypoints, const Points& starts, const std::string& source);

}  // namespace mrta
