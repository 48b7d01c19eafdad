#include "env/site_pool.hpp"

#include <numeric>

#include "env/error.hpp"

namespace mrta {

void validate(const SitePool& pool) {
  const int nodes = pool.size() + static_cast<int>(pool.starts.rows());
  if (pool.size() < 1) throw Error(pool.name + ": the site pool is empty");
  if (pool.distances.size() != nodes)
    throw Error(pool.name + ": the site pool has " + std::to_string(pool.distances.size()) +
                " distance rows for " + std::to_string(pool.size()) + " sites and " +
                std::to_string(pool.starts.rows()) + " starts");
  if (!(pool.frame.scale > 0.0)) throw Error(pool.name + ": the site pool's frame has no extent");
}

std::vector<int> draw_sites(const SitePool& pool, int n, Pcg64& rng) {
  const int p = pool.size();
  if (n < 1 || n > p)
    throw Error(pool.name + ": cannot draw " + std::to_string(n) + " distinct waypoints from " + std::to_string(p) +
                " sites");
  std::vector<int> order(static_cast<std::size_t>(p));
  std::iota(order.begin(), order.end(), 0);
  for (int i = 0; i < n; ++i) {
    const int j = i + static_cast<int>(rng.below(static_cast<std::uint64_t>(p - i)));
    std::swap(order[static_cast<std::size_t>(i)], order[static_cast<std::size_t>(j)]);
  }
  order.resize(static_cast<std::size_t>(n));
  return order;
}

DistanceMatrix site_distances(const SitePool& pool, const std::vector<int>& chosen, bool with_starts) {
  std::vector<int> nodes = chosen;
  if (with_starts)
    for (int k = 0; k < pool.starts.rows(); ++k) nodes.push_back(pool.size() + k);
  const int n = static_cast<int>(nodes.size());
  std::vector<double> entries(static_cast<std::size_t>(n) * n);
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j)
      entries[static_cast<std::size_t>(i) * n + j] =
          pool.distances(nodes[static_cast<std::size_t>(i)], nodes[static_cast<std::size_t>(j)]) / pool.frame.scale;
  return DistanceMatrix::from_entries(n, std::move(entries), pool.name);
}

}  // namespace mrta
