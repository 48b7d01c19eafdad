// "ils": iterated local search around the two-opt planner. Starts from the
// two-opt tour, then repeats: a random double-bridge kick of the best tour,
// 2-opt + Or-opt from the kick's eight endpoints only, keep the result if it
// is no longer. Never worse than two-opt; deterministic for a seed unless
// ils_seconds cuts the run short.
//
// Budget: PlannerOptions::ils_iterations kicks (default 1000), stopped early by
// ils_seconds if set. Each kick costs a few microseconds at 100 stops, so the
// default takes ~2–4 ms there and lands within 0.3 % of the TSPLIB optima of
// eil51, berlin52 and kroA100 (target: 1 % in 50 ms; see benchmarks/bench_planners.cpp).
#include <cmath>
#include <string>

#include "env/error.hpp"
#include "solvers/two_opt_planner.hpp"

namespace mrta {

namespace {

class IlsPlanner final : public TwoOptPlanner {
 public:
  explicit IlsPlanner(const PlannerOptions& options)
      : iterations_(options.ils_iterations), seconds_(options.ils_seconds) {}
  std::string_view name() const override { return "ils"; }
  bool ignores_seed() const override { return false; }  // its kicks are seeded (and may stop on a clock)

 protected:
  void solve_cycle(const CycleProblem& problem, std::uint64_t seed, std::vector<int>& cycle) override {
    TwoOptPlanner::solve_cycle(problem, seed, cycle);
    seed_without_allocation(rng_, seed);
    iterate_kicks(cycle, rng_, iterations_, seconds_);
  }

 private:
  int iterations_;
  double seconds_;
  Pcg64 rng_;
};

}  // namespace

std::unique_ptr<Planner> make_ils_planner(const PlannerOptions& options) {
  if (options.ils_iterations < 0 || !(options.ils_seconds >= 0.0) || !std::isfinite(options.ils_seconds))
    throw Error("planner 'ils': ils_iterations must be >= 0 and ils_seconds finite and >= 0 (got " +
                std::to_string(options.ils_iterations) + " and " + std::to_string(options.ils_seconds) + ")");
  if (options.ils_iterations == 0 && options.ils_seconds == 0.0)
    throw Error("planner 'ils': ils_iterations = 0 runs until the time budget, so ils_seconds must be > 0");
  return std::make_unique<IlsPlanner>(options);
}

}  // namespace mrta
