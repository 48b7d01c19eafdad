// k-means seeds for robot tokens: where robots are interchangeable, a
// clustering of the waypoints gives each robot a place to start from, and a
// distance prior makes a fresh agent allocate roughly as k-means does, which
// policy-gradient training then improves on (the `fleet` agent's
// seeds=kmeans option).
//
// For one instance, waypoints p (N×2, unit square) and K robots:
//   labels = kmeans(p, K, seed 1, best of 4 k-means++ starts)   (env/kmeans.hpp)
//   c_k    = mean of robot k's waypoints (the waypoints' centroid m when k got none)
//   tokens (K×5): 0 cx, 1 cy, 2 cx − mx, 3 cy − my, 4 share (robot k's waypoints / N)
//   d(n, k) = |p_n − c_k|²,  s = max(mean_n min_k d(n, k), 1e-6)   (unit square units²)
//   prior (N×K): (d(n, k) − min_k d(n, k)) / s: 0 at a waypoint's nearest seed, and
//                how much farther the others are, in units of the instance's spread
// The same points give the same bits on any thread.
#pragma once

#include <array>
#include <string_view>

#include "env/batch.hpp"

namespace mrta {

inline constexpr std::array<std::string_view, 5> kmeans_seed_names{"seed_x", "seed_y", "seed_dx", "seed_dy",
                                                                   "seed_share"};
inline constexpr int kmeans_seed_count = static_cast<int>(kmeans_seed_names.size());

// How well the seeds fit: log(s / v), v = max(mean_n |p_n − m|², 1e-6) the
// waypoints' spread round their centroid. About −log K on uniform points, far
// lower where the waypoints come in tight blobs the seeds found.
struct SeedFit {
  double log_spread_ratio = 0.0;
};

// `points`: the instance's N×2 (x, y) rows; fills `tokens` (K×5) and `prior`
// (N×K), K = tokens.rows() = prior.cols(). N = 0 leaves every seed at the origin.
SeedFit kmeans_seeds(const Eigen::Ref<const RowMatrix>& points, Eigen::Ref<RowMatrix> tokens,
                     Eigen::Ref<RowMatrix> prior);

}  // namespace mrta
