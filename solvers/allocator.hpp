// An allocator shares the waypoints of one instance out among K robots: the
// classical baselines here, and (through an adapter) trained agents, so both
// are interchangeable on the command line.
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "env/instance.hpp"
#include "env/problem.hpp"

namespace mrta {

class Allocator {
 public:
  virtual ~Allocator() = default;
  virtual std::string_view name() const = 0;

  // points: N×2 waypoints in the unit square (a shared depot included).
  // Returns N labels in [0, K); a shared depot's label is -1. `seed` drives
  // every random choice. The problem must already be validated.
  virtual std::vector<int> allocate(const Points& points, const ProblemDef& problem, std::uint64_t seed) = 0;

  // `count` candidate allocations for best-of-S decoding. By default: allocate()
  // with seeds derive_seed(seed, i); a learned policy samples from itself instead.
  virtual std::vector<std::vector<int>> candidates(const Points& points, const ProblemDef& problem,
                                                   std::uint64_t seed, int count);
};

// Registered: "random", "kmeans". Unknown name: mrta::Error listing the known ones.
std::unique_ptr<Allocator> make_allocator(std::string_view name);
std::vector<std::string> allocator_names();

// Moves waypoints between robots until each has at least min_per_robot:
// a short robot takes, from robots that can spare one, the waypoint nearest
// its centroid (an empty robot takes the waypoint farthest from its own
// robot's centroid). Throws mrta::Error if K·min_per_robot exceeds the
// allocatable waypoints. labels: length N, -1 entries are left alone.
void enforce_min_per_robot(const Points& points, const ProblemDef& problem, std::vector<int>& labels);

}  // namespace mrta
