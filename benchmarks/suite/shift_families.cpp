#include "benchmarks/suite/shift_families.hpp"

#include <cmath>
#include <numbers>

#include "env/error.hpp"
#include "env/generators.hpp"
#include "env/rng.hpp"

namespace mrta::bench {

namespace {

// n - 1 targets after a depot fixed at (x, y).
Points with_depot(double x, double y, const Points& targets) {
  Points points(targets.rows() + 1, 2);
  points.row(0) << x, y;
  points.bottomRows(targets.rows()) = targets;
  return points;
}

Points ring_targets(int count, Pcg64& rng) {
  Points points(count, 2);
  for (int i = 0; i < count; ++i) {
    const double angle = 2.0 * std::numbers::pi * rng.uniform();
    const double radius = 0.4 + 0.1 * rng.uniform();
    points.row(i) << 0.5 + radius * std::cos(angle), 0.5 + radius * std::sin(angle);
  }
  return points;
}

Points aisle_targets(int count, Pcg64& rng) {
  constexpr int aisles = 5;
  Points points(count, 2);
  for (int i = 0; i < count; ++i) {
    const double aisle = static_cast<double>(rng.below(aisles));
    points.row(i) << 0.1 + 0.9 * rng.uniform(), 0.1 + 0.2 * aisle;
  }
  return points;
}

// Three blobs in the far quarter of the square. clustered_points draws its
// centres on the whole square; scaling its draw into the quarter would change
// the committed instances in their last bits, so centres and noise are drawn
// here in clustered_points' order.
Points remote_blob_targets(int count, Pcg64& rng) {
  constexpr int blobs = 3;
  const double spread = ClusteredDef{}.spread;
  Points centres(blobs, 2);
  for (int c = 0; c < blobs; ++c) centres.row(c) << 0.5 + 0.5 * rng.uniform(), 0.5 + 0.5 * rng.uniform();
  Points points(count, 2);
  for (int i = 0; i < count; ++i) {
    const auto c = static_cast<Eigen::Index>(rng.below(blobs));
    const double dx = spread * rng.normal();
    const double dy = spread * rng.normal();
    points.row(i) << centres(c, 0) + dx, centres(c, 1) + dy;
  }
  return points;
}

using FamilyDraw = Points (*)(int n, Pcg64& rng);

struct Family {
  const char* name;
  FamilyDraw draw;  // all n waypoints, the depot first
};

// One table for the names and the draws, in the header's order.
constexpr Family families[] = {
    {"uniform", [](int n, Pcg64& rng) { return uniform_points(n, rng); }},
    {"clustered", [](int n, Pcg64& rng) { return draw_points(Distribution::clustered, n, rng); }},
    {"corner-depot", [](int n, Pcg64& rng) { return with_depot(0.0, 0.0, uniform_points(n - 1, rng)); }},
    {"central-depot", [](int n, Pcg64& rng) { return with_depot(0.5, 0.5, uniform_points(n - 1, rng)); }},
    {"strip",
     [](int n, Pcg64& rng) {
       Points points = uniform_points(n, rng);
       points.col(1) *= 0.25;
       return points;
     }},
    {"ring", [](int n, Pcg64& rng) { return with_depot(0.5, 0.5, ring_targets(n - 1, rng)); }},
    {"aisles", [](int n, Pcg64& rng) { return with_depot(0.0, 0.5, aisle_targets(n - 1, rng)); }},
    {"remote-depot", [](int n, Pcg64& rng) { return with_depot(0.0, 0.0, remote_blob_targets(n - 1, rng)); }},
};

}  // namespace

const std::vector<std::string>& shift_family_names() {
  static const std::vector<std::string> names = [] {
    std::vector<std::string> all;
    for (const Family& family : families) all.emplace_back(family.name);
    return all;
  }();
  return names;
}

Instance shift_instance(const std::string& family, int n, std::uint64_t seed) {
  if (n < 2)
    throw Error("bench shift: n counts the depot and at least one target, got n = " + std::to_string(n));
  for (const Family& known : families)
    if (family == known.name) {
      Pcg64 rng(seed);
      Instance instance;
      instance.waypoints = known.draw(n, rng);
      instance.name = family + "-n" + std::to_string(n) + "-s" + std::to_string(seed);
      return instance;
    }
  std::string known;
  for (const auto& name : shift_family_names()) known += (known.empty() ? "" : ", ") + name;
  throw Error("bench shift: unknown instance family '" + family + "' (known: " + known + ")");
}

}  // namespace mrta::bench
