#pragma once
// Deterministic chunked parallel loops: the index range is cut into fixed blocks whose
// boundaries do not depend on the thread count, so per-block partial results combined in block
// order are bit-identical whatever the number of threads. The helper threads are kept in a pool
// (created once, sleeping between loops) and a loop never waits for a helper that has not
// started: on a loaded machine a helper the scheduler wakes late finds no block left and the
// caller goes on (thread creation and join per loop cost ~1 ms each there, bunny 30k's Newton
// system paid 44 of them per call). A loop started while the pool serves another (a nested
// loop, or another caller thread) runs on threads of its own, as before.
// Spec: none of its own; the loops of spec §3 (assembly), §6 (stretch) and §8 (location).
#include <algorithm>
#include <atomic>
#include <condition_variable>
#include <cstdlib>
#include <functional>
#include <mutex>
#include <thread>
#include <vector>

namespace shellmaps {

// Threads to use when a caller passes 0: $SHELLMAPS_NUM_THREADS if set and > 0, else
// std::thread::hardware_concurrency() (at least 1).
inline int default_thread_count() {
  if (const char* env = std::getenv("SHELLMAPS_NUM_THREADS")) {
    int n = std::atoi(env);
    if (n > 0) return n;
  }
  unsigned hc = std::thread::hardware_concurrency();
  return hc > 0 ? static_cast<int>(hc) : 1;
}

namespace parallel_detail {

// Helper threads that run one job at a time beside the caller.
class HelperPool {
 public:
  static HelperPool& instance() {
    static HelperPool pool;
    return pool;
  }
  // Runs work() on the calling thread and on up to `helpers` pool threads that wake while it
  // runs; returns when the caller's work() has returned and every helper that joined has
  // returned. False (nothing run) when the pool is serving another job.
  bool run(int helpers, const std::function<void()>& work) {
    {
      std::lock_guard<std::mutex> lk(m_);
      if (busy_ || stop_) return false;
      busy_ = true;
      while (static_cast<int>(threads_.size()) < helpers) threads_.emplace_back([this] { loop(); });
      job_ = &work;
      ++generation_;
      wanted_ = helpers;
    }
    work_cv_.notify_all();
    work();
    std::unique_lock<std::mutex> lk(m_);
    job_ = nullptr;  // a helper that wakes from now on finds no job
    wanted_ = 0;
    done_cv_.wait(lk, [this] { return active_ == 0; });
    busy_ = false;
    return true;
  }
  ~HelperPool() {
    {
      std::lock_guard<std::mutex> lk(m_);
      stop_ = true;
    }
    work_cv_.notify_all();
    for (auto& t : threads_) t.join();
  }

 private:
  HelperPool() = default;
  void loop() {
    std::unique_lock<std::mutex> lk(m_);
    unsigned long seen = 0;
    for (;;) {
      work_cv_.wait(lk, [&] { return stop_ || (job_ && generation_ != seen && wanted_ > 0); });
      if (stop_) return;
      seen = generation_;
      --wanted_;
      ++active_;
      const std::function<void()>* job = job_;
      lk.unlock();
      (*job)();
      lk.lock();
      if (--active_ == 0) done_cv_.notify_all();
    }
  }

  std::mutex m_;
  std::condition_variable work_cv_, done_cv_;
  std::vector<std::thread> threads_;
  const std::function<void()>* job_ = nullptr;
  unsigned long generation_ = 0;
  int wanted_ = 0, active_ = 0;
  bool busy_ = false, stop_ = false;
};

}  // namespace parallel_detail

// Calls body(block, begin, end) for every block [begin, end) of `block_size` indices in
// [0, count); blocks are handed out dynamically to `threads` threads (0 = default). The
// block partition depends only on count and block_size. body must not throw.
template <typename Body>
void parallel_for_blocks(long long count, long long block_size, int threads, Body&& body) {
  if (count <= 0) return;
  if (block_size < 1) block_size = 1;
  const long long blocks = (count + block_size - 1) / block_size;
  if (threads <= 0) threads = default_thread_count();
  threads = static_cast<int>(std::min<long long>(threads, blocks));
  std::atomic<long long> next{0};
  auto worker = [&]() {
    for (;;) {
      long long b = next.fetch_add(1, std::memory_order_relaxed);
      if (b >= blocks) break;
      long long begin = b * block_size;
      long long end = std::min(count, begin + block_size);
      body(b, begin, end);
    }
  };
  if (threads <= 1) {
    worker();
    return;
  }
  const std::function<void()> work = worker;
  if (parallel_detail::HelperPool::instance().run(threads - 1, work)) return;
  std::vector<std::thread> pool;
  pool.reserve(threads - 1);
  for (int i = 1; i < threads; ++i) pool.emplace_back(worker);
  worker();
  for (auto& t : pool) t.join();
}

}  // namespace shellmaps
