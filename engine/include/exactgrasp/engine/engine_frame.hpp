// The anchor frame seen through the engine's sign kernel: the frame-kernel interface of the
// seed-form conditions (a FrameKernel, sign_kernel.hpp) answered by orientations of input
// wrenches, so Engine<K> evaluates the very rows of seed::a1 … seed::a4 with its own kernel K
// (exact for WrenchTable, doubles for fast::DoubleSigns, both for the shadow kernel).
//
// With a = −w_il, b = −w_ir, the frame image r* = (x, y, t) of a wrench r has (docs/theory.md §3)
//   x = c·r            sign x = sign det[w_ir, w_il, r]      (the raw side of the plane Π_i)
//   P_A r = (x, y + t) the projection along a:  cross(P_A p, P_A q) ~ det[p, q, a] = −det[p, q, w_il]
//   P_B r = (x, y − t) along b:                 cross(P_B p, P_B q) ~ det[p, q, b] = −det[p, q, w_ir]
//   sign t             the dual sign: K::frame_sign (a dot product, the one non-orientation primitive)
// and, for r on Π_i (x = 0, r = −λ w_il − μ w_ir): sign(y + t) = sign μ = −coef_sign(r, il, ir),
// sign(y − t) = −sign λ = coef_sign(r, ir, il).
//
// The seed's α comparisons fold d_A = s·P_A (s = ±1 the dual sign, + at infinity) into x ≥ 0:
// u_r = (ξ_r x_r, s_r (y_r + t_r)) with ξ_r = sign x_r. For p, q on the same side of the axis
// (ξ_p s_p = ξ_q s_q) cross(u_p, u_q) = ξ_p s_q cross(P_A p, P_A q); for p, q on opposite sides
// cross(u_p, ū_q) = −ξ_p s_q cross(P_A p, P_A q), ū the reflection of α + α′ vs π. Both are signs
// of orientations; with x ≠ 0 on both the zero case is "equal" (the folded vectors point into
// x > 0). The seed's rows only ever compare α (β) of points on one side and α + α′ (β + β′) of
// points on opposite sides (every row of A.1–A.4 and (a) does), which is all this adapter answers;
// any other question is a logic error. tests/test_engine_frame.cpp checks every primitive
// against ExactFrameKernel on exhaustive small configurations.
#pragma once
#include <cstdint>
#include <stdexcept>

#include "exactgrasp/engine/point_class.hpp"
#include "exactgrasp/engine/sign_kernel.hpp"

namespace exactgrasp {

template <EngineKernel K>
class EngineFrame {
 public:
  struct Point {
    const EngineFrame* f = nullptr;
    std::uint32_t w = 0;  // wrench index
    PointClass cls;
  };

  // The frame of anchor contact i (its wrenches il = 2i, ir = 2i + 1 independent).
  EngineFrame(const K& k, std::size_t il, std::size_t ir) : k_(&k), il_(il), ir_(ir), row_(k.frame_row(il, ir)) {}

  // The class of w_r (the seed's V_side^sign, on A / on B).
  Point point(std::size_t r) const {
    Point p;
    p.f = this;
    p.w = static_cast<std::uint32_t>(r);
    PointClass& c = p.cls;
    const int x = k_->orient(ir_, il_, r);
    c.sign = k_->frame_sign(row_, r);
    const int s = c.sign >= 0 ? 1 : -1;
    c.side = s * x > 0 ? Side::R : (s * x < 0 ? Side::L : Side::M);
    if (x == 0) {
      c.on_A = k_->parallel(r, il_);
      c.on_B = k_->parallel(r, ir_);
    }
    return p;
  }

  // ---- the frame-kernel interface (static, as the seed templates call it) ----
  static const PointClass& cls(const Point& p) { return p.cls; }
  static int compare_alpha(const Point& p, const Point& q) { return p.f->fold(p, q, true, false); }
  static int compare_alpha_sum_pi(const Point& p, const Point& q) { return p.f->fold(p, q, true, true); }
  static int compare_beta(const Point& p, const Point& q) { return p.f->fold(p, q, false, false); }
  static int compare_beta_sum_pi(const Point& p, const Point& q) { return p.f->fold(p, q, false, true); }
  static bool alpha_is_zero(const Point& r) { return !r.cls.on_A && r.f->vertical(r, true) > 0; }
  static bool alpha_is_pi(const Point& r) { return !r.cls.on_A && r.f->vertical(r, true) < 0; }
  static bool beta_is_zero(const Point& r) { return !r.cls.on_B && r.f->vertical(r, false) > 0; }
  static bool beta_is_pi(const Point& r) { return !r.cls.on_B && r.f->vertical(r, false) < 0; }
  static int orient_A(const Point& p, const Point& q) { return -p.f->k_->orient(p.w, q.w, p.f->il_); }
  static int orient_B(const Point& p, const Point& q) { return -p.f->k_->orient(p.w, q.w, p.f->ir_); }
  static int orient(const Point& p, const Point& q, const Point& r) { return p.f->k_->orient(p.w, q.w, r.w); }

 private:
  static int dual(const Point& p) { return p.cls.sign >= 0 ? 1 : -1; }
  // sign(θ_p − θ_q) (sum: θ_p + θ_q − π) of the folded directions, from one orientation.
  int fold(const Point& p, const Point& q, bool alpha, bool sum) const {
    if (p.cls.side == Side::M || q.cls.side == Side::M || (p.cls.side == q.cls.side) == sum)
      throw std::logic_error(sum ? "EngineFrame: angle sum of points on one side (not a seed row)"
                                 : "EngineFrame: angle comparison across the axis (not a seed row)");
    const int xi_p = dual(p) * static_cast<int>(p.cls.side);  // sign x_p
    const int o = alpha ? orient_A(p, q) : orient_B(p, q);
    // α: cross(u_p, u_q) = ξ_p s_q cross(P_A); β folds s·(t − y): the sign turns.
    const int s = xi_p * dual(q) * (alpha ? 1 : -1) * (sum ? -1 : 1);
    return s * o;
  }
  // Sign of the folded vertical component of a point on the axis (x = 0).
  int vertical(const Point& r, bool alpha) const {
    if (r.cls.side != Side::M) return 0;
    // α: s·sign(y + t) = s·(−coef_sign(r, il, ir));  β: s·sign(t − y) = s·(−coef_sign(r, ir, il)).
    const int c = alpha ? -k_->coef_sign(r.w, il_, ir_) : -k_->coef_sign(r.w, ir_, il_);
    return dual(r) * c;
  }

  const K* k_;
  std::size_t il_, ir_;
  typename K::FrameRow row_;
};

}  // namespace exactgrasp
