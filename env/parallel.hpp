// A persistent pool of worker threads for loops over independent items.
// Results must not depend on which thread runs which item: callers give each
// item its own seed and its own output slot. Threads start once, so a loop
// per env.step costs two wake-ups, not thread creation, and allocates nothing.
#pragma once

#include <atomic>
#include <condition_variable>
#include <exception>
#include <mutex>
#include <thread>
#include <vector>

namespace mrta {

class WorkerPool {
 public:
  // threads <= 0 means all hardware threads; the calling thread is one of them.
  explicit WorkerPool(int threads = 0);
  ~WorkerPool();
  WorkerPool(const WorkerPool&) = delete;
  WorkerPool& operator=(const WorkerPool&) = delete;

  int workers() const { return static_cast<int>(threads_.size()) + 1; }

  // Calls fn(item, worker) for every item in [0, items), worker in [0, workers()),
  // and returns when all are done. The first exception thrown is rethrown here.
  template <class Fn>
  void run(int items, Fn&& fn) {
    run_erased(items, [](void* f, int item, int worker) { (*static_cast<std::remove_reference_t<Fn>*>(f))(item, worker); },
               static_cast<void*>(&fn));
  }

 private:
  using Call = void (*)(void*, int, int);
  void run_erased(int items, Call call, void* fn);
  void drain(int worker);
  void loop(int worker);

  std::vector<std::jthread> threads_;
  std::mutex mutex_;
  std::condition_variable start_, done_;
  std::uint64_t generation_ = 0;
  int busy_ = 0;
  bool stop_ = false;
  Call call_ = nullptr;
  void* fn_ = nullptr;
  int items_ = 0;
  std::atomic<int> next_{0};
  std::exception_ptr failure_;
};

}  // namespace mrta
