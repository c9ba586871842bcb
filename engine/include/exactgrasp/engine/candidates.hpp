// CandidateRows<K>, the candidates: per-anchor bitmaps of candidate pairs {j, k} (the (a) and (c)
// slots, one slot per (b) rule, and the contacts (b) proposes with every partner), the proposals
// into them, and the rows streamed out in canonical order, each uncertain candidate settled by
// the exact test and counted per source.
#pragma once
#include <algorithm>
#include <bit>
#include <cstddef>
#include <cstdint>
#include <utility>
#include <vector>

#include "exactgrasp/engine/brute_force.hpp"
#include "exactgrasp/engine/engine_part.hpp"
#include "exactgrasp/engine/pairs.hpp"
#include "exactgrasp/engine/sign_kernel.hpp"
#include "exactgrasp/engine/stats.hpp"

namespace exactgrasp {

// Bits set in x. std::popcount is a libgcc call unless the target has POPCNT; this is the
// branch-free SWAR count (GCC turns it into the instruction where there is one).
inline unsigned popcount64(std::uint64_t x) {
  x = x - ((x >> 1) & 0x5555555555555555u);
  x = (x & 0x3333333333333333u) + ((x >> 2) & 0x3333333333333333u);
  x = (x + (x >> 4)) & 0x0f0f0f0f0f0f0f0fu;
  return static_cast<unsigned>((x * 0x0101010101010101u) >> 56);
}

template <EngineKernel K>
class CandidateRows : EnginePart {
 public:
  explicit CandidateRows(const K& k)
      : k_(k), n_(static_cast<std::uint32_t>(k.contacts())), stride_((std::size_t{n_} + 63) / 64) {}

  // Every bitmap zero, for a run over all anchors (b_bits_: allocated by the first (b) proposal).
  void reset() {
    cand_bits_.assign(std::size_t{n_} * stride_ * kSlots, 0);
    row_hi_.assign(n_, 0);
    b_bits_.clear();
    b_dirty_.assign(n_, 0);
  }
  // The bitmaps allocated if they are not (for single anchors; they are zero between anchors).
  void ensure() {
    if (cand_bits_.size() != std::size_t{n_} * stride_ * kSlots) {
      cand_bits_.assign(std::size_t{n_} * stride_ * kSlots, 0);
      row_hi_.assign(n_, 0);
    }
    if (b_dirty_.size() != n_) b_dirty_.assign(n_, 0);
  }
  // A new anchor: no contact proposed with every partner.
  void begin_anchor() {
    in_span_.assign(n_, 0);
    on_plane_.assign(n_, 0);
    span_bits_.assign(stride_, 0);
    plane_bits_.assign(stride_, 0);
  }

  // ---- Per-anchor candidates: row j of `cand_bits_` holds the pairs {j, k}, j < k, three words
  // per 64 columns side by side (one cache line per proposal): ----
  enum Slot : std::size_t { kCrossSlot = 0, kConeSlot = 1, kStrictSlot = 2, kSlots = 3 };
  //   kCrossSlot: (a) proper crossings (certain); kConeSlot: (c) a wrench in E_l;
  //   kStrictSlot: (c) a wrench strictly inside E_l (certain).
  std::uint64_t* cand_word(std::uint32_t j, std::uint32_t k) {
    if (j > k) std::swap(j, k);
    row_hi_[j] = std::max(row_hi_[j], k / 64 + 1);
    return &cand_bits_[(j * stride_ + k / 64) * kSlots];
  }
  // (The callers count the proposals in locals: a counter in the stats would be reloaded after
  // every store into the bitmaps.)
  void propose_crossing(std::uint32_t j, std::uint32_t k) { cand_word(j, k)[kCrossSlot] |= bit(std::max(j, k)); }
  void propose_cone(std::uint32_t j, std::uint32_t k, bool strict) {
    std::uint64_t* w = cand_word(j, k);
    const std::uint64_t b = bit(std::max(j, k));
    w[kConeSlot] |= b;
    if (strict) w[kStrictSlot] |= b;
  }

  // The (b) contacts proposed with every partner (tested): l in span (wholesale, or a row that
  // disagrees), c with a wrench on Π_i inside −F_i (wholesale).
  bool in_span(std::uint32_t l) const { return in_span_[l] != 0; }
  bool on_plane(std::uint32_t c) const { return on_plane_[c] != 0; }
  // Contact l proposed with every partner (the wholesale (b) row of a contact in span).
  void mark_span(std::uint32_t i, std::uint32_t l, const FcPairs<K>& fc, EngineStats& stats) {
    in_span_[l] = 1;
    span_bits_[l / 64] |= std::uint64_t{1} << (l % 64);
    stats.proposed[EngineStats::kSpan] += pair_free_partners(i, l, fc);
  }
  // Contact c proposed with every partner (the wholesale rule "on the plane").
  void mark_plane(std::uint32_t i, std::uint32_t c, const FcPairs<K>& fc, EngineStats& stats) {
    on_plane_[c] = 1;
    plane_bits_[c / 64] |= std::uint64_t{1} << (c % 64);
    stats.proposed[EngineStats::kOnPlane] += pair_free_partners(i, c, fc);
  }

  // Every pair a row certifies is FC (the row holds strictly, or the rule is an exact
  // necessary-and-sufficient condition), so it is reported with no test, one slot per condition
  // for --stats.
  enum BSlot : std::size_t { kOnPlaneSlot = 0, kB1iSlot, kB1iiSlot, kB2iiSlot, kB2iiiSlot, kEdgeSlot, kBSlots };
  // b_bits_ (n²·kBSlots/64 words, the largest bitmap) is allocated by the first proposal: a
  // set without (b) situations never pays for it.
  void propose_b(BSlot slot, std::uint32_t j, std::uint32_t k) {
    if (j > k) std::swap(j, k);
    if (b_bits_.empty()) b_bits_.assign(std::size_t{n_} * stride_ * kBSlots, 0);
    b_bits_[(j * stride_ + k / 64) * kBSlots + slot] |= bit(k);
    b_dirty_[j] = 1;
  }
  // Whether {j, k} is already reported by that slot (its other wrenches need no evaluation).
  bool has_b(BSlot slot, std::uint32_t j, std::uint32_t k) const {
    if (j > k) std::swap(j, k);
    if (b_bits_.empty()) return false;
    return (b_bits_[(j * stride_ + k / 64) * kBSlots + slot] >> (k % 64)) & 1;
  }

  // Streams the FC triples {i, j, k} row by row in canonical order, 64 values of k a step: row j
  // is everything (FC pair {i, j}), or the FC partners of i or of j above j, and the candidates of
  // row j, the uncertain ones settled by the exact test. Clears the candidate rows as it goes.
  // A row is read only up to the last word that can hold anything: its highest candidate
  // (row_hi_, kept by cand_word), the highest FC partner of i and of j (FcPairs::hi), or the whole
  // row when (b) marked it or a contact in span / on the plane is proposed with every row. So an
  // anchor with no candidate and no FC pair costs O(n), not O(n²/64): O(n + Σ_rows read n/64 +
  // output) per anchor, no sort.
  template <class Out>
  void emit(std::uint32_t i, const FcPairs<K>& fc, Out& out, EngineStats& stats) {
    const std::uint64_t* pi = fc.row(i);
    const std::size_t last = (std::size_t{n_} - 1) / 64;
    const std::uint64_t last_mask = ~std::uint64_t{0} >> (63 - (std::size_t{n_} - 1) % 64);
    std::uint64_t from_pairs = 0;
    bool every_row = false;  // a (b) contact proposed with every partner: its column is in every row
    for (std::size_t w = 0; w < stride_ && !every_row; ++w) every_row = (span_bits_[w] | plane_bits_[w]) != 0;
    for (std::uint32_t j = i + 1; j + 1 < n_; ++j) {
      std::uint64_t* row = &cand_bits_[j * stride_ * kSlots];
      const std::size_t first = (std::size_t{j} + 1) / 64;
      const std::size_t cand_end = row_hi_[j];  // words [first, cand_end) may hold candidates
      row_hi_[j] = 0;
      if (fc.is_pair(i, j)) {
        emit_range(out, i, j, j + 1, n_);
        from_pairs += n_ - j - 1;
        if (cand_end > first) std::fill(row + first * kSlots, row + cand_end * kSlots, 0);
        if (b_dirty_[j]) std::fill(&b_bits_[j * stride_ * kBSlots], &b_bits_[(j + 1) * stride_ * kBSlots], 0);
        b_dirty_[j] = 0;
        continue;
      }
      const std::uint64_t* pj = fc.row(j);
      const std::size_t end = every_row || in_span_[j] || on_plane_[j] || b_dirty_[j]
                                  ? last + 1
                                  : std::max({cand_end, std::size_t{fc.hi(i)}, std::size_t{fc.hi(j)}});
      for (std::size_t w = first; w < end; ++w) {
        std::uint64_t valid = w == last ? last_mask : ~std::uint64_t{0};
        if (w == first) valid &= ~std::uint64_t{0} << ((j + 1) % 64);
        std::uint64_t* c = row + w * kSlots;
        const std::uint64_t pairs = (pi[w] | pj[w]) & valid;
        const std::uint64_t free = valid & ~pairs;
        std::uint64_t cross = c[kCrossSlot] & free, cone = c[kConeSlot] & free, strict = c[kStrictSlot] & free;
        c[kCrossSlot] = c[kConeSlot] = c[kStrictSlot] = 0;
        std::uint64_t span = (in_span_[j] ? valid : span_bits_[w]) & free;
        std::uint64_t plane = (on_plane_[j] ? valid : plane_bits_[w]) & free;
        // (b) rows: certain, one slot per condition (the rule "on the plane" in kOnPlaneSlot).
        std::uint64_t bs[kBSlots] = {};
        std::uint64_t brows = 0;
        if (b_dirty_[j]) {
          std::uint64_t* bw = &b_bits_[(j * stride_ + w) * kBSlots];
          for (std::size_t t = 0; t < kBSlots; ++t) {
            bs[t] = bw[t] & free, bw[t] = 0;
            brows |= bs[t];
          }
        }
        plane |= bs[kOnPlaneSlot];
        std::uint64_t cand = cross | cone | span | plane | brows;
        if (cand == 0 && pairs == 0) continue;
        stats.candidates += popcount64(cand);
        std::uint64_t uncertain = cand & ~(cross | strict | brows);
        const std::uint64_t b_only = uncertain & (span | plane) & ~cone;
        if (uncertain) stats.tested += popcount64(uncertain);
        if (b_only) stats.b_tested += popcount64(b_only);
        while (uncertain) {
          const std::uint64_t b = uncertain & (~uncertain + 1);
          uncertain ^= b;
          const auto k = static_cast<std::uint32_t>(64 * w + static_cast<std::size_t>(std::countr_zero(b)));
          const std::uint32_t idx[6] = {2 * i, 2 * i + 1, 2 * j, 2 * j + 1, 2 * k, 2 * k + 1};
          const bool by_b = (b & b_only) != 0;
          const auto tt = by_b ? Clock::now() : Clock::time_point{};
          const bool is_fc = spans(k_, idx, 6);
          if (by_b) stats.seconds_b_tests += seconds_since(tt);
          if (!is_fc) {
            cand ^= b, ++stats.rejected;
            if (by_b) ++stats.b_rejected;
          }
        }
        cross &= cand, cone &= cand, span &= cand, plane &= cand;
        count_sources(cross, plane, span, cone, bs, stats);
        if (pairs) from_pairs += popcount64(pairs);
        if (const std::uint64_t all = cand | pairs) emit_word(out, i, j, static_cast<std::uint32_t>(64 * w), all);
      }
      b_dirty_[j] = 0;
    }
    stats.found[EngineStats::kPair] += from_pairs;
    stats.only[EngineStats::kPair] += from_pairs;
    stats.triples += from_pairs;
  }

  // The output of a row: a run of k, or the set bits of one word (k = base + bit).
  template <class Out>
  static void emit_range(Out& out, std::uint32_t i, std::uint32_t j, std::uint32_t k0, std::uint32_t k1) {
    if constexpr (requires { out.range(i, j, k0, k1); }) out.range(i, j, k0, k1);
    else
      for (std::uint32_t k = k0; k < k1; ++k) out(i, j, k);
  }
  template <class Out>
  static void emit_word(Out& out, std::uint32_t i, std::uint32_t j, std::uint32_t base, std::uint64_t mask) {
    if constexpr (requires { out.word(i, j, base, mask); }) out.word(i, j, base, mask);
    else
      for (; mask; mask &= mask - 1) out(i, j, base + static_cast<std::uint32_t>(std::countr_zero(mask)));
  }

 private:
  // Triples, and found / only per source, for 64 verified candidates at once (a bit set per source).
  static void count_sources(std::uint64_t cross, std::uint64_t plane, std::uint64_t span, std::uint64_t cone,
                     const std::uint64_t* bs, EngineStats& stats) {
    // Every source but the FC pairs (the last, counted by the caller), in EngineStats' order.
    constexpr unsigned kRowSources = EngineStats::kPair;
    static_assert(EngineStats::kPair + 1 == EngineStats::kSources);
    static_assert(kRowSources == 9, "count_sources: a new source of engine/stats.hpp needs its bits in by[]");
    std::uint64_t by[kRowSources] = {};
    by[EngineStats::kCrossing] = cross, by[EngineStats::kOnPlane] = plane, by[EngineStats::kSpan] = span;
    by[EngineStats::kCone] = cone, by[EngineStats::kB1i] = bs[kB1iSlot], by[EngineStats::kB1ii] = bs[kB1iiSlot];
    by[EngineStats::kB2ii] = bs[kB2iiSlot], by[EngineStats::kB2iii] = bs[kB2iiiSlot], by[EngineStats::kEdge] = bs[kEdgeSlot];
    std::uint64_t all = 0, multi = 0;  // multi: proposed by two sources or more
    for (unsigned s = 0; s < kRowSources; ++s) multi |= all & by[s], all |= by[s];
    if (all == 0) return;
    stats.triples += popcount64(all);
    for (unsigned s = 0; s < kRowSources; ++s)
      if (by[s]) {
        stats.found[s] += popcount64(by[s] & all);
        stats.only[s] += popcount64(by[s] & ~multi);
      }
  }

  // The number of third contacts m > i, m ≠ l, for which {i, l, m} contains no FC pair.
  std::uint64_t pair_free_partners(std::uint32_t i, std::uint32_t l, const FcPairs<K>& fc) const {
    if (fc.is_pair(i, l)) return 0;
    std::uint64_t c = 0;
    for (std::uint32_t m = i + 1; m < n_; ++m) c += m != l && !fc.is_pair(i, m) && !fc.is_pair(l, m);
    return c;
  }

  const K& k_;
  std::uint32_t n_;
  std::size_t stride_;  // 64-bit words per bitmap row
  std::vector<std::uint64_t> cand_bits_;         // n rows × stride_ × kSlots, zero between anchors
  std::vector<std::uint32_t> row_hi_;            // per row: one past its highest word with a candidate (0: none)
  std::vector<std::uint64_t> b_bits_;            // (b) rows' certain pairs: n rows × stride_ × kBSlots
  std::vector<char> b_dirty_;                    // row j of b_bits_ has a bit set
  std::vector<char> in_span_, on_plane_;         // (b) contacts proposed with every other (tested)
  std::vector<std::uint64_t> span_bits_, plane_bits_;  // the same as one bitmap row
};

}  // namespace exactgrasp
