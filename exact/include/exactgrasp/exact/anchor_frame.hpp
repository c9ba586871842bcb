// The anchor frame T of an anchor contact (theory.md §4, docs/theory.md §3).
//
// For an anchor contact i with independent a = −w_il, b = −w_ir, c = b × a and
// M = [c | (b−a)/2 | (a+b)/2], T = M⁻¹ maps a to A = (0,−1,1) and b to B = (0,1,1). With
// det M = |c|²/2 > 0, the rows of |c|²·T are
//     c,   (a+b) × c,   c × (b−a),
// so |c|²·T r = (c·r, ((a+b)×c)·r, (c×(b−a))·r) is a positive multiple of T r. Every sign and
// direction question below is invariant under positive scaling, so FramePoint stores that
// integer-friendly image r* = |c|²·T r (exact) together with interval enclosures of it.
//
// Nothing here computes an angle: α and β comparisons are signs of 2×2 determinants and dot
// products of direction vectors, first in interval arithmetic, exactly (GMP) when uncertain.
//
// An anchor whose boundary wrenches are dependent (w_il × w_ir = 0: a frictionless contact, μ = 0,
// or equal edge directions) has no frame: AnchorFrame::make returns std::nullopt, and every
// seed-form condition for that anchor is "not applicable" (false). The geometric forms are
// evaluated anyway (they need no frame); for such an anchor (a) and (b) are false by their own
// strict inequalities, and (c) is the complete criterion (see docs/theory.md §6).
#pragma once
#include <array>
#include <cstdint>
#include <optional>
#include <string>

#include "exactgrasp/engine/point_class.hpp"
#include "exactgrasp/engine/sign_kernel.hpp"
#include "exactgrasp/exact/geometry.hpp"

namespace exactgrasp {

// Closed enclosure [lo, hi] of a rational (lo = hi when the rational is a double).
struct Enclosure {
  double lo = 0, hi = 0;
};

// An exact vector of Q³ with interval enclosures of its components (the input of every filtered
// predicate: the interval pass reads iv, the exact pass reads e).
struct EWrench {
  Wrench e;                       // exact
  std::array<Enclosure, 3> iv{};  // enclosures of e.x, e.y, e.t
};
EWrench enclose(const Wrench& w);

// A wrench r seen in an anchor frame: e = r* = |c|²·T r = (x, y, t), a positive multiple of T r.
struct FramePoint : EWrench {
  PointClass cls;
};

class AnchorFrame {
 public:
  // The frame of an anchor with boundary wrenches w_l, w_r; std::nullopt if they are dependent.
  // With swap = true the roles of w_l and w_r are exchanged (a = −w_r, b = −w_l): the frame of
  // the beta version, in which the dual plane is turned by π (x' ↦ −x', y' ↦ −y').
  static std::optional<AnchorFrame> make(const Wrench& w_l, const Wrench& w_r, bool swap = false);

  const Wrench& a() const { return a_; }  // −w_il
  const Wrench& b() const { return b_; }  // −w_ir
  const Wrench& c() const { return c_; }  // b × a
  const Q& scale() const { return c2_; }  // |c|² = 2 det M > 0
  // The row of |c|²·T giving t' (c × (b − a)): its sign on r is the dual sign of r.
  const Wrench& t_row() const { return row_t_; }

  // r* = |c|²·T r, exact, with enclosures and class.
  FramePoint map(const Wrench& r) const;
  // T r exactly (r* / |c|²): T a = (0,−1,1), T b = (0,1,1).
  Wrench image(const Wrench& r) const;
  // M x (inverse of image).
  Wrench preimage(const Wrench& x) const;

 private:
  Wrench a_, b_, c_, row_y_, row_t_;
  Q c2_;
};

// The classification of an exact image r* = (x, y, t) (used by map; exposed for tests).
PointClass classify_image(const Wrench& e);

// ---- Exact, filtered comparisons on frame points (theory §4) ----
//
// d_A(r) = s·(x, y + t), d_B(r) = s·(x, y − t), s = +1 if t ≥ 0 else −1: the direction from A
// (from B) to the dual point (for a point at infinity, its direction (x, y)).
// α(r) ∈ [0, π] is the angle between (0, 1) and d_A(r); β(r) the angle between (0, −1) and d_B(r).
// Preconditions: α comparisons need !cls.on_A for both operands, β comparisons !cls.on_B.
namespace frame {

int compare_alpha(const FramePoint& p, const FramePoint& q);      // sign(α_p − α_q)
int compare_alpha_sum_pi(const FramePoint& p, const FramePoint& q);  // sign(α_p + α_q − π)
int compare_beta(const FramePoint& p, const FramePoint& q);       // sign(β_p − β_q)
int compare_beta_sum_pi(const FramePoint& p, const FramePoint& q);   // sign(β_p + β_q − π)
// α_r = 0 (d_A points along +y) / α_r = π (along −y); likewise β_r = 0 (along −y) / π (+y).
bool alpha_is_zero(const FramePoint& r);
bool alpha_is_pi(const FramePoint& r);
bool beta_is_zero(const FramePoint& r);
bool beta_is_pi(const FramePoint& r);
// sign det[p, q, a] = sign cross(P_A p, P_A q), P_A r = (x, y + t) (projection along a);
// sign det[p, q, b] = sign cross(P_B p, P_B q), P_B r = (x, y − t). (det M > 0: same signs as on
// the original wrenches.)
int orient_A(const FramePoint& p, const FramePoint& q);
int orient_B(const FramePoint& p, const FramePoint& q);
// sign det[p, q, r] of three images (same sign as on the original wrenches).
int orient(const FramePoint& p, const FramePoint& q, const FramePoint& r);

}  // namespace frame

// The exact frame kernel: a FrameKernel (engine/sign_kernel.hpp), the one the seed-form
// conditions of conditions.hpp run on.
struct ExactFrameKernel {
  using Point = FramePoint;
  static const PointClass& cls(const Point& p) { return p.cls; }
  static int compare_alpha(const Point& p, const Point& q) { return frame::compare_alpha(p, q); }
  static int compare_alpha_sum_pi(const Point& p, const Point& q) {
    return frame::compare_alpha_sum_pi(p, q);
  }
  static int compare_beta(const Point& p, const Point& q) { return frame::compare_beta(p, q); }
  static int compare_beta_sum_pi(const Point& p, const Point& q) {
    return frame::compare_beta_sum_pi(p, q);
  }
  static bool alpha_is_zero(const Point& r) { return frame::alpha_is_zero(r); }
  static bool alpha_is_pi(const Point& r) { return frame::alpha_is_pi(r); }
  static bool beta_is_zero(const Point& r) { return frame::beta_is_zero(r); }
  static bool beta_is_pi(const Point& r) { return frame::beta_is_pi(r); }
  static int orient_A(const Point& p, const Point& q) { return frame::orient_A(p, q); }
  static int orient_B(const Point& p, const Point& q) { return frame::orient_B(p, q); }
  static int orient(const Point& p, const Point& q, const Point& r) { return frame::orient(p, q, r); }
};

static_assert(FrameKernel<ExactFrameKernel>);

}  // namespace exactgrasp
