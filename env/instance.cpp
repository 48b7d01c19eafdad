#include "env/instance.hpp"

#include <cmath>

#include "env/error.hpp"

namespace mrta {

namespace {
void require_finite(const Points& points, const std::string& source, const char* what) {
  for (Eigen::Index i = 0; i < points.rows(); ++i)
    for (int c = 0; c < 2; ++c)
      if (!std::isfinite(points(i, c)))
        throw Error(source + ": " + what + " " + std::to_string(i) + " has a non-finite coordinate (" +
                    (std::isnan(points(i, c)) ? "NaN" : "infinite") + ")");
}
}  // namespace

void validate(const Instance& instance, const std::string& source) {
  if (instance.waypoints.rows() == 0) throw Error(source + ": the instance has no waypoints");
  require_finite(instance.waypoints, source, "waypoint");
  require_finite(instance.starts, source, "start");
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
