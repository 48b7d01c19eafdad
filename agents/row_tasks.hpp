// The fixed partition that lets agents use both cores and stay deterministic.
//
// Work is cut into tasks by shape alone (chunks of `row_chunk` rows, blocks of
// `column_block` output columns), never by thread count; every task writes its
// own slice of the output. So a forward or backward gives the same bits on 1,
// 2 or 64 threads, and with no pool at all (tasks then run in order here).
#pragma once

#include <Eigen/Core>

#include "env/parallel.hpp"

namespace mrta {

struct IndexRange {
  Eigen::Index begin = 0, count = 0;
};

// Rows per chunk: large enough that Eigen's product kernels run at full speed
// on a 64×128 · 128×128 block, small enough to balance 3 experts on 2 cores.
inline constexpr Eigen::Index row_chunk = 256;
// Output columns per parameter-gradient task (dW[:, block] += xᵀ·dy[:, block]).
inline constexpr Eigen::Index column_block = 64;

inline int range_count(Eigen::Index size, Eigen::Index block) { return static_cast<int>((size + block - 1) / block); }
inline IndexRange range_at(int index, Eigen::Index size, Eigen::Index block) {
  const Eigen::Index begin = index * block;
  return {begin, std::min(block, size - begin)};
}

// fn(task) for every task in [0, tasks): on the pool's threads, or in order on
// this one when pool is null.
template <class Fn>
void run_tasks(WorkerPool* pool, int tasks, Fn&& fn) {
  if (pool == nullptr) {
    for (int task = 0; task < tasks; ++task) fn(task);
    return;
  }
  pool->run(tasks, [&fn](int task, int) { fn(task); });
}

}  // namespace mrta
