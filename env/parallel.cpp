#include "env/parallel.hpp"

#include <algorithm>
#include <string>
#include <utility>

#include "env/error.hpp"

namespace mrta {

namespace {
// More threads than this is a mistyped --threads, not a machine (docs/input-limits.md).
constexpr int max_threads = 1024;
}  // namespace

WorkerPool::WorkerPool(int threads) {
  if (threads > max_threads)
    throw Error("--threads " + std::to_string(threads) + ": at most " + std::to_string(max_threads) + " threads");
  const int hardware = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  const int total = threads > 0 ? threads : hardware;
  threads_.reserve(total - 1);
  for (int w = 1; w < total; ++w) threads_.emplace_back([this, w] { loop(w); });
}

WorkerPool::~WorkerPool() {
  {
    std::lock_guard lock(mutex_);
    stop_ = true;
  }
  start_.notify_all();
  threads_.clear();  // joins
}

void WorkerPool::drain(int worker) {
  for (int item = next_++; item < items_; item = next_++) {
    try {
      call_(fn_, item, worker);
    } catch (...) {
      std::lock_guard lock(mutex_);
      if (!failure_) failure_ = std::current_exception();
      next_ = items_;  // hand out no more work
    }
  }
}

void WorkerPool::loop(int worker) {
  std::uint64_t seen = 0;
  for (;;) {
    {
      std::unique_lock lock(mutex_);
      start_.wait(lock, [&] { return stop_ || generation_ != seen; });
      if (stop_) return;
      seen = generation_;
    }
    drain(worker);
    std::lock_guard lock(mutex_);
    if (--busy_ == 0) done_.notify_one();
  }
}

void WorkerPool::run_erased(int items, Call call, void* fn) {
  call_ = call;
  fn_ = fn;
  items_ = items;
  next_ = 0;
  failure_ = nullptr;
  if (threads_.empty() || items <= 1) {
    drain(0);
  } else {
    {
      std::lock_guard lock(mutex_);
      busy_ = static_cast<int>(threads_.size());
      ++generation_;
    }
    start_.notify_all();
    drain(0);
    std::unique_lock lock(mutex_);
    done_.wait(lock, [&] { return busy_ == 0; });
  }
  if (failure_) std::rethrow_exception(std::exchange(failure_, nullptr));
}

}  // namespace mrta
