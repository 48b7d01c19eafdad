#include "env/parallel.hpp"

#include <algorithm>
#include <atomic>
#include <exception>
#include <mutex>
#include <thread>
#include <vector>

namespace mrta {

int worker_count(int items, int threads) {
  const int hardware = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  return std::max(1, std::min(items, threads > 0 ? threads : hardware));
}

void parallel_for(int items, int threads, const std::function<void(int, int)>& fn) {
  const int workers = worker_count(items, threads);
  if (workers == 1) {
    for (int i = 0; i < items; ++i) fn(i, 0);
    return;
  }
  std::atomic<int> next{0};
  std::exception_ptr failure;
  std::mutex failure_mutex;
  auto work = [&](int worker) {
    for (int i = next++; i < items; i = next++) {
      try {
        fn(i, worker);
      } catch (...) {
        std::lock_guard lock(failure_mutex);
        if (!failure) failure = std::current_exception();
        next = items;  // stop handing out work
      }
    }
  };
  std::vector<std::jthread> pool;
  pool.reserve(workers - 1);
  for (int w = 1; w < workers; ++w) pool.emplace_back(work, w);
  work(0);
  pool.clear();  // joins
  if (failure) std::rethrow_exception(failure);
}

}  // namespace mrta
