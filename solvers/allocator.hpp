// An allocator shares the waypoints of one instance out among K robots: the
// classical baselines here, and (through an adapter) trained agents, so both
// are interchangeable on the command line.
#pragma once

#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "env/distance.hpp"
#include "env/instance.hpp"
#include "env/problem.hpp"
#include "env/routing.hpp"

namespace mrta {

class Allocator {
 public:
  virtual ~Allocator() = default;
  virtual std::string_view name() const = 0;

  // points: N×2 waypoints in the unit square (a shared depot included).
  // Returns N labels in [0, K); a shared depot's label is -1. `seed` drives
  // every random choice. The problem must already be validated.
  virtual std::vector<int> allocate(const Points& points, const ProblemDef& problem, std::uint64_t seed) = 0;

  // The robots' docks for DepotKind::starts (K×2, unit square, the frame of the
  // points), given before allocate() or candidates() by callers that have them
  // (solve(), the trainer's validation). Allocators that cannot see docks ignore
  // them, the default; a learned agent reads them as its robot tokens.
  virtual void set_docks(const Points& docks) { (void)docks; }

  // `count` candidate allocations for best-of-S decoding. By default: allocate()
  // with seeds derive_seed(seed, i); a learned policy samples from itself instead.
  virtual std::vector<std::vector<int>> candidates(const Points& points, const ProblemDef& problem,
                                                   std::uint64_t seed, int count);
  // How many views of an instance candidates() looks from, each giving `count`
  // candidates (an agent with --augment 8: the square's 8 symmetries); solve()
  // picks among candidates when there is more than one.
  virtual int views() const { return 1; }

  // Allocators that plan while they allocate (search, exact-mtsp) return the
  // whole plan here, scored on the instance's own distances `dist` (waypoints,
  // then the K starts for DepotKind::starts); solve() then takes it as it is.
  // points: the same waypoints in the unit square. The default returns nothing,
  // and solve() plans allocate()'s labels with its planner.
  virtual std::optional<Plan> plan(const Points& points, const DistanceMatrix& dist, const ProblemDef& problem,
                                   std::uint64_t seed);
};

// Base of the allocators that build whole plans: allocate() is plan() on the
// Euclidean distances of the unit-square points, for callers without an
// instance (training's validation). Robots' own starts are not in `points`, so
// there DepotKind::starts is an mrta::Error; solve() passes them in `dist`.
class PlanningAllocator : public Allocator {
 public:
  std::vector<int> allocate(const Points& points, const ProblemDef& problem, std::uint64_t seed) override;
  std::optional<Plan> plan(const Points& points, const DistanceMatrix& dist, const ProblemDef& problem,
                           std::uint64_t seed) override = 0;
};

// Labels (length N, -1 for a shared depot) of a plan's routes.
std::vector<int> labels_of(const Plan& plan, int waypoints);

// Registered: "random", "kmeans", "spectral", "mincut", "exact-mtsp". Unknown name: mrta::Error listing the known ones.
std::unique_ptr<Allocator> make_allocator(std::string_view name);
std::vector<std::string> allocator_names();
std::string_view allocator_summary(std::string_view name);  // one line; empty for an unknown name

// The frame of the clustering allocators (kmeans, spectral, mincut, single-link): `cluster`
// labels the allocatable waypoints (a shared depot left out) with robots
// 0..K-1; the depot gets -1, then min_per_robot is enforced.
std::vector<int> allocate_by_clustering(const Points& points, const ProblemDef& problem,
                                        const std::function<std::vector<int>(const Points& allocatable)>& cluster);

// Moves waypoints between robots until each has at least min_per_robot:
// a short robot takes, from robots that can spare one, the waypoint nearest
// its centroid (an empty robot takes the waypoint farthest from its own
// robot's centroid). Throws mrta::Error if K·min_per_robot exceeds the
// allocatable waypoints. labels: length N, -1 entries are left alone.
void enforce_min_per_robot(const Points& points, const ProblemDef& problem, std::vector<int>& labels);

}  // namespace mrta
