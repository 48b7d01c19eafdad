#include "env/generators.hpp"

#include <cmath>
#include <string>

#include "env/error.hpp"

namespace mrta {

namespace {
// The most points one draw makes (160 MB): a mistyped size is an error, not bad_alloc.
constexpr int max_points = 10'000'000;
}  // namespace

Points uniform_points(int n, Pcg64& rng) {
  if (n < 0) throw Error("uniform_points: n must be >= 0, got " + std::to_string(n));
  if (n > max_points) throw Error("random points: " + std::to_string(n) + " is more than " + std::to_string(max_points));
  Points points(n, 2);
  // Row by row, as NumPy fills a C-ordered (n, 2) array.
  for (int i = 0; i < n; ++i) {
    points(i, 0) = rng.uniform();
    points(i, 1) = rng.uniform();
  }
  return points;
}

Instance uniform_instance(int n, std::uint64_t seed) {
  if (n < 1) throw Error("uniform instance: n must be >= 1, got " + std::to_string(n));
  Pcg64 rng(seed);
  Instance instance;
  instance.name = "uniform-n" + std::to_string(n) + "-s" + std::to_string(seed);
  instance.waypoints = uniform_points(n, rng);
  return instance;
}

namespace {
void check(int n, const ClusteredDef& def) {
  if (def.clusters < 1) throw Error("clustered instance: clusters must be >= 1, got " + std::to_string(def.clusters));
  // Written so that NaN fails too.
  if (!(def.spread > 0.0 && std::isfinite(def.spread)))
    throw Error("clustered instance: spread must be a finite number > 0, got " + std::to_string(def.spread));
  if (n < 0) throw Error("clustered instance: n must be >= 0, got " + std::to_string(n));
  if (n > max_points) throw Error("random points: " + std::to_string(n) + " is more than " + std::to_string(max_points));
}
}  // namespace

Points clustered_points(int n, Pcg64& rng, const ClusteredDef& def) {
  check(n, def);
  const Points centres = uniform_points(def.clusters, rng);
  Points points(n, 2);
  for (int i = 0; i < n; ++i) {
    const auto c = static_cast<Eigen::Index>(rng.below(static_cast<std::uint64_t>(def.clusters)));
    const double dx = def.spread * rng.normal();
    const double dy = def.spread * rng.normal();
    points.row(i) << centres(c, 0) + dx, centres(c, 1) + dy;
  }
  return points;
}

Instance clustered_instance(int n, std::uint64_t seed, const ClusteredDef& def) {
  if (n < 1) throw Error("clustered instance: n must be >= 1, got " + std::to_string(n));
  Pcg64 rng(seed);
  Instance instance;
  instance.name = "clustered-n" + std::to_string(n) + "-c" + std::to_string(def.clusters) + "-s" + std::to_string(seed);
  instance.waypoints = clustered_points(n, rng, def);
  return instance;
}

Distribution parse_distribution(std::string_view name) {
  if (name == "uniform") return Distribution::uniform;
  if (name == "clustered") return Distribution::clustered;
  if (name == "mixed") return Distribution::mixed;
  if (name == "apart") return Distribution::apart;
  if (name == "varied") return Distribution::varied;
  throw Error("unknown distribution '" + std::string(name) + "' (known: uniform, clustered, mixed, apart, varied)");
}

std::string_view to_string(Distribution distribution) {
  switch (distribution) {
    case Distribution::uniform: return "uniform";
    case Distribution::clustered: return "clustered";
    case Distribution::mixed: return "mixed";
    case Distribution::apart: return "apart";
    case Distribution::varied: return "varied";
  }
  return "uniform";
}

Points draw_points(Distribution distribution, int n, Pcg64& rng, Distribution* drawn) {
  if (distribution == Distribution::mixed) distribution = rng.uniform() < 0.5 ? Distribution::clustered : Distribution::uniform;
  if (distribution == Distribution::varied) {
    constexpr Distribution sides[] = {Distribution::uniform, Distribution::clustered, Distribution::apart};
    distribution = sides[rng.below(3)];
  }
  if (drawn) *drawn = distribution;
  if (distribution == Distribution::uniform) return uniform_points(n, rng);
  // 2..8 blobs: from two tight groups to nearly uniform coverage.
  const int clusters = 2 + static_cast<int>(rng.below(7));
  Points points = clustered_points(n, rng, {clusters, ClusteredDef{}.spread});
  if (distribution == Distribution::apart && n > 0) {
    // Drawn after the blobs, so the blobs are the clustered draw's own.
    points(0, 0) = rng.uniform();
    points(0, 1) = rng.uniform();
  }
  return points;
}

}  // namespace mrta
