#include "env/coordinates.hpp"

#include <fmt/format.h>

#include <cmath>

#include "env/error.hpp"

namespace mrta {

void check_coordinate(double value, const std::string& source, int line, const std::string& what) {
  if (std::isfinite(value) && std::abs(value) <= max_coordinate) return;
  const std::string where = line > 0 ? fmt::format("{} line {}", source, line) : source;
  const std::string problem = std::isnan(value)    ? "is NaN"
                              : std::isinf(value) ? "is infinite"
                                                  : fmt::format("{:g} is out of range (|value| <= {:g})", value, max_coordinate);
  throw Error(fmt::format("{}: {} {}", where, what, problem));
}

void check_coordinates(const Points& points, const std::string& source, const std::string& what) {
  for (Eigen::Index i = 0; i < points.rows(); ++i)
    for (int c = 0; c < 2; ++c) check_coordinate(points(i, c), source, 0, fmt::format("{} {} {}", what, i, c ? "y" : "x"));
}

void check_extent(const Points& waypoints, const Points& starts, const std::string& source) {
  Eigen::RowVector2d lo = Eigen::RowVector2d::Constant(INFINITY), hi = Eigen::RowVector2d::Constant(-INFINITY);
  for (const Points* points : {&waypoints, &starts})
    if (points->rows() > 0) {
      lo = lo.cwiseMin(points->colwise().minCoeff());
      hi = hi.cwiseMax(points->colwise().maxCoeff());
    }
  const double extent = (hi - lo).maxCoeff();
  if (extent > 0 && extent < min_extent)
    throw Error(fmt::format("{}: the points span only {:g}; distinct points must span at least {:g} (their distances "
                            "would underflow to 0)",
                            source, extent, min_extent));
}

}  // namespace mrta
