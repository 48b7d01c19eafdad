// "kmeans": Lloyd's k-means with k-means++ initialisation (seeded) on the
// unit-square coordinates, one cluster per robot, then min_per_robot enforced.
#pragma once

#include "solvers/allocator.hpp"

namespace mrta {

class KMeansAllocator final : public Allocator {
 public:
  std::string_view name() const override { return "kmeans"; }
  std::vector<int> allocate(const Points& points, const ProblemDef& problem, std::uint64_t seed) override;
};

// Plain k-means on `points` (n×d rows): labels in [0, k), best of `restarts`
// k-means++ runs by inertia. Shared with the spectral allocator's embedding.
std::vector<int> kmeans(const Eigen::MatrixXd& points, int k, std::uint64_t seed, int restarts = 4,
                        int max_iterations = 100);

}  // namespace mrta
