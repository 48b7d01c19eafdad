#include "solvers/mtsp_search.hpp"

#include <algorithm>
#include <charconv>
#include <chrono>
#include <cmath>
#include <limits>
#include <memory>
#include <numeric>
#include <optional>
#include <span>
#include <utility>
#include <string>

#include "env/error.hpp"
#include "env/rng.hpp"
#include "solvers/kmeans_allocator.hpp"
#include "solvers/planner.hpp"

namespace mrta {

SearchBudget parse_search_budget(std::string_view text) {
  const std::string what(text);
  auto number = [&](std::string_view digits) {
    double value = 0.0;
    const auto [end, ec] = std::from_chars(digits.data(), digits.data() + digits.size(), value);
    if (ec != std::errc() || end != digits.data() + digits.size() || !(value > 0.0) || !std::isfinite(value))
      throw Error("search budget '" + what + "': expected a positive number of rounds (500) or a time (50ms, 2s)");
    return value;
  };
  SearchBudget budget;
  if (text.ends_with("ms")) {
    budget.seconds = number(text.substr(0, text.size() - 2)) / 1000.0;
  } else if (text.ends_with("s")) {
    budget.seconds = number(text.substr(0, text.size() - 1));
  } else {
    const double rounds = number(text);
    if (rounds != std::floor(rounds) || rounds > std::numeric_limits<int>::max())
      throw Error("search budget '" + what + "': a number of rounds must be a whole number");
    budget.rounds = static_cast<int>(rounds);
  }
  return budget;
}

namespace {

constexpr int neighbour_count = 12;   // candidate partners per waypoint for the inter-tour moves
constexpr int stall_rounds = 100;     // rounds without a new best before a restart
constexpr double tolerance = 1e-9;    // relative: smaller gains are rounding, not progress
// Of a time budget, the share kept for the final polish. On the longest tour
// (the makespan) the ils planner gained 0-0.37 % at 50 stops (6 instances,
// N = 100, K = 2, 3-4 ms a tour); 10 ms more of rounds buy about 0.1 % at
// N = 100, K = 5 (docs/benchmarks.md).
constexpr double polish_share = 0.1;
constexpr int stops_between_clock_reads = 16;  // a descent reads the clock this often (~0.1 ms at N = 100)

// When a time budget runs out; never under a round budget, which keeps such a
// search deterministic.
class Deadline {
 public:
  using Clock = std::chrono::steady_clock;
  Deadline() = default;
  Deadline(Clock::time_point from, double seconds)
      : at_(from + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(seconds))) {}
  bool passed() const { return at_ && Clock::now() >= *at_; }
  // Seconds left, 0 once passed; infinity without a deadline.
  double seconds_left() const {
    if (!at_) return std::numeric_limits<double>::infinity();
    return std::max(0.0, std::chrono::duration<double>(*at_ - Clock::now()).count());
  }

 private:
  std::optional<Clock::time_point> at_;
};

// Plan quality in the order the objective ranks it: makespan first for `max`
// (the total breaks ties, so a move that shortens a tour off the critical one
// still counts), the total alone for `sum`.
struct Score {
  double max = 0.0, sum = 0.0;
};

bool improves(Objective objective, const Score& next, const Score& now) {
  const auto below = [](double a, double b) { return a < b - tolerance * (1.0 + std::abs(b)); };
  if (objective == Objective::sum) return below(next.sum, now.sum);
  if (below(next.max, now.max)) return true;
  return !below(now.max, next.max) && below(next.sum, now.sum);
}

class Search {
 public:
  Search(const Points& points, const DistanceMatrix& dist, const ProblemDef& problem, std::uint64_t seed)
      : points_(points), dist_(dist), problem_(problem), planner_(make_planner("two-opt")), rng_(seed) {
    const int n = static_cast<int>(points.rows());
    for (int k = 0; k < problem.robots; ++k) ends_.push_back(tour_ends(problem, n, k));
    // 2-opt* joins one tour's head to another's tail; a free closed cycle has neither.
    tails_ = problem.depot != DepotKind::none || problem.open;
    for (int i = 0; i < n; ++i)
      if (!(problem.depot == DepotKind::shared && i == problem.depot_index)) stops_.push_back(i);
    route_of_.assign(static_cast<std::size_t>(n), -1);
    position_.assign(static_cast<std::size_t>(n), -1);
    for (int x : stops_) {
      std::vector<int> others;
      for (int y : stops_)
        if (y != x) others.push_back(y);
      const auto keep = std::min<std::size_t>(others.size(), neighbour_count);
      std::partial_sort(others.begin(), others.begin() + static_cast<std::ptrdiff_t>(keep), others.end(),
                        [&](int a, int b) { return dist(x, a) < dist(x, b) || (dist(x, a) == dist(x, b) && a < b); });
      others.resize(keep);
      neighbours_.push_back(std::move(others));
    }
  }

  // planned: the tours come from a finished descent, so re-planning them again is wasted work.
  void load(const std::vector<std::vector<int>>& routes, bool planned = false) {
    routes_ = routes;
    routes_.resize(static_cast<std::size_t>(problem_.robots));
    lengths_.assign(routes_.size(), 0.0);
    dirty_.assign(routes_.size(), true);
    for (std::size_t r = 0; r < routes_.size(); ++r) refresh(static_cast<int>(r));
    if (planned) dirty_.assign(routes_.size(), false);
  }

  // Fresh routes from a seeded k-means allocation, each planned by the planner.
  void load_kmeans(std::uint64_t seed) {
    const auto labels = KMeansAllocator().allocate(points_, problem_, seed);
    std::vector<std::vector<int>> routes(static_cast<std::size_t>(problem_.robots));
    for (int x : stops_) routes[static_cast<std::size_t>(labels[static_cast<std::size_t>(x)])].push_back(x);
    load(routes);
  }

  // Gives every short tour waypoints from tours that can spare them, cheapest first.
  void repair() {
    for (int r = 0; r < robots(); ++r)
      while (size(r) < problem_.min_per_robot) {
        double best = std::numeric_limits<double>::infinity();
        int from = -1, at = -1, slot = 0;
        for (int a = 0; a < robots(); ++a) {
          if (a == r || size(a) <= problem_.min_per_robot) continue;
          for (int i = 0; i < size(a); ++i)
            for (int j = 0; j <= size(r); ++j) {
              const double delta = insertion_cost(r, j, stop(a, i)) - removal_gain(a, i);
              if (delta < best) best = delta, from = a, at = i, slot = j;
            }
        }
        if (from < 0) throw Error("search: too few waypoints to give every robot min_per_robot");
        move(from, at, r, slot);
      }
  }

  // First-improvement descent to a plan no inter-tour move and no re-planning
  // improves, or until `stop` passes: every move keeps the plan valid and its
  // lengths exact, so a descent cut short leaves a plan as good as any it passed.
  void descend(const Deadline& stop = {}) {
    std::vector<int> order = stops_;
    for (std::size_t i = order.size(); i > 1; --i) std::swap(order[i - 1], order[rng_.below(i)]);
    for (bool improved = true; improved;) {
      improved = false;
      for (int r = 0; r < robots(); ++r)
        if (dirty_[static_cast<std::size_t>(r)]) {
          dirty_[static_cast<std::size_t>(r)] = false;
          replan(r);
        }
      for (std::size_t i = 0; i < order.size(); ++i) {
        if (i % stops_between_clock_reads == 0 && stop.passed()) return;
        const int x = order[i];
        improved |= try_relocate(x) || try_swap(x) || try_exchange(x) || (tails_ && try_two_opt_star(x));
      }
    }
  }

  // Re-plans the tours with the ils planner, longest first, until `end`: the
  // search compares plans by two-opt tours (fast, within about 1 % of
  // optimal), the answer deserves better, and the longest tour is the makespan.
  // Each tour's seed is drawn in tour order whatever the order of polishing, so
  // a polish that `end` does not cut short gives the same tours as before.
  void polish(const Deadline& end = {}) {
    std::vector<std::uint64_t> seeds(static_cast<std::size_t>(robots()));
    std::vector<int> order;
    for (int r = 0; r < robots(); ++r)
      if (size(r) >= 4) {  // up to 3 stops every planner is exact
        seeds[static_cast<std::size_t>(r)] = derive_seed(rng_(), 0);
        order.push_back(r);
      }
    std::stable_sort(order.begin(), order.end(), [&](int a, int b) {
      return lengths_[static_cast<std::size_t>(a)] > lengths_[static_cast<std::size_t>(b)];
    });
    for (int r : order) {
      const double left = end.seconds_left();
      if (left <= 0.0) return;
      PlannerOptions options;
      if (std::isfinite(left)) options.ils_seconds = left;
      auto& route = routes_[static_cast<std::size_t>(r)];
      make_planner("ils", options)->plan(dist_, route, ends_[static_cast<std::size_t>(r)],
                                         seeds[static_cast<std::size_t>(r)], tour_);
      if (tour_.length < lengths_[static_cast<std::size_t>(r)]) {
        route.assign(tour_.stops.begin(), tour_.stops.end());
        refresh(r);
      }
    }
  }

  // A random step away from the current plan, kept within min_per_robot.
  void kick() {
    if (robots() < 2) return;
    const double draw = rng_.uniform();
    const int moves = 1 + static_cast<int>(rng_.below(3));
    if (draw < 0.25) {
      collapse();
    } else if (draw < 0.5) {
      // Sizes stay as they are: the only kick left when every tour is at min_per_robot.
      for (int i = 0; i < moves; ++i) swap_random();
    } else {
      for (int i = 0; i < moves; ++i) move_segment();
    }
    for (int r = 0; r < robots(); ++r) refresh(r);
  }

  Score score() const {
    Score s;
    for (double length : lengths_) s.max = std::max(s.max, length), s.sum += length;
    return s;
  }
  const std::vector<std::vector<int>>& routes() const { return routes_; }

  Plan plan() const {
    Plan p;
    p.routes = routes_;
    p.route_lengths = lengths_;
    p.cost = objective_cost(problem_.objective, lengths_);
    for (const auto& route : routes_) p.degenerate |= static_cast<int>(route.size()) < problem_.min_per_robot;
    return p;
  }

  Pcg64& rng() { return rng_; }

 private:
  int robots() const { return problem_.robots; }
  int size(int r) const { return static_cast<int>(routes_[static_cast<std::size_t>(r)].size()); }
  int stop(int r, int i) const { return routes_[static_cast<std::size_t>(r)][static_cast<std::size_t>(i)]; }
  // Distance with -1 standing for "no node" (an open end, or a free tour's wrap that does not exist).
  double d(int a, int b) const { return a < 0 || b < 0 ? 0.0 : dist_(a, b); }
  int origin(int r) const { return ends_[static_cast<std::size_t>(r)].origin; }
  bool closed(int r) const { return !ends_[static_cast<std::size_t>(r)].open; }

  // The node before position i and after it, as tour_length walks the tour.
  int before(int r, int i) const {
    if (i > 0) return stop(r, i - 1);
    if (origin(r) >= 0) return origin(r);
    return closed(r) && size(r) > 1 ? stop(r, size(r) - 1) : -1;
  }
  int after(int r, int i) const {
    if (i + 1 < size(r)) return stop(r, i + 1);
    if (origin(r) >= 0) return closed(r) ? origin(r) : -1;
    return closed(r) && size(r) > 1 ? stop(r, 0) : -1;
  }
  // How much shorter tour r gets without its stop at position i.
  double removal_gain(int r, int i) const {
    const int x = stop(r, i), p = before(r, i), n = after(r, i);
    return d(p, x) + d(x, n) - (p == n ? 0.0 : d(p, n));
  }
  // How much longer tour r gets with x inserted before position j (0..size).
  double insertion_cost(int r, int j, int x) const {
    return insertion_delta(routes_[static_cast<std::size_t>(r)], ends_[static_cast<std::size_t>(r)], j, x);
  }
  double insertion_delta(std::span<const int> stops, TourEnds ends, int j, int x) const {
    const int l = static_cast<int>(stops.size()), o = ends.origin;
    const bool loop = !ends.open;
    int a, b;
    if (l == 0) {
      a = o;
      b = loop ? o : -1;
    } else {
      a = j > 0 ? stops[j - 1] : (o >= 0 ? o : (loop ? stops[l - 1] : -1));
      b = j < l ? stops[j] : (o >= 0 ? (loop ? o : -1) : (loop ? stops[0] : -1));
    }
    // A free closed tour of one stop y has no edge to break: inserting gives y-x-y.
    return d(a, x) + d(x, b) - (a == b ? 0.0 : d(a, b));
  }
  // Cheapest place for x in `stops`: (added length, position).
  std::pair<double, int> best_insertion(std::span<const int> stops, TourEnds ends, int x) const {
    std::pair<double, int> best{std::numeric_limits<double>::infinity(), 0};
    for (int j = 0; j <= static_cast<int>(stops.size()); ++j)
      if (const double delta = insertion_delta(stops, ends, j, x); delta < best.first) best = {delta, j};
    return best;
  }
  Score score_with(int a, double length_a, int b, double length_b) const {
    Score s;
    for (int r = 0; r < robots(); ++r) {
      const double length = r == a ? length_a : r == b ? length_b : lengths_[static_cast<std::size_t>(r)];
      s.max = std::max(s.max, length);
      s.sum += length;
    }
    return s;
  }

  // Exact length and positions of tour r after its stops changed.
  void refresh(int r) {
    auto& route = routes_[static_cast<std::size_t>(r)];
    lengths_[static_cast<std::size_t>(r)] = tour_length(dist_, route, ends_[static_cast<std::size_t>(r)]);
    for (std::size_t i = 0; i < route.size(); ++i) {
      route_of_[static_cast<std::size_t>(route[i])] = r;
      position_[static_cast<std::size_t>(route[i])] = static_cast<int>(i);
    }
    dirty_[static_cast<std::size_t>(r)] = true;
  }

  void move(int from, int at, int to, int slot) {
    auto& source = routes_[static_cast<std::size_t>(from)];
    const int x = source[static_cast<std::size_t>(at)];
    source.erase(source.begin() + at);
    auto& target = routes_[static_cast<std::size_t>(to)];
    target.insert(target.begin() + slot, x);
    refresh(from);
    refresh(to);
  }

  bool replan(int r) {
    auto& route = routes_[static_cast<std::size_t>(r)];
    if (route.size() < 3) return false;  // every order of 1 or 2 stops is the same tour
    planner_->plan(dist_, route, ends_[static_cast<std::size_t>(r)], derive_seed(rng_(), 0), tour_);
    if (!(tour_.length < lengths_[static_cast<std::size_t>(r)] * (1.0 - tolerance))) return false;
    route.assign(tour_.stops.begin(), tour_.stops.end());
    refresh(r);
    return true;
  }

  bool try_relocate(int x) {
    const int a = route_of_[static_cast<std::size_t>(x)], i = position_[static_cast<std::size_t>(x)];
    if (size(a) <= problem_.min_per_robot) return false;
    const double shorter = lengths_[static_cast<std::size_t>(a)] - removal_gain(a, i);
    const Score now = score();
    auto attempt = [&](int b, int j) {
      const double longer = lengths_[static_cast<std::size_t>(b)] + insertion_cost(b, j, x);
      if (!improves(problem_.objective, score_with(a, shorter, b, longer), now)) return false;
      move(a, i, b, j);
      return true;
    };
    for (int y : neighbours_[static_cast<std::size_t>(index_of(x))]) {
      const int b = route_of_[static_cast<std::size_t>(y)], j = position_[static_cast<std::size_t>(y)];
      if (b != a && (attempt(b, j) || attempt(b, j + 1))) return true;
    }
    for (int b = 0; b < robots(); ++b)  // an empty tour (min_per_robot 0) has no neighbours to find it by
      if (b != a && size(b) == 0 && attempt(b, 0)) return true;
    return false;
  }

  bool try_swap(int x) {
    const int a = route_of_[static_cast<std::size_t>(x)], i = position_[static_cast<std::size_t>(x)];
    const int pa = before(a, i), na = after(a, i);
    const Score now = score();
    for (int y : neighbours_[static_cast<std::size_t>(index_of(x))]) {
      const int b = route_of_[static_cast<std::size_t>(y)];
      if (b == a) continue;
      // x takes the place of y or of one of y's tour neighbours, so it lands next to y.
      const int j = position_[static_cast<std::size_t>(y)];
      for (int k : {j, j - 1, j + 1}) {
        if (k < 0 || k >= size(b)) continue;
        const int z = stop(b, k), pb = before(b, k), nb = after(b, k);
        const double length_a = lengths_[static_cast<std::size_t>(a)] + d(pa, z) + d(z, na) - d(pa, x) - d(x, na);
        const double length_b = lengths_[static_cast<std::size_t>(b)] + d(pb, x) + d(x, nb) - d(pb, z) - d(z, nb);
        if (!improves(problem_.objective, score_with(a, length_a, b, length_b), now)) continue;
        std::swap(routes_[static_cast<std::size_t>(a)][static_cast<std::size_t>(i)],
                  routes_[static_cast<std::size_t>(b)][static_cast<std::size_t>(k)]);
        refresh(a);
        refresh(b);
        return true;
      }
    }
    return false;
  }

  // x (in a) and y (in b) trade tours, each going to its cheapest place in the
  // other. y ranges over x's neighbours and every stop of a tour of at most two:
  // that is how the singletons of a min-sum plan change hands, which relocate
  // cannot do (it would empty the singleton's tour) and swap does badly (y
  // would land where x was, usually far from y's best place).
  bool try_exchange(int x) {
    const int a = route_of_[static_cast<std::size_t>(x)], i = position_[static_cast<std::size_t>(x)];
    const Score now = score();
    auto attempt = [&](int y) {
      const int b = route_of_[static_cast<std::size_t>(y)], j = position_[static_cast<std::size_t>(y)];
      if (b == a) return false;
      new_a_ = routes_[static_cast<std::size_t>(a)];
      new_a_.erase(new_a_.begin() + i);
      new_b_ = routes_[static_cast<std::size_t>(b)];
      new_b_.erase(new_b_.begin() + j);
      const auto [into_a, at_a] = best_insertion(new_a_, ends_[static_cast<std::size_t>(a)], y);
      const auto [into_b, at_b] = best_insertion(new_b_, ends_[static_cast<std::size_t>(b)], x);
      const double length_a = lengths_[static_cast<std::size_t>(a)] - removal_gain(a, i) + into_a;
      const double length_b = lengths_[static_cast<std::size_t>(b)] - removal_gain(b, j) + into_b;
      if (!improves(problem_.objective, score_with(a, length_a, b, length_b), now)) return false;
      new_a_.insert(new_a_.begin() + at_a, y);
      new_b_.insert(new_b_.begin() + at_b, x);
      routes_[static_cast<std::size_t>(a)].swap(new_a_);
      routes_[static_cast<std::size_t>(b)].swap(new_b_);
      refresh(a);
      refresh(b);
      return true;
    };
    for (int y : neighbours_[static_cast<std::size_t>(index_of(x))])
      if (attempt(y)) return true;
    for (int b = 0; b < robots(); ++b)
      if (b != a && size(b) <= 2)
        for (int k = 0; k < size(b); ++k)
          if (attempt(stop(b, k))) return true;
    return false;
  }

  // Tours a = head_a + tail_a and b = head_b + tail_b become head_a + tail_b and
  // head_b + tail_a, cut so that x (in a) is followed by its neighbour y (in b),
  // or y by x.
  bool try_two_opt_star(int x) {
    const int a = route_of_[static_cast<std::size_t>(x)], i = position_[static_cast<std::size_t>(x)];
    const Score now = score();
    for (int y : neighbours_[static_cast<std::size_t>(index_of(x))]) {
      const int b = route_of_[static_cast<std::size_t>(y)], j = position_[static_cast<std::size_t>(y)];
      if (b == a) continue;
      // (cut after position ca in a, cut after cb in b): x then y, or y then x.
      for (auto [ca, cb] : {std::pair{i, j - 1}, std::pair{i - 1, j}}) {
        const auto& ra = routes_[static_cast<std::size_t>(a)];
        const auto& rb = routes_[static_cast<std::size_t>(b)];
        new_a_.assign(ra.begin(), ra.begin() + ca + 1);
        new_a_.insert(new_a_.end(), rb.begin() + cb + 1, rb.end());
        new_b_.assign(rb.begin(), rb.begin() + cb + 1);
        new_b_.insert(new_b_.end(), ra.begin() + ca + 1, ra.end());
        if (static_cast<int>(new_a_.size()) < problem_.min_per_robot ||
            static_cast<int>(new_b_.size()) < problem_.min_per_robot)
          continue;
        const double length_a = tour_length(dist_, new_a_, ends_[static_cast<std::size_t>(a)]);
        const double length_b = tour_length(dist_, new_b_, ends_[static_cast<std::size_t>(b)]);
        if (!improves(problem_.objective, score_with(a, length_a, b, length_b), now)) continue;
        routes_[static_cast<std::size_t>(a)].swap(new_a_);
        routes_[static_cast<std::size_t>(b)].swap(new_b_);
        refresh(a);
        refresh(b);
        return true;
      }
    }
    return false;
  }

  // Moves 1-3 consecutive stops of a random tour that can spare them to their
  // cheapest place in another random tour.
  void move_segment() {
    std::vector<int> donors;
    for (int r = 0; r < robots(); ++r)
      if (size(r) > problem_.min_per_robot) donors.push_back(r);
    if (donors.empty()) return;
    const int a = donors[rng_.below(donors.size())];
    const int length = 1 + static_cast<int>(rng_.below(static_cast<std::uint64_t>(std::min(3, size(a) - problem_.min_per_robot))));
    const int first = static_cast<int>(rng_.below(static_cast<std::uint64_t>(size(a) - length + 1)));
    int b = static_cast<int>(rng_.below(static_cast<std::uint64_t>(robots() - 1)));
    if (b >= a) ++b;
    auto& source = routes_[static_cast<std::size_t>(a)];
    const std::vector<int> segment(source.begin() + first, source.begin() + first + length);
    source.erase(source.begin() + first, source.begin() + first + length);
    int best_slot = 0;
    double best = std::numeric_limits<double>::infinity();
    for (int j = 0; j <= size(b); ++j) {
      const double cost = insertion_cost(b, j, segment.front()) + insertion_cost(b, j, segment.back());
      if (cost < best) best = cost, best_slot = j;
    }
    auto& target = routes_[static_cast<std::size_t>(b)];
    target.insert(target.begin() + best_slot, segment.begin(), segment.end());
  }

  // Trades two random stops of two random non-empty tours.
  void swap_random() {
    const int a = static_cast<int>(rng_.below(static_cast<std::uint64_t>(robots())));
    int b = static_cast<int>(rng_.below(static_cast<std::uint64_t>(robots() - 1)));
    if (b >= a) ++b;
    if (size(a) == 0 || size(b) == 0) return;
    std::swap(routes_[static_cast<std::size_t>(a)][rng_.below(static_cast<std::uint64_t>(size(a)))],
              routes_[static_cast<std::size_t>(b)][rng_.below(static_cast<std::uint64_t>(size(b)))]);
  }

  // Empties a random tour down to min_per_robot stops (at least one kept when
  // min_per_robot is 0 only if the tour had one), each removed stop going to its
  // cheapest place in the other tours.
  void collapse() {
    std::vector<int> donors;
    for (int r = 0; r < robots(); ++r)
      if (size(r) > problem_.min_per_robot) donors.push_back(r);
    if (donors.empty()) return;
    const int a = donors[rng_.below(donors.size())];
    auto& source = routes_[static_cast<std::size_t>(a)];
    for (std::size_t i = source.size(); i > 1; --i) std::swap(source[i - 1], source[rng_.below(i)]);
    std::vector<int> moved(source.begin() + problem_.min_per_robot, source.end());
    source.resize(static_cast<std::size_t>(problem_.min_per_robot));
    for (int r = 0; r < robots(); ++r) refresh(r);
    for (int x : moved) {
      double best = std::numeric_limits<double>::infinity();
      int to = -1, slot = 0;
      for (int b = 0; b < robots(); ++b) {
        if (b == a) continue;
        for (int j = 0; j <= size(b); ++j)
          if (const double cost = insertion_cost(b, j, x); cost < best) best = cost, to = b, slot = j;
      }
      routes_[static_cast<std::size_t>(to)].insert(routes_[static_cast<std::size_t>(to)].begin() + slot, x);
    }
  }

  // Row of waypoint x in neighbours_ (the allocatable waypoints in index order).
  int index_of(int x) const {
    return problem_.depot == DepotKind::shared && x > problem_.depot_index ? x - 1 : x;
  }

  const Points& points_;
  const DistanceMatrix& dist_;
  const ProblemDef& problem_;
  std::unique_ptr<Planner> planner_;
  Pcg64 rng_;
  std::vector<TourEnds> ends_;
  bool tails_ = false;
  std::vector<int> stops_;                   // allocatable waypoints
  std::vector<std::vector<int>> neighbours_;  // per allocatable waypoint: nearest others
  std::vector<std::vector<int>> routes_;
  std::vector<double> lengths_;
  std::vector<bool> dirty_;                  // tour changed since it was last re-planned
  std::vector<int> route_of_, position_;     // per waypoint
  std::vector<int> new_a_, new_b_;           // 2-opt* scratch
  Tour tour_;
};

}  // namespace

Plan search_mtsp(const Points& points, const DistanceMatrix& dist, const ProblemDef& problem, const Plan& start,
                 SearchBudget budget, std::uint64_t seed) {
  const auto began = Deadline::Clock::now();
  const bool timed = budget.seconds > 0.0;
  // The rounds stop early enough to leave the polish its share; the polish stops at the budget.
  const Deadline rounds_end = timed ? Deadline(began, (1.0 - polish_share) * budget.seconds) : Deadline();
  const Deadline end = timed ? Deadline(began, budget.seconds) : Deadline();
  Search search(points, dist, problem, seed);
  search.load(start.routes);
  search.repair();
  search.descend();
  // Iterated local search: kick the current plan, descend, keep it if it is
  // better; `best` is the best seen, `current` where the next kick starts.
  auto best = search.routes(), current = best;
  Score best_score = search.score(), current_score = best_score;
  int stall = 0;
  for (int round = 0; (budget.rounds == 0 || round < budget.rounds) && !rounds_end.passed(); ++round) {
    const bool restart = stall >= stall_rounds;
    if (restart) {
      search.load_kmeans(search.rng()());
      stall = 0;
    } else {
      search.load(current, true);
      search.kick();
    }
    search.descend(rounds_end);
    if (restart || improves(problem.objective, search.score(), current_score)) {
      current = search.routes();
      current_score = search.score();
    }
    if (improves(problem.objective, search.score(), best_score)) {
      best = search.routes();
      best_score = search.score();
      stall = 0;
    } else {
      ++stall;
    }
  }
  search.load(best, true);
  search.polish(end);
  return search.plan();
}

}  // namespace mrta
