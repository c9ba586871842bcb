// The anchor frame and its filtered α/β comparators (docs/theory.md §3).
#include "exactgrasp/exact/anchor_frame.hpp"

#include <stdexcept>

#include "conditions_filter.hpp"

namespace exactgrasp {

using detail::filtered;
using detail::IA;
using detail::NTTag;
using detail::sign_of;

EWrench enclose(const Wrench& w) {
  EWrench r;
  r.e = w;
  const Q* comp[3] = {&w.x, &w.y, &w.t};
  for (std::size_t k = 0; k < 3; ++k) {
    const auto p = CGAL::to_interval(*comp[k]);
    r.iv[k] = {p.first, p.second};
  }
  return r;
}

std::optional<AnchorFrame> AnchorFrame::make(const Wrench& w_l, const Wrench& w_r, bool swap) {
  AnchorFrame f;
  f.a_ = swap ? -w_r : -w_l;
  f.b_ = swap ? -w_l : -w_r;
  f.c_ = cross(f.b_, f.a_);
  if (is_zero(f.c_)) return std::nullopt;  // dependent boundary wrenches: no frame
  f.c2_ = dot(f.c_, f.c_);
  f.row_y_ = cross(f.a_ + f.b_, f.c_);
  f.row_t_ = cross(f.c_, f.b_ - f.a_);
  return f;
}

PointClass classify_image(const Wrench& e) {
  PointClass c;
  c.sign = sgn(e.t);
  const int s = c.sign >= 0 ? 1 : -1;
  const int side = s * sgn(e.x);
  c.side = side > 0 ? Side::R : (side < 0 ? Side::L : Side::M);
  if (sgn(e.x) == 0) {
    c.on_A = sgn(e.y + e.t) == 0;
    c.on_B = sgn(e.y - e.t) == 0;
  }
  return c;
}

FramePoint AnchorFrame::map(const Wrench& r) const {
  FramePoint p;
  static_cast<EWrench&>(p) = enclose({dot(c_, r), dot(row_y_, r), dot(row_t_, r)});
  p.cls = classify_image(p.e);
  return p;
}

Wrench AnchorFrame::image(const Wrench& r) const {
  const FramePoint p = map(r);
  return {p.e.x / c2_, p.e.y / c2_, p.e.t / c2_};
}

Wrench AnchorFrame::preimage(const Wrench& x) const {
  const Q half(1, 2);
  return x.x * c_ + (x.y * half) * (b_ - a_) + (x.t * half) * (a_ + b_);
}

namespace frame {
namespace {

// The vector whose angle from (0, 1), in [0, π], is α(r) (A) or β(r) (!A): the direction
// d_A = s(x, y + t) folded into the half-plane x ≥ 0, resp. d_B = s(x, y − t) turned by π and
// folded. The sign of x is read from the exact value, so folding never needs the filter.
template <class NT>
void half_vec(const FramePoint& p, bool A, NT& ux, NT& uy) {
  const NT x = detail::coord<NT>(p, 0), y = detail::coord<NT>(p, 1), t = detail::coord<NT>(p, 2);
  const int s = p.cls.sign >= 0 ? 1 : -1;
  ux = sgn(p.e.x) >= 0 ? x : NT(-x);
  if (A)
    uy = s > 0 ? NT(y + t) : NT(-(y + t));
  else
    uy = s > 0 ? NT(t - y) : NT(y - t);
}

// sign(θ_u − θ_v), θ the angle from (0, 1) of a nonzero vector with x ≥ 0.
// cross(u, v) = |u||v| sin(θ_u − θ_v); |θ_u − θ_v| = π only for u, v opposite on the y axis.
template <class NT>
int compare_half(const NT& ux, const NT& uy, const NT& vx, const NT& vy) {
  const int c = sign_of(NT(ux * vy - uy * vx));
  if (c != 0) return c;
  if (sign_of(NT(ux * vx + uy * vy)) > 0) return 0;
  return sign_of(uy) > 0 ? -1 : 1;  // u = up (θ = 0) and v = down (θ = π), or the reverse
}

void require(bool ok, const char* what) {
  if (!ok) throw std::logic_error(what);
}

int cmp(const FramePoint& p, const FramePoint& q, bool A, bool sum, Prim prim) {
  if (A)
    require(!p.cls.on_A && !q.cls.on_A, "alpha comparison of a point at A (alpha undefined)");
  else
    require(!p.cls.on_B && !q.cls.on_B, "beta comparison of a point at B (beta undefined)");
  return filtered(prim, [&](auto tag) {
    using NT = typename decltype(tag)::type;
    NT ux, uy, vx, vy;
    half_vec(p, A, ux, uy);
    half_vec(q, A, vx, vy);
    // θ + θ' vs π is θ vs π − θ', the angle of the vector reflected in the x axis.
    if (sum) vy = -vy;
    return compare_half(ux, uy, vx, vy);
  });
}

// Sign of the second component of the folded vector (its x component is 0 when this is asked).
int vertical(const FramePoint& r, bool A, Prim prim) {
  if (sgn(r.e.x) != 0) return 0;
  return filtered(prim, [&](auto tag) {
    using NT = typename decltype(tag)::type;
    NT ux, uy;
    half_vec(r, A, ux, uy);
    return sign_of(uy);
  });
}

}  // namespace

int compare_alpha(const FramePoint& p, const FramePoint& q) {
  return cmp(p, q, true, false, Prim::alpha_cmp);
}
int compare_alpha_sum_pi(const FramePoint& p, const FramePoint& q) {
  return cmp(p, q, true, true, Prim::alpha_sum);
}
int compare_beta(const FramePoint& p, const FramePoint& q) {
  return cmp(p, q, false, false, Prim::beta_cmp);
}
int compare_beta_sum_pi(const FramePoint& p, const FramePoint& q) {
  return cmp(p, q, false, true, Prim::beta_sum);
}
bool alpha_is_zero(const FramePoint& r) { return !r.cls.on_A && vertical(r, true, Prim::alpha_cmp) > 0; }
bool alpha_is_pi(const FramePoint& r) { return !r.cls.on_A && vertical(r, true, Prim::alpha_cmp) < 0; }
bool beta_is_zero(const FramePoint& r) { return !r.cls.on_B && vertical(r, false, Prim::beta_cmp) > 0; }
bool beta_is_pi(const FramePoint& r) { return !r.cls.on_B && vertical(r, false, Prim::beta_cmp) < 0; }

int orient_A(const FramePoint& p, const FramePoint& q) {
  return filtered(Prim::orient_A, [&](auto tag) {
    using NT = typename decltype(tag)::type;
    const auto u = detail::v3<NT>(p), v = detail::v3<NT>(q);
    return sign_of(NT(u.x * (v.y + v.t) - v.x * (u.y + u.t)));
  });
}
int orient_B(const FramePoint& p, const FramePoint& q) {
  return filtered(Prim::orient_B, [&](auto tag) {
    using NT = typename decltype(tag)::type;
    const auto u = detail::v3<NT>(p), v = detail::v3<NT>(q);
    return sign_of(NT(u.x * (v.y - v.t) - v.x * (u.y - u.t)));
  });
}
int orient(const FramePoint& p, const FramePoint& q, const FramePoint& r) {
  return filtered(Prim::det3, [&](auto tag) {
    using NT = typename decltype(tag)::type;
    return sign_of(detail::det3(detail::v3<NT>(p), detail::v3<NT>(q), detail::v3<NT>(r)));
  });
}

}  // namespace frame
}  // namespace exactgrasp
