// Robot seeds: where robots are interchangeable (free or shared depots), a
// classical clustering of the waypoints gives each robot a place to start
// from, and a prior makes a fresh agent allocate as that clustering does;
// policy-gradient training then learns where to depart from it (the `fleet`
// agent's seeds option).
//
// For one instance, waypoints p (N×2, unit square) and K robots:
//   labels  kmeans: kmeans(p, K, seed 1, best of 4 k-means++ starts)  (env/kmeans.hpp)
//           single-link: the minimum spanning tree without its K − 1 longest edges
//                        (env/single_linkage.hpp), what min-sum with free depots rewards
//   c_k     mean of robot k's waypoints (the waypoints' centroid m when k got none)
//   tokens (K×5): 0 cx, 1 cy, 2 cx − mx, 3 cy − my, 4 share (robot k's waypoints / N)
//   prior (N×K):  0 where labels(n) = k, else 1
//   fit           log(s / v): s = mean_n |p_n − c_{labels n}|², v = mean_n |p_n − m|²
//                 (both at least 1e-6): about −log K on uniform points, far lower where
//                 the waypoints come in tight blobs the seeds found
// The same points give the same bits on any thread. The clusterings allocate
// their scratch (a few vectors of N and K entries) on every call: with seeds,
// a warmed-up `fleet` forward is the one that still allocates (agents/agent.hpp);
// a greedy solve at N=100, K=10 with the shipped minsum takes 0.68 ms.
#pragma once

#include <array>
#include <string_view>

#include "env/batch.hpp"

namespace mrta {

enum class SeedMethod { kmeans, single_link };

inline constexpr std::array<std::string_view, 5> robot_seed_names{"seed_x", "seed_y", "seed_dx", "seed_dy",
                                                                  "seed_share"};
inline constexpr int robot_seed_count = static_cast<int>(robot_seed_names.size());

struct SeedFit {
  double log_spread_ratio = 0.0;
};

// `points`: the instance's N×2 (x, y) rows; fills `tokens` (K×5) and `prior`
// (N×K), K = tokens.rows() = prior.cols(). N = 0 leaves every seed at the origin.
SeedFit robot_seeds(SeedMethod method, const Eigen::Ref<const RowMatrix>& points, Eigen::Ref<RowMatrix> tokens,
                    Eigen::Ref<RowMatrix> prior);

}  // namespace mrta
