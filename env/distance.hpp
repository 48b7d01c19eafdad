// Dense symmetric distance matrix over a point set (waypoints, then any starts).
// Entries are in the points' units: real Euclidean by default, or TSPLIB's own
// integer rounding of the instance's EDGE_WEIGHT_TYPE (`--distance tsplib`).
#pragma once

#include <string_view>
#include <vector>

#include "env/instance.hpp"

namespace mrta {

enum class Metric { euclidean, tsplib };

Metric parse_metric(std::string_view name);  // "euclidean" | "tsplib"; mrta::Error otherwise

// One TSPLIB distance between two points under `type` (TSPLIB 95, section 2):
// EUC_2D nint, CEIL_2D ceiling, ATT pseudo-Euclidean, GEO great-circle in km.
double tsplib_distance(EdgeWeightType type, double xi, double yi, double xj, double yj);

class DistanceMatrix {
 public:
  DistanceMatrix() = default;
  // points: n×2. O(n²) time and memory.
  DistanceMatrix(const Points& points, Metric metric = Metric::euclidean,
                 EdgeWeightType type = EdgeWeightType::euc_2d);
  // Given pairwise distances (row-major n×n, any units, e.g. obstacle-aware
  // path lengths). Throws mrta::Error naming `source` unless there are n×n
  // finite, non-negative, symmetric entries with a zero diagonal.
  static DistanceMatrix from_entries(int n, std::vector<double> entries, std::string_view source);

  double operator()(int i, int j) const { return d_[static_cast<std::size_t>(i) * n_ + j]; }
  int size() const { return n_; }

 private:
  int n_ = 0;
  std::vector<double> d_;  // row-major n×n
};

}  // namespace mrta
