// Radix sort by the high 32 bits: per pass, every block of the input counts its digits, the
// offsets of (digit, block) follow in digit-major order, and every block scatters its values
// there, so the order is that of a sequential stable pass whatever the thread count.
#include "core/base/radix_sort.h"

#include <algorithm>
#include <cstddef>
#include <utility>

#include "core/base/parallel_for.h"

namespace shellmaps {

void radix_sort_by_high32(std::vector<std::uint64_t>& values, int threads) {
  constexpr int kBits = 11, kBuckets = 1 << kBits, kPasses = 3;
  constexpr long long kBlock = 1 << 16;
  const long long n = static_cast<long long>(values.size());
  if (n < 2) return;
  const long long blocks = (n + kBlock - 1) / kBlock;
  std::vector<std::uint64_t> buffer(values.size());
  std::vector<std::size_t> count(static_cast<std::size_t>(blocks) * kBuckets);
  std::vector<std::uint64_t>* from = &values;
  std::vector<std::uint64_t>* to = &buffer;
  for (int p = 0; p < kPasses; ++p) {
    const int shift = 32 + kBits * p;
    std::fill(count.begin(), count.end(), 0);
    parallel_for_blocks(n, kBlock, threads, [&](long long b, long long begin, long long end) {
      std::size_t* c = &count[static_cast<std::size_t>(b) * kBuckets];
      for (long long i = begin; i < end; ++i) ++c[((*from)[i] >> shift) & (kBuckets - 1)];
    });
    // All values in one bucket: the pass would not move anything.
    const int first = static_cast<int>(((*from)[0] >> shift) & (kBuckets - 1));
    std::size_t in_first = 0;
    for (long long b = 0; b < blocks; ++b) in_first += count[static_cast<std::size_t>(b) * kBuckets + first];
    if (in_first == values.size()) continue;
    std::size_t sum = 0;
    for (int d = 0; d < kBuckets; ++d)
      for (long long b = 0; b < blocks; ++b) {
        std::size_t& c = count[static_cast<std::size_t>(b) * kBuckets + d];
        const std::size_t k = c;
        c = sum;
        sum += k;
      }
    parallel_for_blocks(n, kBlock, threads, [&](long long b, long long begin, long long end) {
      std::size_t* c = &count[static_cast<std::size_t>(b) * kBuckets];
      for (long long i = begin; i < end; ++i) {
        const std::uint64_t v = (*from)[i];
        (*to)[c[(v >> shift) & (kBuckets - 1)]++] = v;
      }
    });
    std::swap(from, to);
  }
  if (from != &values) values.swap(buffer);
}

}  // namespace shellmaps
