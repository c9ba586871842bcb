// FcPairs<K>, the FC pairs: every pair {j, k} of contacts whose four wrenches positively span R³
// (candidates from the anchor's plane, the exact test), kept as an n × n bitmap the rows read;
// with the contacts' fans (which are rays) and the predicates of an anchor's plane Π_i that the
// pairs and the anchor's view (anchor_view.hpp) ask.
#pragma once
#include <algorithm>
#include <array>
#include <cstddef>
#include <cstdint>
#include <vector>

#include "exactgrasp/engine/brute_force.hpp"
#include "exactgrasp/engine/decisions.hpp"
#include "exactgrasp/engine/engine_part.hpp"
#include "exactgrasp/engine/sign_kernel.hpp"
#include "exactgrasp/engine/stats.hpp"

namespace exactgrasp {

template <EngineKernel K>
class FcPairs : EnginePart {
 public:
  explicit FcPairs(const K& k)
      : k_(k), n_(static_cast<std::uint32_t>(k.contacts())), stride_((std::size_t{n_} + 63) / 64) {
    ray_.resize(n_);
    for (std::uint32_t c = 0; c < n_; ++c) ray_[c] = k_.parallel(2 * std::size_t{c}, 2 * std::size_t{c} + 1);
  }
  // `other`'s fans and pairs (computed or not) over the kernel `k` (a copy of other's, e.g. one
  // per thread).
  FcPairs(const K& k, const FcPairs& other)
      : k_(k), n_(other.n_), ray_(other.ray_), done_(other.done_), stride_(other.stride_), pairs_(other.pairs_),
        pair_bits_(other.pair_bits_), pair_hi_(other.pair_hi_) {}

  std::uint32_t n() const { return n_; }
  std::size_t stride() const { return stride_; }  // 64-bit words per bitmap row
  bool done() const { return done_; }
  // All FC pairs {j, k}, j < k, in lexicographic order (after compute).
  const std::vector<std::array<std::uint32_t, 2>>& list() const { return pairs_; }
  // Row j of the bitmap: the FC partners of j (stride() words).
  const std::uint64_t* row(std::uint32_t j) const { return &pair_bits_[j * stride_]; }
  // One past the word of j's highest FC partner (0: none).
  std::uint32_t hi(std::uint32_t j) const { return pair_hi_[j]; }
  bool is_pair(std::uint32_t j, std::uint32_t k) const {
    return (pair_bits_[j * stride_ + k / 64] >> (k % 64)) & 1;
  }

  // F_c is a ray: w_cl ∥ w_cr (a frictionless contact, or equal edges).
  bool fan_is_ray(std::uint32_t c) const { return ray_[c]; }
  Anchor anchor(std::uint32_t i) const { return EnginePart::anchor(i, fan_is_ray(i)); }

  // a = −w_il lies in span(F_l): the line of action of the anchor's left edge passes through
  // contact l (or F_l is a ray along ±a).
  bool a_in_span(std::uint32_t i, std::uint32_t l) const {
    const std::size_t il = 2 * i;
    if (fan_is_ray(l)) return k_.parallel(2 * l, il);
    return k_.orient(2 * l, 2 * l + 1, il) == 0;
  }
  // Side of w_r with respect to Π_i (frame anchors): sign det[−w_ir, −w_il, r] = orient(ir, il, r).
  int side(const Anchor& A, std::size_t r) const { return k_.orient(A.ir, A.il, r); }
  // r on Π_i lies in the open sector S = SPAN+{−w_il, −w_ir}: both coefficients negative.
  bool in_open_sector(const Anchor& A, std::size_t r) const {
    EXACTGRASP_EXPENSIVE_CHECK(!has_exact_signs<K>() || side(A, r) == 0, "in_open_sector: a wrench off the anchor plane");
    return k_.coef_sign(r, A.ir, A.il) < 0 && k_.coef_sign(r, A.il, A.ir) < 0;
  }
  // Proper crossing (a): u above, v below Π_i, and the fan SPAN+{u, v} meets the open sector:
  // det[u, v, a] > 0 and det[u, v, b] < 0.
  bool crosses(const Anchor& A, std::size_t u, std::size_t v) const {
    return k_.orient(u, v, A.il) < 0 && k_.orient(u, v, A.ir) > 0;
  }

  // The FC pairs (once): per anchor i the later contacts in span, with a wrench on Π_i inside
  // S or a proper crossing, each tested.
  void compute(EngineStats& stats);

 private:
  // FC pairs as an n × n bitmap, row j = the FC partners of j, rows of `stride_` words (n²/8
  // bytes: 2 MB at n = 4000), read a word at a time when rows are emitted.
  void set_pair_bit(std::uint32_t j, std::uint32_t k) {
    pair_bits_[j * stride_ + k / 64] |= std::uint64_t{1} << (k % 64);
  }

  const K& k_;
  std::uint32_t n_;
  std::vector<char> ray_;
  bool done_ = false;
  std::size_t stride_;
  std::vector<std::array<std::uint32_t, 2>> pairs_;
  std::vector<std::uint64_t> pair_bits_;
  std::vector<std::uint32_t> pair_hi_;  // per contact: one past the word of its highest FC partner (0: none)
};

template <EngineKernel K>
void FcPairs<K>::compute(EngineStats& stats) {
  const auto t0 = Clock::now();
  pairs_.clear();
  std::vector<std::uint32_t> cand;
  note_decision(k_, Decision::kPairs);
  for (std::uint32_t i = 0; i + 1 < n_; ++i) {
    const Anchor A = anchor(i);
    cand.clear();
    for (std::uint32_t k = i + 1; k < n_; ++k) {
      bool c = a_in_span(i, k);
      if (!c && A.frame) {
        const std::size_t w0 = 2 * std::size_t{k}, w1 = w0 + 1;
        const int s0 = side(A, w0), s1 = side(A, w1);
        if (s0 == 0 && in_open_sector(A, w0)) c = true;
        if (s1 == 0 && in_open_sector(A, w1)) c = true;
        if (s0 > 0 && s1 < 0 && crosses(A, w0, w1)) c = true;
        if (s1 > 0 && s0 < 0 && crosses(A, w1, w0)) c = true;
      }
      if (c) cand.push_back(k);
    }
    stats.pair_candidates += cand.size();
    for (auto k : cand)
      if (pair_spans(k_, i, k)) pairs_.push_back({i, k});
  }
  stats.pairs = pairs_.size();
  pair_bits_.assign(static_cast<std::size_t>(n_) * stride_, 0);
  pair_hi_.assign(n_, 0);
  for (const auto& [j, k] : pairs_) {
    set_pair_bit(j, k);
    set_pair_bit(k, j);
    pair_hi_[j] = std::max(pair_hi_[j], k / 64 + 1);  // k > j: the partners above j
    pair_hi_[k] = std::max(pair_hi_[k], j / 64 + 1);
  }
  done_ = true;
  stats.seconds_pairs += seconds_since(t0);
}

}  // namespace exactgrasp
