#include "solvers/two_opt_planner.hpp"

#include <algorithm>
#include <chrono>
#include <limits>

namespace mrta {

namespace {
// SplitMix64 steps.
std::uint64_t splitmix64(std::uint64_t& x) {
  std::uint64_t z = (x += 0x9e3779b97f4a7c15ULL);
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
  return z ^ (z >> 31);
}

// The kicks of small depot and open problems: fixed, so two-opt stays seed-independent.
constexpr std::uint64_t small_kick_seed = 0x2f0b7c4d;
}  // namespace

void seed_without_allocation(Pcg64& rng, std::uint64_t seed) {
  rng.set_state({splitmix64(seed), splitmix64(seed), splitmix64(seed), splitmix64(seed) | 1});  // odd increment
}

void TwoOptPlanner::solve_cycle(const CycleProblem& problem, std::uint64_t, std::vector<int>& cycle) {
  const int n = problem.size();
  search_.load(problem);
  double best = std::numeric_limits<double>::infinity();
  // Sparse problems start from greedy alone: at N = 100,000, K = 10 the three
  // nearest-neighbour starts (KdTree walks) shorten the plan by 0.03 % for 25 % more time.
  const int starts = problem.dense() ? nearest_starts : 0;
  for (int start = 0; start <= starts; ++start) {
    if (start == 0)
      greedy_.build(problem, search_.neighbour_lists(), search_.neighbours_per_node(), start_);
    else
      nearest_neighbour_cycle(problem, (problem.anchor() + (start - 1) * n / nearest_starts) % n, start_,
                              visited_);
    search_.set_cycle(start_);
    search_.optimise();
    if (const double length = search_.length(); length < best) {
      best = length;
      cycle.assign(search_.cycle().begin(), search_.cycle().end());
    }
  }
  // The full 2-opt scan only once, on the winner: the guarantee matters for the result alone.
  search_.set_cycle(cycle);
  search_.polish();
  cycle.assign(search_.cycle().begin(), search_.cycle().end());
  const bool free_closed = problem.size() == problem.stop_count();  // neither an origin nor a dummy
  if (!free_closed && n <= small_nodes) {
    seed_without_allocation(kick_rng_, small_kick_seed);
    iterate_kicks(cycle, kick_rng_, kicks_per_node * n, 0.0);
  }
}

void TwoOptPlanner::iterate_kicks(std::vector<int>& best, Pcg64& rng, int kicks, double seconds) {
  double best_length = search_.length();
  using clock = std::chrono::steady_clock;
  const auto start = clock::now();
  std::array<int, 8> ends;
  for (int i = 0; kicks == 0 || i < kicks; ++i) {
    if (seconds > 0.0 && std::chrono::duration<double>(clock::now() - start).count() >= seconds) break;
    kick(best, rng, kicked_, ends);
    search_.set_cycle(kicked_, false);
    for (const int node : ends) search_.activate(node);
    search_.optimise();
    const double length = search_.length();
    // Accepting ties lets the search drift across plateaus of equal length.
    if (length <= best_length) {
      best_length = length;
      best.assign(search_.cycle().begin(), search_.cycle().end());
    }
  }
  search_.set_cycle(best);
  search_.polish();
  best.assign(search_.cycle().begin(), search_.cycle().end());
}

// Double bridge: cut the cycle into A B C D at four random edges and
// reconnect as A C B D, a move 2-opt and Or-opt cannot undo in one step.
void TwoOptPlanner::kick(std::span<const int> from, Pcg64& rng, std::vector<int>& to, std::array<int, 8>& ends) {
  const int n = static_cast<int>(from.size());
  const int offset = static_cast<int>(rng.below(static_cast<std::uint64_t>(n)));
  int cut[3];
  do {  // three distinct cuts in 1..n-1, sorted; n >= 4, so a draw succeeds often
    for (int& c : cut) c = 1 + static_cast<int>(rng.below(static_cast<std::uint64_t>(n - 1)));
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

std::unique_ptr<Planner> make_two_opt_planner() { return std::make_unique<TwoOptPlanner>(); }

}  // namespace mrta
