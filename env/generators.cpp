#include "env/generators.hpp"

#include <cmath>
#include <string>

#include "env/error.hpp"

namespace mrta {

Points uniform_points(int n, Pcg64& rng) {
  if (n < 0) throw Error("uniform_points: n must be >= 0, got " + std::to_string(n));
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

Instance clustered_instance(int n, std::uint64_t seed, const ClusteredDef& def) {
  if (n < 1) throw Error("clustered instance: n must be >= 1, got " + std::to_string(n));
  if (def.clusters < 1) throw Error("clustered instance: clusters must be >= 1, got " + std::to_string(def.clusters));
  // Written so that NaN fails too.
  if (!(def.spread > 0.0 && std::isfinite(def.spread)))
    throw Error("clustered instance: spread must be a finite number > 0, got " + std::to_string(def.spread));

  Pcg64 rng(seed);
  const Points centres = uniform_points(def.clusters, rng);
  Instance instance;
  instance.name = "clustered-n" + std::to_string(n) + "-c" + std::to_string(def.clusters) + "-s" + std::to_string(seed);
  instance.waypoints.resize(n, 2);
  for (int i = 0; i < n; ++i) {
    const auto c = static_cast<Eigen::Index>(rng.below(static_cast<std::uint64_t>(def.clusters)));
    const double dx = def.spread * rng.normal();
    const double dy = def.spread * rng.normal();
    instance.waypoints.row(i) << centres(c, 0) + dx, centres(c, 1) + dy;
  }
  return instance;
}

}  // namespace mrta
