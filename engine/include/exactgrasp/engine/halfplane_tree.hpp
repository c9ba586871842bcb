// Halfplane range reporting for the engine's (c) sweep (docs/engine.md step 5 and "Cost").
//
// The points are the wrenches of one side of the anchor plane Π_i, seen in the projective chart
// w ↦ w/(c·w) (c the normal of Π_i; the lower side's wrenches negated). In that affine plane the
// anchor point a is the point at infinity of the vertical direction, so the angular order around a
// is the order by the horizontal coordinate, and the plane of a fan F_l meets the chart in a
// non-vertical line L. The orientation of three chart points is sign det of their *raw* wrenches
// (both sides: docs/engine.md derives the signs), so every decision below is one orientation of
// input wrenches, exactly the kernel's `orient`; nothing new is computed.
//
// In the canonical picture of one side (array order = left to right, "up" = the side of L that a
// query reports), `HalfplaneTree` is a segment tree over the points in that order, each node above
// kLeaf points storing the upper and the lower convex chain of its points (Andrew's monotone
// chain: linear per node, the points being sorted already; of a run of equal x only its top
// point, the last of the run in the array, can be a vertex of the upper chain, only its bottom
// point, the first, of the lower). A query reports the points of an index range [ql, qh) on or
// above L, where L passes through a point P strictly left (or strictly right) of every point of
// the range: at a node inside the range, the upper chain's vertex T of largest slope seen from P
// (smallest, from the right) is found by binary search — the turn signs O(P, h_t, h_t+1) along a
// strictly concave chain seen from a point beyond one end change sign once — and some point of
// the node is on or above L iff T is; likewise all of them are iff the lower chain's vertex of
// smallest slope is. Empty nodes are pruned, full ones reported whole (with no orientation per
// point when that vertex is strictly above L), the others refined down to the leaves, whose
// points are tested one by one. O(lg² m) orientations per query plus O(lg² m) per reported point.
#pragma once
#include <cstdint>
#include <utility>
#include <vector>

#include "exactgrasp/engine/sign_kernel.hpp"

namespace exactgrasp {

template <SignKernel K>
class HalfplaneTree {
 public:
  using Pair = decltype(std::declval<const K&>().pair(0, 0));
  static constexpr std::uint32_t kLeaf = 8;  // nodes of at most this many points are scanned

  // pts[0..m): wrench indices in canonical order; run_last[t]: pts[t] is the last (top) point of
  // its run of equal x. `work` counts the orientations asked.
  void build(const K& k, const std::uint32_t* pts, const std::uint8_t* run_last, std::uint32_t m,
             std::uint64_t& work) {
    pts_ = pts, run_last_ = run_last, m_ = m;
    off_.assign(m > kLeaf ? 4 * (m / kLeaf + 1) : 2, 0);
    len_.assign(off_.size(), 0);
    loff_.assign(off_.size(), 0);
    llen_.assign(off_.size(), 0);
    chain_.clear(), edge_.clear();
    if (m > kLeaf) build_node(k, 1, 0, m, work);
  }

  // Calls report(t, alpha) for every t in [ql, qh) with alpha = alpha_of(pts[t]) ≥ 0 (alpha_of:
  // the sign of the query's linear form, ≥ 0 on or above L). P: the wrench p (negated if p_neg)
  // is a point of L strictly left of every point of the range (p_left) or strictly right of it.
  // Stops and returns false as soon as `work` exceeds `budget`.
  template <class Alpha, class Report>
  bool query(const K& k, std::uint32_t ql, std::uint32_t qh, std::size_t p, bool p_neg, bool p_left,
             Alpha&& alpha_of, Report&& report, std::uint64_t& work, std::uint64_t budget) const {
    if (ql >= qh) return true;
    const Q q{ql, qh, p, p_neg ? -1 : 1, p_left};
    return visit(k, q, 1, 0, m_, alpha_of, report, work, budget);
  }

 private:
  struct Q {
    std::uint32_t ql, qh;
    std::size_t p;
    int p_sign;
    bool p_left;
  };

  // One chain of pts[s..e) into chain_, left to right: upper (sign +1: pop while the last two and
  // the new point do not turn clockwise, O ≥ 0) or lower (sign −1: pop while O ≤ 0).
  void build_chain(const K& k, std::uint32_t s, std::uint32_t e, int sign, std::uint32_t& off, std::uint32_t& len,
                   std::uint64_t& work) {
    off = static_cast<std::uint32_t>(chain_.size());
    const std::size_t base = chain_.size();
    for (std::uint32_t t = s; t < e; ++t) {
      // Only the top (upper) or bottom (lower) point of its run within the node.
      if (sign > 0 ? !run_last_[t] && t + 1 != e : t != s && !run_last_[t - 1]) continue;
      const std::uint32_t w = pts_[t];
      while (chain_.size() >= base + 2) {
        const std::size_t n = chain_.size();
        ++work;
        if (sign * k.orient(chain_[n - 2], chain_[n - 1], w) < 0) break;
        chain_.pop_back();
      }
      chain_.push_back(w);
    }
    len = static_cast<std::uint32_t>(chain_.size() - base);
    // The edges' pairs, for O(P, h_t, h_t+1) = det[h_t, h_t+1, P] in one step.
    edge_.resize(chain_.size());
    for (std::size_t t = base; t + 1 < chain_.size(); ++t) edge_[t] = k.pair(chain_[t], chain_[t + 1]);
  }

  void build_node(const K& k, std::uint32_t node, std::uint32_t s, std::uint32_t e, std::uint64_t& work) {
    build_chain(k, s, e, +1, off_[node], len_[node], work);
    build_chain(k, s, e, -1, loff_[node], llen_[node], work);
    if (e - s > kLeaf) {
      const std::uint32_t mid = s + (e - s) / 2;
      if (mid - s > kLeaf) build_node(k, 2 * node, s, mid, work);
      if (e - mid > kLeaf) build_node(k, 2 * node + 1, mid, e, work);
    }
  }

  // alpha_of at the vertex of the upper chain of extreme slope from P (upper: ≥ 0 iff some point
  // of the node is on or above L), or of the lower chain (lower: ≥ 0 iff all of them are; > 0 iff
  // all are strictly above).
  template <class Alpha>
  int extreme(const K& k, const Q& q, std::uint32_t node, bool upper, Alpha& alpha_of, std::uint64_t& work) const {
    const std::uint32_t off = upper ? off_[node] : loff_[node], len = upper ? len_[node] : llen_[node];
    const int sign = upper ? q.p_sign : -q.p_sign;  // the lower chain: the upper one of the mirror image
    std::uint32_t lo = 0, hi = len - 1;  // search over the edges t = 0 … len−2
    while (lo < hi) {
      const std::uint32_t mid = (lo + hi) / 2;
      ++work;
      const int o = sign * k.orient(edge_[off + mid], chain_[off + mid], chain_[off + mid + 1], q.p);
      // From the left: the slope rises while O > 0 (T = first t with O ≤ 0); from the right the
      // signs run the other way (T = first t with O > 0).
      const bool before_t = q.p_left ? o > 0 : o <= 0;
      if (before_t) lo = mid + 1; else hi = mid;
    }
    ++work;
    return alpha_of(chain_[off + lo]);
  }

  template <class Alpha, class Report>
  bool visit(const K& k, const Q& q, std::uint32_t node, std::uint32_t s, std::uint32_t e, Alpha& alpha_of,
             Report& report, std::uint64_t& work, std::uint64_t budget) const {
    if (q.qh <= s || e <= q.ql) return true;
    if (e - s <= kLeaf) {
      for (std::uint32_t t = std::max(s, q.ql), end = std::min(e, q.qh); t < end; ++t) {
        ++work;
        const int al = alpha_of(pts_[t]);
        if (al >= 0) report(t, al);
      }
      return work <= budget;
    }
    if (q.ql <= s && e <= q.qh) {
      if (extreme(k, q, node, true, alpha_of, work) < 0) return work <= budget;  // none on or above L
      const int all = extreme(k, q, node, false, alpha_of, work);
      if (all > 0) {  // all strictly above L
        for (std::uint32_t t = s; t < e; ++t) report(t, 1);
        return work <= budget;
      }
      if (all == 0) {  // all on or above L
        work += e - s;
        for (std::uint32_t t = s; t < e; ++t) report(t, alpha_of(pts_[t]));
        return work <= budget;
      }
    }
    if (work > budget) return false;
    const std::uint32_t mid = s + (e - s) / 2;
    return visit(k, q, 2 * node, s, mid, alpha_of, report, work, budget) &&
           visit(k, q, 2 * node + 1, mid, e, alpha_of, report, work, budget);
  }

  const std::uint32_t* pts_ = nullptr;
  const std::uint8_t* run_last_ = nullptr;
  std::uint32_t m_ = 0;
  std::vector<std::uint32_t> off_, len_, loff_, llen_;  // per node (heap order, root 1): its chains in chain_
  std::vector<std::uint32_t> chain_;
  std::vector<Pair> edge_;  // edge_[t] = pair(chain_[t], chain_[t + 1]) within a chain
};

}  // namespace exactgrasp
