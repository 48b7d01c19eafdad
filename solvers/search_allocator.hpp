// "search": the reference solver. k-means allocation, each tour planned by the
// two-opt planner, then route-to-route local search (solvers/mtsp_search.hpp)
// for `budget`: 1000 kick-and-descend rounds by default, so results repeat
// exactly for a seed. Costs are those of the instance's own distances.
#pragma once

#include "solvers/allocator.hpp"
#include "solvers/mtsp_search.hpp"

namespace mrta {

class SearchAllocator final : public PlanningAllocator {
 public:
  static constexpr int default_rounds = 1000;

  explicit SearchAllocator(SearchBudget budget = {default_rounds, 0.0}) : budget_(budget) {}
  std::string_view name() const override { return "search"; }
  std::optional<Plan> plan(const Points& points, const DistanceMatrix& dist, const ProblemDef& problem,
                           std::uint64_t seed) override;

 private:
  SearchBudget budget_;
};

}  // namespace mrta
