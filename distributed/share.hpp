// The fixed split of a job's items (gradient chunks, validation chunks, bench
// tasks) over its ranks: rank r takes one contiguous block, the blocks in rank
// order, so gathering them in rank order puts every item back in its place.
#pragma once

namespace mrta::distributed {

struct Share {
  int begin = 0, count = 0;  // items [begin, begin + count)
  int end() const { return begin + count; }
};

// Rank `rank` of `ranks`' block of `items`: sizes differ by at most one.
inline Share share_of(int items, int rank, int ranks) {
  const auto at = [&](int r) { return static_cast<int>(static_cast<long long>(items) * r / ranks); };
  return {at(rank), at(rank + 1) - at(rank)};
}

}  // namespace mrta::distributed
