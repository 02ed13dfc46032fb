// Radix sort by the high 32 bits: one counting pass for the three digits, then three
// scatter passes between the array and a buffer (the result ends in the buffer, then swapped).
#include "core/radix_sort.h"

#include <cstddef>
#include <utility>

namespace shellmaps {

void radix_sort_by_high32(std::vector<std::uint64_t>& values) {
  constexpr int kBits = 11, kBuckets = 1 << kBits, kPasses = 3;
  if (values.size() < 2) return;
  std::vector<std::size_t> count(static_cast<std::size_t>(kPasses) * kBuckets, 0);
  for (std::uint64_t v : values)
    for (int p = 0; p < kPasses; ++p) ++count[p * kBuckets + ((v >> (32 + kBits * p)) & (kBuckets - 1))];
  std::vector<std::uint64_t> buffer(values.size());
  std::vector<std::uint64_t>* from = &values;
  std::vector<std::uint64_t>* to = &buffer;
  for (int p = 0; p < kPasses; ++p) {
    std::size_t* c = &count[p * kBuckets];
    if (c[((*from)[0] >> (32 + kBits * p)) & (kBuckets - 1)] == values.size()) continue;  // one digit: skip
    std::size_t sum = 0;
    for (int b = 0; b < kBuckets; ++b) {
      const std::size_t n = c[b];
      c[b] = sum;
      sum += n;
    }
    for (std::uint64_t v : *from) (*to)[c[(v >> (32 + kBits * p)) & (kBuckets - 1)]++] = v;
    std::swap(from, to);
  }
  if (from != &values) values.swap(buffer);
}

}  // namespace shellmaps
