// "kmeans": Lloyd's k-means with k-means++ initialisation (seeded) on the
// unit-square coordinates, one cluster per robot, then min_per_robot enforced.
#pragma once

#include "env/kmeans.hpp"  // kmeans(), which the spectral allocator shares
#include "solvers/allocator.hpp"

namespace mrta {

class KMeansAllocator final : public Allocator {
 public:
  std::string_view name() const override { return "kmeans"; }
  std::vector<int> allocate(const Points& points, const ProblemDef& problem, std::uint64_t seed) override;
};

}  // namespace mrta
