#pragma once
// Deterministic chunked parallel loops over std::thread: the index range is cut into
// fixed blocks whose boundaries do not depend on the thread count, so per-block partial
// results combined in block order are bit-identical whatever the number of threads.
// Spec: none of its own; the loops of spec §3 (assembly), §6 (stretch) and §8 (location).
#include <algorithm>
#include <atomic>
#include <cstdlib>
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
  std::vector<std::thread> pool;
  pool.reserve(threads - 1);
  for (int i = 1; i < threads; ++i) pool.emplace_back(worker);
  worker();
  for (auto& t : pool) t.join();
}

}  // namespace shellmaps
