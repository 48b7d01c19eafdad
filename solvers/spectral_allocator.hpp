// "spectral": multi-way spectral clustering of the waypoints (Ng, Jordan &
// Weiss 2002), the decoupled baseline of the paper's ablation (section V-D,
// ref. [59]: a 10-NN graph as affinity, no tuning parameters). On the N'
// allocatable waypoints (a shared depot left out, its label -1):
//   W  N'×N'  symmetric 10-nearest-neighbour graph, binary weights
//   L  N'×N'  normalised Laplacian I - D^{-1/2} W D^{-1/2}
//   U  N'×K   eigenvectors of L's K smallest eigenvalues, rows scaled to unit length
//   labels    seeded k-means of U's rows, then enforce_min_per_robot.
// The eigensolver is dense: O(N'³) time, O(N'²) memory (measured on one core:
// 0.3 s at N' = 1000, 4 s at 2000), so N' is capped at kSpectralMaxWaypoints.
#pragma once

#include <Eigen/Core>

#include "solvers/allocator.hpp"

namespace mrta {

inline constexpr int kSpectralNeighbours = 10;        // κ of the affinity graph (the paper's 10-NNG)
inline constexpr int kSpectralKMeansRestarts = 10;    // k-means++ runs on the embedding; best inertia kept
inline constexpr int kSpectralMaxWaypoints = 3000;    // larger N': mrta::Error (est. 13 s, 72 MB per N'×N' matrix)
inline constexpr double kSpectralBridgeWeight = 1e-6; // uniform link added only when W is disconnected

class SpectralAllocator final : public Allocator {
 public:
  std::string_view name() const override { return "spectral"; }
  std::vector<int> allocate(const Points& points, const ProblemDef& problem, std::uint64_t seed) override;
};

// The NJW embedding U (n×k, unit rows) of `points` (n×2, any units) on their
// symmetric kSpectralNeighbours-NN graph. Needs 1 <= k <= n and n >= 2, and
// n <= kSpectralMaxWaypoints (mrta::Error otherwise). A disconnected graph
// gets a weak uniform link (kSpectralBridgeWeight per pair) first, so the
// embedding is well defined whatever the number of components.
Eigen::MatrixXd spectral_embedding(const Points& points, int k);

// Labels in [0, k) for the n rows of `points`: k-means of the embedding,
// seeded. n <= kSpectralNeighbours + 1 (the graph would be complete, its
// eigenvectors carry no geometry): k-means of the coordinates instead.
// No min-size repair here; the allocator adds it.
std::vector<int> spectral_clustering(const Points& points, int k, std::uint64_t seed);

}  // namespace mrta
