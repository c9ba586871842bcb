#include "exactgrasp/exact/triple_sink.hpp"

#include <bit>

namespace exactgrasp {

// Only exact integer inputs and correctly rounded + − × ÷ (no libm): every machine computes the
// same costs, so shards cut on different machines still meet exactly.
double anchor_cost(std::uint32_t n, std::uint32_t i) {
  if (i + 1 >= n) return 0;
  const std::uint32_t mi = n - 1 - i;
  const double m = static_cast<double>(mi);
  return m * m + 16 * m * static_cast<double>(std::bit_width(std::uint64_t{mi} + 1));
}

AnchorRange shard_anchors(std::uint32_t n, std::uint32_t k, std::uint32_t N) {
  // Cut at the first anchor whose cumulative cost reaches s/N of the total, for s = k and k + 1:
  // the same rule for every shard, so consecutive shards meet exactly.
  double total = 0;
  for (std::uint32_t a = 0; a < n; ++a) total += anchor_cost(n, a);
  auto cut = [&](std::uint32_t s) -> std::uint32_t {
    if (s == 0) return 0;
    if (s >= N) return n;
    const double goal = total * static_cast<double>(s) / static_cast<double>(N);
    double acc = 0;
    for (std::uint32_t a = 0; a < n; ++a) {
      if (acc >= goal) return a;
      acc += anchor_cost(n, a);
    }
    return n;
  };
  return AnchorRange{cut(k), cut(k + 1)};
}

}  // namespace exactgrasp
