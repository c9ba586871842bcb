// What the engine tells a kernel that asks (the opt-ins of sign_kernel.hpp): the kind of each
// decision it makes, and each evaluation of a case condition's row. The shadow kernel
// (fast/shadow.hpp) attributes every sign it compares to them.
#pragma once
#include <cstdint>

namespace exactgrasp {

// The kinds of decision the engine makes, for a kernel that wants to know (the shadow kernel of
// fast/shadow.hpp attributes each orientation it compares to the decision it served). A kernel
// opts in by providing `void decide(Decision) const`.
enum class Decision : unsigned {
  kPairs,          // FC-pair candidates and their exact test
  kSpan,           // (b) a ∈ span(F_j): an anchor edge in the plane of a fan
  kSide,           // side of Π_i: the class V_L / V_R / V_M of a wrench
  kOnPlane,        // (b) a wrench on Π_i inside −F_i
  kAlphaOrder,     // the angular (α) order around a
  kBetaOrder,      // the β order of the wrenches below Π_i
  kCrossing,       // (a) α_u + α_v < π and β_u + β_v < π (FINDINTS)
  kConeArc,        // (c) the arc −P(F_l) in the α order
  kConeInside,     // (c) w on a's side of the plane of F_l, strictly or not
  kVerify,         // the brute-force test of an uncertain candidate
  kFrameClass,     // (b) the seed's classes: dual sign and on-A / on-B of a wrench
  kCaseBArc,       // (b) the arcs of the angular order the A.2 / A.3 rows are read from
  kCaseBRows,      // (b) the A.1–A.4 rows themselves (also counted per row: Condition)
  kCaseBSplit,     // (b) the geometric split of a ∈ span(F_l): a in RI(F_l), on its boundary, outside
  kCount
};
inline constexpr const char* kDecisionNames[static_cast<unsigned>(Decision::kCount)] = {
    "FC pairs (candidates and test)", "(b) anchor edge in a fan's plane (A.1-A.4 incidences)",
    "side of the anchor plane (V_L/V_R/V_M)", "(b) wrench on the anchor plane inside -F_i",
    "alpha order", "beta order", "(a) crossing: alpha+alpha<pi, beta+beta<pi", "(c) arc of -F_l around a",
    "(c) inside SPAN+{a,-w_ll,-w_lr}", "exact test of a candidate", "(b) classes (dual sign, on A/B)",
    "(b) arcs of the angular order (A.2, A.3 ranges)", "(b) rows of A.1-A.4",
    "(b) split of a in span(F_l): in RI(F_l), on its boundary, outside"};

// The conditions whose rows the engine evaluates, for a kernel that counts them per row (the
// shadow kernel). Each evaluation of one row on specific wrenches is announced by
// `void condition(Condition, unsigned row, std::uint32_t anchor, std::uint32_t c1, std::uint32_t c2,
// std::uint32_t c3) const` before its signs are asked and closed by `void condition_end() const`.
// Rows are those of seed::a1_row … a4_row; the engine's own (b) rules have row 1: "on the plane"
// (a wrench of j on Π_i inside −F_i: b1-i with F_i as the fan), "coplanar" (A.1 with F_k ⊂ Π_i,
// seed-errata C2); (a) is one query, (c) one arc or one visited wrench.
// "(b) a on F_l's boundary" is the engine's exact rule for a contact l with a ∈ span(F_l) where
// A.1 fails and a is a positive multiple of a boundary wrench p of F_l (or F_l a ray along a):
// the projections along a of p′, w_ir, w_ml, w_mr positively span the plane (docs/engine.md,
// "Case (b) by rows"); its rows: 1 p′ off Π_i, 2 p′ on Π_i, 3 F_l a ray.
// "(b) split" is the geometric decision the rows are checked against, for a contact l with
// a ∈ span(F_l) off Π_i: a ∈ RI(F_l), a positive multiple of a boundary wrench, or outside F_l,
// from the signs of the coefficients of w_il in the basis w_ll, w_lr (row 1), or for a ray F_l
// (w_ll ∥ w_il) the sign of w_ll · w_il (row 2). (C2, F_l ⊂ Π_i, is the same decision under the
// name "coplanar A.1".)
enum class Condition : unsigned { kA1, kA2, kA3, kA4, kOnPlane, kCoplanar, kCaseA, kCaseC, kEdge, kSplit, kCount };
inline constexpr const char* kConditionNames[static_cast<unsigned>(Condition::kCount)] = {
    "A.1", "A.2", "A.3", "A.4", "(b) on the anchor plane", "(b) coplanar A.1 (C2)", "(a)", "(c)",
    "(b) a on F_l's boundary (projections along a)", "(b) split: a in RI(F_l), on its boundary, outside"};
inline constexpr unsigned kConditionRows[static_cast<unsigned>(Condition::kCount)] = {6, 6, 8, 6, 1, 1, 1, 1, 3, 2};

template <class K>
void note_condition(const K& k, Condition c, unsigned row, std::uint32_t anchor, std::uint32_t c1,
                    std::uint32_t c2, std::uint32_t c3) {
  if constexpr (requires { k.condition(c, row, anchor, c1, c2, c3); }) k.condition(c, row, anchor, c1, c2, c3);
}
template <class K>
void note_condition_end(const K& k) {
  if constexpr (requires { k.condition_end(); }) k.condition_end();
}

template <class K>
void note_decision(const K& k, Decision d) {
  if constexpr (requires { k.decide(d); }) k.decide(d);
}

}  // namespace exactgrasp
