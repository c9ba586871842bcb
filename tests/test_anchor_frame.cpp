// The anchor frame T, its classes and the exact α/β comparators.
#include <doctest/doctest.h>

#include <cmath>
#include <random>

#include "conditions_fixtures.hpp"

using namespace exactgrasp;
using namespace exactgrasp::testing;

namespace {

Wrench W(const Q& x, const Q& y, const Q& t) { return {x, y, t}; }

// A frame whose images are easy to write: a = (0,−1,1), b = (0,1,1) ⇒ c = (2,0,0), T = diag(1/2,1,1).
AnchorFrame unit_frame() { return *AnchorFrame::make(W(0, 1, -1), W(0, -1, -1)); }

double alpha_ref(const Wrench& img, bool A) {
  // Reference α / β with doubles (only used far from ties).
  const double x = img.x.get_d(), y = img.y.get_d(), t = img.t.get_d();
  const double s = t >= 0 ? 1 : -1;
  const double dx = s * x, dy = A ? s * (y + t) : s * (y - t);
  return A ? std::atan2(std::fabs(dx), dy) : std::atan2(std::fabs(dx), -dy);
}

}  // namespace

TEST_CASE("frame: T a = (0,-1,1), T b = (0,1,1), det M = |c|^2/2, |c|^2 T r formula") {
  std::mt19937 rng(7);
  std::uniform_int_distribution<int> d(-9, 9);
  int checked = 0;
  for (int it = 0; it < 300; ++it) {
    const Contact c = cn(q(d(rng), 3), q(d(rng), 2), q(d(rng)), q(d(rng)), q(std::abs(d(rng)), 4));
    if (is_zero(c.left)) continue;
    const Fan f = fan_of(c);
    const auto fr = AnchorFrame::make(f.l, f.r);
    if (sgn(cross(c.right, c.left)) == 0) {
      CHECK_FALSE(fr.has_value());  // frictionless: no frame
      continue;
    }
    REQUIRE(fr.has_value());
    CHECK(fr->image(fr->a()) == W(0, -1, 1));
    CHECK(fr->image(fr->b()) == W(0, 1, 1));
    const Wrench a = fr->a(), b = fr->b(), cc = fr->c();
    const Q half(1, 2);
    const Q detM = det(cc, half * (b - a), half * (a + b));
    CHECK(detM == fr->scale() / 2);
    CHECK(sgn(detM) > 0);
    const Wrench r = W(q(d(rng)), q(d(rng), 7), q(d(rng), 5));
    CHECK(fr->preimage(fr->image(r)) == r);  // M (T r) = r
    const FramePoint p = fr->map(r);
    CHECK(p.e == W(dot(cc, r), dot(cross(a + b, cc), r), dot(cross(cc, b - a), r)));
    CHECK(W(p.e.x / fr->scale(), p.e.y / fr->scale(), p.e.t / fr->scale()) == fr->image(r));
    ++checked;
  }
  CHECK(checked > 100);
  // Equal explicit edges: dependent boundary wrenches, no frame.
  const Contact e = ce({q(1), q(2)}, {q(1), q(1)}, {q(2), q(2)});
  const Fan fe = fan_of(e);
  CHECK_FALSE(AnchorFrame::make(fe.l, fe.r).has_value());
}

TEST_CASE("frame: the nine classes and the positions at A and B") {
  const AnchorFrame f = unit_frame();
  auto cls = [&](const Wrench& img) { return f.map(f.preimage(img)).cls; };
  CHECK(cls(W(1, 5, 2)) == PointClass{Side::R, 1, false, false});
  CHECK(cls(W(-1, 5, 2)) == PointClass{Side::L, 1, false, false});
  CHECK(cls(W(1, 5, 0)) == PointClass{Side::R, 0, false, false});
  CHECK(cls(W(-1, 5, 0)) == PointClass{Side::L, 0, false, false});
  // A negative point's dual is on the other side of its x' sign.
  CHECK(cls(W(1, 5, -2)) == PointClass{Side::L, -1, false, false});
  CHECK(cls(W(-1, 5, -2)) == PointClass{Side::R, -1, false, false});
  CHECK(cls(W(0, 5, 2)) == PointClass{Side::M, 1, false, false});
  CHECK(cls(W(0, 5, 0)) == PointClass{Side::M, 0, false, false});
  CHECK(cls(W(0, 5, -2)) == PointClass{Side::M, -1, false, false});
  // At A: positive multiple of a coincides with A; a negative multiple sits at A too (α undefined).
  CHECK(cls(W(0, -3, 3)).at_A());
  CHECK(cls(W(0, 3, -3)).on_A);
  CHECK_FALSE(cls(W(0, 3, -3)).at_A());
  CHECK(cls(W(0, 3, 3)).at_B());
  CHECK(to_text(cls(W(-1, 5, -2))) == "V_R^-");
  // Off A by 2^-60: no longer at A.
  CHECK_FALSE(cls(W(0, Q(-3) + tiny(60), 3)).on_A);
  CHECK_FALSE(cls(W(tiny(60), -3, 3)).on_A);
}

TEST_CASE("frame: alpha/beta comparators agree with atan2 away from ties") {
  const AnchorFrame f = unit_frame();
  std::mt19937 rng(11);
  std::uniform_int_distribution<int> d(-20, 20);
  int n = 0;
  for (int it = 0; it < 4000; ++it) {
    const Wrench ip = W(d(rng), d(rng), d(rng)), iq = W(d(rng), d(rng), d(rng));
    const FramePoint p = f.map(f.preimage(ip)), qq = f.map(f.preimage(iq));
    if (is_zero(ip) || is_zero(iq)) continue;
    for (bool A : {true, false}) {
      if (A ? (p.cls.on_A || qq.cls.on_A) : (p.cls.on_B || qq.cls.on_B)) continue;
      const double ap = alpha_ref(ip, A), aq = alpha_ref(iq, A);
      const int c = A ? frame::compare_alpha(p, qq) : frame::compare_beta(p, qq);
      const int s = A ? frame::compare_alpha_sum_pi(p, qq) : frame::compare_beta_sum_pi(p, qq);
      if (std::fabs(ap - aq) > 1e-9) {
        CHECK(c == (ap < aq ? -1 : 1));
        ++n;
      }
      if (std::fabs(ap + aq - M_PI) > 1e-9) CHECK(s == (ap + aq < M_PI ? -1 : 1));
      // Antisymmetry.
      CHECK((A ? frame::compare_alpha(qq, p) : frame::compare_beta(qq, p)) == -c);
    }
  }
  CHECK(n > 1000);
}

TEST_CASE("frame: exact ties and 2^-60 steps of the alpha/beta orders") {
  const AnchorFrame f = unit_frame();
  auto P = [&](const Q& x, const Q& y, const Q& t) { return f.map(f.preimage(W(x, y, t))); };
  const Q e = tiny(60);
  // d_A = s(x, y + t). p: positive, d_A = (1, 1); q: negative with d_A = −(−2, −2 + (−...)):
  // q image (−2, −1, −1) ⇒ s = −1, d_A = (2, 2): the same α as p (45°), same side R.
  const FramePoint p = P(1, 0, 1);
  const FramePoint qeq = P(-2, -1, -1);
  CHECK(frame::compare_alpha(p, qeq) == 0);
  CHECK(frame::compare_alpha(p, P(-2, Q(-1) - e, -1)) == 1);  // d_A = (2, 2 + 2^-60): α_q < α_p
  CHECK(frame::compare_alpha(p, P(-2, Q(-1) + e, -1)) == -1);
  // α_p + α_r = π: r on the left with d_A = (−1, −1) (135°).
  CHECK(frame::compare_alpha_sum_pi(p, P(-1, -2, 1)) == 0);
  CHECK(frame::compare_alpha_sum_pi(p, P(-1, Q(-2) + e, 1)) == -1);
  CHECK(frame::compare_alpha_sum_pi(p, P(-1, Q(-2) - e, 1)) == 1);
  // Points at infinity: d_A = d_B = (x, y).
  CHECK(frame::compare_alpha(P(1, 1, 0), p) == 0);
  CHECK(frame::compare_beta_sum_pi(P(1, 1, 0), P(-1, -1, 0)) == 0);
  CHECK(frame::compare_beta_sum_pi(P(1, 1, 0), P(-1, Q(-1) + e, 0)) == 1);
  // β: d_B = s(x, y − t); p: (1, −1) ⇒ β_p = 45°; r = (1, 2, 1) ⇒ d_B = (1, 1) ⇒ β = 135°.
  CHECK(frame::compare_beta_sum_pi(p, P(1, 2, 1)) == 0);
  CHECK(frame::compare_beta(p, P(1, 2, 1)) == -1);
  // Vertical directions: α = 0 and α = π are π apart (cross product 0, dot < 0).
  CHECK(frame::compare_alpha(P(0, 1, 1), P(0, -3, 1)) == -1);
  CHECK(frame::alpha_is_zero(P(0, 1, 1)));
  CHECK(frame::alpha_is_pi(P(0, -3, 1)));
  CHECK(frame::beta_is_zero(P(0, -3, 1)));
  CHECK(frame::beta_is_pi(P(0, 3, 1)));
  // The α comparison of a point at A is a precondition violation.
  CHECK_THROWS(frame::compare_alpha(P(0, -1, 1), p));
}

TEST_CASE("frame: orient_A / orient_B are det[p, q, a] / det[p, q, b]; beta is alpha of the swapped frame") {
  std::mt19937 rng(5);
  std::uniform_int_distribution<int> d(-6, 6);
  int n = 0;
  for (int it = 0; it < 400; ++it) {
    const Contact c = cn(q(d(rng)), q(d(rng)), q(d(rng)), q(d(rng)), q(1 + std::abs(d(rng)), 3));
    if (is_zero(c.left) || sgn(cross(c.right, c.left)) == 0) continue;
    const Fan fan = fan_of(c);
    const auto f = AnchorFrame::make(fan.l, fan.r);
    const auto g = AnchorFrame::make(fan.l, fan.r, true);
    REQUIRE(f);
    REQUIRE(g);
    const Wrench r1 = W(d(rng), d(rng), d(rng)), r2 = W(d(rng), d(rng), d(rng));
    if (is_zero(r1) || is_zero(r2)) continue;
    const FramePoint p = f->map(r1), qq = f->map(r2);
    CHECK(frame::orient_A(p, qq) == sgn(det(r1, r2, f->a())));
    CHECK(frame::orient_B(p, qq) == sgn(det(r1, r2, f->b())));
    CHECK(frame::orient(p, qq, f->map(f->a())) == sgn(det(r1, r2, f->a())));
    const FramePoint ps = g->map(r1), qs = g->map(r2);
    // Swapped frame: sides exchange, α' = β.
    if (p.cls.side != Side::M) CHECK(ps.cls.side != p.cls.side);
    CHECK(ps.cls.sign == p.cls.sign);
    if (!p.cls.on_B && !qq.cls.on_B) {
      CHECK(frame::compare_alpha(ps, qs) == frame::compare_beta(p, qq));
      CHECK(frame::compare_alpha_sum_pi(ps, qs) == frame::compare_beta_sum_pi(p, qq));
      ++n;
    }
  }
  CHECK(n > 100);
}

TEST_CASE("frame: the interval filter decides easy signs and falls back to GMP on 2^-60 ties") {
  const AnchorFrame f = unit_frame();
  auto P = [&](const Q& x, const Q& y, const Q& t) { return f.map(f.preimage(W(x, y, t))); };
  auto& st = predicate_stats();
  st.reset();
  CHECK(frame::compare_alpha(P(1, 0, 1), P(-2, -1, -1)) == 0);  // integer tie: point intervals
  CHECK(st.exact[static_cast<std::size_t>(Prim::alpha_cmp)] == 0);
  const Q third(1, 3);
  // Tie with non-dyadic rationals: intervals straddle 0, exact path decides "equal".
  CHECK(frame::compare_alpha(P(third, 0, third), P(-2, -1, -1)) == 0);
  CHECK(frame::compare_alpha(P(1, 0, 1), P(-2, Q(-1) + tiny(60) * third, -1)) == -1);
  CHECK(st.exact[static_cast<std::size_t>(Prim::alpha_cmp)] >= 1);
  CHECK(st.calls[static_cast<std::size_t>(Prim::alpha_cmp)] == 3);
  CHECK(st.to_text().find("alpha_cmp") != std::string::npos);
}
