// "nearest": the nearest-neighbour construction alone. Fast and about 25 %
// above optimal on uniform points; a baseline, and the floor the others beat.
#include "solvers/cycle_construct.hpp"
#include "solvers/cycle_planner.hpp"

namespace mrta {

namespace {

class NearestPlanner final : public CyclePlanner {
 public:
  NearestPlanner() : CyclePlanner(3) {}
  std::string_view name() const override { return "nearest"; }
  bool ignores_seed() const override { return true; }

 protected:
  void solve_cycle(const CycleProblem& problem, std::uint64_t, std::vector<int>& cycle) override {
    nearest_neighbour_cycle(problem, problem.anchor(), cycle, visited_);
  }

 private:
  std::vector<unsigned char> visited_;
};

}  // namespace

std::unique_ptr<Planner> make_nearest_planner() { return std::make_unique<NearestPlanner>(); }

}  // namespace mrta
