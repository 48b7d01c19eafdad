#include <gtest/gtest.h>

#include <stdexcept>
#include <vector>

#include "env/parallel.hpp"
#include "test_support.hpp"

namespace mrta {

TEST(WorkerPool, RunsEveryItemExactlyOnceAcrossManyRuns) {
  for (int threads : {1, 2, 4}) {
    WorkerPool pool(threads);
    EXPECT_EQ(pool.workers(), threads);
    for (int run = 0; run < 50; ++run) {
      std::vector<int> hits(37, 0);
      std::vector<int> worker_of(37, -1);
      pool.run(37, [&](int item, int worker) {
        ++hits[item];
        worker_of[item] = worker;
      });
      for (int i = 0; i < 37; ++i) {
        ASSERT_EQ(hits[i], 1) << "threads " << threads << " run " << run << " item " << i;
        ASSERT_GE(worker_of[i], 0);
        ASSERT_LT(worker_of[i], threads);
      }
    }
  }
}

TEST(WorkerPool, RethrowsTheFirstFailureAndStaysUsable) {
  WorkerPool pool(3);
  EXPECT_THROW(pool.run(20, [](int item, int) {
    if (item == 7) throw std::runtime_error("item 7");
  }),
               std::runtime_error);
  int count = 0;
  pool.run(1, [&](int, int) { ++count; });
  EXPECT_EQ(count, 1);
  pool.run(0, [&](int, int) { ++count; });
  EXPECT_EQ(count, 1);
}

}  // namespace mrta

namespace mrta {

TEST(WorkerPool, AbsurdThreadCountsAreAnErrorNotBadAlloc) {
  EXPECT_EQ(test::error_of([] { WorkerPool pool(2147483647); }), "--threads 2147483647: at most 1024 threads");
  EXPECT_EQ(WorkerPool(3).workers(), 3);
}

}  // namespace mrta
