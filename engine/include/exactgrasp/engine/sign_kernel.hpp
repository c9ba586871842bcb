// The kernels the generic algorithms are written against, each member documented here once.
//
// Wrenches are numbered by the kernel: index 2c is w_cl, 2c + 1 is w_cr, the boundary wrenches of
// contact c. Every answer is a sign (or a yes/no) of input wrenches; nothing else crosses.
//
//   SignKernel   what the brute-force test needs (brute_force.hpp: spans, pair_spans, the brute
//                FC pairs and triples).
//   EngineKernel a SignKernel with what the output-sensitive engine (engine.hpp) and its anchor
//                frame (engine_frame.hpp) also ask.
//   FrameKernel  the static interface the seed's rows are written against (seed_rows.hpp): the
//                classes and the α / β comparisons of points in an anchor frame.
//
// Models, each with its static_assert beside it: WrenchTable (exact, filtered;
// exact/wrench_table.hpp), fast::DoubleSigns (doubles with a tolerance; fast/double_brute.hpp),
// fast::ShadowKernel (both, compared sign by sign; fast/shadow.hpp) are EngineKernels; the test
// kernels too (tests/test_case_b_split.cpp's WrongClasses); ExactFrameKernel
// (exact/anchor_frame.hpp) and EngineFrame<K> (engine_frame.hpp) are FrameKernels.
//
// Opt-ins, probed with `requires` (a kernel without them behaves as documented):
//   static constexpr bool exact_signs = true;  every sign is exact, so the engine may trust
//       positions in its sorted orders (has_exact_signs below); without it the engine treats the
//       kernel as one with a tolerance (asks again, always scans in (c)).
//   void decide(Decision) const;  told the kind of each decision before its signs are asked.
//   void condition(Condition, unsigned row, std::uint32_t anchor, std::uint32_t c1,
//                  std::uint32_t c2, std::uint32_t c3) const;  void condition_end() const;
//       told each evaluation of a condition's row, before and after its signs (decisions.hpp).
#pragma once
#include <concepts>
#include <cstddef>

#include "exactgrasp/engine/point_class.hpp"

namespace exactgrasp {

template <class K>
concept SignKernel = requires(const K& k, std::size_t a, std::size_t b, std::size_t c) {
  // The number of contacts (wrenches 0 … 2·contacts() − 1).
  { k.contacts() } -> std::convertible_to<std::size_t>;
  // Anything the kernel precomputes for the pair (w_a, w_b), for orient's first argument (the
  // type is the kernel's own: decltype(k.pair(a, b))).
  k.pair(a, b);
  // sign det[w_a, w_b, w_c] given p = pair(a, b): +1, 0 or −1.
  { k.orient(k.pair(a, b), a, b, c) } -> std::convertible_to<int>;
  // Whether w_a × w_b = 0 (the two wrenches are parallel).
  { k.parallel(a, b) } -> std::convertible_to<bool>;
};

template <class K>
concept EngineKernel = SignKernel<K> && requires(const K& k, std::size_t a, std::size_t b, std::size_t c,
                                                 const typename K::FrameRow& row) {
  // sign det[w_a, w_b, w_c] (orient(pair(a, b), a, b, c)).
  { k.orient(a, b, c) } -> std::convertible_to<int>;
  // For w_a in the plane of independent w_b, w_c (w_a = α w_b + β w_c): the sign of β, that is
  // sign((w_b × w_a)·(w_b × w_c)). Asked in degenerate (coplanar) situations only.
  { k.coef_sign(a, b, c) } -> std::convertible_to<int>;
  // sign(w_a · w_b), asked of parallel wrenches only: +1 w_b a positive multiple of w_a, −1 a
  // negative one (it does not depend on the units of force and torque there).
  { k.dot_sign(a, b) } -> std::convertible_to<int>;
  // The seed's dual sign of w_c in the frame of the anchor with independent boundary wrenches
  // w_a = w_il, w_b = w_ir (docs/theory.md §3: the sign of t' in T w_c; +1 a positive dual
  // point, 0 at infinity, −1 negative): the sign of n·w_c for the frame's t' row
  // n = c × (b − a) (a = −w_il, b = −w_ir, c = b × a). frame_row precomputes n per anchor.
  { k.frame_row(a, b) } -> std::convertible_to<typename K::FrameRow>;
  { k.frame_sign(row, c) } -> std::convertible_to<int>;
};

template <class K>
concept FrameKernel = requires(const typename K::Point& p, const typename K::Point& q,
                               const typename K::Point& r) {
  // A wrench seen in the anchor frame, and its class (side, dual sign, at A / at B).
  { K::cls(p) } -> std::convertible_to<const PointClass&>;
  // sign(α_p − α_q) and sign(α_p + α_q − π) (α defined: not on A); the same for β (not on B).
  { K::compare_alpha(p, q) } -> std::convertible_to<int>;
  { K::compare_alpha_sum_pi(p, q) } -> std::convertible_to<int>;
  { K::compare_beta(p, q) } -> std::convertible_to<int>;
  { K::compare_beta_sum_pi(p, q) } -> std::convertible_to<int>;
  // α_r = 0 (d_A along +y) / α_r = π (along −y); β_r = 0 (d_B along −y) / β_r = π (along +y).
  { K::alpha_is_zero(r) } -> std::convertible_to<bool>;
  { K::alpha_is_pi(r) } -> std::convertible_to<bool>;
  { K::beta_is_zero(r) } -> std::convertible_to<bool>;
  { K::beta_is_pi(r) } -> std::convertible_to<bool>;
  // sign det[p, q, a] and sign det[p, q, b] (the projections along a and b); sign det[p, q, r].
  { K::orient_A(p, q) } -> std::convertible_to<int>;
  { K::orient_B(p, q) } -> std::convertible_to<int>;
  { K::orient(p, q, r) } -> std::convertible_to<int>;
};

// The opt-in `exact_signs` (above): false unless the kernel declares it true.
template <class K>
constexpr bool has_exact_signs() {
  if constexpr (requires { K::exact_signs; }) return K::exact_signs;
  return false;
}

}  // namespace exactgrasp
