// "exact": Held–Karp, optimal for up to 12 stops (14 local nodes with an
// origin and an open end's dummy).
#include <string>

#include "env/error.hpp"
#include "solvers/cycle_planner.hpp"

namespace mrta {

namespace {

constexpr int max_stops = 12;
static_assert(max_stops + 2 <= HeldKarp::max_nodes);

class ExactPlanner final : public CyclePlanner {
 public:
  ExactPlanner() : CyclePlanner(max_stops) {}
  std::string_view name() const override { return "exact"; }
  bool ignores_seed() const override { return true; }

 protected:
  // Reached only past max_stops: 2^n memory makes larger calls a mistake, not a wait.
  void solve_cycle(const CycleProblem& problem, std::uint64_t, std::vector<int>&) override {
    throw Error("planner 'exact' (Held-Karp) solves at most " + std::to_string(max_stops) +
                " stops, got " + std::to_string(problem.stop_count()) + "; use 'two-opt' or 'ils'");
  }
};

}  // namespace

std::unique_ptr<Planner> make_exact_planner() { return std::make_unique<ExactPlanner>(); }

}  // namespace mrta
