// CaseBRuns<K>, Case (b) on runs of the angular order: b2-iii's antipodal order, the projections
// test of the rule "a on F_l's boundary", and b1-ii on pairs of opposite runs (A.1 and A.2 on
// mixed fans, docs/engine.md step 4), with b1-ii's scratch; CaseBRows (case_b_rows.hpp) calls
// them.
#pragma once
#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <utility>
#include <vector>

#include "exactgrasp/engine/anchor_view.hpp"
#include "exactgrasp/engine/candidates.hpp"
#include "exactgrasp/engine/decisions.hpp"
#include "exactgrasp/engine/engine_frame.hpp"
#include "exactgrasp/engine/engine_part.hpp"
#include "exactgrasp/engine/kernel_sort.hpp"
#include "exactgrasp/engine/pairs.hpp"
#include "exactgrasp/engine/seed_rows.hpp"
#include "exactgrasp/engine/sign_kernel.hpp"

namespace exactgrasp {

template <EngineKernel K>
class CaseBRuns : EnginePart {
  static constexpr bool kExactSigns = has_exact_signs<K>();
  using Rows = CandidateRows<K>;
  using Frame = EngineFrame<K>;
  using FPoint = typename Frame::Point;
  using Ang = typename AnchorView<K>::Ang;

 public:
  explicit CaseBRuns(const K& k) : k_(k) {}
  // A new anchor over W wrenches: no A.2 row of b1-ii's S evaluated.
  void begin(std::size_t W) { s_row_.assign(W, -1); }

  // b2-iii's order of the vectors ±w off Π_i (negated: the flag): by side of Π_i, then by the
  // chart point w / (c·w) of docs/engine.md "(c) by halfplane range reporting" (c = b × a),
  // compared along b (sign det[u, v, a]) and then along a (sign det[u, v, b]). For two vectors on
  // one side both signs 0 iff they are positive multiples of each other, so the order is total on
  // directions and q′ = −κ p′ iff −q′ and p′ compare equal. < 0: (u, nu) first.
  int antipodal_order(const AnchorView<K>& view, std::size_t u, bool nu, std::size_t v, bool nv) const {
    const Anchor& A = view.A;
    const int su = nu ? -view.raw_side[u] : view.raw_side[u], sv = nv ? -view.raw_side[v] : view.raw_side[v];
    if (su != sv) return su < sv ? -1 : 1;
    const int flip = nu != nv ? -1 : 1;
    if (const int s = -flip * k_.orient(u, v, A.il)) return -s;  // det[u, v, a] > 0: u first
    return flip * k_.orient(u, v, A.ir);                         // det[u, v, b] = −orient(u, v, ir) < 0: u first
  }

  // Whether the projections along a of the wrenches x[0 … n) (none of them ∥ a) positively span
  // the plane: no closed half-plane holds them all, i.e. every one has another strictly on
  // either side of its line (a half-plane holding them can be turned until its boundary passes
  // through one of them). det₂(P x, P y) has the sign of det[x, y, a] = −orient(x, y, il).
  bool projections_span(const Anchor& A, const std::size_t* x, unsigned n) const {
    unsigned pos[4] = {}, neg[4] = {};
    for (unsigned u = 0; u < n; ++u)
      for (unsigned v = u + 1; v < n; ++v) {
        const int t = -k_.orient(x[u], x[v], A.il);
        if (t > 0) pos[u] |= 1, neg[v] |= 1;
        if (t < 0) neg[u] |= 1, pos[v] |= 1;
      }
    for (unsigned u = 0; u < n; ++u)
      if (!pos[u] || !neg[u]) return false;
    return n >= 3;
  }

  // b1-ii on one pair of opposite runs of the angular order: p ∈ run0 with P(p) = d, q ∈ run1
  // with P(q) = −d, so every fan SPAN+{p, q} lies in the one plane H_d = span(a, d). Writing
  // p = s_p (x_p a + d), q = t_q (y_q a − d) (s_p, t_q > 0), a ∈ RI(SPAN+{p, q}) (A.1) iff
  // x_p + y_q > 0, and with σ = sign det[a, d, b] (≠ 0: the runs are off Π_i)
  //   sign(x_p − x_p′) = −σ·orient(p, p′, ir),   sign(x_p + y_q) = σ·orient(p, q, ir)
  // (det[p̂, q̂, b] = −(x_p + y_q) det[a, d, b]). A.2 for both pairing wrenches is "beyond H_d
  // from w_ir", the same plane for every pair: orient(il, p0, r) = −σ. So S (the wrenches whose
  // pairing wrench is beyond H_d) is found in one pass, S of run0 sorted by x_p is the seed's
  // ordered list ˢ𝒰, and for each q of S in run1 the p that satisfy A.1 with it are a prefix of
  // it (one binary search): O(|runs| + |S| lg |S| + K). A.2's row is evaluated once on each
  // member of S in a reported pair (the line through A and the member itself, as the seed builds
  // S); A.1's row at each cut (exact signs: the cut is its verdict on every pair) or, for a
  // kernel with a tolerance, on every reported pair. A row refusing what the lists report is
  // counted (b_arc_row_mismatch; exact kernels: never).
  template <class Pt, class Ord, class Row, class Report>
  void mixed_fans(const AnchorView<K>& v, const FcPairs<K>& fc, const CandidateRows<K>& rows, std::pair<std::uint32_t, std::uint32_t> run0,
                  std::pair<std::uint32_t, std::uint32_t> run1, Pt& pt, const Ord& ord, Row& row, Report& report,
                  std::uint64_t& mismatch) {
    const Anchor& A = v.A;
    const std::uint32_t i = A.i;
    if (v.ang[run0.first].x == 0) return;  // runs on Π_i: A.1's rows need both points off the axis
    const std::size_t p0 = v.ang[run0.first].w;
    note_decision(k_, Decision::kCaseBArc);
    const int sigma = k_.orient(A.il, p0, A.ir);  // det[a, p0, b] = det[w_il, p0, w_ir]
    if (sigma == 0) return;
    auto in_s = [&](std::uint32_t from, std::uint32_t to, std::vector<std::uint32_t>& out) {
      out.clear();
      for (std::uint32_t pos = from; pos < to; ++pos) {
        const std::size_t p = v.ang[pos].w;
        if (fc.is_pair(i, contact(p))) continue;
        // p′ strictly beyond H_d from w_ir: sign det[a, p0, p′] = sign det[a, p0, b].
        if (k_.orient(A.il, p0, p ^ 1u) == -sigma) out.push_back(static_cast<std::uint32_t>(p));
      }
    };
    in_s(run0.first, run0.second, s0_);
    if (s0_.empty()) return;
    in_s(run1.first, run1.second, s1_);
    if (s1_.empty()) return;
    // ˢ𝒰 of run0: decreasing x_p.
    kernel_sort<K>(s0_.begin(), s0_.end(),
                   [&](std::uint32_t p, std::uint32_t q) { return sigma * k_.orient(p, q, A.ir) < 0; });
    for (std::uint32_t q : s1_) {
      const std::uint32_t m = contact(q);
      std::size_t lo = 0, hi = s0_.size();  // the prefix with x_p + y_q > 0
      while (lo < hi) {
        const std::size_t mid = (lo + hi) / 2;
        if (sigma * k_.orient(s0_[mid], q, A.ir) > 0) lo = mid + 1; else hi = mid;
      }
      auto a1 = [&](std::uint32_t p) {
        note_decision(k_, Decision::kCaseBRows);
        const FPoint &P = pt(p), &Qp = pt(q);
        return row(Condition::kA1, seed::a1_row(P.cls, Qp.cls), contact(p), m, m,
                   [&] { return seed::a1(ord, P, Qp).has_value(); });
      };
      if constexpr (kExactSigns) {
        // Exact signs: the list's cut is A.1's verdict on every pair (monotone), so the row is
        // evaluated at the cut only, on the last pair in and the first pair out of the prefix.
        if (lo > 0 && !a1(s0_[lo - 1])) ++mismatch;
        if (lo < s0_.size() && a1(s0_[lo])) ++mismatch;
        if (lo > 0 && !member(q, pt, ord, row)) ++mismatch;
      }
      for (std::size_t t = 0; t < lo; ++t) {
        const std::uint32_t p = s0_[t], l = contact(p);
        if (l == m || fc.is_pair(l, m) || rows.has_b(Rows::kB1iiSlot, l, m)) continue;
        if constexpr (kExactSigns) {
          if (member(p, pt, ord, row)) report(Rows::kB1iiSlot, l, m);
          else ++mismatch;
        } else {
          // A kernel with a tolerance asks every reported pair's rows.
          if (a1(p) && member(p, pt, ord, row) && member(q, pt, ord, row)) report(Rows::kB1iiSlot, l, m);
          else ++mismatch;
        }
      }
    }
    for (std::uint32_t p : s0_) s_row_[p] = -1;
    for (std::uint32_t q : s1_) s_row_[q] = -1;
  }
  // A.2's row for the pairing wrench of p with the line through A and p (b1-ii's S), cached.
  template <class Pt, class Ord, class Row>
  bool member(std::size_t p, Pt& pt, const Ord& ord, Row& row) {
    if (s_row_[p] < 0) {
      const FPoint& P = pt(p);
      const seed::LineRef<Frame> line{&P, P.cls.side == Side::L, &P};
      const FPoint& PP = pt(p ^ 1u);
      const std::uint32_t l = contact(p);
      s_row_[p] = row(Condition::kA2, seed::a2_row(PP.cls), l, l, l, [&] { return seed::a2(ord, line, PP, nullptr, "p'"); });
    }
    return s_row_[p] > 0;
  }

 private:
  const K& k_;
  std::vector<std::uint32_t> s0_, s1_;  // b1-ii: the members of S on the two runs
  std::vector<std::int8_t> s_row_;  // b1-ii: A.2's row of a member of S (−1: not evaluated)
};

}  // namespace exactgrasp
