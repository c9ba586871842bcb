// Where an enumeration's FC triples go, a run at a time.
//
// The engine finds triples row by row: for anchor i and second contact j, either every k > j (the
// pair {i, j} is FC: a whole run) or the set bits of 64-bit words of verified candidates. A
// sink that takes those runs whole (a counter adds a popcount, a text writer writes the row's
// prefix once) does no per-triple work beyond its own output. `triple` is the only member a sink
// must have; `range` and `word` default to it.
#pragma once
#include <bit>
#include <cstdint>
#include <memory>
#include <string>

namespace exactgrasp {

class TripleSink {
 public:
  virtual ~TripleSink() = default;
  // The FC triple {i, j, k}, i < j < k; calls come in lexicographic order.
  virtual void triple(std::uint32_t i, std::uint32_t j, std::uint32_t k) = 0;
  // Every {i, j, k} with k0 <= k < k1.
  virtual void range(std::uint32_t i, std::uint32_t j, std::uint32_t k0, std::uint32_t k1) {
    for (std::uint32_t k = k0; k < k1; ++k) triple(i, j, k);
  }
  // {i, j, base + b} for every set bit b of mask, ascending.
  virtual void word(std::uint32_t i, std::uint32_t j, std::uint32_t base, std::uint64_t mask) {
    for (; mask; mask &= mask - 1) triple(i, j, base + static_cast<std::uint32_t>(std::countr_zero(mask)));
  }
  // The engine's callback form (engine.hpp probes for range and word).
  void operator()(std::uint32_t i, std::uint32_t j, std::uint32_t k) { triple(i, j, k); }
};

// Counts, and nothing else: --count.
class CountingSink final : public TripleSink {
 public:
  void triple(std::uint32_t, std::uint32_t, std::uint32_t) override { ++count; }
  void range(std::uint32_t, std::uint32_t, std::uint32_t k0, std::uint32_t k1) override { count += k1 - k0; }
  void word(std::uint32_t, std::uint32_t, std::uint32_t, std::uint64_t mask) override {
    count += static_cast<std::uint64_t>(std::popcount(mask));
  }
  std::uint64_t count = 0;
};

// A sink that encodes its triples into `bytes` (text, binary, …) for someone to write out and
// clear, and counts them. `fresh()` makes an empty sink of the same kind: one per thread's
// buffer in a parallel enumeration (enumeration.hpp).
class BufferedSink : public TripleSink {
 public:
  std::string bytes;
  std::uint64_t triples = 0;
  virtual std::unique_ptr<BufferedSink> fresh() const = 0;
};

// Anchors [begin, end): a shard of an enumeration (the triples whose smallest index is in it).
struct AnchorRange {
  std::uint32_t begin = 0, end = 0;
};

// The engine's cost model for anchor i of n (docs/engine.md, "Cost"): anchor i sorts and sweeps
// the m = n − 1 − i contacts above it and may own up to C(m, 2) triples, so its work is taken as
// m² + 16 m · bit_width(m + 1) units (bit_width(x) = ⌊lg x⌋ + 1). Shards and progress estimates are cut by it.
std::uint64_t anchor_cost(std::uint32_t n, std::uint32_t i);

// Shard k of N (0 <= k < N) of the anchors 0 … n − 1: consecutive ranges of about equal cost,
// which together cover every anchor once, in order (so shard outputs concatenate to the whole).
AnchorRange shard_anchors(std::uint32_t n, std::uint32_t k, std::uint32_t N);

}  // namespace exactgrasp
