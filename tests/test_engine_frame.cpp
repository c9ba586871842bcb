// EngineFrame — the seed's frame kernel answered by the engine's sign kernel — against the
// exact frame (ExactFrameKernel over AnchorFrame images) on the degenerate families: the same
// classes, the same α/β comparisons on every pair the seed's rows can compare, the same rows of
// A.1–A.4; the frame sign exactly on its boundary and 2^-60 off; the double kernel's rows on
// integer data.
#include <doctest/doctest.h>

#include "exactgrasp/exact/conditions.hpp"
#include "exactgrasp/engine/engine_frame.hpp"
#include "exactgrasp/exact/wrench_table.hpp"
#include "exactgrasp/fast/double_brute.hpp"
#include "exactgrasp/fuzz/generators.hpp"

using namespace exactgrasp;

namespace {

using EF = EngineFrame<WrenchTable>;
using XK = ExactFrameKernel;

struct Counts {
  std::size_t points = 0, alpha = 0, sums = 0, vertical = 0, rows = 0, rows_held = 0;
};

// Every primitive and every row on one anchor of one set.
void check_anchor(const std::vector<Wrench>& w, const WrenchTable& t, std::size_t i, Counts& n) {
  const std::size_t il = 2 * i, ir = il + 1;
  const auto frame = AnchorFrame::make(w[il], w[ir]);
  if (!frame) return;
  const EF ef(t, il, ir);
  std::vector<EF::Point> P;
  std::vector<FramePoint> X;
  for (std::size_t r = 0; r < w.size(); ++r) {
    if (r / 2 == i) continue;
    P.push_back(ef.point(r));
    X.push_back(frame->map(w[r]));
    REQUIRE(P.back().cls == X.back().cls);
    ++n.points;
  }
  for (const Version v : {Version::alpha, Version::beta}) {
    const seed::Ord<EF> oe{v};
    const seed::Ord<XK> ox{v};
    for (std::size_t a = 0; a < P.size(); ++a) {
      const PointClass& ca = P[a].cls;
      if (ca.side == Side::M) {
        CHECK(oe.is_zero(P[a]) == ox.is_zero(X[a]));
        CHECK(oe.is_pi(P[a]) == ox.is_pi(X[a]));
        ++n.vertical;
      }
      for (std::size_t b = 0; b < P.size(); ++b) {
        const PointClass& cb = P[b].cls;
        CHECK(oe.orient_anchor(P[a], P[b]) == ox.orient_anchor(X[a], X[b]));
        if (ca.side != Side::M && cb.side != Side::M) {
          if (ca.side == cb.side) {
            if (oe.def(P[a]) && oe.def(P[b])) {
              CHECK(oe.cmp(P[a], P[b]) == ox.cmp(X[a], X[b]));
              ++n.alpha;
            }
            if (oe.def_other(P[a]) && oe.def_other(P[b])) CHECK(oe.cmp_other(P[a], P[b]) == ox.cmp_other(X[a], X[b]));
            CHECK_THROWS_AS(oe.sum(P[a], P[b]), std::logic_error);
          } else {
            if (oe.def(P[a]) && oe.def(P[b])) {
              CHECK(oe.sum(P[a], P[b]) == ox.sum(X[a], X[b]));
              ++n.sums;
            }
            if (oe.def_other(P[a]) && oe.def_other(P[b])) CHECK(oe.sum_other(P[a], P[b]) == ox.sum_other(X[a], X[b]));
            CHECK_THROWS_AS(oe.cmp(P[a], P[b]), std::logic_error);
          }
        }
        // The rows: A.1 (and A.2 on its line for every r), A.3, A.4 — the same verdicts.
        const auto le = seed::a1(oe, P[a], P[b]);
        const auto lx = seed::a1(ox, X[a], X[b]);
        REQUIRE(le.has_value() == lx.has_value());
        ++n.rows;
        if (le) {
          ++n.rows_held;
          for (std::size_t r = 0; r < P.size(); ++r) CHECK(seed::a2(oe, *le, P[r]) == seed::a2(ox, *lx, X[r]));
        }
        CHECK(seed::a3(oe, P[a], P[b]) == seed::a3(ox, X[a], X[b]));
        CHECK(seed::a4(oe, P[a], P[b]) == seed::a4(ox, X[a], X[b]));
        CHECK(seed::crossing<EF>(P[a], P[b]) == seed::crossing<XK>(X[a], X[b]));
      }
    }
  }
}

}  // namespace

TEST_CASE("EngineFrame equals the exact frame on every degenerate family: classes, comparisons, rows") {
  fuzz::Rng rng(11);
  Counts n;
  for (const auto& fam : fuzz::families()) {
    for (int rep = 0; rep < 6; ++rep) {
      const fuzz::Generated g = fuzz::generate(fam, rng, fuzz::GenOptions{});
      if (g.set.size() > 7) continue;  // the check is cubic in the wrenches
      CAPTURE(fam.name);
      const std::vector<Wrench> w = boundary_wrenches(g.set);
      const WrenchTable t(w);
      for (std::size_t i = 0; i < g.set.size(); ++i) check_anchor(w, t, i, n);
    }
  }
  for (const auto& s : {fuzz::grid_rectangle(1, 1, 2, Q(1, 2)), fuzz::grid_rectangle(1, 1, 1, Q(1))}) {
    const std::vector<Wrench> w = boundary_wrenches(s);
    const WrenchTable t(w);
    for (std::size_t i = 0; i < s.size(); ++i) check_anchor(w, t, i, n);
  }
  // The comparisons and rows were exercised, including the axis and rows that hold.
  CHECK(n.points > 500);
  CHECK(n.alpha > 1000);
  CHECK(n.sums > 1000);
  CHECK(n.vertical > 10);
  CHECK(n.rows_held > 10);
}

TEST_CASE("frame sign exactly on the plane t' = 0 and 2^-60 off it on both sides") {
  // Anchor wrenches w_0l, w_0r; the frame's t' row n; r = n × e has n·r = 0 exactly.
  const Wrench wl{Q(1), Q(2), Q(3)}, wr{Q(-2), Q(1), Q(1)};
  const auto frame = AnchorFrame::make(wl, wr);
  REQUIRE(frame);
  const Wrench n = frame->t_row();
  const Wrench on = cross(n, Wrench{Q(0), Q(0), Q(1)});
  const Q eps(1, mpz_class(1) << 60);
  const Wrench up = on + eps * n, down = on - eps * n;
  const WrenchTable t(std::vector<Wrench>{wl, wr, on, up, down, Wrench{Q(1), Q(0), Q(0)}});
  const auto row = t.frame_row(0, 1);
  CHECK(t.frame_sign(row, 2) == 0);
  CHECK(t.frame_sign(row, 3) == 1);
  CHECK(t.frame_sign(row, 4) == -1);
  // The same signs as the exact frame's classes.
  CHECK(frame->map(on).cls.sign == 0);
  CHECK(frame->map(up).cls.sign == 1);
  CHECK(frame->map(down).cls.sign == -1);
  // Far from the boundary the filter decides (no exact run).
  const std::uint64_t before = t.stats.exact;
  CHECK(t.frame_sign(row, 5) == sgn(dot(n, Wrench{Q(1), Q(0), Q(0)})));
  CHECK(t.stats.exact == before);
  CHECK(t.stats.exact > 0);  // the boundary cases ran exactly
}

TEST_CASE("dot sign (the Case (b) split's same-sense test) exactly at u·v = 0 and 2^-60 off it on both sides") {
  // v ⟂ u exactly, then tilted toward u and away from it by 2^-60 of u; and the parallel pairs
  // the engine asks about (w along ±w_il): same sense +1, opposite sense -1.
  const Wrench u{Q(1), Q(2), Q(3)};
  const Wrench on = cross(u, Wrench{Q(0), Q(0), Q(1)});
  const Q eps(1, mpz_class(1) << 60);
  const Wrench up = on + eps * u, down = on - eps * u;
  const WrenchTable t(std::vector<Wrench>{u, on, up, down, Q(3, 7) * u, Q(-5, 2) * u});
  CHECK(sgn(dot(u, on)) == 0);
  CHECK(t.dot_sign(0, 1) == 0);
  CHECK(t.dot_sign(0, 2) == 1);
  CHECK(t.dot_sign(0, 3) == -1);
  CHECK(t.dot_sign(2, 0) == 1);  // symmetric
  CHECK(t.dot_sign(0, 4) == 1);
  CHECK(t.dot_sign(0, 5) == -1);
  CHECK(t.dot_sign(4, 5) == -1);
  CHECK(t.parallel(0, 5));
  CHECK_FALSE(t.parallel(0, 2));
}

TEST_CASE("the double kernel's frame agrees with the exact one on integer grids") {
  for (const Q& mu : {Q(1), Q(1, 2)}) {
    const ContactSet s = fuzz::grid_rectangle(2, 1, 2, mu);
    const WrenchTable t(s);
    const fast::DoubleSigns d(s, fast::kDefaultTolerance);
    std::size_t compared = 0;
    for (std::size_t i = 0; i < s.size(); ++i) {
      if (!AnchorFrame::make(t.wrench(2 * i), t.wrench(2 * i + 1))) continue;
      const EngineFrame<WrenchTable> fe(t, 2 * i, 2 * i + 1);
      const EngineFrame<fast::DoubleSigns> fd(d, 2 * i, 2 * i + 1);
      for (std::size_t r = 0; r < 2 * s.size(); ++r) {
        if (r / 2 == i) continue;
        CHECK(fe.point(r).cls == fd.point(r).cls);
        ++compared;
      }
    }
    CHECK(compared > 100);
  }
}
