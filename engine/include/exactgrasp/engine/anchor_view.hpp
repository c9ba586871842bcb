// AnchorView<K>, the anchor's view: the incidences a ∈ span(F_l), the raw sides of Π_i, the
// wrenches on the line of a, the contacts inside the anchor's cone left out, and the angular
// order around a (projection along a) that (a), (b) and (c) read (docs/engine.md steps 2–3).
// Built once per anchor (build); the cases read it through `const AnchorView&`.
#pragma once
#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <utility>
#include <vector>

#include "exactgrasp/engine/candidates.hpp"
#include "exactgrasp/engine/decisions.hpp"
#include "exactgrasp/engine/engine_part.hpp"
#include "exactgrasp/engine/kernel_sort.hpp"
#include "exactgrasp/engine/pairs.hpp"
#include "exactgrasp/engine/sign_kernel.hpp"
#include "exactgrasp/engine/stats.hpp"

namespace exactgrasp {

// How the engine handles Case (b): `rows` evaluates the seed's A.1–A.4 (docs/engine.md step 4);
// `wholesale` is the former source (every partner of a degenerate incidence, settled by the exact
// test), kept as a differential check (`enumerate --case-b wholesale`).
enum class CaseBMode : std::uint8_t { rows, wholesale };

// The kernel's precomputation for a pair of wrenches (orient's first argument).
template <class K>
using KernelPair = decltype(std::declval<const K&>().pair(0, 0));

template <EngineKernel K>
class AnchorView : EnginePart {
 public:
  using Pair = KernelPair<K>;
  struct Ang {
    std::size_t w;   // wrench index
    int x;           // side: sign det[n1, w, a]
    int half;        // 0: angles [0, π) from P(n1), 1: [π, 2π)
    Pair pa;         // the kernel's precomputation for (w_il, w): det[il, w, ·] in one step
  };

  explicit AnchorView(const K& k) : k_(k), n_(static_cast<std::uint32_t>(k.contacts())) {}

  // The view of anchor A (docs/engine.md steps 2–3): (b)'s incidences (wholesale, or an anchor
  // without a frame: their rows marked in `rows`), the sides of Π_i, the wrenches on Π_i inside
  // −F_i (wholesale: marked), and the angular order.
  void build(const Anchor& anchor, CaseBMode mode, const FcPairs<K>& fc, CandidateRows<K>& rows, EngineStats& stats);

  // sign det[x, y, a] for wrench x and (possibly negated) wrench y: the turn from P(x) to P(y).
  int turn(std::size_t x, std::size_t y, bool y_negated) const {
    const int s = -k_.orient(x, y, A.il);
    return y_negated ? -s : s;
  }
  // The half of ±P(w) for a wrench w in the angular order, or the anchor's w_ir (angle 0).
  int half_of(std::size_t w, bool negated) const {
    const int h = w == A.ir ? 0 : half_index[w];
    return negated ? 1 - h : h;
  }
  // Position of the first angular entry not before direction ±w (lower) or after it (upper).
  std::size_t bound(std::size_t w, bool negated, int half, bool upper) const {
    const Pair wp = k_.pair(w, A.il);  // det[e, w, il] = det[w, il, e]
    std::size_t lo = 0, hi = ang.size();
    while (lo < hi) {
      const std::size_t mid = (lo + hi) / 2;
      const Ang& e = ang[mid];
      bool go_right;
      if (e.half != half) {
        go_right = e.half < half;
      } else {
        const int d = -k_.orient(wp, w, A.il, e.w);  // turn(e, w) = det[e, w, a] = −det[e, w, il]
        const int t = negated ? -d : d;              // > 0: e before the key direction
        go_right = upper ? t >= 0 : t > 0;
      }
      if (go_right) lo = mid + 1; else hi = mid;
    }
    return lo;
  }

  // The view, written by build only.
  Anchor A{};
  std::vector<char> a_span;                      // a ∈ span(F_l)
  std::vector<std::int8_t> raw_side;             // sign det[w_ir, w_il, w] per wrench (0: on Π_i)
  std::vector<std::uint32_t> on_a, on_plane_w;   // wrenches ∥ a; wrenches on Π_i inside −F_i
  std::vector<std::uint32_t> pos_of;  // per wrench: its position in the angular order (~0: none)
  std::vector<Ang> ang;               // the angular order
  std::vector<std::uint32_t> ang_w;   // ang[p].w, compact for the (c) sweeps
  std::vector<int> half_index;        // per wrench: its half (−1: not in the order)

 private:
  // A later contact m with F_m ⊆ F_i (both wrenches in the closed cone of the anchor's: a copy
  // of the anchor, say) adds nothing to F_i, so {i, l, m} is FC iff {i, l} is an FC pair, and
  // the FC pairs emit those triples. Its wrenches leave the anchor's angular order (and the line
  // of a), so that no source looks at them: a contact with t copies of it and t contacts whose
  // cones have an edge along −w_ir would otherwise put t² wrenches per anchor on the boundary of
  // (c)'s cones, each tested (docs/engine.md "Cost"). Exact kernels only (the test is two
  // coefficient signs, or a dot sign, per wrench on Π_i).
  void drop_inside_anchor(EngineStats& stats) {
    inside_.assign(n_, 0);
    bool any = false;
    auto in_fi = [&](std::size_t w) {
      if (k_.parallel(w, A.il)) return k_.dot_sign(w, A.il) > 0;
      return raw_side[w] == 0 && k_.coef_sign(w, A.il, A.ir) >= 0 && k_.coef_sign(w, A.ir, A.il) >= 0;
    };
    for (std::uint32_t m = A.i + 1; m < n_; ++m)
      if (raw_side[2 * m] == 0 && raw_side[2 * m + 1] == 0 && in_fi(2 * std::size_t{m}) && in_fi(2 * std::size_t{m} + 1))
        inside_[m] = 1, any = true;
    if (!any) return;
    std::erase_if(ang, [&](const Ang& e) { return inside_[contact(e.w)] != 0; });
    std::erase_if(on_a, [&](std::uint32_t w) { return inside_[contact(w)] != 0; });
    stats.inside_anchor += static_cast<std::uint64_t>(std::count(inside_.begin(), inside_.end(), 1));
  }

  const K& k_;
  std::uint32_t n_;
  std::vector<std::int8_t> inside_;  // per contact: F_m ⊆ F_i (drop_inside_anchor)
};

template <EngineKernel K>
void AnchorView<K>::build(const Anchor& anchor, CaseBMode mode, const FcPairs<K>& fc, CandidateRows<K>& rows, EngineStats& stats) {
  A = anchor;
  const std::uint32_t i = A.i;
  note_decision(k_, Decision::kSpan);
  a_span.assign(n_, 0);
  rows.begin_anchor();
  // Wholesale, or an anchor without a frame (no rows): every contact in span is a (b) row.
  const bool wholesale = mode == CaseBMode::wholesale || !A.frame;
  const auto tw = Clock::now();
  for (std::uint32_t l = i + 1; l < n_; ++l)
    if (fc.a_in_span(i, l)) {
      a_span[l] = 1;
      if (wholesale) rows.mark_span(i, l, fc, stats);
    }
  stats.seconds_case_b += seconds_since(tw);  // both modes: the incidences a ∈ span(F_l)
  // The wrenches of the later contacts, off the line of a, in angular order around a.
  ang.clear();
  note_decision(k_, Decision::kSide);
  std::size_t n1 = A.ir;
  bool have_n1 = A.frame;
  raw_side.assign(2 * std::size_t{n_}, 0);
  on_a.clear();
  for (std::size_t w = 2 * std::size_t{i} + 2; w < 2 * std::size_t{n_}; ++w) {
    if (k_.parallel(w, A.il)) {  // on the line of a: its contact is in span
      on_a.push_back(static_cast<std::uint32_t>(w));
      continue;
    }
    if (!have_n1) n1 = w, have_n1 = true;
    const int x = -k_.orient(n1, w, A.il);
    raw_side[w] = static_cast<std::int8_t>(x);
    int half = x > 0 ? 0 : 1;
    if (x == 0) half = k_.coef_sign(w, A.il, n1) > 0 ? 0 : 1;
    ang.push_back({w, x, half, k_.pair(A.il, w)});
  }
  if constexpr (has_exact_signs<K>()) {
    if (A.frame) drop_inside_anchor(stats);
  }
  on_plane_w.clear();
  if (A.frame) {
    // (b): a wrench on Π_i inside the open sector S.
    note_decision(k_, Decision::kOnPlane);
    for (const auto& e : ang) {
      const std::uint32_t c = contact(e.w);
      if (e.x == 0 && fc.in_open_sector(A, e.w)) {
        if (mode == CaseBMode::rows) {
          on_plane_w.push_back(static_cast<std::uint32_t>(e.w));
        } else if (!rows.on_plane(c)) {
          const auto tp = Clock::now();
          rows.mark_plane(i, c, fc, stats);
          stats.seconds_case_b += seconds_since(tp);
        }
      }
    }
  }
  // turn(p, q) = det[p, q, a] = −det[il, p, q]: q counter-clockwise from p.
  note_decision(k_, Decision::kAlphaOrder);
  kernel_sort<K>(ang.begin(), ang.end(), [&](const Ang& p, const Ang& q) {
    if (p.half != q.half) return p.half < q.half;
    return k_.orient(p.pa, A.il, p.w, q.w) < 0;
  });
  half_index.assign(2 * std::size_t{n_}, -1);
  ang_w.clear();
  pos_of.assign(2 * std::size_t{n_}, ~std::uint32_t{0});
  for (const auto& e : ang) {
    half_index[e.w] = e.half;
    pos_of[e.w] = static_cast<std::uint32_t>(ang_w.size());
    ang_w.push_back(static_cast<std::uint32_t>(e.w));
  }
}

}  // namespace exactgrasp
