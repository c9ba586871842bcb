// The Ferrari–Canny epsilon (docs/quality.md): exact values where they are known by hand, the
// force-closure boundary and the threshold eps = r exactly and 2^-60 off both sides, degenerate
// hulls (coplanar wrenches, duplicate contacts, μ = 0), certified enclosures of algebraic values,
// and the hull path against the independent oracle and against is_force_closure / margin on every
// fuzz family (exact ones and their near- copies).
#include <doctest/doctest.h>

#include <cstdlib>
#include <stdexcept>

#include "cli_support.hpp"
#include "exactgrasp/exact/oracle.hpp"
#include "exactgrasp/exact/quality.hpp"
#include "exactgrasp/exact/wrench_table.hpp"
#include "exactgrasp/fuzz/generators.hpp"
#include "exactgrasp/verify/verify.hpp"

using namespace exactgrasp;

namespace {

Q two_pow(int e) {
  Q q = 1;
  for (int k = 0; k < (e < 0 ? -e : e); ++k) q *= e < 0 ? Q(1, 2) : Q(2);
  return q;
}

// Whether q is in lowest terms with a positive denominator.
bool canonical(const Q& q) {
  Q c = q;
  c.canonicalize();
  return c.get_num() == q.get_num() && c.get_den() == q.get_den();
}

// Contacts from (x, y, nx, ny, mu) rows.
ContactSet make_set(const std::vector<std::array<Q, 5>>& rows) {
  ContactSet s;
  s.source = "<test>";
  for (const auto& r : rows) s.contacts.push_back(contact_from_normal({r[0], r[1]}, {r[2], r[3]}, r[4]));
  return s;
}

// The antipodal pair of docs/quality.md's example: (0,0) and (2,y), normals ±x, μ = 1/2.
ContactSet pair_at(const Q& y) { return make_set({{0, 0, 1, 0, Q(1, 2)}, {2, y, -1, 0, Q(1, 2)}}); }

QualityParams params(QualityMetric m, ForceNormalisation n = ForceNormalisation::UnitNormal) {
  QualityParams p;
  p.metric = m;
  p.normalisation = n;
  return p;
}

// Every field of the hull path equals the oracle's (the facet aside: the oracle names none).
void check_agrees(const ContactSet& set, const Grasp& g, const QualityParams& p) {
  const Quality a = grasp_quality(set, g, p);
  const Quality b = grasp_quality_oracle(set, g, p);
  CHECK(a.fc == b.fc);
  CHECK(a.rational == b.rational);
  CHECK(a.eps2 == b.eps2);
  CHECK(a.lower == b.lower);
  CHECK(a.upper == b.upper);
  CHECK(a.eps.has_value() == b.eps.has_value());
  if (a.eps && b.eps) CHECK(*a.eps == *b.eps);
  CHECK(a.lower <= a.upper);
  for (const Q* x : {&a.lower, &a.upper, &a.eps2}) CHECK(canonical(*x));  // the project's invariant
  if (a.fc && a.rational) {
    // the closest facet: its plane at distance eps, every point on its inner side
    CHECK(a.offset * a.offset / dot(a.normal, a.normal) == a.eps2);
    CHECK(sgn(a.offset) > 0);
  }
}

}  // namespace

TEST_CASE("a symmetric antipodal pair: eps_L1 = 1/3 exactly, by both paths") {
  const ContactSet s = pair_at(0);
  QualityParams p = params(QualityMetric::L1);
  p.center = {1, 0};
  const Quality q = grasp_quality(s, {0, 1}, p);
  CHECK(q.fc);
  CHECK(q.rational);
  CHECK(q.eps2 == Q(1, 9));
  REQUIRE(q.eps);
  CHECK(*q.eps == Q(1, 3));
  CHECK(q.lower == Q(1, 3));
  CHECK(q.upper == Q(1, 3));
  CHECK(q.points == 4);
  check_agrees(s, {0, 1}, p);
  // the point names: L1 the boundary wrenches, Linf one summand per contact
  CHECK(quality_point_name({0, 1}, QualityMetric::L1, 3) == "w_1r");
  CHECK(quality_point_name({0, 4}, QualityMetric::Linf, 5, 1) == "w_1l+w_5r");
  CHECK(quality_point_name({0, 4}, QualityMetric::Linf, 1) == "0+w_4l");
}

TEST_CASE("the threshold eps = r exactly and 2^-60 off both sides") {
  const ContactSet s = pair_at(0);
  QualityParams p = params(QualityMetric::L1);
  p.center = {1, 0};
  const Q r(1, 3), d = two_pow(-60);
  const Quality q = grasp_quality(s, {0, 1}, p);
  CHECK(q.eps2 >= r * r);
  CHECK_FALSE(q.eps2 >= (r + d) * (r + d));
  CHECK(q.eps2 >= (r - d) * (r - d));
  // moving the centre off the symmetric point by 2^-60 lowers eps below 1/3 (both sides)
  for (int side : {-1, 1}) {
    p.center = {Q(1 + side * d), Q(0)};
    const Quality o = grasp_quality(s, {0, 1}, p);
    CHECK(o.fc);
    CHECK(o.eps2 < r * r);
    CHECK(o.eps2 > (r - d) * (r - d));
    check_agrees(s, {0, 1}, p);
  }
}

TEST_CASE("the force-closure boundary: eps = 0 on it, > 0 2^-60 inside, 0 2^-60 outside") {
  // The pair is FC iff the segment between the contacts is strictly inside both cones: |y| < 1.
  for (auto m : {QualityMetric::L1, QualityMetric::Linf}) {
    CAPTURE(metric_name(m));
    const QualityParams p = params(m);
    const Q d = two_pow(-60);
    const Quality on = grasp_quality(pair_at(1), {0, 1}, p);
    const Quality in = grasp_quality(pair_at(1 - d), {0, 1}, p);
    const Quality out = grasp_quality(pair_at(1 + d), {0, 1}, p);
    CHECK_FALSE(on.fc);
    CHECK(on.eps2 == 0);
    CHECK(on.upper == 0);
    CHECK(in.fc);
    CHECK(sgn(in.eps2) > 0);
    CHECK(in.eps2 < d);  // tiny: the ball is squeezed by the nearly flat hull
    CHECK_FALSE(out.fc);
    CHECK(out.eps2 == 0);
    for (const Q& y : std::vector<Q>{Q(1), Q(1 - d), Q(1 + d)}) check_agrees(pair_at(y), {0, 1}, p);
    // and fc agrees with the oracle of force closure
    for (const Q& y : std::vector<Q>{Q(1), Q(1 - d), Q(1 + d)}) {
      const WrenchTable t(pair_at(y));
      const std::uint32_t g[] = {0, 1};
      CHECK(grasp_quality(pair_at(y), {0, 1}, p).fc == is_force_closure(t, g));
    }
  }
}

TEST_CASE("degenerate hulls: coplanar wrenches, duplicate contacts, mu = 0") {
  for (auto m : {QualityMetric::L1, QualityMetric::Linf}) {
    CAPTURE(metric_name(m));
    const QualityParams p = params(m);
    // coplanar: every contact on the x axis with normal ±y: all torques along one plane
    const ContactSet flat = make_set({{0, 0, 0, 1, 1}, {1, 0, 0, 1, 1}, {2, 0, 0, -1, 1}});
    const Quality f = grasp_quality(flat, {0, 1, 2}, p);
    check_agrees(flat, {0, 1, 2}, p);
    CHECK(f.fc == is_force_closure(WrenchTable(flat), std::vector<std::uint32_t>{0, 1, 2}));
    // duplicate contacts: the same contact twice gives the pair's value
    const ContactSet dup = make_set({{0, 0, 1, 0, Q(1, 2)}, {2, 0, -1, 0, Q(1, 2)}, {2, 0, -1, 0, Q(1, 2)}});
    const Quality d3 = grasp_quality(dup, {0, 1, 2}, p);
    const Quality d2 = grasp_quality(dup, {0, 1}, p);
    CHECK(d3.fc);
    if (m == QualityMetric::L1) CHECK(d3.eps2 == d2.eps2);  // the same point set
    else CHECK(d3.eps2 > d2.eps2);                          // two fingers pushing: a larger sum
    check_agrees(dup, {0, 1, 2}, p);
    // mu = 0: three frictionless contacts are never FC in the plane; both edges are one point
    const ContactSet fl = make_set({{0, 0, 1, 0, 0}, {2, 0, -1, 0, 0}, {1, 1, 0, -1, 0}});
    const Quality z = grasp_quality(fl, {0, 1, 2}, p);
    CHECK_FALSE(z.fc);
    CHECK(z.eps2 == 0);
    check_agrees(fl, {0, 1, 2}, p);
    // four frictionless contacts can be FC: a box pinched on all four sides, off the centre lines
    const ContactSet box = make_set({{-1, Q(1, 2), 1, 0, 0}, {1, Q(-1, 3), -1, 0, 0},
                                     {Q(1, 2), 1, 0, -1, 0}, {Q(-1, 4), -1, 0, 1, 0}});
    const Quality b = grasp_quality(box, {0, 1, 2, 3}, p);
    CHECK(b.fc == is_force_closure(WrenchTable(box), std::vector<std::uint32_t>{0, 1, 2, 3}));
    check_agrees(box, {0, 1, 2, 3}, p);
  }
}

TEST_CASE("square roots: unit edges give a certified enclosure of an algebraic eps") {
  // Unit edges scale every force of pair_at(0) by 2/sqrt(5): eps = 2/(3 sqrt 5), eps² = 4/45.
  const ContactSet s = pair_at(0);
  QualityParams p = params(QualityMetric::L1, ForceNormalisation::UnitEdge);
  p.center = {1, 0};
  for (int digits : {0, 5, 20, 60}) {
    CAPTURE(digits);
    p.digits = digits;
    const Quality q = grasp_quality(s, {0, 1}, p);
    CHECK(q.fc);
    CHECK_FALSE(q.rational);
    CHECK_FALSE(q.eps);
    CHECK(q.lower * q.lower <= Q(4, 45));
    CHECK(q.upper * q.upper > Q(4, 45));
    Q width = 1;
    for (int k = 0; k < digits; ++k) width /= 10;
    CHECK(q.upper - q.lower == width);
    check_agrees(s, {0, 1}, p);
  }
  // the normal normalisation of a rational unit normal stays rational; of (1, 1) it does not
  const ContactSet tilted = make_set({{0, 0, 1, 1, Q(1, 2)}, {2, 2, -1, -1, Q(1, 2)}});
  const Quality t = grasp_quality(tilted, {0, 1}, params(QualityMetric::L1));
  CHECK_FALSE(t.rational);
  CHECK(t.fc);
  const Quality t0 = grasp_quality(tilted, {0, 1}, params(QualityMetric::L1, ForceNormalisation::None));
  CHECK(t0.rational);
  check_agrees(tilted, {0, 1}, params(QualityMetric::L1));
  // the torque scale max-radius: the largest contact distance from the centre, sqrt(8) here
  QualityParams mr = params(QualityMetric::Linf, ForceNormalisation::None);
  mr.max_radius = true;
  CHECK(max_radius_squared(tilted, mr.center) == 8);
  const Quality m = grasp_quality(tilted, {0, 1}, mr);
  CHECK_FALSE(m.rational);
  check_agrees(tilted, {0, 1}, mr);
}

TEST_CASE("parameters outside docs/quality.md are refused") {
  const ContactSet s = pair_at(0);
  QualityParams p = params(QualityMetric::L1);
  p.torque_scale = 0;
  CHECK_THROWS_AS(grasp_quality(s, {0, 1}, p), std::invalid_argument);
  p.torque_scale = -1;
  CHECK_THROWS_AS(grasp_quality(s, {0, 1}, p), std::invalid_argument);
  p.torque_scale = 1;
  p.digits = -1;
  CHECK_THROWS_AS(grasp_quality(s, {0, 1}, p), std::invalid_argument);
  p.digits = 20;
  CHECK_THROWS_AS(grasp_quality(s, {0, 2}, p), std::invalid_argument);
  // the torque scale divides the torque: rho = 2 halves every torque coordinate
  p.normalisation = ForceNormalisation::None;
  p.center = {1, 0};
  p.torque_scale = 2;
  const Quality q2 = grasp_quality(s, {0, 1}, p);
  CHECK(q2.fc);
  CHECK(q2.eps2 != Q(1, 9));
  check_agrees(s, {0, 1}, p);
}

TEST_CASE("every fuzz family: the hull path = the oracle, and eps > 0 iff FC (is_force_closure, margin)") {
  // 4 cases a family (2 under the sanitizers, where the hulls cost 10 times as much).
  std::size_t cases = cli_test::sanitized() ? 2 : 4;
  if (const char* e = std::getenv("EXACTGRASP_QUALITY_SEEDS")) cases = std::strtoul(e, nullptr, 10);
  fuzz::GenOptions o;
  o.max_n = 6;
  std::size_t fc = 0, not_fc = 0, algebraic = 0;
  for (const auto& fam : fuzz::families()) {
    CAPTURE(fam.name);
    for (std::size_t s = 0; s < cases; ++s) {
      fuzz::Rng rng(77 + s);
      const fuzz::Generated g = fuzz::generate(fam, rng, o);
      const ContactSet& set = g.set;
      const WrenchTable table(set);
      const std::size_t n = set.size();
      CAPTURE(s);
      // a few triples per case: the first, the last and one from the middle of the order
      std::vector<Grasp> triples;
      for (std::uint32_t i = 0; i < n; ++i)
        for (std::uint32_t j = i + 1; j < n; ++j)
          for (std::uint32_t k = j + 1; k < n; ++k) triples.push_back({i, j, k});
      std::vector<Grasp> picked;
      if (!triples.empty()) picked = {triples.front(), triples[triples.size() / 2], triples.back()};
      // and every FC triple of the case (at most 4), so that each family contributes FC grasps
      for (const auto& t : triples)
        if (picked.size() < 7 && is_force_closure(table, t)) picked.push_back(t);
      for (const auto& t : picked) {
        CAPTURE(t[0]);
        CAPTURE(t[1]);
        CAPTURE(t[2]);
        const bool is_fc = is_force_closure(table, t);
        CHECK(is_fc == (sgn(grasp_margin(set, t)) > 0));
        for (auto m : {QualityMetric::L1, QualityMetric::Linf}) {
          CAPTURE(metric_name(m));
          const QualityParams p = params(m, ForceNormalisation::None);
          check_agrees(set, t, p);
          CHECK(grasp_quality(set, t, p).fc == is_fc);
          (is_fc ? fc : not_fc)++;
        }
        // the algebraic path on one triple per case
        if (s == 0 && &t == &picked.back()) {
          const QualityParams p = params(QualityMetric::L1);
          const Quality a = grasp_quality(set, t, p);
          if (!a.rational) ++algebraic;
          CHECK(a.fc == is_fc);
          check_agrees(set, t, p);
        }
      }
    }
  }
  MESSAGE("fc " << fc << " not fc " << not_fc << " algebraic " << algebraic);
  CHECK(fc > 25 * cases);
  CHECK(not_fc > 25 * cases);
  CHECK(algebraic > 10);
}

TEST_CASE("exact comparisons of eps: thresholds at r and 2^-60 off, ties between algebraic values") {
  const ContactSet s = pair_at(0);
  QualityParams p = params(QualityMetric::L1);
  p.center = {1, 0};
  const Q r(1, 3), d = two_pow(-60);
  const Quality q = grasp_quality(s, {0, 1}, p);
  CHECK(q.exact.compare(r) == 0);
  CHECK(q.exact.compare(Q(r + d)) < 0);
  CHECK(q.exact.compare(Q(r - d)) > 0);
  CHECK(q.exact.compare(Q(-1)) > 0);
  // algebraic: eps = 2/(3 sqrt 5) against its own enclosure, and a tie with an equal value
  p.normalisation = ForceNormalisation::UnitEdge;
  const Quality a = grasp_quality(s, {0, 1}, p);
  CHECK(a.exact.compare(a.lower) > 0);
  CHECK(a.exact.compare(a.upper) < 0);
  CHECK(a.exact.compare(q.exact) < 0);  // 2/(3 sqrt 5) < 1/3
  CHECK(q.exact.compare(a.exact) > 0);
  // the mirrored pair (contacts listed the other way round in the set) has the same eps exactly
  const ContactSet m = make_set({{2, 0, -1, 0, Q(1, 2)}, {0, 0, 1, 0, Q(1, 2)}});
  const Quality b = grasp_quality(m, {0, 1}, p);
  CHECK(a.exact.compare(b.exact) == 0);
  CHECK(b.exact.compare(a.exact) == 0);
  // not FC compares as 0
  const Quality z = grasp_quality(pair_at(1), {0, 1}, p);
  CHECK(z.exact.compare(Q(0)) == 0);
  CHECK(a.exact.compare(z.exact) > 0);
}

TEST_CASE("ties between algebraic values: equal eps by one closest facet, decided without an Expr zero test") {
  // A generic set's FC triples share closest facets (a facet of two contacts' wrenches): such
  // pairs are equal; every comparison agrees with the enclosures and is antisymmetric.
  fuzz::GenOptions o;
  o.min_n = 14;
  o.max_n = 14;
  std::vector<Quality> qs;
  std::vector<ContactSet> sets;  // kept alive: the Qualities are compared after
  for (std::uint64_t seed = 1; qs.size() < 12 && seed < 40; ++seed) {
    fuzz::Rng rng(seed);
    sets.push_back(fuzz::generate(*fuzz::find_family("generic"), rng, o).set);
    const ContactSet& set = sets.back();
    const WrenchTable t(set);
    qs.clear();
    const auto n = static_cast<std::uint32_t>(set.size());
    for (std::uint32_t i = 0; i < n; ++i)
      for (std::uint32_t j = i + 1; j < n; ++j)
        for (std::uint32_t k = j + 1; k < n; ++k)
          if (is_force_closure(t, std::vector<std::uint32_t>{i, j, k})) qs.push_back(grasp_quality(set, {i, j, k}, QualityParams{}));
  }
  REQUIRE(qs.size() >= 12);
  std::size_t ties = 0;
  for (std::size_t a = 0; a < qs.size(); ++a)
    for (std::size_t b = 0; b < qs.size(); ++b) {
      CHECK_FALSE(qs[a].rational);
      const int c = qs[a].exact.compare(qs[b].exact);
      CHECK(c == -qs[b].exact.compare(qs[a].exact));
      if (c < 0) CHECK(qs[a].lower <= qs[b].upper);
      if (c > 0) CHECK(qs[a].upper >= qs[b].lower);
      if (c == 0) {
        CHECK(qs[a].lower == qs[b].lower);  // equal values have equal enclosures
        if (a != b) ++ties;
      }
    }
  MESSAGE(qs.size() << " FC triples, " << ties / 2 << " tied pairs");
  CHECK(ties > 0);
}
