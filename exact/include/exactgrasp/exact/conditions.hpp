// The case conditions of the thesis algorithm (theory.md §5, docs/theory.md §4–§6), each in two
// forms:
//
//  * geom::…  — the geometric statement, computed directly on wrenches (triple products, cross
//    and dot products). This is the authoritative form.
//  * seed::…  — the thesis's formulation in classes (V_L^+ … V_M^−) and α/β comparisons, as the
//    seed (Appendix A) writes it, corrected where it is wrong (docs/seed-errata.md): templates
//    over a FrameKernel in engine/seed_rows.hpp (evaluated here on ExactFrameKernel, by the
//    output-sensitive engine on EngineFrame<K>).
//
// Roles: anchor contact i, version alpha: a = −w_il, b = −w_ir; version beta: a = −w_ir,
// b = −w_il (the seed's "beta version": swap w_il and w_ir). p, q, r are boundary wrenches of
// other contacts; p′ (written pp) is the pairing wrench of p (the other boundary wrench of p's
// contact).
//
// Every sign is exact: interval filter first, GMP when uncertain (conditions_stats.hpp counts).
#pragma once
#include <array>
#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "exactgrasp/engine/seed_rows.hpp"
#include "exactgrasp/exact/anchor_frame.hpp"
#include "exactgrasp/exact/conditions_stats.hpp"
#include "exactgrasp/exact/contact.hpp"
#include "exactgrasp/exact/oracle.hpp"

namespace exactgrasp {

const char* name(Version v);  // "alpha", "beta"

// One sign fact a geometric condition depends on: "det[{p},{q},{a}] = 0", "… > 0".
// Placeholders {a} {b} {p} {q} {r} {p'} {q'} {u} {v} name the roles; explain.cpp substitutes the
// wrench names.
enum class Need : std::uint8_t { pos, neg, zero, nonzero };
struct Atom {
  std::string what;  // the quantity, with placeholders
  int value = 0;     // its exact sign
  Need need = Need::pos;
  bool ok() const {
    switch (need) {
      case Need::pos: return value > 0;
      case Need::neg: return value < 0;
      case Need::zero: return value == 0;
      case Need::nonzero: return value != 0;
    }
    return false;
  }
  // A strict requirement missed only by an exact zero: the condition sits on its boundary.
  bool tight() const { return value == 0 && need != Need::zero; }
};
using Trace = std::vector<Atom>;
std::string to_text(const Atom& a);  // "det[{p},{q},{a}] = 0 (needs ≠ 0)"

// ---------------------------------------------------------------------------------------------
// Geometric forms. Inputs are exact wrenches with enclosures (enclose(w) in anchor_frame.hpp).
// With trace ≠ nullptr every atom is evaluated (no short cut) and appended.
// ---------------------------------------------------------------------------------------------
namespace geom {

// (a) FanCrossing: −F_i = SPAN+{a, b} and G = SPAN+{p, q} meet in a ray interior to both and are
// not coplanar: d[a,b,p]·d[a,b,q] < 0, d[p,q,a]·d[p,q,b] < 0, sign d[a,b,q] = sign d[p,q,a].
bool fan_crossing(const EWrench& a, const EWrench& b, const EWrench& p, const EWrench& q,
                  Trace* t = nullptr);

// A.1: a ∈ RI(SPAN+{p, q}) with p, q independent: det[p,q,a] = 0, (p×a)·(p×q) > 0,
// (a×q)·(p×q) > 0 (a = λp + μq with λ, μ > 0).
bool in_relative_interior(const EWrench& a, const EWrench& p, const EWrench& q,
                          Trace* t = nullptr);

// A.2: r lies strictly on b's side of the plane of p, q — i.e. strictly on the other side of that
// plane from w_ir = −b: det[p,q,r]·det[p,q,b] > 0.
bool beyond_plane(const EWrench& p, const EWrench& q, const EWrench& b, const EWrench& r,
                  Trace* t = nullptr, const char* rname = "{r}");

// p coincides with a: p is a positive multiple of a (p × a = 0, p·a > 0).
bool coincides(const EWrench& a, const EWrench& p, Trace* t = nullptr, const char* pname = "{p}",
               const char* aname = "{a}");

// A.3: −r lies in the open wedge R·(−a) + SPAN+{−b, p′} spanned by F_i ∪ F_k when p = a-multiple:
// r strictly opposite p′ across the plane of F_i, det[a,b,r]·det[a,b,p′] < 0, and strictly on
// b's side of the plane of F_k, det[a,p′,r]·det[a,p′,b] > 0.
bool in_open_wedge(const EWrench& a, const EWrench& b, const EWrench& pp, const EWrench& r,
                   Trace* t = nullptr);

// A.4: p′ and q′ antipodal (p′ × q′ = 0, p′·q′ < 0) and off the plane of F_i (det[a,b,p′] ≠ 0;
// on the plane all six wrenches are coplanar).
bool antipodal_off_plane(const EWrench& a, const EWrench& b, const EWrench& pp, const EWrench& qq,
                         Trace* t = nullptr);

// (c): a ∈ int SPAN+(W) (W: the four boundary wrenches of F_l ∪ F_m): rank W = 3 and a is
// strictly inside every facet plane of the cone (for every pair u, v ∈ W with all det[u,v,w] of
// one weak sign σ, σ·det[u,v,a] > 0).
bool interior(const EWrench& a, std::span<const EWrench> W, Trace* t = nullptr);
// The same decided as in the oracle: W ∪ {−a} positively spans R³.
bool interior_by_spanning(const EWrench& a, std::span<const EWrench> W);

// The composite conditions.
inline bool case_b1(const EWrench& a, const EWrench& b, const EWrench& p, const EWrench& q,
                    const EWrench& r) {  // b1-i: A.1 ∧ A.2 (p, q: F_k; r: a third contact)
  return in_relative_interior(a, p, q) && beyond_plane(p, q, b, r);
}
inline bool case_b1ii(const EWrench& a, const EWrench& b, const EWrench& p, const EWrench& q,
                      const EWrench& pp, const EWrench& qq) {  // A.1 ∧ A.2(p′) ∧ A.2(q′)
  return in_relative_interior(a, p, q) && beyond_plane(p, q, b, pp) && beyond_plane(p, q, b, qq);
}
inline bool case_b2ii(const EWrench& a, const EWrench& b, const EWrench& p, const EWrench& pp,
                      const EWrench& r) {  // p ≡ a ∧ A.3
  return coincides(a, p) && in_open_wedge(a, b, pp, r);
}
inline bool case_b2iii(const EWrench& a, const EWrench& b, const EWrench& p, const EWrench& pp,
                       const EWrench& q, const EWrench& qq) {  // p ≡ a, q ≡ b, A.4
  return coincides(a, p) && coincides(b, q) && antipodal_off_plane(a, b, pp, qq);
}

}  // namespace geom

// ---------------------------------------------------------------------------------------------
// Triple-level evaluation: every case instance of one anchor, both forms.
// ---------------------------------------------------------------------------------------------

// Wrench index convention: 2c is w_cl, 2c + 1 is w_cr.
struct CaseResult {
  CaseKind kind{};
  Version version = Version::alpha;  // (a) has no version: alpha
  std::uint32_t anchor = 0;
  // Witnessing wrench indices:
  //   (a): p, q (G = SPAN+{p, q});  b1-i: p, q (F_k), r;  b1-ii: p, q, p′, q′;
  //   b2-ii: p (≡ anchor point), p′, r;  b2-iii: p (≡ A or B per version), p′, q, q′;
  //   (c): the four wrenches of F_l ∪ F_m.
  std::vector<std::uint32_t> wrenches;
  Grasp grasp;            // the FC grasp the condition certifies when it holds (sorted)
  bool geometric = false; // geometric form holds
  bool has_frame = true;  // the anchor has a frame (seed forms applicable)
  bool seed = false;      // corrected seed form holds (false without a frame)
  bool literal = false;   // the seed's formulas read literally (differs from seed only where an
                          // erratum applies: A.2 α_p for p ∈ V_R, A.3, A.4)
  Trace atoms;            // geometric atoms (when traced)
  seed::Notes notes;      // seed-form notes (when traced)
  // Exactly on the boundary: fails only through an exact zero of a strict requirement.
  bool on_boundary() const;
};

// Every case instance of anchor `i` against the contacts `others` (one or two of them, distinct
// from i), over the boundary wrenches `w` (canonical order). trace = record atoms and notes.
// For two others {j, k}: (a) for F_j, F_k and the four mixed fans; b1-i, b1-ii, b2-ii, b2-iii and
// (c) in both versions. Without a frame (dependent anchor wrenches) only the geometric forms are
// evaluated (has_frame = false).
std::vector<CaseResult> anchor_cases(std::span<const Wrench> w, std::uint32_t i,
                                     std::span<const std::uint32_t> others, bool trace = false);

// All case instances of a triple (every anchor against the other two).
std::vector<CaseResult> triple_cases(std::span<const Wrench> w, std::uint32_t i, std::uint32_t j,
                                     std::uint32_t k, bool trace = false);

// Whether some case instance of the triple certifies it (or a pair inside it) as FC, by the
// geometric forms.
bool triple_found(const std::vector<CaseResult>& cases);

}  // namespace exactgrasp
