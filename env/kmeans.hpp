// Plain k-means (Lloyd's iterations from k-means++ seeds) on rows of points:
// the clustering behind the "kmeans" and "spectral" allocators and the
// `fleet` agent's k-means robot seeds.
#pragma once

#include <cstdint>
#include <vector>

#include <Eigen/Dense>

namespace mrta {

// Labels in [0, k) for the n rows of `points` (n×d), the best of `restarts`
// seeded k-means++ runs by inertia, each at most `max_iterations` Lloyd steps.
// A cluster may end up empty (k > n, or coincident points); the same seed
// gives the same labels.
std::vector<int> kmeans(const Eigen::MatrixXd& points, int k, std::uint64_t seed, int restarts = 4,
                        int max_iterations = 100);

}  // namespace mrta
