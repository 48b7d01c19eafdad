#include "env/instance.hpp"


#include "env/coordinates.hpp"
#include "env/error.hpp"

namespace mrta {

std::string_view to_string(EdgeWeightType type) {
  switch (type) {
    case EdgeWeightType::euc_2d: return "EUC_2D";
    case EdgeWeightType::ceil_2d: return "CEIL_2D";
    case EdgeWeightType::att: return "ATT";
    case EdgeWeightType::geo: return "GEO";
  }
  return "EUC_2D";
}

std::optional<EdgeWeightType> edge_weight_type_named(std::string_view name) {
  for (const EdgeWeightType type : {EdgeWeightType::euc_2d, EdgeWeightType::ceil_2d, EdgeWeightType::att, EdgeWeightType::geo})
    if (to_string(type) == name) return type;
  return std::nullopt;
}

void validate(const Instance& instance, const std::string& source) {
  if (instance.waypoints.rows() == 0) throw Error(source + ": the instance has no waypoints");
  check_coordinates(instance.waypoints, source, "waypoint");
  check_coordinates(instance.starts, source, "start");
  check_extent(instance.waypoints, instance.starts, source);
}

Normalisation Normalisation::fit(const Points& waypoints) {
  Normalisation n;
  if (waypoints.rows() == 0) return n;
  n.offset = waypoints.colwise().minCoeff();
  const double extent = (waypoints.colwise().maxCoeff() - n.offset).maxCoeff();
  // All points coincide: any scale maps them to the origin; 1 keeps costs (all 0) exact.
  n.scale = extent > 0 ? extent : 1.0;
  return n;
}

Points Normalisation::apply(const Points& points) const {
  return (points.rowwise() - offset) / scale;
}

}  // namespace mrta
