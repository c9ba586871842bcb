// The seed's case conditions in its own terms (Appendix A, corrected where it is wrong:
// docs/seed-errata.md): the rows of A.1–A.4, (a) and (c) on the classes V_L^+ … V_M^− and the
// α / β orders of an anchor frame, written once over a FrameKernel (sign_kernel.hpp). The engine
// evaluates them on EngineFrame<K> (engine_frame.hpp), the exact conditions of
// exact/conditions.hpp on ExactFrameKernel; the seed's literal (uncorrected) readings are kept
// as seed::literal_… for the errata tests.
#pragma once
#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <utility>
#include <vector>

#include "exactgrasp/engine/point_class.hpp"
#include "exactgrasp/engine/sign_kernel.hpp"

namespace exactgrasp {

// The seed's two versions: alpha (a = −w_il, b = −w_ir) and beta (w_il and w_ir swapped).
enum class Version : std::uint8_t { alpha, beta };

// ---------------------------------------------------------------------------------------------
// Seed forms (classes and α/β orders), templates over a frame kernel K.
// ---------------------------------------------------------------------------------------------
namespace seed {

// What a seed-form evaluation looked at: the rows whose class pattern matched and the sign of the
// order comparison there. tight = the comparison was exactly 0 where a strict inequality was
// needed ("π − α_p = α_r exactly").
struct Note {
  std::string text;
  bool tight = false;
};
using Notes = std::vector<Note>;

inline const char* side_name(Side s) { return s == Side::L ? "L" : (s == Side::R ? "R" : "M"); }
inline std::string cls_name(const PointClass& c) { return to_text(c); }
inline const char* rel(int s) { return s < 0 ? "<" : (s > 0 ? ">" : "="); }

// The α (version alpha) or β (version beta) order, and the other one.
template <FrameKernel K>
struct Ord {
  using P = typename K::Point;
  Version v;
  bool def(const P& p) const { return v == Version::alpha ? !K::cls(p).on_A : !K::cls(p).on_B; }
  bool def_other(const P& p) const {
    return v == Version::alpha ? !K::cls(p).on_B : !K::cls(p).on_A;
  }
  int cmp(const P& p, const P& q) const {
    return v == Version::alpha ? K::compare_alpha(p, q) : K::compare_beta(p, q);
  }
  int sum(const P& p, const P& q) const {
    return v == Version::alpha ? K::compare_alpha_sum_pi(p, q) : K::compare_beta_sum_pi(p, q);
  }
  int cmp_other(const P& p, const P& q) const {
    return v == Version::alpha ? K::compare_beta(p, q) : K::compare_alpha(p, q);
  }
  int sum_other(const P& p, const P& q) const {
    return v == Version::alpha ? K::compare_beta_sum_pi(p, q) : K::compare_alpha_sum_pi(p, q);
  }
  bool is_zero(const P& r) const {
    return v == Version::alpha ? K::alpha_is_zero(r) : K::beta_is_zero(r);
  }
  bool is_pi(const P& r) const { return v == Version::alpha ? K::alpha_is_pi(r) : K::beta_is_pi(r); }
  // p coincides with the version's anchor point (A: positive multiple of −w_il; B: of −w_ir).
  bool at_anchor(const P& p) const {
    return v == Version::alpha ? K::cls(p).at_A() : K::cls(p).at_B();
  }
  bool at_other(const P& p) const {
    return v == Version::alpha ? K::cls(p).at_B() : K::cls(p).at_A();
  }
  int orient_anchor(const P& p, const P& q) const {
    return v == Version::alpha ? K::orient_A(p, q) : K::orient_B(p, q);
  }
  const char* n() const { return v == Version::alpha ? "α" : "β"; }
  const char* n_other() const { return v == Version::alpha ? "β" : "α"; }
};

inline void note(Notes* ns, std::string text, bool tight = false) {
  if (ns) ns->push_back({std::move(text), tight});
}

// The line of A.1 (through p, q and the anchor point) and its angle on the left of the axis:
// λ = α_ref if the reference point is on the left, π − α_ref if it is on the right.
template <FrameKernel K>
struct LineRef {
  const typename K::Point* ref = nullptr;  // the point whose angle gives λ
  bool left = true;                        // ref is on the left (λ = α_ref) or right (π − α_ref)
  const typename K::Point* row_p = nullptr;  // the seed row's "p" (the positive point; rows 1–2:
                                             // the left one) — what a literal reading uses
};

// A.1 (rows as in the seed; p, q unordered):
//   (α_p + α_q = π ∧ p ∈ V_R^+ ∧ q ∈ V_L^+) ∨ (… p ∈ V_L^+ ∧ q ∈ V_R^+) ∨
//   (α_p + α_q = π ∧ p ∈ V_L^+ ∧ q ∈ V_R^0) ∨ (… p ∈ V_R^+ ∧ q ∈ V_L^0) ∨
//   (α_p = α_q ∧ β_p < β_q ∧ p ∈ V_R^+ ∧ q ∈ V_R^−) ∨ (… p ∈ V_L^+ ∧ q ∈ V_L^−).
// Geometric meaning: the anchor point lies in the relative interior of the dual of SPAN+{p, q}
// (not on the axis). Returns the line for A.2 when it holds.
template <FrameKernel K>
std::optional<LineRef<K>> a1(const Ord<K>& o, const typename K::Point& p,
                             const typename K::Point& q, Notes* ns = nullptr) {
  for (int flip = 0; flip < 2; ++flip) {
    const auto& x = flip ? q : p;
    const auto& y = flip ? p : q;
    const char* xn = flip ? "q" : "p";
    const char* yn = flip ? "p" : "q";
    if (!o.def(x) || !o.def(y)) continue;
    const PointClass& cx = K::cls(x);
    const PointClass& cy = K::cls(y);
    const bool opp = (cx.is(Side::R, 1) && (cy.is(Side::L, 1) || cy.is(Side::L, 0))) ||
                     (cx.is(Side::L, 1) && cy.is(Side::R, 0));
    if (opp) {
      const int s = o.sum(x, y);
      if (ns) note(ns, std::string("A.1: ") + o.n() + "_" + xn + " + " + o.n() + "_" + yn + " " + rel(s) +
                   " π (" + xn + " ∈ " + cls_name(cx) + ", " + yn + " ∈ " + cls_name(cy) + ")");
      if (s == 0) {
        const auto* left_pt = cy.side == Side::L ? &y : &x;
        const auto* row_p = cy.sign > 0 && cy.side == Side::L ? &y : &x;
        return LineRef<K>{left_pt, true, row_p};
      }
    }
    const bool same = (cx.is(Side::R, 1) && cy.is(Side::R, -1)) ||
                      (cx.is(Side::L, 1) && cy.is(Side::L, -1));
    if (same && o.def_other(x) && o.def_other(y)) {
      const int e = o.cmp(x, y);
      const int f = e == 0 ? o.cmp_other(x, y) : 1;
      if (ns) note(ns,
           std::string("A.1: ") + o.n() + "_" + xn + " " + rel(e) + " " + o.n() + "_" + yn +
               (e == 0 ? std::string(", ") + o.n_other() + "_" + xn + " " + rel(f) + " " +
                             o.n_other() + "_" + yn
                       : std::string()) +
               " (" + xn + " ∈ " + cls_name(cx) + ", " + yn + " ∈ " + cls_name(cy) + ")",
           e == 0 && f == 0);
      if (e == 0 && f < 0) return LineRef<K>{&x, cx.side == Side::L, &x};
    }
  }
  return std::nullopt;
}

// A.2 with λ the left angle of the A.1 line (the corrected reading of the seed's α_p):
//   (λ > α_r ∧ r ∈ V_L^+ ∪ V_L^0) ∨ (π − λ > α_r ∧ r ∈ V_R^+ ∪ V_R^0) ∨ (λ < α_r ∧ r ∈ V_L^−) ∨
//   (π − λ < α_r ∧ r ∈ V_R^−) ∨ (α_r = 0 ∧ r ∈ V_M^+ ∪ V_M^0) ∨ (α_r = π ∧ r ∈ V_M^−).
// Geometric meaning: r strictly on the anchor's b side of the plane of the A.1 fan.
template <FrameKernel K>
bool a2(const Ord<K>& o, const LineRef<K>& line, const typename K::Point& r, Notes* ns = nullptr,
        const char* rn = "r") {
  const PointClass& c = K::cls(r);
  if (!o.def(r)) {
    if (ns) note(ns, std::string("A.2: ") + rn + " at the anchor point (on the plane)", true);
    return false;
  }
  const auto& L = *line.ref;
  // sign(λ − α_r) and sign((π − λ) − α_r).
  auto lam = [&] { return line.left ? o.cmp(L, r) : -o.sum(L, r); };
  auto comp = [&] { return line.left ? -o.sum(L, r) : o.cmp(L, r); };
  const std::string a_r = ns ? std::string(o.n()) + "_" + rn : std::string();
  auto report = [&](const char* lhs, int s, int need) {
    if (ns) note(ns, std::string("A.2: ") + lhs + " " + rel(s) + " " + a_r + " (" + rn + " ∈ " +
                 cls_name(c) + ", needs " + rel(need) + ")",
         s == 0);
    return s == need;
  };
  if (c.pos_or_inf(Side::L)) return report("λ", lam(), 1);
  if (c.pos_or_inf(Side::R)) return report("π − λ", comp(), 1);
  if (c.is(Side::L, -1)) return report("λ", lam(), -1);
  if (c.is(Side::R, -1)) return report("π − λ", comp(), -1);
  if (c.sign >= 0) {
    const bool z = o.is_zero(r);
    if (ns) note(ns, std::string("A.2: ") + a_r + (z ? " = 0" : " = π") + " (" + rn + " ∈ " + cls_name(c) + ")");
    return z;
  }
  const bool pi = o.is_pi(r);
  if (ns) note(ns, std::string("A.2: ") + a_r + (pi ? " = π" : " = 0") + " (" + rn + " ∈ " + cls_name(c) + ")");
  return pi;
}

// A.2 read literally: λ := α_p for the p of the matching A.1 row, whatever side p is on.
// (Wrong when p ∈ V_R — docs/seed-errata.md E1.)
template <FrameKernel K>
bool literal_a2(const Ord<K>& o, const LineRef<K>& line, const typename K::Point& r) {
  return a2(o, LineRef<K>{line.row_p, true, line.row_p}, r);
}

// A.3 (corrected; the seed puts r on the same side of the axis as p′ — errata E2):
//   (π − α_p′ > α_r ∧ p′ ∈ V_L^{+,0} ∧ r ∈ V_R^{+,0}) ∨ (π − α_p′ > α_r ∧ p′ ∈ V_R^{+,0} ∧ r ∈ V_L^{+,0}) ∨
//   (α_p′ < α_r ∧ p′ ∈ V_L^{+,0} ∧ r ∈ V_L^−)       ∨ (α_p′ < α_r ∧ p′ ∈ V_R^{+,0} ∧ r ∈ V_R^−) ∨
//   (α_p′ > α_r ∧ p′ ∈ V_L^− ∧ r ∈ V_L^{+,0})       ∨ (α_p′ > α_r ∧ p′ ∈ V_R^− ∧ r ∈ V_R^{+,0}) ∨
//   (π − α_p′ < α_r ∧ p′ ∈ V_L^− ∧ r ∈ V_R^−)       ∨ (π − α_p′ < α_r ∧ p′ ∈ V_R^− ∧ r ∈ V_L^−).
// Geometric meaning: r strictly on the other side of the plane of F_i from p′ and strictly on the
// anchor's b side of the line through A and p′ (−r in the open wedge of F_i ∪ F_k).
template <FrameKernel K>
bool a3(const Ord<K>& o, const typename K::Point& pp, const typename K::Point& r,
        Notes* ns = nullptr) {
  if (!o.def(pp) || !o.def(r)) return false;
  const PointClass& cp = K::cls(pp);
  const PointClass& cr = K::cls(r);
  if (cp.side == Side::M || cr.side == Side::M) return false;
  const bool p_pos = cp.sign >= 0, r_pos = cr.sign >= 0;
  const bool same_side = cp.side == cr.side;
  int s = 0, need = 0;
  const char* lhs = "";
  if (p_pos && r_pos && !same_side) { s = -o.sum(pp, r); need = 1; lhs = "π − α_p'"; }
  else if (p_pos && !r_pos && same_side) { s = o.cmp(pp, r); need = -1; lhs = "α_p'"; }
  else if (!p_pos && r_pos && same_side) { s = o.cmp(pp, r); need = 1; lhs = "α_p'"; }
  else if (!p_pos && !r_pos && !same_side) { s = -o.sum(pp, r); need = -1; lhs = "π − α_p'"; }
  else return false;  // r on the same side of the plane of F_i as p′
  if (ns) note(ns, std::string("A.3: ") + lhs + " " + rel(s) + " α_r (p' ∈ " + cls_name(cp) + ", r ∈ " +
               cls_name(cr) + ", needs " + rel(need) + ")" + (o.v == Version::beta ? " [β]" : ""),
       s == 0);
  return s == need;
}

// A.3 as the seed writes it (eight rows, r on the same side as p′ for p′ ∈ V^{+,0}).
template <FrameKernel K>
bool literal_a3(const Ord<K>& o, const typename K::Point& pp, const typename K::Point& r) {
  if (!o.def(pp) || !o.def(r)) return false;
  const PointClass& cp = K::cls(pp);
  const PointClass& cr = K::cls(r);
  if (cp.side == Side::M || cr.side == Side::M) return false;
  const bool p_pos = cp.sign >= 0, r_pos = cr.sign >= 0;
  const bool same_side = cp.side == cr.side;
  if (p_pos && r_pos && same_side) return o.cmp(pp, r) > 0;        // rows 1, 2
  if (p_pos && !r_pos && !same_side) return -o.sum(pp, r) < 0;     // rows 3, 4
  if (!p_pos && r_pos && same_side) return o.cmp(pp, r) < 0;       // rows 5, 6
  if (!p_pos && !r_pos && !same_side) return -o.sum(pp, r) > 0;    // rows 7, 8
  return false;
}

// A.4 (corrected; the seed lists only p′ positive, q′ negative — errata E3):
//   (α_p′ = α_q′ ∧ β_p′ = β_q′ ∧ {p′, q′} = {V_S^+, V_S^−} for S ∈ {L, R}) ∨
//   (α_p′ + α_q′ = π ∧ β_p′ + β_q′ = π ∧ {p′, q′} = {V_L^0, V_R^0}).
// Geometric meaning: p′ and q′ antipodal and off the plane of F_i.
template <FrameKernel K>
bool a4(const Ord<K>& o, const typename K::Point& pp, const typename K::Point& qq,
        Notes* ns = nullptr, bool literal = false) {
  const PointClass& cp = K::cls(pp);
  const PointClass& cq = K::cls(qq);
  if (cp.side == Side::M || cq.side == Side::M) return false;  // α, β defined off the axis
  if (cp.sign != 0 && cq.sign != 0) {
    if (cp.side != cq.side || cp.sign == cq.sign) return false;
    if (literal && cp.sign < 0) return false;
    const int e = o.cmp(pp, qq);
    const int f = e == 0 ? o.cmp_other(pp, qq) : 1;
    if (ns) note(ns, std::string("A.4: ") + o.n() + "_p' " + rel(e) + " " + o.n() + "_q'" +
                 (e == 0 ? std::string(", ") + o.n_other() + "_p' " + rel(f) + " " + o.n_other() + "_q'"
                         : std::string()) +
                 " (p' ∈ " + cls_name(cp) + ", q' ∈ " + cls_name(cq) + ")");
    return e == 0 && f == 0;
  }
  if (cp.sign == 0 && cq.sign == 0 && cp.side != cq.side) {
    const int e = o.sum(pp, qq);
    const int f = e == 0 ? o.sum_other(pp, qq) : 1;
    if (ns) note(ns, std::string("A.4: ") + o.n() + "_p' + " + o.n() + "_q' " + rel(e) + " π" +
                 (e == 0 ? std::string(", ") + o.n_other() + "_p' + " + o.n_other() + "_q' " + rel(f) + " π"
                         : std::string()) +
                 " (p' ∈ " + cls_name(cp) + ", q' ∈ " + cls_name(cq) + ")");
    return e == 0 && f == 0;
  }
  return false;
}

// The row of each condition that a class pattern selects, numbered as in the formulas above
// (1-based; 0: no row of the condition matches the classes, so it compares nothing and is false).
// A.1 is unordered (C1): rows 1, 2 are (p, q) ∈ (V_R^+, V_L^+) and (V_L^+, V_R^+) in the given
// order, rows 3–6 either order. A.2 by the class of r; A.3 the corrected table of
// docs/seed-errata.md E2 (row k = k-th line, left column first); A.4 rows 1–4 the seed's, 5–6
// the two rows E3 adds. The engine and the shadow count evaluations per row with these.
inline unsigned a1_row(const PointClass& p, const PointClass& q) {
  auto unordered = [&](Side s1, int g1, Side s2, int g2) {
    return (p.is(s1, g1) && q.is(s2, g2)) || (p.is(s2, g2) && q.is(s1, g1));
  };
  if (p.is(Side::R, 1) && q.is(Side::L, 1)) return 1;
  if (p.is(Side::L, 1) && q.is(Side::R, 1)) return 2;
  if (unordered(Side::L, 1, Side::R, 0)) return 3;
  if (unordered(Side::R, 1, Side::L, 0)) return 4;
  if (unordered(Side::R, 1, Side::R, -1)) return 5;
  if (unordered(Side::L, 1, Side::L, -1)) return 6;
  return 0;
}
inline unsigned a2_row(const PointClass& r) {
  if (r.side == Side::M) return r.sign >= 0 ? 5 : 6;
  const bool left = r.side == Side::L;
  if (r.sign >= 0) return left ? 1 : 2;
  return left ? 3 : 4;
}
inline unsigned a3_row(const PointClass& pp, const PointClass& r) {
  if (pp.side == Side::M || r.side == Side::M) return 0;
  const bool pl = pp.side == Side::L, rl = r.side == Side::L;
  const bool p_pos = pp.sign >= 0, r_pos = r.sign >= 0;
  if (p_pos && r_pos && pl != rl) return pl ? 1 : 2;
  if (p_pos && !r_pos && pl == rl) return pl ? 3 : 4;
  if (!p_pos && r_pos && pl == rl) return pl ? 5 : 6;
  if (!p_pos && !r_pos && pl != rl) return pl ? 7 : 8;
  return 0;
}
inline unsigned a4_row(const PointClass& pp, const PointClass& qq) {
  if (pp.is(Side::L, 1) && qq.is(Side::L, -1)) return 1;
  if (pp.is(Side::R, 1) && qq.is(Side::R, -1)) return 2;
  if (pp.is(Side::L, 0) && qq.is(Side::R, 0)) return 3;
  if (pp.is(Side::R, 0) && qq.is(Side::L, 0)) return 4;
  if (pp.is(Side::L, -1) && qq.is(Side::L, 1)) return 5;
  if (pp.is(Side::R, -1) && qq.is(Side::R, 1)) return 6;
  return 0;
}

// (a), reconstructed in the frame (the seed describes it only through FINDINTS): with p, q
// unordered,
//   (p ∈ V_R^+, q ∈ V_L^+ ∪ V_L^0 or p ∈ V_L^+, q ∈ V_R^+ ∪ V_R^0): α_p + α_q < π ∧ β_p + β_q < π;
//   (p ∈ V_R^+, q ∈ V_R^− or p ∈ V_L^+, q ∈ V_L^−):                 α_p < α_q ∧ β_p < β_q.
// Geometric meaning: the dual of SPAN+{p, q} crosses the open segment AB (−F_i) transversally.
template <FrameKernel K>
bool crossing(const typename K::Point& p, const typename K::Point& q, Notes* ns = nullptr) {
  for (int flip = 0; flip < 2; ++flip) {
    const auto& x = flip ? q : p;
    const auto& y = flip ? p : q;
    const PointClass& cx = K::cls(x);
    const PointClass& cy = K::cls(y);
    if (cx.sign <= 0 || cx.side == Side::M) continue;
    const Side other = cx.side == Side::L ? Side::R : Side::L;
    if (cy.side == other && cy.sign >= 0) {
      const int s1 = K::compare_alpha_sum_pi(x, y);
      const int s2 = s1 < 0 ? K::compare_beta_sum_pi(x, y) : 1;
      if (ns) note(ns, std::string("(a): α_p + α_q ") + rel(s1) + " π" +
                   (s1 < 0 ? std::string(", β_p + β_q ") + rel(s2) + " π" : std::string()),
           s1 == 0 || s2 == 0);
      return s1 < 0 && s2 < 0;
    }
    if (cy.side == cx.side && cy.sign < 0) {
      const int s1 = K::compare_alpha(x, y);
      const int s2 = s1 < 0 ? K::compare_beta(x, y) : 1;
      if (ns) note(ns, std::string("(a): α_p ") + rel(s1) + " α_q" +
                   (s1 < 0 ? std::string(", β_p ") + rel(s2) + " β_q" : std::string()),
           s1 == 0 || s2 == 0);
      return s1 < 0 && s2 < 0;
    }
  }
  return false;
}

// (c) in the frame: rank W = 3 and the anchor point is strictly inside every facet of the cone of
// W; the facets are found with 3-D orientations of W, the side of the anchor point is the 2×2
// determinant orient_A (orient_B for beta) of the facet's two wrenches.
template <FrameKernel K>
bool interior(const Ord<K>& o, std::span<const typename K::Point* const> W, Notes* ns = nullptr) {
  const std::size_t m = W.size();
  bool rank3 = false;
  for (std::size_t x = 0; x < m && !rank3; ++x)
    for (std::size_t y = x + 1; y < m && !rank3; ++y)
      for (std::size_t z = y + 1; z < m && !rank3; ++z)
        rank3 = K::orient(*W[x], *W[y], *W[z]) != 0;
  if (!rank3) {
    if (ns) note(ns, "(c): the four wrenches do not span R³");
    return false;
  }
  for (std::size_t x = 0; x < m; ++x)
    for (std::size_t y = x + 1; y < m; ++y) {
      bool pos = false, neg = false;
      for (std::size_t z = 0; z < m; ++z) {
        if (z == x || z == y) continue;
        const int s = K::orient(*W[x], *W[y], *W[z]);
        pos |= s > 0;
        neg |= s < 0;
      }
      if (pos == neg) continue;  // not a facet (both sides), or u ∥ v (all zero)
      const int s = (pos ? 1 : -1) * o.orient_anchor(*W[x], *W[y]);
      if (s <= 0) {
        if (ns) note(ns, std::string("(c): the anchor point is ") + (s == 0 ? "on" : "outside") +
                     " a facet of the cone", s == 0);
        return false;
      }
    }
  return true;
}

}  // namespace seed

}  // namespace exactgrasp
