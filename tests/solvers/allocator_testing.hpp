// Helpers for the allocator tests: seeded Gaussian blobs with their truth,
// partition equality up to renaming, and per-robot counts.
#pragma once

#include <map>
#include <vector>

#include "env/instance.hpp"
#include "env/rng.hpp"

namespace mrta::test {

struct Blobs {
  Points points;
  std::vector<int> truth;  // blob of each point
};

// `per_blob` points around each centre, N(0, spread²) per axis, blob-major order.
inline Blobs make_blobs(const std::vector<Eigen::RowVector2d>& centres, int per_blob, double spread, std::uint64_t seed) {
  Pcg64 rng(seed);
  Blobs b;
  b.points.resize(static_cast<Eigen::Index>(centres.size()) * per_blob, 2);
  for (std::size_t c = 0; c < centres.size(); ++c)
    for (int j = 0; j < per_blob; ++j) {
      const auto i = static_cast<Eigen::Index>(c) * per_blob + j;
      b.points(i, 0) = centres[c](0) + spread * rng.normal();
      b.points(i, 1) = centres[c](1) + spread * rng.normal();
      b.truth.push_back(static_cast<int>(c));
    }
  return b;
}

// True when a and b are the same partition up to renaming labels (-1 must match -1).
inline bool same_partition(const std::vector<int>& a, const std::vector<int>& b) {
  if (a.size() != b.size()) return false;
  std::map<int, int> ab, ba;
  for (std::size_t i = 0; i < a.size(); ++i) {
    if ((a[i] < 0) != (b[i] < 0)) return false;
    if (a[i] < 0) continue;
    if (ab.emplace(a[i], b[i]).first->second != b[i]) return false;
    if (ba.emplace(b[i], a[i]).first->second != a[i]) return false;
  }
  return true;
}

// Waypoints per robot (label -1, a shared depot, is not counted).
inline std::vector<int> counts_of(const std::vector<int>& labels, int k) {
  std::vector<int> counts(k, 0);
  for (int label : labels)
    if (label >= 0) ++counts[label];
  return counts;
}

}  // namespace mrta::test
