// Symmetric distances over a point set (waypoints, then any starts).
// Entries are in the points' units: real Euclidean by default, or TSPLIB's own
// integer rounding of the instance's EDGE_WEIGHT_TYPE (`--distance tsplib`).
#pragma once

#include <span>
#include <string_view>
#include <vector>

#include "env/instance.hpp"

namespace mrta {

enum class Metric { euclidean, tsplib };

Metric parse_metric(std::string_view name);  // "euclidean" | "tsplib"; mrta::Error otherwise

// One TSPLIB distance between two points under `type` (TSPLIB 95, section 2):
// EUC_2D nint, CEIL_2D ceiling, ATT pseudo-Euclidean, GEO great-circle in km.
double tsplib_distance(EdgeWeightType type, double xi, double yi, double xj, double yj);

// The distances between the nodes of a problem. Dense (n×n entries, a
// look-up) when that is cheap: up to dense_limit points, and always for
// given entries (from_entries, e.g. obstacle-aware grid distances). Beyond
// dense_limit points, each distance is computed from the coordinates when
// asked, by the same arithmetic the dense matrix is filled with, so both give
// the same bits (tests/env/test_distance.cpp): memory O(n) instead of O(n²).
class DistanceMatrix {
 public:
  // Up to this many points the matrix is dense: 1024² doubles are 8 MiB,
  // within the last-level cache of any current CPU, and filled in ~1.5 ms.
  // A look-up is then no cheaper than computing the distance (~3.5 ns either
  // way, BM_DistanceLookup), and beyond the cache filling the matrix gets an
  // order of magnitude slower per entry (on this machine's 32 MiB L3:
  // 7 ms at 2040 points, 96 ms at 2048; BM_DistanceMatrix), while its memory
  // grows as n² (3.2 GB at 20,000 points, 80 GB at 100,000).
  static constexpr int dense_limit = 1024;

  DistanceMatrix() = default;
  // points: n×2. Dense up to dense_limit points (O(n²) time and memory), else
  // computed on the fly (O(n) memory).
  DistanceMatrix(const Points& points, Metric metric = Metric::euclidean,
                 EdgeWeightType type = EdgeWeightType::euc_2d);
  // Given pairwise distances (row-major n×n, any units, e.g. obstacle-aware
  // path lengths). Throws mrta::Error naming `source` unless there are n×n
  // finite, non-negative, symmetric entries with a zero diagonal.
  static DistanceMatrix from_entries(int n, std::vector<double> entries, std::string_view source);

  double operator()(int i, int j) const {
    return dense_ ? d_[static_cast<std::size_t>(i) * n_ + j] : computed(i, j);
  }
  int size() const { return n_; }
  bool dense() const { return dense_; }
  // Dense only: row i of the matrix, for loops that read many entries.
  const double* row(int i) const { return d_.data() + static_cast<std::size_t>(i) * n_; }

  // The points the distances come from (n×2), or nullptr for given entries.
  const Points* coordinates() const { return from_points_ ? &points_ : nullptr; }
  // An upper bound on the distance between any two of `nodes`, from their
  // bounding box: O(|nodes|). Only for distances from coordinates.
  double bound(std::span<const int> nodes) const;

 private:
  // The distance as the dense matrix holds it: its upper triangle (i < j) is
  // what is computed, the lower one a copy. Out of line, so that operator()
  // stays small enough to inline into the planners' dense hot loops.
  double computed(int i, int j) const;

  int n_ = 0;
  bool dense_ = true;
  bool from_points_ = false;
  Metric metric_ = Metric::euclidean;
  EdgeWeightType type_ = EdgeWeightType::euc_2d;
  Points points_;         // from coordinates: n×2
  std::vector<double> d_;  // dense: row-major n×n
};

}  // namespace mrta
