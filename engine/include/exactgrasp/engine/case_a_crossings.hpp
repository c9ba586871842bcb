// FanCrossings<K>, Case (a): the fan crossings (FINDINTS, α_u + α_v < π ∧ β_u + β_v < π) as an
// offline 2-D dominance sweep over the α and β orders (docs/engine.md step 3), proposed into the
// rows' (a) slot.
#pragma once
#include <algorithm>
#include <bit>
#include <cstddef>
#include <cstdint>
#include <vector>

#include "exactgrasp/engine/anchor_view.hpp"
#include "exactgrasp/engine/candidates.hpp"
#include "exactgrasp/engine/decisions.hpp"
#include "exactgrasp/engine/engine_part.hpp"
#include "exactgrasp/engine/kernel_sort.hpp"
#include "exactgrasp/engine/pairs.hpp"
#include "exactgrasp/engine/sign_kernel.hpp"
#include "exactgrasp/engine/stats.hpp"

namespace exactgrasp {

template <EngineKernel K>
class FanCrossings : EnginePart {
  using Pair = KernelPair<K>;

 public:
  explicit FanCrossings(const K& k) : k_(k) {}

  // (a): for every u above Π_i, the v below it whose fan SPAN+{u, v} crosses S. Within the open
  // lower half the angular order is the α order; the qualifying v are a prefix of it (α_u + α_v
  // < π) and a prefix of the β order (β_u + β_v < π): a 2-D dominance query. Offline: the queries
  // sorted by their α prefix, the lower wrenches inserted in α order into a bitmap over β
  // positions (with a summary word per 64 words), each query reporting the set bits of its β
  // prefix. O(m log m) for the orders and the prefixes, O(1 + m/4096 + k) per query.
  void run(const AnchorView<K>& v, const FcPairs<K>& fc, CandidateRows<K>& rows, EngineStats& stats);

 private:
  const K& k_;
  std::vector<std::size_t> up_, down_;
  std::vector<Pair> down_b_;
  std::vector<std::uint32_t> border_, beta_pos_, beta_contact_;
  struct Query {
    std::uint32_t alpha, beta;  // lengths of the α and β prefixes
    std::uint32_t contact;      // of the upper wrench
  };
  std::vector<Query> queries_;
  std::vector<std::uint64_t> beta_bits_, beta_summary_;
};

template <EngineKernel K>
void FanCrossings<K>::run(const AnchorView<K>& v, const FcPairs<K>& fc, CandidateRows<K>& rows, EngineStats& stats) {
  const Anchor& A = v.A;
  up_.clear();
  down_.clear();
  down_b_.clear();
  for (const auto& e : v.ang) {
    if (e.x > 0) up_.push_back(e.w);
    if (e.x < 0) {
      down_.push_back(e.w);  // in α order (angular order of the lower half)
      down_b_.push_back(k_.pair(A.ir, e.w));
    }
  }
  const std::size_t m = down_.size();
  if (up_.empty() || m == 0) return;
  // β order of the lower wrenches: det[v, v', b] < 0, i.e. orient(v, v', ir) > 0.
  border_.resize(m);
  for (std::size_t p = 0; p < m; ++p) border_[p] = static_cast<std::uint32_t>(p);
  // orient(v, v', ir) = det[ir, v, v'].
  note_decision(k_, Decision::kBetaOrder);
  kernel_sort<K>(border_.begin(), border_.end(), [&](std::uint32_t p, std::uint32_t q) {
    return k_.orient(down_b_[p], A.ir, down_[p], down_[q]) > 0;
  });
  beta_pos_.resize(m);
  beta_contact_.resize(m);
  for (std::size_t q = 0; q < m; ++q) {
    beta_pos_[border_[q]] = static_cast<std::uint32_t>(q);
    beta_contact_[q] = contact(down_[border_[q]]);
  }
  // The two prefixes of every upper wrench. Both predicates are monotone along their order
  // (wrenches of equal β answer alike), so binary searches find them.
  note_decision(k_, Decision::kCrossing);
  queries_.clear();
  for (std::size_t u : up_) {
    note_condition(k_, Condition::kCaseA, 1, A.i, contact(u), contact(u), contact(u));
    // prefix in α order: orient(u, v, il) = det[il, u, v] < 0.
    const Pair ua = k_.pair(A.il, u), ub = k_.pair(A.ir, u);
    std::size_t lo = 0, hi = m;
    while (lo < hi) {
      const std::size_t mid = (lo + hi) / 2;
      if (k_.orient(ua, A.il, u, down_[mid]) < 0) lo = mid + 1; else hi = mid;
    }
    const std::size_t pa = lo;
    if (pa == 0) continue;
    // prefix in β order: orient(u, v, ir) > 0.
    lo = 0, hi = m;
    while (lo < hi) {
      const std::size_t mid = (lo + hi) / 2;
      if (k_.orient(ub, A.ir, u, down_[border_[mid]]) > 0) lo = mid + 1; else hi = mid;
    }
    if (lo == 0) continue;
    // {i, contact(u), ·} with an FC pair {i, contact(u)}: emitted from the pairs, not proposed.
    if (!fc.is_pair(A.i, contact(u)))
      queries_.push_back({static_cast<std::uint32_t>(pa), static_cast<std::uint32_t>(lo), contact(u)});
  }
  note_condition_end(k_);
  std::sort(queries_.begin(), queries_.end(), [](const Query& x, const Query& y) { return x.alpha < y.alpha; });
  const std::size_t words = (m + 63) / 64;
  beta_bits_.assign(words, 0);
  beta_summary_.assign((words + 63) / 64, 0);
  std::size_t inserted = 0;
  std::uint64_t proposed = 0;
  for (const Query& q : queries_) {
    for (; inserted < q.alpha; ++inserted) {
      const std::uint32_t b = beta_pos_[inserted];
      beta_bits_[b / 64] |= bit(b);
      beta_summary_[b / 4096] |= bit(b / 64);
    }
    // Set bits at β positions [0, q.beta).
    const std::size_t end_word = (q.beta - 1) / 64;
    for (std::size_t s = 0; s <= end_word / 64; ++s) {
      std::uint64_t summary = beta_summary_[s];
      if (s == end_word / 64) summary &= ~std::uint64_t{0} >> (63 - end_word % 64);
      for (; summary; summary &= summary - 1) {
        const std::size_t w = 64 * s + static_cast<std::size_t>(std::countr_zero(summary));
        std::uint64_t x = beta_bits_[w];
        if (w == end_word) x &= ~std::uint64_t{0} >> (63 - (q.beta - 1) % 64);
        for (; x; x &= x - 1) {
          const std::uint32_t cv = beta_contact_[64 * w + static_cast<std::size_t>(std::countr_zero(x))];
          if (cv != q.contact && !fc.is_pair(A.i, cv) && !fc.is_pair(q.contact, cv)) {
            rows.propose_crossing(q.contact, cv);
            ++proposed;
          }
        }
      }
    }
  }
  stats.proposed[EngineStats::kCrossing] += proposed;
}

}  // namespace exactgrasp
