// CaseBRows<K>, Case (b) by rows: the seed's A.1–A.4 evaluated on the anchor's frame classes,
// the geometric split of a ∈ span(F_l), and the engine's exact rules "on the plane", "coplanar
// A.1" and "a on F_l's boundary" (docs/engine.md step 4), proposed into the rows' (b) slots.
// b1-ii's runs and b2-iii's order are in case_b_runs.hpp.
#pragma once
#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <type_traits>
#include <utility>
#include <vector>

#include "exactgrasp/engine/anchor_view.hpp"
#include "exactgrasp/engine/candidates.hpp"
#include "exactgrasp/engine/case_b_runs.hpp"
#include "exactgrasp/engine/decisions.hpp"
#include "exactgrasp/engine/engine_frame.hpp"
#include "exactgrasp/engine/engine_part.hpp"
#include "exactgrasp/engine/kernel_sort.hpp"
#include "exactgrasp/engine/pairs.hpp"
#include "exactgrasp/engine/seed_rows.hpp"
#include "exactgrasp/engine/sign_kernel.hpp"
#include "exactgrasp/engine/stats.hpp"

namespace exactgrasp {

template <EngineKernel K>
class CaseBRows : EnginePart {
  static constexpr bool kExactSigns = has_exact_signs<K>();
  using Rows = CandidateRows<K>;
  using Frame = EngineFrame<K>;
  using FPoint = typename Frame::Point;
  using Ang = typename AnchorView<K>::Ang;

 public:
  explicit CaseBRows(const K& k) : k_(k), runs_(k) {}

  // Case (b) of the anchor of `v` (a frame anchor): every rule and row of the seed, each pair it
  // certifies proposed into its (b) slot of `rows`; the contacts whose rows disagree with the
  // split proposed with every partner (tested). Counters into `stats`.
  void run(const AnchorView<K>& v, const FcPairs<K>& fc, CandidateRows<K>& rows, EngineStats& stats);

 private:
  // Calls f(p) for the positions p of the open arc of the angular order around a that runs
  // counter-clockwise from the direction D1 = ±P(w1) to D2 = ±P(w2) (both ends excluded, with
  // the wrenches projecting onto them). h1, h2: the halves of D1, D2.
  // With `within`: f(p) is not called; instead within(inside) receives the arc's membership test
  // on positions, for a caller that visits a shorter list of its own.
  template <class F, class G = std::nullptr_t>
  void open_arc(const AnchorView<K>& v, std::size_t w1, bool neg1, int h1, std::size_t w2, bool neg2, int h2, F&& f,
                G&& within = nullptr) {
    const std::size_t from = v.bound(w1, neg1, h1, true), to = v.bound(w2, neg2, h2, false);
    const bool wraps = h1 > h2 || (h1 == h2 && v.turn(w1, w2, neg1 != neg2) <= 0);
    if constexpr (!std::is_same_v<std::decay_t<G>, std::nullptr_t>) {
      const std::size_t len = wraps ? v.ang.size() - from + to : (to > from ? to - from : 0);
      if (within([&](std::size_t p) { return wraps ? p >= from || p < to : p >= from && p < to; }, len)) return;
    }
    if (!wraps) {
      for (std::size_t p = from; p < to; ++p) f(p);
    } else {
      for (std::size_t p = from; p < v.ang.size(); ++p) f(p);
      for (std::size_t p = 0; p < to; ++p) f(p);
    }
  }

  const K& k_;
  CaseBRuns<K> runs_;
  std::vector<FPoint> pts_;                      // (b) classes of the anchor's frame, on demand
  std::vector<char> pts_ok_;
  std::vector<std::uint32_t> above_, below_, both_, fa_, fb_;
  std::vector<std::pair<std::uint32_t, std::uint32_t>> edge_;  // (b): (l, its wrench at a, or 2n) for the rule
};

template <EngineKernel K>
void CaseBRows<K>::run(const AnchorView<K>& v, const FcPairs<K>& fc, CandidateRows<K>& rows, EngineStats& stats) {
  const Anchor& A = v.A;
  const std::uint32_t i = A.i, n = fc.n();
  const std::size_t W = 2 * std::size_t{n};
  std::optional<Frame> frame;
  pts_.resize(W);
  pts_ok_.assign(W, 0);
  runs_.begin(W);
  auto pt = [&](std::size_t w) -> const FPoint& {
    if (!frame) frame.emplace(k_, A.il, A.ir);
    if (!pts_ok_[w]) {
      note_decision(k_, Decision::kFrameClass);
      pts_[w] = frame->point(w);
      pts_ok_[w] = 1;
    }
    return pts_[w];
  };
  const seed::Ord<Frame> ord{Version::alpha};
  std::uint64_t evals = 0, mismatch = 0, a1_mismatch = 0, proposed[Rows::kBSlots] = {};
  std::uint64_t by_condition[static_cast<unsigned>(Condition::kCount)] = {};
  auto row = [&](Condition c, unsigned r, std::uint32_t c1, std::uint32_t c2, std::uint32_t c3, auto&& eval) {
    ++evals;
    ++by_condition[static_cast<unsigned>(c)];
    note_condition(k_, c, r, i, c1, c2, c3);
    const bool ok = eval();
    note_condition_end(k_);
    return ok;
  };
  auto report = [&](typename Rows::BSlot slot, std::uint32_t l, std::uint32_t m) {
    if (l == m || fc.is_pair(i, m) || fc.is_pair(l, m)) return;
    rows.propose_b(slot, l, m);
    ++proposed[slot];
  };
  // The later contacts with a wrench strictly above Π_i, strictly below, and both.
  bool sides_done = false;
  auto sides = [&] {
    if (sides_done) return;
    sides_done = true;
    above_.clear(), below_.clear(), both_.clear();
    for (std::uint32_t m = i + 1; m < n; ++m) {
      const int s0 = v.raw_side[2 * m], s1 = v.raw_side[2 * m + 1];
      const bool up = s0 > 0 || s1 > 0, down = s0 < 0 || s1 < 0;
      if (up) above_.push_back(m);
      if (down) below_.push_back(m);
      if (up && down) both_.push_back(m);
    }
  };
  // The plane lemma: when F_i ∪ F_l positively spans a plane H, {i, l, m} is FC iff the other
  // wrenches have some strictly on both sides of H. Here H = Π_i: σ = side of the remaining
  // wrench of F_l (0: none off the plane).
  auto on_plane_partners = [&](typename Rows::BSlot slot, std::uint32_t l, int sigma) {
    sides();
    for (std::uint32_t m : sigma > 0 ? below_ : sigma < 0 ? above_ : both_) report(slot, l, m);
  };

  // On the plane: u ∈ F_j on Π_i inside −F_i, i.e. −u ∈ RI(F_i) (b1-i with F_i as the fan).
  note_decision(k_, Decision::kCaseBRows);
  for (std::uint32_t u : v.on_plane_w) {
    const std::uint32_t j = contact(u);
    if (fc.is_pair(i, j)) continue;
    row(Condition::kOnPlane, 1, j, j, j, [] { return true; });
    on_plane_partners(Rows::kOnPlaneSlot, j, v.raw_side[u ^ 1u]);
  }

  // b1-i: −w_il ∈ RI(F_l) (A.1), r strictly beyond the plane of F_l, away from w_ir (A.2).
  // The case is decided geometrically (docs/engine.md, "Case (b) by rows"), and the seed's rows
  // are checked against it: with w_il = x_p w_lp + x_q w_lq (F_l a fan), a ∈ RI(F_l) iff x_p,
  // x_q < 0, a is a positive multiple of w_lp iff x_q = 0 > x_p (of w_lq likewise), and a lies
  // outside F_l otherwise; a ray F_l (w_ll ∥ w_il) lies along a iff w_ll · w_il < 0. These
  // signs are in F_l's own basis: they do not go through the anchor's frame, which the classes
  // do. A contact whose A.1 row (or, below, C3's at-A class) disagrees with the split, and one
  // with an arc wrench that A.2's row refuses, is counted (exact kernels: never) and proposed
  // with every partner, tested: never dropped.
  auto mistrust = [&](std::uint32_t l, std::uint64_t& counter) {
    ++counter;
    if (!rows.in_span(l)) rows.mark_span(i, l, fc, stats);
  };
  for (std::uint32_t l = i + 1; l < n; ++l) {
    if (!v.a_span[l] || fc.is_pair(i, l)) continue;
    const std::size_t p = 2 * std::size_t{l}, q = p + 1;
    std::size_t at = W;  // the wrench of F_l that is a positive multiple of a (W: none)
    if (fc.fan_is_ray(l)) {
      note_decision(k_, Decision::kCaseBSplit);
      if (row(Condition::kSplit, 2, l, l, l, [&] { return k_.dot_sign(p, A.il) < 0; })) at = p;
      edge_.push_back({l, static_cast<std::uint32_t>(at)});
      continue;
    }
    std::optional<seed::LineRef<Frame>> line;
    note_decision(k_, Decision::kCaseBRows);
    const FPoint &P = pt(p), &Qp = pt(q);
    row(Condition::kA1, seed::a1_row(P.cls, Qp.cls), l, l, l, [&] {
      line = seed::a1(ord, P, Qp);
      return line.has_value();
    });
    // C2: F_l ⊂ Π_i, where A.1 has no row (its classes are V_M) and the split is its row.
    const bool c2 = v.raw_side[p] == 0 && v.raw_side[q] == 0;
    int xp = 0, xq = 0;
    note_decision(k_, Decision::kCaseBSplit);
    const bool ri = row(c2 ? Condition::kCoplanar : Condition::kSplit, 1, l, l, l, [&] {
      xq = k_.coef_sign(A.il, p, q), xp = k_.coef_sign(A.il, q, p);
      return xp < 0 && xq < 0;
    });
    if (xq == 0 && xp < 0) at = p;
    else if (xp == 0 && xq < 0) at = q;
    if (line.has_value() != (ri && !c2)) {
      mistrust(l, a1_mismatch);
      continue;
    }
    if (ri && c2) {
      on_plane_partners(Rows::kB1iSlot, l, 0);
      continue;
    }
    if (!ri) {
      edge_.push_back({l, static_cast<std::uint32_t>(at)});  // a on F_l's boundary or outside F_l: below
      continue;
    }
    // A.2's r: the open half-space beyond the plane of F_l (which contains a) away from w_ir,
    // an open arc of the angular order from ±P(w_lp) to ∓P(w_lp): the one not holding P(w_ir).
    note_decision(k_, Decision::kCaseBArc);
    const bool neg = v.turn(p, A.ir, false) > 0;  // w_ir ccw from P(w_lp): start at −P(w_lp)
    const int h = v.half_of(p, neg);
    open_arc(v, p, neg, h, p, !neg, 1 - h, [&](std::size_t pos) {
      const std::size_t r = v.ang_w[pos];
      const std::uint32_t m = contact(r);
      if (m == l || fc.is_pair(i, m) || fc.is_pair(l, m) || rows.has_b(Rows::kB1iSlot, l, m)) return;
      note_decision(k_, Decision::kCaseBRows);
      const FPoint& R = pt(r);
      if (row(Condition::kA2, seed::a2_row(R.cls), l, m, m, [&] { return seed::a2(ord, *line, R); }))
        report(Rows::kB1iSlot, l, m);
      else
        mistrust(l, mismatch);
    });
  }

  // b1-ii: a mixed fan SPAN+{p, q} (p, q of different contacts) with −w_il in its relative
  // interior: P(p), P(q) opposite, so p and q lie in opposite runs of equal direction of the
  // angular order. S: the wrenches whose pairing wrench satisfies A.2 for the line through
  // A and p (the A.1 line); the pairs of S in opposite runs that satisfy A.1 are reported.
  // One merge of the two halves of the angular order (half 1 negated is in half 0's order):
  // the first entries that meet are the starts of their runs, which are then extended; runs
  // that meet no opposite run are never delimited. O(n) orientations per anchor.
  note_decision(k_, Decision::kCaseBArc);
  std::size_t h1 = 0;
  while (h1 < v.ang.size() && v.ang[h1].half == 0) ++h1;
  for (std::size_t p0 = 0, p1 = h1; p0 < h1 && p1 < v.ang.size();) {
    const Ang& e0 = v.ang[p0];
    const int t = k_.orient(e0.pa, A.il, e0.w, v.ang[p1].w);  // turn(w0, −w1) > 0: −P(w1) ccw from P(w0)
    if (t > 0) { ++p0; continue; }
    if (t < 0) { ++p1; continue; }
    std::size_t q0 = p0 + 1, q1 = p1 + 1;
    while (q0 < h1 && k_.orient(e0.pa, A.il, e0.w, v.ang[q0].w) == 0) ++q0;
    while (q1 < v.ang.size() && k_.orient(v.ang[p1].pa, A.il, v.ang[p1].w, v.ang[q1].w) == 0) ++q1;
    runs_.mixed_fans(v, fc, rows, {static_cast<std::uint32_t>(p0), static_cast<std::uint32_t>(q0)},
               {static_cast<std::uint32_t>(p1), static_cast<std::uint32_t>(q1)}, pt, ord, row, report, mismatch);
    p0 = q0, p1 = q1;
  }

  // b2-ii: p ∈ F_k a positive multiple of −w_il (C3); r with −r in the open wedge of
  // F_i ∪ F_k (A.3 corrected): P(r) strictly between −P(p′) and P(b) = −P(w_ir).
  fa_.clear();
  for (std::uint32_t pw : v.on_a) {
    const std::uint32_t k = contact(pw);
    if (fc.is_pair(i, k)) continue;
    note_decision(k_, Decision::kCaseBRows);
    if (!ord.at_anchor(pt(pw))) continue;
    const std::size_t pp = pw ^ 1u;
    fa_.push_back(static_cast<std::uint32_t>(pp));
    if (v.raw_side[pp] == 0) continue;  // p′ on Π_i (or ∥ a): no wedge, A.3 has no row
    const FPoint& PP = pt(pp);
    note_decision(k_, Decision::kCaseBArc);
    const bool ccw = v.turn(pp, A.ir, false) > 0;  // −P(w_ir) ccw from −P(p′)
    auto visit = [&](std::size_t pos) {
      const std::size_t r = v.ang_w[pos];
      const std::uint32_t m = contact(r);
      if (m == k || fc.is_pair(i, m) || fc.is_pair(k, m) || rows.has_b(Rows::kB2iiSlot, k, m)) return;
      note_decision(k_, Decision::kCaseBRows);
      const FPoint& R = pt(r);
      if (row(Condition::kA3, seed::a3_row(PP.cls, R.cls), k, m, m, [&] { return seed::a3(ord, PP, R); }))
        report(Rows::kB2iiSlot, k, m);
      else
        ++mismatch;
    };
    const int hp = v.half_of(pp, true), hb = v.half_of(A.ir, true);
    if (ccw) open_arc(v, pp, true, hp, A.ir, true, hb, visit);
    else open_arc(v, A.ir, true, hb, pp, true, hp, visit);
  }

  // b2-iii: p ≡ −w_il (p ∈ F_k), q ≡ −w_ir (q ∈ F_j, j ≠ k), p′ and q′ antipodal (A.4 with E3).
  if (!fa_.empty()) {
    fb_.clear();
    note_decision(k_, Decision::kCaseBRows);
    for (const auto& e : v.ang)
      if (e.x == 0 && !fc.is_pair(i, contact(e.w)) && k_.parallel(e.w, A.ir) && ord.at_other(pt(e.w)))
        fb_.push_back(static_cast<std::uint32_t>(e.w ^ 1u));
    auto a4 = [&](std::uint32_t pp, std::uint32_t qq) {
      const std::uint32_t k = contact(pp), j = contact(qq);
      if (j == k) return false;
      const FPoint &PP = pt(pp), &QQ = pt(qq);
      if (!row(Condition::kA4, seed::a4_row(PP.cls, QQ.cls), k, j, j, [&] { return seed::a4(ord, PP, QQ); }))
        return false;
      report(Rows::kB2iiiSlot, k, j);
      return true;
    };
    if constexpr (kExactSigns) {
      // The seed's lists 𝔘 in one sorted array: A.4 holds iff q′ = −κ p′ (κ > 0) off Π_i, so
      // the −q′ (off Π_i) are sorted by side and direction (antipodal_order) and each p′ off
      // Π_i finds its partners by one binary search: O(|𝔉′_β| lg |𝔉′_β|) per anchor, then
      // O(lg n + K) per wrench of 𝔉′_α, a row evaluated only on what the list reports (a
      // refusal is counted in b_arc_row_mismatch). Kernels with a tolerance keep the double loop.
      std::erase_if(fb_, [&](std::uint32_t qq) { return v.raw_side[qq] == 0; });
      kernel_sort<K>(fb_.begin(), fb_.end(), [&](std::uint32_t x, std::uint32_t y) { return runs_.antipodal_order(v, x, true, y, true) < 0; });
      for (std::uint32_t pp : fa_) {
        if (v.raw_side[pp] == 0) continue;  // p′ on Π_i: A.4 has no row
        auto lo = std::partition_point(fb_.begin(), fb_.end(), [&](std::uint32_t q) { return runs_.antipodal_order(v, q, true, pp, false) < 0; });
        const auto hi = std::partition_point(lo, fb_.end(), [&](std::uint32_t q) { return runs_.antipodal_order(v, q, true, pp, false) == 0; });
        for (; lo != hi; ++lo)
          if (!a4(pp, *lo) && contact(pp) != contact(*lo)) ++mismatch;
      }
    } else {
      for (std::uint32_t pp : fa_)
        for (std::uint32_t qq : fb_) a4(pp, qq);
    }
  }
  // a ∈ span(F_l) that the split puts on F_l's boundary or outside F_l (A.1 agreeing). If
  // a ≡ p ∈ F_l (a positive multiple of a boundary wrench, C3: the split's p, which C3's class
  // must name too) or F_l is a ray along a, F_i ∪ F_l contain the whole line of a, so {i, l, m} is
  // FC iff the projections along a of p′, w_ir, w_ml, w_mr positively span the plane (lemma 2
  // of docs/engine.md): an exact rule, no test. Otherwise (a outside F_l, or F_l a ray along
  // −a) the triple is FC only if (a), the rule on the plane, (c) for m or m's own (b) finds it
  // (lemma 3): nothing to do here. Partners: F_m must have a wrench strictly on the other side of
  // H = span(F_l) from w_ir (A.2's arc), or on both sides of Π_i when w_ir ∈ H (F_l ⊂ Π_i) or
  // F_l is a ray; and the six wrenches must have some strictly on both sides of Π_i.
  for (const auto& e : edge_) {
    const std::uint32_t l = e.first;
    const std::size_t at = e.second, ll = 2 * std::size_t{l}, lr = ll + 1;
    const bool ray = fc.fan_is_ray(l);
    std::size_t p = W;  // the wrench of F_l at A (a positive multiple of a), by C3's class
    note_decision(k_, Decision::kCaseBRows);
    if (v.half_index[ll] < 0 && ord.at_anchor(pt(ll))) p = ll;
    else if (!ray && v.half_index[lr] < 0 && ord.at_anchor(pt(lr))) p = lr;
    if (p != at) {  // the class against the split: proposed with every partner, tested
      mistrust(l, a1_mismatch);
      continue;
    }
    if (p == W) continue;
    const std::size_t pp = p ^ 1u;
    // X: the wrenches whose projections along a must positively span (those ∥ a project to 0).
    std::size_t X[4];
    unsigned nx = 0;
    if (!ray) X[nx++] = pp;
    X[nx++] = A.ir;
    const unsigned fixed = nx;
    const unsigned row_no = ray ? 3 : (v.raw_side[pp] == 0 ? 2 : 1);
    auto decide = [&](std::uint32_t m) {
      if (m == l || fc.is_pair(i, m) || fc.is_pair(l, m) || rows.has_b(Rows::kEdgeSlot, l, m) || rows.has_b(Rows::kB2iiSlot, l, m) ||
          rows.has_b(Rows::kB2iiiSlot, l, m))
        return;
      const int s0 = v.raw_side[2 * m], s1 = v.raw_side[2 * m + 1];
      const bool l_up = v.raw_side[ll] > 0 || v.raw_side[lr] > 0, l_down = v.raw_side[ll] < 0 || v.raw_side[lr] < 0;
      if (!((l_up || s0 > 0 || s1 > 0) && (l_down || s0 < 0 || s1 < 0))) return;  // Π_i
      nx = fixed;
      for (std::size_t w : {2 * std::size_t{m}, 2 * std::size_t{m} + 1})
        if (v.half_index[w] >= 0) X[nx++] = w;
      if (row(Condition::kEdge, row_no, l, m, m, [&] { return runs_.projections_span(A, X, nx); })) report(Rows::kEdgeSlot, l, m);
    };
    note_decision(k_, Decision::kCaseBArc);
    if (ray || k_.orient(ll, lr, A.ir) == 0) {  // both sides of Π_i
      sides();
      for (std::uint32_t m : both_) decide(m);
      continue;
    }
    // A.2's arc: beyond H = span(a, p′) from w_ir (pp lies in the angular order, on H's trace).
    const bool neg = v.turn(pp, A.ir, false) > 0;
    const int h = v.half_of(pp, neg);
    std::uint32_t last = n;
    const bool l_up = v.raw_side[ll] > 0 || v.raw_side[lr] > 0, l_down = v.raw_side[ll] < 0 || v.raw_side[lr] < 0;
    // The partners need a wrench strictly on the side of Π_i where F_l has none: when those
    // contacts are fewer than the arc's wrenches, they are visited instead, each with a wrench
    // in the arc (exact kernels: positions are trusted). The same partners, in another order.
    auto shorter = [&](auto&& in_arc, std::size_t len) {
      if constexpr (!kExactSigns) return false;
      if (l_up == l_down) return false;
      sides();
      const auto& need = l_up ? below_ : above_;
      if (need.size() >= len) return false;
      for (std::uint32_t m : need)
        for (std::size_t w : {2 * std::size_t{m}, 2 * std::size_t{m} + 1})
          if (v.pos_of[w] != ~std::uint32_t{0} && in_arc(v.pos_of[w])) {
            decide(m);
            break;
          }
      return true;
    };
    open_arc(v, pp, neg, h, pp, !neg, 1 - h,
        [&](std::size_t pos) {
          const std::uint32_t m = contact(v.ang_w[pos]);
          if (m != last) decide(m), last = m;
        },
        shorter);
  }
  edge_.clear();
  stats.b_row_evaluations += evals;
  for (unsigned c = 0; c < static_cast<unsigned>(Condition::kCount); ++c) stats.b_evaluations[c] += by_condition[c];
  stats.b_arc_row_mismatch += mismatch;
  stats.b_a1_row_mismatch += a1_mismatch;
  stats.proposed[EngineStats::kOnPlane] += proposed[Rows::kOnPlaneSlot];
  stats.proposed[EngineStats::kB1i] += proposed[Rows::kB1iSlot];
  stats.proposed[EngineStats::kB1ii] += proposed[Rows::kB1iiSlot];
  stats.proposed[EngineStats::kB2ii] += proposed[Rows::kB2iiSlot];
  stats.proposed[EngineStats::kB2iii] += proposed[Rows::kB2iiiSlot];
  stats.proposed[EngineStats::kEdge] += proposed[Rows::kEdgeSlot];
}

}  // namespace exactgrasp
