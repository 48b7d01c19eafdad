// An instance: N waypoints in the plane, in the instance's own units, plus the
// optional docks robots start from. Shapes: waypoints N×2, starts K×2 or 0×2.
#pragma once

#include <Eigen/Core>
#include <optional>
#include <string>
#include <string_view>

namespace mrta {

using Points = Eigen::Matrix<double, Eigen::Dynamic, 2>;  // one row per point: x, y

// TSPLIB's EDGE_WEIGHT_TYPE: how `--distance tsplib` rounds a distance.
enum class EdgeWeightType { euc_2d, ceil_2d, att, geo };

std::string_view to_string(EdgeWeightType type);  // TSPLIB's spelling: "EUC_2D", "CEIL_2D", "ATT", "GEO"
// The type spelt `name` (upper case, as TSPLIB writes it); nullopt for any other.
std::optional<EdgeWeightType> edge_weight_type_named(std::string_view name);

struct Instance {
  std::string name;
  Points waypoints;                               // N×2, instance units
  Points starts;                                  // K×2 per-robot docks, or 0×2 for none
  EdgeWeightType edge_weight = EdgeWeightType::euc_2d;

  int size() const { return static_cast<int>(waypoints.rows()); }
};

// Throws mrta::Error naming `source` if the instance is empty, any coordinate
// (waypoint or start) is outside env/coordinates.hpp's range (NaN, infinite or
// beyond ±1e150), or the points span more than 0 but less than 1e-150.
// Duplicate waypoints are legal.
void validate(const Instance& instance, const std::string& source);

// Maps an instance into the unit square: each axis is translated by its
// minimum and both are divided by the largest extent, so aspect ratio is kept
// and a length L in unit-square coordinates is L * scale in instance units.
struct Normalisation {
  Eigen::RowVector2d offset = Eigen::RowVector2d::Zero();  // per-axis minimum, instance units
  double scale = 1.0;                                       // largest extent, instance units (1 if all points coincide)

  static Normalisation fit(const Points& waypoints);
  Points apply(const Points& points) const;               // instance units -> unit square
  double to_units(double unit_length) const { return unit_length * scale; }
};

}  // namespace mrta
