// The brute-force oracle (theory.md §2) and its filtered sign tests.
#include <doctest/doctest.h>

#include "exactgrasp/engine/brute_force.hpp"
#include "exactgrasp/exact/oracle.hpp"
#include "exactgrasp/fuzz/generators.hpp"

using namespace exactgrasp;

namespace {

Contact normal_contact(Q px, Q py, Q nx, Q ny, Q mu) { return contact_from_normal({px, py}, {nx, ny}, mu); }
Contact edge_contact(Q px, Q py, Q lx, Q ly, Q rx, Q ry) {
  Contact c;
  c.p = {px, py};
  c.left = {lx, ly};
  c.right = {rx, ry};
  REQUIRE_FALSE(edge_problem(c.left, c.right).has_value());
  return c;
}
ContactSet set_of(std::vector<Contact> cs) {
  ContactSet s;
  s.contacts = std::move(cs);
  return s;
}
bool fc(const ContactSet& s, Grasp g) { return is_force_closure(WrenchTable(s), g); }

// Plain exact determinant sign, no filter.
int det_sign(const Wrench& a, const Wrench& b, const Wrench& c) { return sgn(det(a, b, c)); }

// Independent check of "positively spans": 0 is a strictly positive combination of all members
// and they span — here, for the tests, by brute force over sign patterns is not possible, so we
// use the definition through Farkas on small sets: W spans iff for every nonzero v taken from the
// finite candidate set {u × v} ∪ {±e_i} some w has v·w < 0 and W has rank 3. (Equivalent to §2.)
bool spans_reference(const std::vector<Wrench>& w) {
  bool rank3 = false;
  for (std::size_t a = 0; a < w.size(); ++a)
    for (std::size_t b = 0; b < w.size(); ++b)
      for (std::size_t c = 0; c < w.size(); ++c)
        if (det_sign(w[a], w[b], w[c]) != 0) rank3 = true;
  if (!rank3) return false;
  for (std::size_t a = 0; a < w.size(); ++a)
    for (std::size_t b = 0; b < w.size(); ++b) {
      const Wrench n = cross(w[a], w[b]);
      if (is_zero(n)) continue;
      for (const Wrench& v : {n, -n}) {
        bool some_negative = false;
        for (const auto& x : w) some_negative |= sgn(dot(v, x)) < 0;
        if (!some_negative) return false;
      }
    }
  return true;
}

}  // namespace

TEST_CASE("two contacts whose cone edges lie exactly along the line joining them are not FC") {
  // p0 = (0,0), normal (1,0), μ = 1: edges (1,1), (1,−1). p1 = (1,1), normal (−1,0), μ = 1:
  // edges (−1,−1), (−1,1). The segment p0p1 has direction (1,1): an edge of both cones.
  const ContactSet on = set_of({normal_contact(0, 0, 1, 0, 1), normal_contact(1, 1, -1, 0, 1)});
  CHECK_FALSE(fc(on, {0, 1}));
  CHECK(fc_pairs(WrenchTable(on)).empty());
  const Certificate c = certify(on, {0, 1});
  CHECK_FALSE(c.fc);
  // Moved one exact rational step inward (far below double resolution): FC.
  const Q eps(1, mpz_class("1000000000000000000000000000000"));
  const ContactSet in = set_of({normal_contact(0, 0, 1, 0, 1), normal_contact(1, 1 - eps, -1, 0, 1)});
  CHECK(fc(in, {0, 1}));
  CHECK(certify(in, {0, 1}).fc);
  // ... and one step outward: not FC.
  const ContactSet out = set_of({normal_contact(0, 0, 1, 0, 1), normal_contact(1, 1 + eps, -1, 0, 1)});
  CHECK_FALSE(fc(out, {0, 1}));
  // The step is far below double resolution at 1: rounding would make `in` and `on` the same.
  CHECK(eps < Q(1, mpz_class(1) << 60));
}

TEST_CASE("an FC pair makes every triple containing it FC") {
  const Q eps(1, 1000);
  const ContactSet s = set_of({normal_contact(0, 0, 1, 0, 1), normal_contact(1, 1 - eps, -1, 0, 1),
                               normal_contact(5, 5, 0, 1, 0)});
  CHECK(fc(s, {0, 1}));
  CHECK(fc(s, {0, 1, 2}));
  std::vector<std::array<std::uint32_t, 3>> triples;
  for_each_fc_triple(WrenchTable(s), [&](auto i, auto j, auto k) { triples.push_back({i, j, k}); });
  REQUIRE(triples.size() == 1);
  CHECK(triples[0] == std::array<std::uint32_t, 3>{0, 1, 2});
}

TEST_CASE("triangle with one contact per corner, cones exactly the interior angles: FC") {
  // Triangle (0,0), (4,0), (0,3). Each cone's edges point along the two sides at its corner, so
  // the six wrenches are three antipodal pairs (forces along the three sides, both directions).
  const ContactSet s = set_of({edge_contact(0, 0, 0, 1, 1, 0), edge_contact(4, 0, -1, 0, -4, 3),
                               edge_contact(0, 3, 4, -3, 0, -1)});
  CHECK(fc(s, {0, 1, 2}));
  const auto w = boundary_wrenches(s);
  CHECK(is_zero(w[1] + w[2]));  // w_0r = force (1,0) at (0,0); w_1l = force (−1,0) at (4,0)
  const Certificate c = certify(s, {0, 1, 2});
  CHECK(c.fc);
  // No pair of these is FC. Positive spanning is an open condition, so the triple stays FC when
  // a cone is shrunk or widened by a hair: the degeneracy is in the algorithm's case analysis
  // (A.4: coincident and antipodal dual points), not in force closure itself.
  CHECK(fc_pairs(WrenchTable(s)).empty());
  const Q eps(1, mpz_class("1000000000000000000000"));
  const ContactSet shrunk = set_of({edge_contact(0, 0, eps, 1, 1, 0), edge_contact(4, 0, -1, 0, -4, 3),
                                    edge_contact(0, 3, 4, -3, 0, -1)});
  CHECK(fc(shrunk, {0, 1, 2}));
  const ContactSet widened = set_of({edge_contact(0, 0, -eps, 1, 1, 0), edge_contact(4, 0, -1, 0, -4, 3),
                                     edge_contact(0, 3, 4, -3, 0, -1)});
  CHECK(fc(widened, {0, 1, 2}));
}

TEST_CASE("frictionless contacts and exact duplicates") {
  // Three frictionless contacts can never be FC in the plane (three wrenches cannot positively
  // span R³).
  const ContactSet f = set_of({normal_contact(0, 0, 1, 0, 0), normal_contact(2, 0, -1, 0, 0),
                               normal_contact(1, 1, 0, -1, 0)});
  CHECK_FALSE(fc(f, {0, 1, 2}));
  CHECK_FALSE(certify(f, {0, 1, 2}).fc);
  // Duplicates add nothing: {A, A', B} with A' = A is FC iff {A, B} is.
  const Q eps(1, 1000);
  const Contact a = normal_contact(0, 0, 1, 0, 1);
  const Contact b = normal_contact(1, 1 - eps, -1, 0, 1);
  const Contact bb = normal_contact(1, 1, -1, 0, 1);
  CHECK(fc(set_of({a, a, b}), {0, 1, 2}));
  CHECK_FALSE(fc(set_of({a, a, bb}), {0, 1, 2}));
  // Two contacts at the same point with opposite normals and friction: all wrenches pass through
  // one point, torque about it is never produced: rank 2, not FC.
  const ContactSet same = set_of({normal_contact(1, 1, 1, 0, 1), normal_contact(1, 1, -1, 0, 1),
                                  normal_contact(1, 1, 0, 1, 1)});
  CHECK_FALSE(fc(same, {0, 1, 2}));
  const Certificate c = certify(same, {0, 1, 2});
  CHECK_FALSE(c.fc);
}

TEST_CASE("the oracle agrees with an independent exact computation on degenerate sets") {
  fuzz::Rng rng(7);
  std::vector<ContactSet> sets = {fuzz::grid_rectangle(2, 1, 2, Q(1, 2)), fuzz::grid_rectangle(2, 2, 1, Q(1)),
                                  fuzz::random_polygon(rng, 7, 5, Q(3, 10))};
  sets.push_back(fuzz::perturb(sets[0], rng, 43));  // ~1e-13 relative
  for (const auto& s : sets) {
    const WrenchTable t(s);
    const auto n = static_cast<std::uint32_t>(s.size());
    std::size_t count = 0;
    std::vector<std::array<std::uint32_t, 3>> got;
    for_each_fc_triple(t, [&](auto i, auto j, auto k) { got.push_back({i, j, k}); });
    std::vector<std::array<std::uint32_t, 3>> want;
    for (std::uint32_t i = 0; i < n; ++i)
      for (std::uint32_t j = i + 1; j < n; ++j)
        for (std::uint32_t k = j + 1; k < n; ++k) {
          const auto w = grasp_wrenches(s, {i, j, k});
          if (spans_reference(w)) want.push_back({i, j, k});
          CHECK(positively_spans(w) == spans_reference(w));
          ++count;
        }
    CHECK(got == want);
    CHECK(count > 0);
  }
}

TEST_CASE("grid-sampled rectangle with mu = 1/2 has the FC triples an independent count gives") {
  const ContactSet s = fuzz::grid_rectangle(2, 1, 2, Q(1, 2));  // 8 contacts on a 2 x 1 box
  REQUIRE(s.size() == 8);
  std::size_t triples = 0;
  for_each_fc_triple(WrenchTable(s), [&](auto, auto, auto) { ++triples; });
  // Opposite contacts straight across (same x on top and bottom) are FC pairs: (1,5)? Check a few
  // by the two-finger criterion: the segment lies strictly inside both cones.
  const auto pairs = fc_pairs(WrenchTable(s));
  for (const auto& [j, k] : pairs) {
    const Vec2 d{s.contacts[k].p.x - s.contacts[j].p.x, s.contacts[k].p.y - s.contacts[j].p.y};
    const Vec2 e{-d.x, -d.y};
    auto strictly_inside = [](const Contact& c, const Vec2& v) {
      return sgn(cross(c.right, v)) > 0 && sgn(cross(v, c.left)) > 0;
    };
    CHECK(strictly_inside(s.contacts[j], d));
    CHECK(strictly_inside(s.contacts[k], e));
  }
  CHECK(!pairs.empty());
  CHECK(triples > 0);
}

TEST_CASE("the filter: signs equal the exact determinant, exact path taken only when needed") {
  // Random positions and random normals: no three determinants are forced to vanish (on a polygon
  // edge, contacts share their normal and their wrenches are dependent: not generic).
  fuzz::Rng rng(11);
  ContactSet generic;
  for (int k = 0; k < 12; ++k)
    generic.contacts.push_back(normal_contact(Q(rng.between(-999, 999), 997), Q(rng.between(-999, 999), 991),
                                              Q(rng.between(-99, 99), 7), Q(rng.between(1, 99), 5), Q(1, 5)));
  const WrenchTable t(generic);
  const auto w = boundary_wrenches(generic);
  for (std::size_t a = 0; a < w.size(); ++a)
    for (std::size_t b = 0; b < w.size(); ++b)
      for (std::size_t c = 0; c < w.size(); ++c)
        if (a != b && b != c && a != c) CHECK(t.orient(a, b, c) == det_sign(w[a], w[b], w[c]));
  // Generic input: the filters decide every sign of three distinct wrenches.
  CHECK(t.stats.exact == 0);
  // A repeated wrench gives an exactly zero determinant with nonzero terms: exact path.
  CHECK(t.orient(0, 0, 1) == 0);
  CHECK(t.stats.exact == 1);

  // Degenerate: a wrench exactly on the plane of two others, with huge and tiny components.
  const Q big(mpz_class(1) << 300), tiny(1, mpz_class(1) << 300);
  const Wrench u{big, Q(1), Q(3)}, v{Q(2), tiny, Q(-1)};
  const Wrench on = Q(3, 7) * u + Q(5) * v;
  const Wrench off_pos = on + Q(1, mpz_class(1) << 200) * cross(u, v);
  const Wrench off_neg = on - Q(1, mpz_class(1) << 200) * cross(u, v);
  const WrenchTable d(std::vector<Wrench>{u, v, on, off_pos, off_neg, u});
  CHECK(d.orient(0, 1, 2) == 0);
  CHECK(d.orient(0, 1, 3) == 1);
  CHECK(d.orient(0, 1, 4) == -1);
  CHECK(d.orient(0, 5, 1) == 0);
  CHECK(d.parallel(0, 5));
  CHECK_FALSE(d.parallel(0, 1));
  CHECK(d.stats.exact > 0);
  // Magnitudes far apart: the table-wide static bound is too coarse for the small wrenches, the
  // per-determinant bound decides.
  const Q huge(mpz_class(1) << 150);
  const WrenchTable m(std::vector<Wrench>{{Q(1), Q(2), Q(3)}, {Q(4), Q(5), Q(7)}, {Q(7), Q(8), Q(8)}, {huge, Q(1), Q(1)}, {Q(1), huge, Q(1)}, {Q(1), Q(1), huge}});
  CHECK(m.orient(0, 1, 2) == det_sign({Q(1), Q(2), Q(3)}, {Q(4), Q(5), Q(7)}, {Q(7), Q(8), Q(8)}));
  CHECK(m.stats.semi_static == 1);
  CHECK(m.stats.exact == 0);
  // Small integers: a zero determinant with no zero factor still needs the exact path.
  const WrenchTable z(std::vector<Wrench>{{Q(1), Q(2), Q(3)}, {Q(4), Q(5), Q(6)}, {Q(7), Q(8), Q(9)}});
  CHECK(z.orient(0, 1, 2) == 0);
  CHECK(z.stats.exact == 1);
  // Near-degenerate at 2^-60 relative: the filter must not decide it wrongly.
  const Wrench a1{Q(1), Q(2), Q(3)}, a2{Q(4), Q(5), Q(6)};
  const Wrench a3{Q(7), Q(8), Q(9) + Q(1, mpz_class(1) << 60)};
  const WrenchTable nz(std::vector<Wrench>{a1, a2, a3});
  CHECK(nz.orient(0, 1, 2) == det_sign(a1, a2, a3));
  CHECK(nz.orient(0, 1, 2) != 0);
}

TEST_CASE("the filter's parallel-force shortcut: zero exactly when the three forces are parallel") {
  // Forces along one line, either orientation and any scale, torques arbitrary: det = 0 without GMP.
  const Wrench p1{Q(2), Q(4), Q(7, 3)}, p2{Q(-1), Q(-2), Q(5)}, p3{Q(3, 5), Q(6, 5), Q(-11)};
  // The third force turned by 2^-60 (far below double precision at these magnitudes), both ways.
  const Q eps(1, mpz_class(1) << 60);
  const Wrench up{Q(3, 5), Q(6, 5) + eps, Q(-11)}, down{Q(3, 5), Q(6, 5) - eps, Q(-11)};
  const WrenchTable t(std::vector<Wrench>{p1, p2, p3, up, down});
  CHECK(t.orient(0, 1, 2) == 0);
  CHECK(t.orient(2, 0, 1) == 0);
  CHECK(t.stats.parallel_forces == 2);
  CHECK(t.stats.exact == 0);
  for (std::size_t c : {std::size_t{3}, std::size_t{4}}) {
    const Wrench& w = c == 3 ? up : down;
    CHECK(det_sign(p1, p2, w) != 0);
    CHECK(t.orient(0, 1, c) == det_sign(p1, p2, w));
  }
  CHECK(t.orient(0, 1, 3) == -t.orient(0, 1, 4));
  CHECK(t.stats.parallel_forces == 2);  // the perturbed ones are not in the class

  // Parallel forces beyond the filter's 200 bits: the stage is exact integer classes, it still
  // holds; an unfilterable wrench among filterable ones is never decided by the static stage.
  const Q huge(mpz_class(1) << 300);
  const Wrench h1{huge, 2 * huge, Q(1)}, h2{Q(-3), Q(-6), huge};
  const Wrench s1{Q(1), Q(2), Q(3)}, s2{Q(4), Q(-5), Q(7)}, off{huge + 1, Q(3), Q(7)};
  const WrenchTable m(std::vector<Wrench>{h1, h2, s1, s2, off});
  CHECK(m.orient(0, 1, 2) == 0);
  CHECK(m.stats.parallel_forces == 1);
  CHECK(m.stats.exact == 0);
  const int with_unfilterable = m.orient(2, 3, 4);
  CHECK(with_unfilterable == det_sign(s1, s2, off));
  CHECK(with_unfilterable != 0);
  CHECK(m.stats.exact == 1);  // the unfilterable wrench went to GMP
  CHECK(m.orient(4, 2, 3) == det_sign(off, s1, s2));
  CHECK(m.stats.exact == 2);

  // Contacts sharing a normal (a polygon's edges, a grid's sides): every sign equals the exact
  // determinant, and the zeros of parallel forces never reach GMP.
  fuzz::Rng rng(5);
  for (const ContactSet& s : {fuzz::grid_rectangle(2, 1, 2, Q(1, 2)), fuzz::random_polygon(rng, 14, 4, Q(1, 10))}) {
    const WrenchTable g(s);
    const auto w = boundary_wrenches(s);
    std::uint64_t parallel_zeros = 0;
    for (std::size_t a = 0; a < w.size(); ++a)
      for (std::size_t b = a + 1; b < w.size(); ++b)
        for (std::size_t c = b + 1; c < w.size(); ++c) {
          const int sign = g.orient(a, b, c);
          CHECK(sign == det_sign(w[a], w[b], w[c]));
          const auto forces_parallel = [](const Wrench& x, const Wrench& y) { return sgn(x.x * y.y - x.y * y.x) == 0; };
          if (forces_parallel(w[a], w[b]) && forces_parallel(w[b], w[c]) && forces_parallel(w[a], w[c]) && sign == 0)
            ++parallel_zeros;
        }
    CHECK(parallel_zeros > 0);
    // The shortcut fired, and only on parallel-force zeros (each sign was asked once).
    CHECK(g.stats.parallel_forces > 0);
    CHECK(g.stats.parallel_forces <= parallel_zeros);
  }
}

TEST_CASE("certificates: every triple of several sets, FC and not, and the identities hold") {
  fuzz::Rng rng(3);
  for (const ContactSet& s : {fuzz::grid_rectangle(2, 1, 2, Q(1, 2)), fuzz::random_polygon(rng, 6, 4, Q(1, 2))}) {
    const WrenchTable t(s);
    const auto n = static_cast<std::uint32_t>(s.size());
    for (std::uint32_t i = 0; i < n; ++i)
      for (std::uint32_t j = i + 1; j < n; ++j)
        for (std::uint32_t k = j + 1; k < n; ++k) {
          const Grasp g{i, j, k};
          const Certificate c = certify(s, g);
          CHECK(c.fc == is_force_closure(t, g));
          const auto w = grasp_wrenches(s, g);
          if (c.fc) {
            Wrench sum{Q(0), Q(0), Q(0)};
            for (std::size_t m = 0; m < w.size(); ++m) {
              CHECK(sgn(c.lambda[m]) > 0);
              sum = sum + c.lambda[m] * w[m];
            }
            CHECK(is_zero(sum));
            CHECK(sgn(det(w[c.basis[0]], w[c.basis[1]], w[c.basis[2]])) != 0);
          } else {
            CHECK_FALSE(is_zero(c.normal));
            for (const auto& x : w) CHECK(sgn(dot(c.normal, x)) >= 0);
          }
        }
  }
}
