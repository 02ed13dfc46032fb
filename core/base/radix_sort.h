#pragma once
// Stable least-significant-digit radix sort of 64-bit values by their high 32 bits (a key
// above a 32-bit payload such as an index): three passes of 11 bits, O(n) time, n extra values.
// Each pass counts and scatters fixed blocks in parallel (threads 0 = default_thread_count());
// the result does not depend on the thread count.
// Spec: none of its own; sorts the point-location keys of spec §8.
#include <cstdint>
#include <vector>

namespace shellmaps {

void radix_sort_by_high32(std::vector<std::uint64_t>& values, int threads = 1);

}  // namespace shellmaps
