// TSP planners: every planner in every TourEnds mode, on many seeded random cases.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numeric>
#include <string>
#include <vector>

#include "env/distance.hpp"
#include "env/error.hpp"
#include "env/loaders.hpp"
#include "env/rng.hpp"
#include "solvers/cycle_problem.hpp"
#include "solvers/planner.hpp"
#include "test_support.hpp"

namespace mrta {

namespace {

// A random case: `nodes` points uniform on the unit square, `stops` of them
// picked at random (not contiguous, to exercise the index mapping), and an
// origin that is not a stop.
struct Case {
  DistanceMatrix dist;
  std::vector<int> stops;
  int origin = -1;
};

Case random_case(int nodes, int stops, std::uint64_t seed, double duplicate_share = 0.0) {
  Pcg64 rng(seed);
  Points points(nodes, 2);
  for (int i = 0; i < nodes; ++i) {
    // Some points copy an earlier one: zero distances and ties everywhere.
    if (i > 0 && rng.uniform() < duplicate_share)
      points.row(i) = points.row(static_cast<int>(rng.below(static_cast<std::uint64_t>(i))));
    else
      points.row(i) << rng.uniform(), rng.uniform();
  }
  std::vector<int> order(static_cast<std::size_t>(nodes));
  std::iota(order.begin(), order.end(), 0);
  for (int i = nodes - 1; i > 0; --i)
    std::swap(order[i], order[static_cast<int>(rng.below(static_cast<std::uint64_t>(i + 1)))]);
  Case c{DistanceMatrix(points), {order.begin(), order.begin() + stops}, order[stops]};
  return c;
}

std::vector<TourEnds> all_modes(int origin) {
  return {{-1, false}, {-1, true}, {origin, false}, {origin, true}};
}

std::string describe(TourEnds ends) {
  return std::string(ends.open ? "open" : "closed") + (ends.origin >= 0 ? " from an origin" : " without origin");
}

double brute_force(const DistanceMatrix& dist, std::vector<int> stops, TourEnds ends) {
  std::sort(stops.begin(), stops.end());
  double best = tour_length(dist, stops, ends);
  while (std::next_permutation(stops.begin(), stops.end())) best = std::min(best, tour_length(dist, stops, ends));
  return best;
}

void expect_permutation(std::vector<int> got, std::vector<int> want) {
  std::sort(got.begin(), got.end());
  std::sort(want.begin(), want.end());
  EXPECT_EQ(got, want);
}

// Largest gain of reversing any stretch of the order: a 2-opt move on the tour
// (for open tours this includes moving the free end).
double best_reversal_gain(const DistanceMatrix& dist, const std::vector<int>& stops, TourEnds ends) {
  const double length = tour_length(dist, stops, ends);
  double best = 0.0;
  std::vector<int> trial = stops;
  for (std::size_t i = 0; i < stops.size(); ++i)
    for (std::size_t j = i + 1; j < stops.size(); ++j) {
      trial = stops;
      std::reverse(trial.begin() + static_cast<std::ptrdiff_t>(i), trial.begin() + static_cast<std::ptrdiff_t>(j) + 1);
      best = std::max(best, length - tour_length(dist, trial, ends));
    }
  return best;
}

const std::vector<std::string> names = {"exact", "nearest", "two-opt", "ils"};

}  // namespace

TEST(PlannerRegistry, NamesTheFourPlannersWithTwoOptAsDefault) {
  EXPECT_EQ(planner_names(), names);
  EXPECT_EQ(default_planner, "two-opt");
  for (const std::string& name : names) EXPECT_EQ(make_planner(name)->name(), name);
}

TEST(PlannerRegistry, UnknownNameListsTheKnownOnes) {
  try {
    make_planner("simulated-annealing");
    FAIL() << "expected mrta::Error";
  } catch (const Error& e) {
    const std::string message = e.what();
    EXPECT_NE(message.find("simulated-annealing"), std::string::npos) << message;
    for (const std::string& name : names) EXPECT_NE(message.find(name), std::string::npos) << message;
  }
}

TEST(PlannerRegistry, IlsRejectsBudgetsThatCannotEnd) {
  EXPECT_THROW(make_planner("ils", {.ils_iterations = -1}), Error);
  EXPECT_THROW(make_planner("ils", {.ils_iterations = 10, .ils_seconds = -1.0}), Error);
  EXPECT_THROW(make_planner("ils", {.ils_iterations = 0, .ils_seconds = 0.0}), Error);
  EXPECT_NO_THROW(make_planner("ils", {.ils_iterations = 0, .ils_seconds = 0.01}));
}

TEST(PlannerTourLength, FollowsTheConventionsOfEveryMode) {
  // Four points on a line at 0, 1, 3, 6; node 3 serves as the origin.
  Points points(4, 2);
  points << 0, 0, 1, 0, 3, 0, 6, 0;
  const DistanceMatrix dist(points);
  const std::vector<int> none, one = {1}, two = {0, 2}, three = {0, 1, 2};
  EXPECT_EQ(tour_length(dist, none, {}), 0.0);
  EXPECT_EQ(tour_length(dist, none, {3, true}), 0.0);
  EXPECT_EQ(tour_length(dist, one, {}), 0.0);
  EXPECT_EQ(tour_length(dist, two, {}), 6.0);  // there and back
  EXPECT_EQ(tour_length(dist, two, {-1, true}), 3.0);
  EXPECT_EQ(tour_length(dist, three, {}), 6.0);
  EXPECT_EQ(tour_length(dist, three, {-1, true}), 3.0);
  EXPECT_EQ(tour_length(dist, one, {3, false}), 10.0);
  EXPECT_EQ(tour_length(dist, one, {3, true}), 5.0);
  EXPECT_EQ(tour_length(dist, three, {3, false}), 12.0);
  EXPECT_EQ(tour_length(dist, three, {3, true}), 9.0);  // 6 -> 0 -> 1 -> 3
}

TEST(Planners, ZeroStopsGiveAnEmptyTourOfLengthZero) {
  const Case c = random_case(5, 0, 1);
  for (const std::string& name : names)
    for (const TourEnds ends : all_modes(c.origin)) {
      Tour tour{{7, 8}, 3.0};  // stale contents must go
      make_planner(name)->plan(c.dist, c.stops, ends, 0, tour);
      EXPECT_TRUE(tour.stops.empty()) << name << ", " << describe(ends);
      EXPECT_EQ(tour.length, 0.0) << name << ", " << describe(ends);
    }
}

TEST(Planners, RejectStopsThatAreNotDistinctNodesApartFromTheOrigin) {
  const Case c = random_case(6, 3, 2);
  for (const std::string& name : names) {
    const auto planner = make_planner(name);
    EXPECT_THROW(planner->plan(c.dist, std::vector<int>{0, 6}), Error) << name;
    EXPECT_THROW(planner->plan(c.dist, std::vector<int>{-1, 2}), Error) << name;
    EXPECT_THROW(planner->plan(c.dist, std::vector<int>{1, 2, 1}), Error) << name;
    EXPECT_THROW(planner->plan(c.dist, std::vector<int>{1, 2}, {2, false}), Error) << name;
    EXPECT_THROW(planner->plan(c.dist, std::vector<int>{1, 2}, {6, false}), Error) << name;
    // A rejected call leaves the planner usable.
    EXPECT_EQ(planner->plan(c.dist, c.stops).stops.size(), 3u) << name;
  }
}

TEST(ExactPlanner, MatchesBruteForceUpToSevenStops) {
  const auto exact = make_planner("exact");
  for (int stops = 1; stops <= 7; ++stops)
    for (std::uint64_t seed = 0; seed < 6; ++seed) {
      const Case c = random_case(stops + 3, stops, 100 * stops + seed);
      for (const TourEnds ends : all_modes(c.origin)) {
        const Tour tour = exact->plan(c.dist, c.stops, ends);
        EXPECT_NEAR(tour.length, brute_force(c.dist, c.stops, ends), 1e-12)
            << stops << " stops, seed " << seed << ", " << describe(ends);
      }
    }
}

TEST(ExactPlanner, SolvesTwelveStopsAndRejectsThirteen) {
  const Case c = random_case(14, 13, 3);
  const auto exact = make_planner("exact");
  const std::vector<int> twelve(c.stops.begin(), c.stops.end() - 1);
  EXPECT_EQ(exact->plan(c.dist, twelve, {c.origin, true}).stops.size(), 12u);
  try {
    exact->plan(c.dist, c.stops);
    FAIL() << "expected mrta::Error";
  } catch (const Error& e) {
    const std::string message = e.what();
    EXPECT_NE(message.find("12"), std::string::npos) << message;
    EXPECT_NE(message.find("13"), std::string::npos) << message;
  }
}

// The contract on many small random cases: a permutation of the stops, the
// reported length is the order's tour_length, never below the Held–Karp
// optimum, equal to it for exact and for every planner at three stops or fewer.
TEST(Planners, EveryPlannerAndModeGivesValidToursNoShorterThanOptimal) {
  const auto exact = make_planner("exact");
  for (const std::string& name : names) {
    const auto planner = make_planner(name);
    for (int stops = 1; stops <= 12; ++stops)
      for (std::uint64_t seed = 0; seed < 8; ++seed) {
        const Case c = random_case(stops + 4, stops, 1000 * stops + seed, seed % 4 == 3 ? 0.3 : 0.0);
        for (const TourEnds ends : all_modes(c.origin)) {
          const Tour tour = planner->plan(c.dist, c.stops, ends, seed);
          const Tour best = exact->plan(c.dist, c.stops, ends);
          SCOPED_TRACE(name + ", " + std::to_string(stops) + " stops, seed " + std::to_string(seed) + ", " +
                       describe(ends));
          expect_permutation(tour.stops, c.stops);
          EXPECT_EQ(tour.length, tour_length(c.dist, tour.stops, ends));
          EXPECT_GE(tour.length, best.length - 1e-12);
          if (name == "exact" || stops <= 3) {
            EXPECT_NEAR(tour.length, best.length, 1e-12);
          }
        }
      }
  }
}

TEST(Planners, CoincidentPointsGiveZeroLengthTours) {
  Points points = Points::Constant(20, 2, 0.25);
  const DistanceMatrix dist(points);
  std::vector<int> stops(19);
  std::iota(stops.begin(), stops.end(), 0);
  for (const std::string name : {"nearest", "two-opt", "ils"})
    for (const TourEnds ends : all_modes(19)) {
      const Tour tour = make_planner(name)->plan(dist, stops, ends);
      expect_permutation(tour.stops, stops);
      EXPECT_EQ(tour.length, 0.0) << name << ", " << describe(ends);
    }
}

TEST(TwoOptPlanner, ToursAreTwoOptOptimalInEveryMode) {
  for (const std::string name : {"two-opt", "ils"}) {
    const auto planner = make_planner(name);
    for (std::uint64_t seed = 0; seed < 6; ++seed) {
      const Case c = random_case(51, 50, 5000 + seed, seed == 5 ? 0.3 : 0.0);
      for (const TourEnds ends : all_modes(c.origin)) {
        const Tour tour = planner->plan(c.dist, c.stops, ends, seed);
        expect_permutation(tour.stops, c.stops);
        EXPECT_LE(best_reversal_gain(c.dist, tour.stops, ends), 1e-9)
            << name << ", seed " << seed << ", " << describe(ends);
      }
    }
  }
}

// Held–Karp takes every problem of up to 8 local nodes (stops, an origin, an open end's dummy).
TEST(TwoOptPlanner, SmallProblemsAreSolvedExactly) {
  const auto two_opt = make_planner("two-opt"), exact = make_planner("exact");
  for (std::uint64_t seed = 0; seed < 40; ++seed) {
    const Case c = random_case(12, 4 + static_cast<int>(seed % 5), 7000 + seed);
    for (const TourEnds ends : all_modes(c.origin)) {
      const int nodes = static_cast<int>(c.stops.size()) + (ends.origin >= 0) + ends.open;
      if (nodes > 8) continue;
      EXPECT_EQ(two_opt->plan(c.dist, c.stops, ends).length, exact->plan(c.dist, c.stops, ends).length)
          << "seed " << seed << ", " << describe(ends);
    }
  }
}

// The issue-11 case: small open routes from a shared depot, whose local optimum
// depended on the order the stops came in (8.1 % above optimal on one 8-stop
// route). Each case is planned in ten stop orders; every one must come close
// to the optimum. The four starts alone ended up to 4.5-5.5 % above it here.
TEST(TwoOptPlanner, SmallDepotRoutesAreCloseToOptimalInAnyStopOrder) {
  const auto two_opt = make_planner("two-opt"), exact = make_planner("exact");
  for (const bool open : {true, false})
    for (int stops = 8; stops <= 12; stops += 2) {
      double worst = 0.0, total = 0.0;
      int count = 0;
      for (std::uint64_t seed = 0; seed < 60; ++seed) {
        Case c = random_case(stops + 1, stops, 8000 + 100 * stops + seed);
        const TourEnds ends{c.origin, open};
        const double optimum = exact->plan(c.dist, c.stops, ends).length;
        Pcg64 shuffle(seed);
        for (int order = 0; order < 10; ++order) {
          for (int i = stops - 1; i > 0; --i)
            std::swap(c.stops[i], c.stops[static_cast<int>(shuffle.below(static_cast<std::uint64_t>(i + 1)))]);
          const double gap = two_opt->plan(c.dist, c.stops, ends).length / optimum - 1.0;
          worst = std::max(worst, gap);
          total += gap;
          ++count;
        }
      }
      SCOPED_TRACE(std::to_string(stops) + (open ? " open" : " closed") + " stops from a depot");
      EXPECT_LE(worst, 0.015);
      EXPECT_LE(total / count, 0.0005);
    }
}

TEST(IlsPlanner, NeverWorseThanTwoOpt) {
  const auto two_opt = make_planner("two-opt");
  const auto ils = make_planner("ils", {.ils_iterations = 200});
  for (std::uint64_t seed = 0; seed < 8; ++seed) {
    const Case c = random_case(70, 20 + 6 * static_cast<int>(seed), 6000 + seed, seed % 3 == 2 ? 0.3 : 0.0);
    for (const TourEnds ends : all_modes(c.origin))
      EXPECT_LE(ils->plan(c.dist, c.stops, ends, seed).length, two_opt->plan(c.dist, c.stops, ends).length + 1e-9)
          << "seed " << seed << ", " << describe(ends);
  }
}

TEST(IlsPlanner, TimeBudgetAloneEndsTheSearch) {
  const Case c = random_case(41, 40, 7);
  const Tour tour = make_planner("ils", {.ils_iterations = 0, .ils_seconds = 0.02})->plan(c.dist, c.stops);
  expect_permutation(tour.stops, c.stops);
}

TEST(Planners, DeterministicForASeedWhateverRanBefore) {
  const Case a = random_case(61, 60, 8), b = random_case(40, 25, 9);
  for (const std::string name : {"nearest", "two-opt", "ils"})
    for (const TourEnds ends : all_modes(a.origin)) {
      const auto fresh = make_planner(name), used = make_planner(name);
      used->plan(b.dist, b.stops, {b.origin, !ends.open}, 3);  // leaves differently sized scratch behind
      const Tour first = fresh->plan(a.dist, a.stops, ends, 42);
      const Tour second = used->plan(a.dist, a.stops, ends, 42);
      EXPECT_EQ(first.stops, second.stops) << name << ", " << describe(ends);
      EXPECT_EQ(first.length, second.length) << name << ", " << describe(ends);
    }
}

TEST(IlsPlanner, SeedsChangeTheSearch) {
  // Distinct seeds explore differently; over several instances some result must differ.
  const auto ils = make_planner("ils", {.ils_iterations = 30});
  bool any_differs = false;
  for (std::uint64_t instance = 0; instance < 5 && !any_differs; ++instance) {
    const Case c = random_case(101, 100, 9000 + instance);
    any_differs = ils->plan(c.dist, c.stops, {}, 1).stops != ils->plan(c.dist, c.stops, {}, 2).stops;
  }
  EXPECT_TRUE(any_differs);
}

// Quality on TSPLIB (no timing: time is measured by benchmarks/bench_planners.cpp).
TEST(TwoOptPlanner, TsplibToursAreCloseToOptimal) {
  struct Known {
    const char* file;
    double optimum;
  };
  for (const Known known : {Known{"eil51.tsp", 426}, Known{"berlin52.tsp", 7542}, Known{"kroA100.tsp", 21282}}) {
    MRTA_REQUIRE_TSPLIB(path, known.file);
    const Instance instance = load_tsplib(path);
    const DistanceMatrix dist(instance.waypoints, Metric::tsplib, instance.edge_weight);
    std::vector<int> stops(static_cast<std::size_t>(dist.size()));
    std::iota(stops.begin(), stops.end(), 0);
    EXPECT_LE(make_planner("two-opt")->plan(dist, stops).length, 1.04 * known.optimum) << known.file;
    EXPECT_LE(make_planner("ils")->plan(dist, stops, {}, 1).length, 1.01 * known.optimum) << known.file;
  }
}

}  // namespace mrta

namespace mrta {

// Beyond CycleProblem::dense_nodes local nodes, over distances from
// coordinates, a problem holds no n×n costs: each is the matrix's own.
TEST(CycleProblem, LargeProblemsReadTheirCostsFromTheDistances) {
  const Case c = random_case(2600, 2500, 41);
  ASSERT_FALSE(c.dist.dense());
  for (const TourEnds ends : all_modes(c.origin)) {
    SCOPED_TRACE(describe(ends));
    CycleProblem problem;
    problem.build(c.dist, c.stops, ends);
    ASSERT_FALSE(problem.dense());
    const int origin = ends.origin >= 0 ? 0 : -1, dummy = ends.open ? problem.size() - 1 : -1;
    EXPECT_EQ(problem.origin(), origin);
    EXPECT_EQ(problem.dummy(), dummy);
    std::vector<int> global;  // local node -> node of the matrix
    if (ends.origin >= 0) global.push_back(ends.origin);
    global.insert(global.end(), c.stops.begin(), c.stops.end());
    ASSERT_EQ(problem.coordinates().rows(), static_cast<Eigen::Index>(global.size()));
    double largest = 0.0;
    for (std::size_t i = 0; i < global.size(); i += 7)
      for (std::size_t j = 0; j < global.size(); j += 5) {
        const int a = static_cast<int>(i), b = static_cast<int>(j);
        EXPECT_EQ(problem(a, b), c.dist(global[i], global[j]));
        largest = std::max(largest, problem(a, b));
      }
    EXPECT_GE(problem.max_cost(), largest);
    if (dummy >= 0) {
      EXPECT_EQ(problem(dummy, dummy), 0.0);
      EXPECT_EQ(problem(dummy, 1), problem(1, dummy));
      EXPECT_GT(problem(dummy, 1), 2500 * largest);  // M exceeds every path
      if (origin >= 0) {
        EXPECT_EQ(problem(dummy, origin), 0.0);
      }
    }
  }
}

// Tours of thousands of stops: every planner but exact, every mode, valid and
// measured exactly; two-opt's free closed tour near the expected optimum of
// uniform points, 0.7124 · sqrt(n · area) (Beardwood–Halton–Hammersley; the
// boundary adds a few per cent at this n).
TEST(Planners, LargeToursAreValidInEveryMode) {
  for (const double duplicates : {0.0, 0.2}) {
    const Case c = random_case(3001, 3000, 43, duplicates);
    for (const std::string name : {"nearest", "two-opt", "ils"})
      for (const TourEnds ends : all_modes(c.origin)) {
        SCOPED_TRACE(name + ", " + describe(ends) + ", duplicates " + std::to_string(duplicates));
        const Tour tour = make_planner(name, {.ils_iterations = 200})->plan(c.dist, c.stops, ends, 1);
        expect_permutation(tour.stops, c.stops);
        EXPECT_EQ(tour.length, tour_length(c.dist, tour.stops, ends));
        if (name == "two-opt" && ends.origin < 0 && !ends.open && duplicates == 0.0) {
          EXPECT_LT(tour.length, 1.12 * 0.7124 * std::sqrt(3000.0));
          EXPECT_GT(tour.length, 0.7124 * std::sqrt(3000.0));
        }
      }
  }
}

}  // namespace mrta
