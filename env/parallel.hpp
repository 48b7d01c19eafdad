// A parallel loop over independent items. Results must not depend on which
// thread runs which item: callers give each item its own seed and its own output slot.
#pragma once

#include <functional>

namespace mrta {

// threads <= 0 means all hardware threads. fn(item, worker) with worker in
// [0, workers) so callers can keep per-worker scratch (e.g. one Router each).
// The first exception thrown by any fn is rethrown after all workers stop.
void parallel_for(int items, int threads, const std::function<void(int item, int worker)>& fn);

// How many workers parallel_for will use for `threads` (never more than items).
int worker_count(int items, int threads);

}  // namespace mrta
