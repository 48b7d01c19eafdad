#include "env/distance.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <utility>

#include "env/error.hpp"

namespace mrta {

Metric parse_metric(std::string_view name) {
  if (name == "euclidean") return Metric::euclidean;
  if (name == "tsplib") return Metric::tsplib;
  throw Error("unknown distance '" + std::string(name) + "' (known: euclidean, tsplib)");
}

namespace {
// TSPLIB's GEO: coordinates are DDD.MM (degrees and minutes), converted with PI = 3.141592.
double geo_radians(double x) {
  constexpr double pi = 3.141592;
  const double degrees = std::trunc(x);
  const double minutes = x - degrees;
  return pi * (degrees + 5.0 * minutes / 3.0) / 180.0;
}
}  // namespace

double tsplib_distance(EdgeWeightType type, double xi, double yi, double xj, double yj) {
  const double dx = xi - xj, dy = yi - yj;
  switch (type) {
    case EdgeWeightType::euc_2d: return std::floor(std::sqrt(dx * dx + dy * dy) + 0.5);
    case EdgeWeightType::ceil_2d: return std::ceil(std::sqrt(dx * dx + dy * dy));
    case EdgeWeightType::att: {
      const double r = std::sqrt((dx * dx + dy * dy) / 10.0);
      const double t = std::floor(r + 0.5);
      return t < r ? t + 1.0 : t;
    }
    case EdgeWeightType::geo: {
      constexpr double earth_radius = 6378.388;
      const double lat_i = geo_radians(xi), lon_i = geo_radians(yi);
      const double lat_j = geo_radians(xj), lon_j = geo_radians(yj);
      const double q1 = std::cos(lon_i - lon_j);
      const double q2 = std::cos(lat_i - lat_j);
      const double q3 = std::cos(lat_i + lat_j);
      // TSPLIB truncates (int)(...) + 1; identical points give 0 instead, as a
      // distance to oneself must.
      if (xi == xj && yi == yj) return 0.0;
      return std::trunc(earth_radius * std::acos(0.5 * ((1.0 + q1) * q2 - (1.0 - q1) * q3)) + 1.0);
    }
  }
  return 0.0;
}

double DistanceMatrix::computed(int i, int j) const {
  if (i > j) std::swap(i, j);
  if (metric_ == Metric::euclidean) return (points_.row(i) - points_.row(j)).norm();
  return tsplib_distance(type_, points_(i, 0), points_(i, 1), points_(j, 0), points_(j, 1));
}

DistanceMatrix::DistanceMatrix(const Points& points, Metric metric, EdgeWeightType type)
    : n_(static_cast<int>(points.rows())),
      dense_(points.rows() <= dense_limit),
      from_points_(true),
      metric_(metric),
      type_(type),
      points_(points) {
  if (!dense_) return;
  d_.assign(static_cast<std::size_t>(n_) * static_cast<std::size_t>(n_), 0.0);
  // The upper triangle in 8×8 tiles, each mirrored at once: the copies'
  // column writes then stay within a few cache lines (3× faster at n = 1024).
  constexpr int tile = 16;
  for (int ib = 0; ib < n_; ib += tile)
    for (int jb = ib; jb < n_; jb += tile)
      for (int i = ib; i < std::min(ib + tile, n_); ++i)
        for (int j = std::max(jb, i + 1); j < std::min(jb + tile, n_); ++j) {
          const double d = computed(i, j);
          d_[static_cast<std::size_t>(i) * n_ + j] = d;
          d_[static_cast<std::size_t>(j) * n_ + i] = d;
        }
}

double DistanceMatrix::bound(std::span<const int> nodes) const {
  if (!from_points_) throw Error("DistanceMatrix::bound: the distances were given, not computed from coordinates");
  if (nodes.empty()) return 0.0;
  double min_x = points_(nodes[0], 0), max_x = min_x, min_y = points_(nodes[0], 1), max_y = min_y;
  for (const int i : nodes) {
    min_x = std::min(min_x, points_(i, 0));
    max_x = std::max(max_x, points_(i, 0));
    min_y = std::min(min_y, points_(i, 1));
    max_y = std::max(max_y, points_(i, 1));
  }
  // Every metric but GEO grows with |dx| and |dy|, which the box's diagonal
  // bounds; the margin covers rounding. GEO's great circles are at most half
  // the earth's circumference (π · 6378.388 km, 20,038 km), plus one.
  if (metric_ == Metric::tsplib && type_ == EdgeWeightType::geo) return 20040.0;
  const double diagonal = std::hypot(max_x - min_x, max_y - min_y) * (1.0 + 1e-9);
  return metric_ == Metric::euclidean ? diagonal : tsplib_distance(type_, 0.0, 0.0, diagonal, 0.0) + 1.0;
}

DistanceMatrix DistanceMatrix::from_entries(int n, std::vector<double> entries, std::string_view source) {
  const std::string where(source);
  if (n < 0 || entries.size() != static_cast<std::size_t>(n) * static_cast<std::size_t>(n))
    throw Error(where + ": expected " + std::to_string(n) + "x" + std::to_string(n) + " distances, got " +
                std::to_string(entries.size()));
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) {
      const double d = entries[static_cast<std::size_t>(i) * n + j];
      const double back = entries[static_cast<std::size_t>(j) * n + i];
      if (!std::isfinite(d) || d < 0.0 || (i == j && d != 0.0) || d != back)
        throw Error(where + ": distance " + std::to_string(i) + "-" + std::to_string(j) +
                    " must be finite, non-negative, symmetric and 0 on the diagonal");
    }
  DistanceMatrix m;
  m.n_ = n;
  m.d_ = std::move(entries);
  return m;
}

}  // namespace mrta
