#include "exactgrasp/exact/triple_sink.hpp"

#include <bit>

namespace exactgrasp {

// Integers only: every machine computes the same costs, so shards cut on different machines meet
// exactly. m < 2^21: m² + 16 m · bit_width(m + 1) < 2^43, and a sum over every anchor < 2^64.
std::uint64_t anchor_cost(std::uint32_t n, std::uint32_t i) {
  if (i + 1 >= n) return 0;
  const std::uint64_t m = n - 1 - i;
  return m * m + 16 * m * static_cast<std::uint64_t>(std::bit_width(m + 1));
}

AnchorRange shard_anchors(std::uint32_t n, std::uint32_t k, std::uint32_t N) {
  // Cut at the first anchor whose cumulative cost reaches s/N of the total, for s = k and k + 1:
  // the same rule for every shard, so consecutive shards meet exactly.
  // acc ≥ total · s / N, compared as acc · N ≥ total · s in 128 bits (no rounding anywhere).
  __extension__ using U128 = unsigned __int128;
  std::uint64_t total = 0;
  for (std::uint32_t a = 0; a < n; ++a) total += anchor_cost(n, a);
  auto cut = [&](std::uint32_t s) -> std::uint32_t {
    if (s == 0) return 0;
    if (s >= N) return n;
    const U128 goal = U128{total} * s;
    std::uint64_t acc = 0;
    for (std::uint32_t a = 0; a < n; ++a) {
      if (U128{acc} * N >= goal) return a;
      acc += anchor_cost(n, a);
    }
    return n;
  };
  return AnchorRange{cut(k), cut(k + 1)};
}

}  // namespace exactgrasp
