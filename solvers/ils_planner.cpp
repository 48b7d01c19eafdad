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
#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <string>

#include "env/error.hpp"
#include "env/rng.hpp"
#include "solvers/two_opt_planner.hpp"

namespace mrta {

namespace {

// SplitMix64: spreads a seed over PCG64's state without SeedSequence's heap use.
std::uint64_t splitmix64(std::uint64_t& x) {
  std::uint64_t z = (x += 0x9e3779b97f4a7c15ULL);
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
  return z ^ (z >> 31);
}

class IlsPlanner final : public TwoOptPlanner {
 public:
  explicit IlsPlanner(const PlannerOptions& options)
      : iterations_(options.ils_iterations), seconds_(options.ils_seconds) {}
  std::string_view name() const override { return "ils"; }

 protected:
  void solve_cycle(const CycleProblem& problem, std::uint64_t seed, std::vector<int>& cycle) override;

 private:
  void kick(std::span<const int> from, std::vector<int>& to, std::array<int, 8>& ends);

  int iterations_;
  double seconds_;
  Pcg64 rng_;
  std::vector<int> best_, kicked_;
};

void IlsPlanner::solve_cycle(const CycleProblem& problem, std::uint64_t seed, std::vector<int>& cycle) {
  TwoOptPlanner::solve_cycle(problem, seed, best_);
  std::uint64_t mix = seed;
  rng_.set_state({splitmix64(mix), splitmix64(mix), splitmix64(mix), splitmix64(mix) | 1});  // odd increment
  LocalSearch& search = this->search();
  double best_length = search.length();
  using clock = std::chrono::steady_clock;
  const auto start = clock::now();
  std::array<int, 8> ends;
  for (int i = 0; iterations_ == 0 || i < iterations_; ++i) {
    if (seconds_ > 0.0 && std::chrono::duration<double>(clock::now() - start).count() >= seconds_) break;
    kick(best_, kicked_, ends);
    search.set_cycle(kicked_, false);
    for (const int node : ends) search.activate(node);
    search.optimise();
    const double length = search.length();
    // Accepting ties lets the search drift across plateaus of equal length.
    if (length <= best_length) {
      best_length = length;
      best_.assign(search.cycle().begin(), search.cycle().end());
    }
  }
  search.set_cycle(best_);
  search.polish();
  cycle.assign(search.cycle().begin(), search.cycle().end());
}

// Double bridge: cut the cycle into A B C D at four random edges and
// reconnect as A C B D, a move 2-opt and Or-opt cannot undo in one step.
void IlsPlanner::kick(std::span<const int> from, std::vector<int>& to, std::array<int, 8>& ends) {
  const int n = static_cast<int>(from.size());
  const int offset = static_cast<int>(rng_.below(static_cast<std::uint64_t>(n)));
  int cut[3];
  do {  // three distinct cuts in 1..n-1, sorted; n >= 4, so a draw succeeds often
    for (int& c : cut) c = 1 + static_cast<int>(rng_.below(static_cast<std::uint64_t>(n - 1)));
    std::sort(cut, cut + 3);
  } while (cut[0] == cut[1] || cut[1] == cut[2]);
  to.clear();
  auto append = [&](int begin, int end) {
    for (int p = begin; p < end; ++p) to.push_back(from[(offset + p) % n]);
  };
  append(0, cut[0]);       // A
  append(cut[1], cut[2]);  // C
  append(cut[0], cut[1]);  // B
  append(cut[2], n);       // D
  // The eight ends of the four segments are the only nodes whose edges changed.
  const int at[8] = {0, cut[0] - 1, cut[0], cut[1] - 1, cut[1], cut[2] - 1, cut[2], n - 1};
  for (int e = 0; e < 8; ++e) ends[e] = from[(offset + at[e]) % n];
}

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
