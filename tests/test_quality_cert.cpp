// Quality certificates (docs/quality.md "Certificates"): certify --quality's certificates pass the
// checker's core (proofcheck/quality_core.c) on every fuzz family and on degenerate hulls, every
// tampering fails, claims are decided exactly on eps² and 2^-60 off both sides, and both command-line
// checkers (exactgrasp check --quality, exactgrasp-check --quality) agree on the verdicts.
#include <doctest/doctest.h>

#include <cstdlib>
#include <sstream>

#include "cli_support.hpp"
#include "quality_core.h"
#include "exactgrasp/exact/quality.hpp"
#include "exactgrasp/exact/wrench_table.hpp"
#include "exactgrasp/exact/oracle.hpp"
#include "exactgrasp/fuzz/generators.hpp"
#include "exactgrasp/verify/prover.hpp"

using namespace exactgrasp;

namespace {

Q two_pow(int e) {
  Q q = 1;
  for (int k = 0; k < (e < 0 ? -e : e); ++k) q = e < 0 ? Q(q / 2) : Q(q * 2);
  return q;
}

QualityParams params(QualityMetric m, ForceNormalisation n = ForceNormalisation::None) {
  QualityParams p;
  p.metric = m;
  p.normalisation = n;
  return p;
}

struct Verdict {
  int code = -1;
  std::string why;
};

// One certificate line (without "e ") through the checker's core, with the parameters and the
// claim given here (as a user gives them on the command line).
Verdict core_check(const ContactSet& set, std::size_t arity, const QualityParams& p, int claim, const Q& value,
                   const std::string& fields) {
  const Q one = 1;
  egq* q = egq_new(set.size(), static_cast<unsigned>(arity), p.metric == QualityMetric::L1 ? EGQ_L1 : EGQ_LINF,
                   p.normalisation == ForceNormalisation::None ? EGQ_NONE : p.normalisation == ForceNormalisation::UnitEdge ? EGQ_EDGE : EGQ_NORMAL,
                   p.center.x.get_mpq_t(), p.center.y.get_mpq_t(), p.max_radius ? one.get_mpq_t() : p.torque_scale.get_mpq_t(),
                   p.max_radius, claim, value.get_mpq_t());
  REQUIRE(q);
  for (std::size_t i = 0; i < set.size(); ++i) {
    const Contact& c = set.contacts[i];
    const Q six[6] = {c.p.x, c.p.y, c.left.x, c.left.y, c.right.x, c.right.y};
    mpq_t raw[6];
    for (int k = 0; k < 6; ++k) *raw[k] = *six[k].get_mpq_t();  // views, read only
    egq_contact(q, i, raw[0]);
  }
  Verdict v;
  if (const char* unready = egq_ready(q)) {
    v = {EGQ_UNUSABLE, unready};
  } else {
    std::string text = fields;
    const char* why = nullptr;
    v.code = egq_line(q, text.data(), &why);
    v.why = why ? why : "";
  }
  egq_free(q);
  return v;
}

// The line's fields after "e ".
std::string fields_of(const Grasp& g, const QualityCertificate& c) { return quality_certificate_line(g, c).substr(2); }

// A set whose triple {0, 1, 2} is FC with eps² = 1/14 (L1) and 4/21 (Linf), normalise none: box5's.
ContactSet box5() {
  ContactSet s;
  for (const auto& [p, n] : std::vector<std::pair<Vec2, Vec2>>{{{1, 0}, {0, 1}}, {{3, 0}, {0, 1}}, {{2, 2}, {0, -1}},
                                                              {{0, 1}, {1, 0}}, {{4, 1}, {-1, 0}}})
    s.contacts.push_back(contact_from_normal(p, n, Q(1, 2)));
  return s;
}

}  // namespace

TEST_CASE("a claim of eps² exactly holds, 2^-60-relative above fails, below holds as a lower bound only") {
  const ContactSet s = box5();
  for (auto m : {QualityMetric::L1, QualityMetric::Linf}) {
    CAPTURE(metric_name(m));
    const QualityParams p = params(m);
    const QualityCertificate c = quality_certificate(s, {0, 1, 2}, p);
    const Q e = c.eps2;
    CHECK(e == (m == QualityMetric::L1 ? Q(1, 14) : Q(4, 21)));
    CHECK(e == grasp_quality(s, {0, 1, 2}, p).eps2);
    const std::string f = fields_of({0, 1, 2}, c);
    const Q above = e * (1 + two_pow(-60)), below = e * (1 - two_pow(-60));
    CHECK(core_check(s, 3, p, EGQ_EQUAL, e, f).code == EGQ_HOLDS);
    CHECK(core_check(s, 3, p, EGQ_AT_LEAST, e, f).code == EGQ_HOLDS);
    CHECK(core_check(s, 3, p, EGQ_AT_MOST, e, f).code == EGQ_HOLDS);
    // above: neither equal nor at least; at most holds
    const Verdict va = core_check(s, 3, p, EGQ_EQUAL, above, f);
    CHECK(va.code == EGQ_FAILS);
    CHECK(cli_test::contains(va.why, "less than the claimed"));
    CHECK(cli_test::contains(va.why, "facet "));  // names the facet that is closer than claimed
    CHECK(core_check(s, 3, p, EGQ_AT_LEAST, above, f).code == EGQ_FAILS);
    CHECK(core_check(s, 3, p, EGQ_AT_MOST, above, f).code == EGQ_HOLDS);
    // below: at least holds, equal and at most fail (naming the upper plane)
    CHECK(core_check(s, 3, p, EGQ_AT_LEAST, below, f).code == EGQ_HOLDS);
    const Verdict vb = core_check(s, 3, p, EGQ_EQUAL, below, f);
    CHECK(vb.code == EGQ_FAILS);
    CHECK(cli_test::contains(vb.why, "the upper plane"));
    CHECK(core_check(s, 3, p, EGQ_AT_MOST, below, f).code == EGQ_FAILS);
    // the line's own eps² 2^-60 off: above, no facet proves it; below, the upper plane does not
    QualityCertificate hi = c, lo = c;
    hi.eps2 = above;
    lo.eps2 = below;
    const Verdict vh = core_check(s, 3, p, EGQ_AT_LEAST, 0, fields_of({0, 1, 2}, hi));
    CHECK(vh.code == EGQ_FAILS);
    CHECK(cli_test::contains(vh.why, "< the line's eps^2"));
    const Verdict vl = core_check(s, 3, p, EGQ_AT_LEAST, 0, fields_of({0, 1, 2}, lo));
    CHECK(vl.code == EGQ_FAILS);
    CHECK(cli_test::contains(vl.why, "the upper plane is at distance^2"));
  }
}

TEST_CASE("every tampering of a certificate fails: facets dropped, duplicated, flipped, re-indexed; planes shifted") {
  const ContactSet s = box5();
  for (auto m : {QualityMetric::L1, QualityMetric::Linf}) {
    CAPTURE(metric_name(m));
    const QualityParams p = params(m);
    const Grasp g{0, 1, 2};
    const QualityCertificate c = quality_certificate(s, g, p);
    const std::size_t points = m == QualityMetric::L1 ? 6 : 27;
    REQUIRE(c.facets.size() >= 4);
    const auto fails = [&](const QualityCertificate& t) { return core_check(s, 3, p, EGQ_AT_LEAST, 0, fields_of(g, t)); };
    std::size_t tampered = 0;
    for (std::size_t f = 0; f < c.facets.size(); ++f) {
      CAPTURE(f);
      QualityCertificate t = c;  // dropped: the surface is open
      t.facets.erase(t.facets.begin() + static_cast<std::ptrdiff_t>(f));
      const Verdict d = fails(t);
      CHECK(d.code == EGQ_FAILS);
      CHECK(cli_test::contains(d.why, "no closed surface"));
      t = c;  // duplicated: a directed edge twice
      t.facets.push_back(c.facets[f]);
      CHECK(fails(t).code == EGQ_FAILS);
      t = c;  // flipped: inward, so not supporting
      std::swap(t.facets[f][1], t.facets[f][2]);
      const Verdict fl = fails(t);
      CHECK(fl.code == EGQ_FAILS);
      CHECK(cli_test::contains(fl.why, "not a supporting plane"));
      t = c;  // rotated: the same triangle, still valid (no tampering)
      std::rotate(t.facets[f].begin(), t.facets[f].begin() + 1, t.facets[f].end());
      CHECK(fails(t).code == EGQ_HOLDS);
      for (std::size_t k = 0; k < 3; ++k)
        for (std::size_t v = 0; v < points; ++v) {  // every other point index in every position
          if (v == c.facets[f][k]) continue;
          t = c;
          t.facets[f][k] = v;
          CHECK(fails(t).code == EGQ_FAILS);
          ++tampered;
        }
    }
    CHECK(tampered == c.facets.size() * 3 * (points - 1));
    // a facet replaced by a triangle that is not a face of the hull (three hull vertices of no facet)
    QualityCertificate t = c;
    bool replaced = false;
    for (std::size_t a = 0; a < points && !replaced; ++a)
      for (std::size_t b = 0; b < points && !replaced; ++b)
        for (std::size_t d = 0; d < points && !replaced; ++d) {
          if (a == b || b == d || a == d) continue;
          bool face = false;
          for (const auto& f : c.facets)
            for (int r = 0; r < 3; ++r)
              face |= f[static_cast<std::size_t>(r)] == a && f[static_cast<std::size_t>((r + 1) % 3)] == b &&
                      f[static_cast<std::size_t>((r + 2) % 3)] == d;
          if (face) continue;
          t.facets[0] = {a, b, d};
          replaced = true;
        }
    REQUIRE(replaced);
    CHECK(fails(t).code == EGQ_FAILS);
    // no facets at all for eps² > 0
    t = c;
    t.facets.clear();
    CHECK(cli_test::contains(fails(t).why, "no facets"));
    // the upper plane shifted out (H + 1: its distance exceeds eps²) or in (H - 1: points beyond it)
    t = c;
    t.offset += 1;
    CHECK(cli_test::contains(fails(t).why, "the upper plane is at distance^2"));
    t = c;
    t.offset -= 1;
    CHECK(cli_test::contains(fails(t).why, "point"));
    t = c;
    t.normal[0] += 1;
    CHECK(fails(t).code == EGQ_FAILS);
    t = c;
    t.normal = {0, 0, 0};
    CHECK(cli_test::contains(fails(t).why, "normal is zero"));
    t = c;
    t.offset = -t.offset;
    CHECK(fails(t).code == EGQ_FAILS);
  }
}

TEST_CASE("a certificate checked under other parameters than it was made for fails (metric, center, torque scale, normalisation)") {
  const ContactSet s = box5();
  const Grasp g{0, 1, 2};
  for (auto m : {QualityMetric::L1, QualityMetric::Linf}) {
    const QualityParams p = params(m);
    const QualityCertificate c = quality_certificate(s, g, p);
    const std::string f = fields_of(g, c);
    std::vector<QualityParams> others;
    QualityParams o = p;
    o.metric = m == QualityMetric::L1 ? QualityMetric::Linf : QualityMetric::L1;
    others.push_back(o);
    o = p;
    o.center = {Q(1), Q(0)};
    others.push_back(o);
    o = p;
    o.center = {Q(0), two_pow(-60)};
    others.push_back(o);
    o = p;
    o.torque_scale = 2;
    others.push_back(o);
    o = p;
    o.torque_scale = 1 + two_pow(-60);
    others.push_back(o);
    o = p;
    o.normalisation = ForceNormalisation::UnitNormal;  // box5's normals are unit: the same wrenches, it holds
    CHECK(core_check(s, 3, o, EGQ_EQUAL, c.eps2, f).code == EGQ_HOLDS);
    o.normalisation = ForceNormalisation::UnitEdge;
    CHECK(core_check(s, 3, o, EGQ_EQUAL, c.eps2, f).code == EGQ_UNUSABLE);  // |edge|² = 5/4: irrational
    for (const auto& x : others) {
      CAPTURE(quality_parameters_text(x));
      CAPTURE(metric_name(x.metric));
      const Verdict v = core_check(s, 3, x, EGQ_AT_LEAST, 0, f);
      CHECK(v.code != EGQ_HOLDS);
    }
  }
}

TEST_CASE("degenerate hulls: coplanar wrenches, duplicate contacts, mu = 0, rank-deficient: eps = 0 or exact, certified") {
  std::vector<std::pair<std::string, ContactSet>> sets;
  ContactSet co;  // every contact at the origin: every torque is 0, the wrenches coplanar
  for (const Vec2& n : {Vec2{0, 1}, Vec2{1, 0}, Vec2{-1, -1}}) co.contacts.push_back(contact_from_normal({0, 0}, n, Q(1, 2)));
  sets.emplace_back("coplanar", co);
  ContactSet dup;  // an antipodal pair (FC) and a copy of one of its contacts: duplicate points
  dup.contacts.push_back(contact_from_normal({0, 0}, {1, 0}, Q(1, 2)));
  dup.contacts.push_back(contact_from_normal({2, 0}, {-1, 0}, Q(1, 2)));
  dup.contacts.push_back(contact_from_normal({2, 0}, {-1, 0}, Q(1, 2)));
  sets.emplace_back("duplicate", dup);
  ContactSet mu0;  // frictionless: three contacts never close a planar grasp
  for (const auto& [p, n] : std::vector<std::pair<Vec2, Vec2>>{{{0, 0}, {1, 0}}, {{2, 0}, {-1, 0}}, {{1, 1}, {0, -1}}})
    mu0.contacts.push_back(contact_from_normal(p, n, Q(0)));
  sets.emplace_back("mu0", mu0);
  ContactSet same;  // one contact three times: two distinct points (rank 1)
  for (int k = 0; k < 3; ++k) same.contacts.push_back(contact_from_normal({1, 1}, {0, 1}, Q(0)));
  sets.emplace_back("rank1", same);
  ContactSet line;  // contacts on a line with parallel normals: rank-deficient wrenches
  for (int k = 0; k < 3; ++k) line.contacts.push_back(contact_from_normal({k, 0}, {0, 1}, Q(1)));
  sets.emplace_back("parallel", line);
  std::size_t fc = 0;
  for (const auto& [name, set] : sets) {
    for (auto m : {QualityMetric::L1, QualityMetric::Linf}) {
      CAPTURE(name);
      CAPTURE(metric_name(m));
      const QualityParams p = params(m);
      const Quality q = grasp_quality(set, {0, 1, 2}, p);
      const QualityCertificate c = quality_certificate(set, {0, 1, 2}, p);
      CHECK(c.eps2 == q.eps2);
      fc += q.fc;
      if (!q.fc) CHECK(c.facets.empty());
      const std::string f = fields_of({0, 1, 2}, c);
      CHECK(core_check(set, 3, p, EGQ_EQUAL, c.eps2, f).code == EGQ_HOLDS);
      CHECK(core_check(set, 3, p, EGQ_AT_LEAST, c.eps2 + two_pow(-60), f).code == EGQ_FAILS);
      if (q.fc) continue;
      // eps = 0: the upper plane passes through the origin; lifting it off fails
      CHECK(sgn(c.offset) == 0);
      QualityCertificate t = c;
      t.offset = 1;
      CHECK(core_check(set, 3, p, EGQ_AT_MOST, 0, fields_of({0, 1, 2}, t)).code == EGQ_FAILS);
    }
  }
  CHECK(fc == 2);  // the duplicate set's L1 and Linf
}

TEST_CASE("irrational wrenches: no certificate, the contact named; max-radius rational and irrational") {
  ContactSet s;  // contact 1's normal (1, 1) has an irrational length
  s.contacts.push_back(contact_from_normal({0, 0}, {1, 0}, Q(1, 2)));
  s.contacts.push_back(contact_from_normal({2, 0}, {-1, -1}, Q(1, 2)));
  s.contacts.push_back(contact_from_normal({1, 2}, {0, -1}, Q(1, 2)));
  QualityParams p = params(QualityMetric::L1, ForceNormalisation::UnitNormal);
  try {
    quality_certificate(s, {0, 1, 2}, p);
    FAIL("no error");
  } catch (const QualityNotRational& e) {
    CHECK(e.contact == 1);
  }
  const QualityCertificate none = quality_certificate(s, {0, 1, 2}, params(QualityMetric::L1));
  const Verdict v = core_check(s, 3, p, EGQ_AT_LEAST, 0, fields_of({0, 1, 2}, none));
  CHECK(v.code == EGQ_UNUSABLE);
  CHECK(cli_test::contains(v.why, "contact 1:"));
  // max-radius: rho² = the largest squared distance from the center to a contact
  p = params(QualityMetric::L1);
  p.max_radius = true;
  p.center = {Q(1), Q(2)};  // distances² 5, 5, 0: irrational
  CHECK_THROWS_AS(quality_certificate(s, {0, 1, 2}, p), QualityNotRational);
  CHECK(core_check(s, 3, p, EGQ_AT_LEAST, 0, fields_of({0, 1, 2}, none)).code == EGQ_UNUSABLE);
  ContactSet r;  // contacts at distance 5 from the origin (3-4-5): rho = 5
  r.contacts.push_back(contact_from_normal({3, 4}, {-3, -4}, Q(1, 2)));
  r.contacts.push_back(contact_from_normal({-3, -4}, {3, 4}, Q(1, 2)));
  r.contacts.push_back(contact_from_normal({4, -3}, {-4, 3}, Q(1, 2)));
  p.center = {Q(0), Q(0)};
  const QualityCertificate c = quality_certificate(r, {0, 1, 2}, p);
  CHECK(c.eps2 == grasp_quality(r, {0, 1, 2}, p).eps2);
  CHECK(core_check(r, 3, p, EGQ_EQUAL, c.eps2, fields_of({0, 1, 2}, c)).code == EGQ_HOLDS);
  QualityParams five = params(QualityMetric::L1);
  five.torque_scale = 5;
  CHECK(core_check(r, 3, five, EGQ_EQUAL, c.eps2, fields_of({0, 1, 2}, c)).code == EGQ_HOLDS);  // the same rho
}

TEST_CASE("every fuzz family: certify's certificates equal grasp_quality and pass the checker's core, L1 and Linf") {
  std::size_t cases = cli_test::sanitized() ? 1 : 3;
  if (const char* e = std::getenv("EXACTGRASP_QUALITY_SEEDS")) cases = std::strtoul(e, nullptr, 10);
  fuzz::GenOptions o;
  o.max_n = 6;
  std::size_t fc = 0, not_fc = 0, lines = 0;
  for (const auto& fam : fuzz::families()) {
    CAPTURE(fam.name);
    for (std::size_t s = 0; s < cases; ++s) {
      fuzz::Rng rng(91 + s);
      const fuzz::Generated gen = fuzz::generate(fam, rng, o);
      const ContactSet& set = gen.set;
      const WrenchTable table(set);
      const auto n = static_cast<std::uint32_t>(set.size());
      std::vector<Grasp> triples, picked;
      for (std::uint32_t i = 0; i < n; ++i)
        for (std::uint32_t j = i + 1; j < n; ++j)
          for (std::uint32_t k = j + 1; k < n; ++k) triples.push_back({i, j, k});
      if (!triples.empty()) picked = {triples.front(), triples[triples.size() / 2], triples.back()};
      for (const auto& t : triples)
        if (picked.size() < 6 && is_force_closure(table, t)) picked.push_back(t);
      for (const auto& t : picked)
        for (auto m : {QualityMetric::L1, QualityMetric::Linf}) {
          CAPTURE(s);
          CAPTURE(metric_name(m));
          const QualityParams p = params(m);
          const QualityCertificate c = quality_certificate(set, t, p);
          const Quality q = grasp_quality(set, t, p);
          CHECK(c.eps2 == q.eps2);
          CHECK(c.facets.empty() == !q.fc);
          const Verdict v = core_check(set, 3, p, EGQ_EQUAL, q.eps2, fields_of(t, c));
          CHECK_MESSAGE(v.code == EGQ_HOLDS, v.why);
          if (q.fc) CHECK(core_check(set, 3, p, EGQ_AT_LEAST, q.eps2 * (1 + two_pow(-60)), fields_of(t, c)).code == EGQ_FAILS);
          (q.fc ? fc : not_fc)++;
          ++lines;
        }
    }
  }
  MESSAGE("certificates " << lines << " fc " << fc << " not fc " << not_fc);
  CHECK(fc > 20 * cases);
  CHECK(not_fc > 20 * cases);
}

TEST_CASE("the rules a tampering meets first: a degenerate triangle is collinear, a facet through the origin proves nothing") {
  const ContactSet s = box5();
  const Grasp g{0, 1, 2};
  const QualityParams p = params(QualityMetric::L1);
  QualityCertificate t = quality_certificate(s, g, p);
  t.facets[0][1] = t.facets[0][0];
  CHECK(cli_test::contains(core_check(s, 3, p, EGQ_AT_LEAST, 0, fields_of(g, t)).why, "collinear"));
  // Wrenches (1, 0, 0), (0, 1, 0), (-1, -1, 0) twice and (1, 0, 1) twice: a tetrahedron whose base
  // (in tau = 0) has the origin at its centroid. Not FC (eps = 0), and its closed outward surface has
  // a facet through the origin: refused even with the claim eps² >= 0.
  ContactSet o;
  Contact a;
  a.p = {0, 0};
  a.left = {1, 0};
  a.right = {0, 1};
  o.contacts.push_back(a);
  o.contacts.push_back(contact_from_normal({0, 0}, {-1, -1}, Q(0)));
  o.contacts.push_back(contact_from_normal({0, -1}, {1, 0}, Q(0)));
  const QualityCertificate c = quality_certificate(o, g, p);
  CHECK(c.eps2 == 0);
  CHECK(sgn(c.offset) == 0);
  t = c;
  t.facets = {{0, 2, 1}, {2, 0, 4}, {1, 2, 4}, {0, 1, 4}};
  const Verdict v = core_check(o, 3, p, EGQ_AT_LEAST, 0, fields_of(g, t));
  CHECK(v.code == EGQ_FAILS);
  CHECK(cli_test::contains(v.why, "facet 0 (points 0 2 1): its plane passes through or beyond the origin"));
  t.facets[0] = {0, 1, 2};  // the base turned inward: not supporting
  CHECK(cli_test::contains(core_check(o, 3, p, EGQ_AT_LEAST, 0, fields_of(g, t)).why, "not a supporting plane"));
  CHECK(core_check(o, 3, p, EGQ_EQUAL, 0, fields_of(g, c)).code == EGQ_HOLDS);
}

// ---- the command line: certify --quality, check --quality, exactgrasp-check --quality ----------

namespace {

cli_test::Result run_checker(const cli_test::TempDir& dir, const std::vector<std::string>& args) {
  return cli_test::run_in(dir.path(), args, cli_test::default_timeout(), std::string(), EXACTGRASP_CHECK_BINARY);
}

// Both checkers on one certificate file with the same command-line claim: the same stdout and exit.
cli_test::Result both(const cli_test::TempDir& dir, std::vector<std::string> args) {
  std::vector<std::string> ours{"check"};
  ours.insert(ours.end(), args.begin(), args.end());
  const cli_test::Result a = cli_test::run_in(dir, ours), b = run_checker(dir, args);
  CLI_REQUIRE_CLEAN(a);
  CLI_REQUIRE_CLEAN(b);
  CHECK_MESSAGE(a.status == b.status, a << "\n" << b);
  CHECK_MESSAGE(a.out == b.out, a << "\n" << b);
  return a;
}

}  // namespace

TEST_CASE("certify --quality and both checkers: verdicts, about lines, refusals, errors") {
  cli_test::TempDir dir;
  dir.copy("cli/box5.txt", "box5.txt");
  auto r = cli_test::run_in(dir, {"certify", "--contacts-out", "set.txt", "-o", "fc.jsonl", "box5.txt"});
  CLI_REQUIRE_CLEAN(r);
  for (const std::string m : {"L1", "Linf"}) {
    CAPTURE(m);
    r = cli_test::run_in(dir, {"certify", "--quality", m, "-o", "q.txt", "box5.txt"});
    CLI_REQUIRE_CLEAN(r);
    REQUIRE(r.status == 0);
    const auto lines = cli_test::lines_of(dir.read("q.txt"));
    REQUIRE(lines.size() == 11);  // the header and the 10 triples of 5 contacts
    CHECK(lines[0] == "q 3 5 " + m + " 0 0 1 normal");
    CHECK(cli_test::starts_with(lines[1], std::string("e 0 1 2 ") + (m == "L1" ? "1/14 " : "4/21 ")));
    dir.write("one.txt", lines[0] + "\n" + lines[1] + "\n");
    const std::string e2 = m == "L1" ? "1/14" : "4/21";
    r = both(dir, {"--quality", m, "--claim-eps2", e2, "set.txt", "one.txt"});
    CHECK(r.status == 0);
    CHECK(cli_test::lines_of(r.out).back().rfind("about " + m + " eps^2 = " + e2 +
                                                     " (center (0, 0), torque scale 1, normalise normal) of triples of 5 contacts, sha256 ",
                                                 0) == 0);
    // 2^-60 relative above eps² fails in both, naming the facet
    const Q e = Q(e2);
    const Q above = e * (1 + two_pow(-60));
    r = both(dir, {"--quality", m, "--claim-eps2", above.get_str(), "set.txt", "one.txt"});
    CHECK(r.status == 1);
    CHECK(cli_test::contains(r.out, "fails line 2: proves eps^2 = " + e2 + ", less than the claimed"));
    r = both(dir, {"--quality", m, "--at-least-eps2", Q(e * (1 - two_pow(-60))).get_str(), "set.txt", "one.txt"});
    CHECK(r.status == 0);
    r = both(dir, {"--quality", m, "--at-most-eps2", Q(e * (1 - two_pow(-60))).get_str(), "set.txt", "one.txt"});
    CHECK(r.status == 1);
    // every triple: at least 0 holds; the not-FC ones fail a positive claim
    r = both(dir, {"--quality", m, "--at-least-eps2", "0", "set.txt", "q.txt"});
    CHECK(r.status == 0);
    CHECK(cli_test::contains(r.out, "certificates 10 hold 10 fail 0\n"));
    r = both(dir, {"--quality", m, "--at-least-eps2", "1/1000", "set.txt", "q.txt"});
    CHECK(r.status == 1);
    CHECK(cli_test::contains(r.out, "certificates 10 hold 4 fail 6\n"));
    // other parameters on the command line than in the header: refused, exit 1
    for (const std::vector<std::string>& other : {std::vector<std::string>{"--quality", m == "L1" ? "Linf" : "L1"},
                                                  {"--quality", m, "--center", "1", "0"},
                                                  {"--quality", m, "--torque-scale", "2"},
                                                  {"--quality", m, "--torque-scaling", "2"},
                                                  {"--quality", m, "--normalise", "none"},
                                                  {"--quality", m, "--pairs"}}) {
      std::vector<std::string> a = other;
      for (const std::string x : {"--at-least-eps2", "0", "set.txt", "q.txt"}) a.push_back(x);
      r = both(dir, a);
      CHECK(r.status == 1);
      CHECK(cli_test::starts_with(r.out, "refused: the certificates are for 'q 3 5 " + m + " 0 0 1 normal', but"));
    }
    // the header edited to match other parameters: the lines fail under them
    std::string forged = dir.read("one.txt");
    forged.replace(0, lines[0].size(), "q 3 5 " + m + " 0 0 2 normal");
    dir.write("forged.txt", forged);
    r = both(dir, {"--quality", m, "--torque-scale", "2", "--at-least-eps2", "0", "set.txt", "forged.txt"});
    CHECK(r.status == 1);
    CHECK(cli_test::contains(r.out, "fails line 2: "));
  }
  // no claim, two claims, no metric: usage (2); a header only: nothing is proved (1)
  dir.write("empty.txt", "q 3 5 L1 0 0 1 normal\n");
  r = both(dir, {"--quality", "L1", "--at-least-eps2", "0", "set.txt", "empty.txt"});
  CHECK(r.status == 1);
  CHECK(cli_test::contains(r.out, "no certificates: nothing is proved\n"));
  for (const std::vector<std::string>& bad : {std::vector<std::string>{"--quality", "L1", "set.txt", "empty.txt"},
                                              {"--quality", "L1", "--claim-eps2", "0", "--at-most-eps2", "0", "set.txt", "empty.txt"},
                                              {"--claim-eps2", "0", "set.txt", "empty.txt"},
                                              {"--quality", "L2", "--claim-eps2", "0", "set.txt", "empty.txt"},
                                              {"--quality", "L1", "--claim-eps2", "-1", "set.txt", "empty.txt"}}) {
    std::vector<std::string> ours{"check"};
    ours.insert(ours.end(), bad.begin(), bad.end());
    CHECK(cli_test::run_in(dir, ours).status == 2);
    CHECK(run_checker(dir, bad).status == 2);
  }
  // malformed lines: exit 2 naming the file and line, in both
  for (const std::string line : {"e 0 1 2 1/14 2 -3 1 1 8", "e 0 1 2 2/28 2 -3 1 1 0", "e 0 1 2 1/14  2 -3 1 1 0", "e 2 1 0 0 1 0 0 0 0",
                                 "e 0 1 2 0 1 0 0 0 0 7", "x 0 1 2"}) {
    CAPTURE(line);
    dir.write("bad.txt", "q 3 5 L1 0 0 1 normal\n" + line + "\n");
    const auto a = cli_test::run_in(dir, {"check", "--quality", "L1", "--at-least-eps2", "0", "set.txt", "bad.txt"});
    const auto b = run_checker(dir, {"--quality", "L1", "--at-least-eps2", "0", "set.txt", "bad.txt"});
    CHECK_MESSAGE(a.status == 2, a);
    CHECK_MESSAGE(b.status == 2, b);
    CHECK(cli_test::contains(a.err, "bad.txt:2"));
    CHECK(cli_test::contains(b.err, "bad.txt:2"));
  }
  // irrational wrenches: certify refuses, exit 2, naming the contact; nothing written
  dir.write("irr.txt", "0 0 1 0 1/2\n2 0 -1 -1 1/2\n1 2 0 -1 1/2\n");
  r = cli_test::run_in(dir, {"certify", "--quality", "L1", "-o", "irr.q", "irr.txt"});
  CHECK(r.status == 2);
  CHECK(cli_test::contains(r.err, "irr.txt: contact 1: its unit normal (--normalise normal) needs"));
  CHECK_FALSE(dir.exists("irr.q"));
  r = cli_test::run_in(dir, {"certify", "--quality", "L1", "--normalise", "none", "--contacts-out", "irr.set", "-o", "irr.q", "irr.txt"});
  CHECK(r.status == 2);  // --contacts-out is certify's FC form
  r = cli_test::run_in(dir, {"certify", "--quality", "L1", "--normalise", "none", "-o", "irr.q", "irr.txt"});
  CHECK(r.status == 0);
  r = cli_test::run_in(dir, {"certify", "--contacts-out", "irr.set", "-o", "/dev/null", "irr.txt"});
  dir.write("irr1.q", "q 3 3 L1 0 0 1 normal\n" + cli_test::lines_of(dir.read("irr.q"))[1] + "\n");
  const auto a = cli_test::run_in(dir, {"check", "--quality", "L1", "--at-least-eps2", "0", "irr.set", "irr1.q"});
  const auto b = run_checker(dir, {"--quality", "L1", "--at-least-eps2", "0", "irr.set", "irr1.q"});
  CHECK(a.status == 2);
  CHECK(b.status == 2);
  CHECK(cli_test::contains(a.err, "contact 1: the unit normal needs the square root of 8"));
  CHECK(cli_test::contains(b.err, "contact 1: the unit normal needs the square root of 8"));
  // quality parameters without --quality, and --quality with FC-proof options: usage
  CHECK(cli_test::run_in(dir, {"certify", "--center", "1", "0", "box5.txt"}).status == 2);
  CHECK(cli_test::run_in(dir, {"certify", "--quality", "L1", "--complete", "box5.txt"}).status == 2);
  CHECK(cli_test::run_in(dir, {"certify", "--quality", "L1", "--canonical", "box5.txt"}).status == 2);
}

TEST_CASE("every fuzz family through the command line: certify --quality's file passes both checkers") {
  cli_test::TempDir dir;
  fuzz::GenOptions o;
  o.max_n = 6;
  std::size_t files = 0, index = 0, want = 0;
  for (const auto& fam : fuzz::families()) {
    if (cli_test::sanitized() && index++ % 3 != 0) continue;  // every third family under the sanitizers
    CAPTURE(fam.name);
    want += 2;
    fuzz::Rng rng(5);
    const fuzz::Generated gen = fuzz::generate(fam, rng, o);
    dir.write("set.txt", Prover::canonical_contacts(gen.set));
    for (const std::string m : {"L1", "Linf"}) {
      auto r = cli_test::run_in(dir, {"certify", "--quality", m, "--normalise", "none", "-o", "q.txt", "set.txt"});
      CLI_REQUIRE_CLEAN(r);
      REQUIRE_MESSAGE(r.status == 0, r);
      r = both(dir, {"--quality", m, "--normalise", "none", "--at-least-eps2", "0", "set.txt", "q.txt"});
      CHECK_MESSAGE(r.status == 0, r);
      ++files;
    }
  }
  CHECK(files == want);
  CHECK(want >= (cli_test::sanitized() ? 2 * (fuzz::families().size() / 3) : 2 * fuzz::families().size()));
}

TEST_CASE("exactgrasp-check --quality refuses a contact file the contact rules refuse (opposite or zero edges), exit 2") {
  // Found by scripts/mutate_proofs.py (a contact's edge scaled by -1): the quality reader took the
  // contacts without the proof checker's rules.
  cli_test::TempDir dir;
  dir.write("raw.txt", "0 0 1 1 -1 1\n2 0 -1 1 -1 -1\n1 2 1 -1 -1 -1\n");
  auto r = cli_test::run_in(dir, {"certify", "--contacts-out", "set.txt", "-o", "/dev/null", "raw.txt"});
  CLI_REQUIRE_CLEAN(r);
  r = cli_test::run_in(dir, {"certify", "--quality", "Linf", "--normalise", "none", "-o", "q.txt", "set.txt"});
  CLI_REQUIRE_CLEAN(r);
  REQUIRE(r.status == 0);
  r = both(dir, {"--quality", "Linf", "--normalise", "none", "--at-least-eps2", "0", "set.txt", "q.txt"});
  CHECK(r.status == 0);
  for (const std::string bad : {"0 0 1 1 -1 -1\n", "0 0 0 0 -1 1\n", "0 0 1 1 0 0\n"}) {
    CAPTURE(bad);
    const auto lines = cli_test::lines_of(dir.read("set.txt"));
    dir.write("bad.txt", bad + lines[1] + "\n" + lines[2] + "\n");
    const auto a = run_checker(dir, {"--quality", "Linf", "--normalise", "none", "--at-least-eps2", "0", "bad.txt", "q.txt"});
    CHECK_MESSAGE(a.status == 2, a);
    CHECK(cli_test::contains(a.err, "bad.txt:1: contact 0: the "));
    const auto b = cli_test::run_in(dir, {"check", "--quality", "Linf", "--normalise", "none", "--at-least-eps2", "0", "bad.txt", "q.txt"});
    CHECK_MESSAGE(b.status == 2, b);
  }
}

TEST_CASE("unit normals of edges of irrational but proportional lengths are rational: certified (t = |r|/|l| rational)") {
  // Contact 1's edges (1, 1) and (2, -2): |l| = sqrt 2, |r| = 2 sqrt 2, the unit bisector (1, 0), so
  // the normalised forces (1, 1) and (1, -1) are rational. The same contact with those edges under
  // --normalise none has the same eps²; (1, 1) and (1, -2) (t = sqrt(5/2)) have none.
  ContactSet s, same;
  for (ContactSet* set : {&s, &same}) {
    set->contacts.push_back(contact_from_normal({2, 0}, {-1, 0}, Q(1, 2)));
    Contact c;
    c.p = {0, 0};
    c.left = set == &s ? Vec2{1, 1} : Vec2{1, 1};
    c.right = set == &s ? Vec2{2, -2} : Vec2{1, -1};
    set->contacts.push_back(c);
    set->contacts.push_back(contact_from_normal({1, 1}, {0, -1}, Q(1, 2)));
  }
  const QualityParams normal = params(QualityMetric::L1, ForceNormalisation::UnitNormal);
  const Quality q = grasp_quality(s, {0, 1, 2}, normal);
  CHECK(q.rational);
  CHECK(q.eps2 == grasp_quality(same, {0, 1, 2}, normal).eps2);
  CHECK(q.eps2 == grasp_quality_oracle(s, {0, 1, 2}, normal).eps2);
  const QualityCertificate c = quality_certificate(s, {0, 1, 2}, normal);
  CHECK(c.eps2 == q.eps2);
  CHECK(core_check(s, 3, normal, EGQ_EQUAL, q.eps2, fields_of({0, 1, 2}, c)).code == EGQ_HOLDS);
  s.contacts[1].right = {1, -2};
  CHECK_THROWS_AS(quality_certificate(s, {0, 1, 2}, normal), QualityNotRational);
  CHECK_FALSE(grasp_quality(s, {0, 1, 2}, normal).rational);
  CHECK(core_check(s, 3, normal, EGQ_EQUAL, q.eps2, fields_of({0, 1, 2}, c)).code == EGQ_UNUSABLE);
}
