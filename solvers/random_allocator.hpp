// "random": every allocatable waypoint gets a uniform robot label, redrawn
// until every robot has min_per_robot waypoints.
#pragma once

#include "solvers/allocator.hpp"

namespace mrta {

class RandomAllocator final : public Allocator {
 public:
  std::string_view name() const override { return "random"; }
  std::vector<int> allocate(const Points& points, const ProblemDef& problem, std::uint64_t seed) override;
};

}  // namespace mrta
