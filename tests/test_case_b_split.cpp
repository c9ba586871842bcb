// Case (b)'s geometric split (docs/engine.md, "Case (b) by rows"): for a contact l with
// a = −w_il ∈ span(F_l) the engine decides a ∈ RI(F_l) / on its boundary / outside F_l from
// coefficient signs, checks the seed's rows (A.1, C3's at-A class, A.2 on b1-i's arc) against it,
// and proposes a contact where they disagree with every partner, tested: never dropped. Exact
// kernels never disagree; the double kernel does, on an anchor with a tiny μ (its frame, which the
// rows' classes come from, is ill-conditioned; the split, in F_l's own basis or by w_ll · w_il, is not).
#include <doctest/doctest.h>

#include <cstdlib>
#include <map>

#include "exactgrasp/exact/exact_engine.hpp"
#include "exactgrasp/exact/oracle.hpp"
#include "exactgrasp/fast/fast_engine.hpp"
#include "exactgrasp/fast/shadow.hpp"
#include "exactgrasp/fuzz/generators.hpp"
#include "exactgrasp/verify/grasp_writer.hpp"

using namespace exactgrasp;

namespace {

using Triples = std::vector<std::array<std::uint32_t, 3>>;

Triples brute(const ContactSet& s) {
  Triples t;
  for_each_fc_triple(WrenchTable(s), [&](auto i, auto j, auto k) { t.push_back({i, j, k}); });
  return t;
}
Triples exact(const ContactSet& s, CaseBMode mode, EngineStats* st = nullptr) {
  Triples t;
  exact_fc_triples(WrenchTable(s), [&](auto i, auto j, auto k) { t.push_back({i, j, k}); }, st, mode);
  return t;
}
Triples fast_engine(const ContactSet& s, CaseBMode mode, EngineStats* st = nullptr) {
  Triples t;
  fast::fast_fc_triples(s, fast::kDefaultTolerance, [&](auto i, auto j, auto k) { t.push_back({i, j, k}); }, st, mode);
  return t;
}

// Sets per fuzz family (EXACTGRASP_CASE_B_SETS; docs/fast.md's table used 1000).
int sets_per_family() {
  if (const char* e = std::getenv("EXACTGRASP_CASE_B_SETS")) return std::atoi(e);
  return 200;
}

Q rat(std::int64_t num, std::int64_t den) {
  Q q{mpz_class(num), mpz_class(den)};
  q.canonicalize();
  return q;
}
Q pm(fuzz::Rng& g, Q q) { return g.coin() ? q : Q(-q); }
Vec2 neg(const Vec2& v) { return {-v.x, -v.y}; }
Vec2 random_dir(fuzz::Rng& g) {
  for (;;) {
    const Vec2 v{Q(g.between(-3, 3)), Q(g.between(-3, 3))};
    if (!is_zero(v)) return v;
  }
}

// The construction of the report (issue 21) and variations: contact 0 with a tiny μ (10⁻⁹, and
// 10⁻⁶, 10⁻¹², 10⁻¹⁵), contact 1 on the line of one of 0's edges e with −e strictly inside F_1
// (A.1; two cases in three), or on F_1's boundary, beside it, F_1 a ray along ±e; one to three
// random contacts after them. `kind` returns which (0: −e ∈ RI(F_1)).
ContactSet tiny_mu_edge_through_contact(fuzz::Rng& g, int* kind = nullptr) {
  static const std::int64_t dens[] = {1000000000, 1000000, 1000000000000, 1000000000000000};
  ContactSet s;
  const Vec2 p0{rat(g.between(-9, 9), 3), rat(g.between(-9, 9), 3)};
  const Contact c0 = contact_from_normal(p0, random_dir(g), rat(1, dens[g.below(3) == 0 ? 1 + g.below(3) : 0]));
  const Vec2 e = g.coin() ? c0.left : c0.right;
  Contact c1;
  const Q t = pm(g, rat(g.between(1, 6), 3));
  c1.p = {p0.x + t * e.x, p0.y + t * e.y};
  const int k = g.below(3) != 0 ? 0 : 1 + static_cast<int>(g.below(3));
  switch (k) {
    case 0:  // −e rotated both ways: strictly inside
      c1.left = fuzz::rotate(neg(e), g.between(1, 3), g.between(4, 6));
      c1.right = fuzz::rotate(neg(e), -g.between(1, 3), g.between(4, 6));
      break;
    case 1:  // an edge along −e: a on the boundary
      if (g.coin()) c1.left = neg(e), c1.right = fuzz::rotate(neg(e), -g.between(1, 3), g.between(4, 6));
      else c1.right = neg(e), c1.left = fuzz::rotate(neg(e), g.between(1, 3), g.between(4, 6));
      break;
    case 2:  // beside −e, not containing it
      c1.right = fuzz::rotate(neg(e), g.between(1, 3), g.between(7, 9));
      c1.left = fuzz::rotate(c1.right, g.between(1, 3), g.between(4, 6));
      break;
    default:  // a ray along ±e
      c1.left = c1.right = g.coin() ? e : neg(e);
  }
  s.contacts = {c0, c1};
  const std::size_t more = 1 + g.below(3);
  while (s.contacts.size() < 2 + more) {
    const Vec2 n{Q(g.between(-3, 3)), Q(g.between(-2, 3))};
    if (is_zero(n)) continue;
    s.contacts.push_back(contact_from_normal({rat(g.between(-9, 9), 3), rat(g.between(-9, 9), 3)}, n,
                                             rat(g.between(1, 4), 4)));
  }
  if (kind) *kind = k;
  return s;
}

// The exact kernel with wrong classes: the seed's dual sign of every wrench flipped, except for
// the contacts with a wrench along an anchor edge (so C3's at-A / at-B classes, and the rows of
// b2-ii and b2-iii that read them, stay right). Every other sign is exact, so the split, the arcs
// and the tests are right, and a row that the wrong classes make fail must cost a test, never a
// triple. (Not `exact_signs`: the engine treats it as a kernel with a tolerance.)
class WrongClasses {
 public:
  explicit WrongClasses(const WrenchTable& t) : t_(t) {}
  using Pair = WrenchTable::PairApprox;
  std::size_t contacts() const { return t_.contacts(); }
  Pair pair(std::size_t a, std::size_t b) const { return t_.pair(a, b); }
  int orient(const Pair& p, std::size_t a, std::size_t b, std::size_t c) const { return t_.orient(p, a, b, c); }
  int orient(std::size_t a, std::size_t b, std::size_t c) const { return t_.orient(a, b, c); }
  bool parallel(std::size_t a, std::size_t b) const { return t_.parallel(a, b); }
  int coef_sign(std::size_t r, std::size_t p, std::size_t q) const { return t_.coef_sign(r, p, q); }
  int dot_sign(std::size_t a, std::size_t b) const { return t_.dot_sign(a, b); }
  struct FrameRow {
    WrenchTable::FrameRow f;
    std::size_t il, ir;
  };
  FrameRow frame_row(std::size_t il, std::size_t ir) const { return {t_.frame_row(il, ir), il, ir}; }
  int frame_sign(const FrameRow& r, std::size_t w) const {
    const int s = t_.frame_sign(r.f, w);
    for (std::size_t v : {w, w ^ 1u})
      if (t_.parallel(v, r.il) || t_.parallel(v, r.ir)) return s;
    return s == 0 ? 1 : -s;
  }

 private:
  const WrenchTable& t_;
};
static_assert(EngineKernel<WrongClasses>);

}  // namespace

TEST_CASE("wrong classes (a kernel whose rows lie): every row that disagrees with the split costs a test, never a triple") {
  // Before the split, an A.1 row that failed on a ∈ RI(F_l) sent the contact to the rule "a on
  // F_l's boundary" and its triples were lost, and an A.2 row refusing an arc's wrench dropped
  // that triple: with these classes the engine before the split missed triples on 9 of these
  // 950 sets (a1, a4, small-int 2 each; anchor-infinity, origin, near-equal-beta 1).
  fuzz::Rng rng(77);
  std::size_t a1 = 0, arc = 0, sets = 0;
  for (const auto& fam : fuzz::families()) {
    CAPTURE(fam.name);
    for (int rep = 0; rep < 25; ++rep) {
      const fuzz::Generated g = fuzz::generate(fam, rng, fuzz::GenOptions{});
      const WrenchTable t(g.set);
      const WrongClasses k(t);
      Engine<WrongClasses> e(k);
      Triples got;
      e.fc_triples([&](auto i, auto j, auto m) { got.push_back({i, j, m}); });
      CHECK(got == brute(g.set));
      a1 += e.stats.b_a1_row_mismatch;
      arc += e.stats.b_arc_row_mismatch;
      ++sets;
    }
  }
  MESSAGE("wrong classes: " << a1 << " A.1 / C3 and " << arc << " A.2 disagreements with the split on " << sets << " sets");
  CHECK(a1 > 10);
  CHECK(arc > 0);
}

TEST_CASE("the reported set: anchor mu = 1e-9, contact 1 on its left edge's line, -w_0l in RI(F_1): fast rows find {0, 1, 2}") {
  // Before the split, the double kernel's A.1 row failed on contact 1 (the anchor's frame is
  // ill-conditioned), the contact went to the rule "a on F_l's boundary", which found no wrench of
  // F_1 at a, and the triple was lost with no counter.
  auto edges = [](Q px, Q py, Q lx, Q ly, Q rx, Q ry) {
    Contact c;
    c.p = {px, py}, c.left = {lx, ly}, c.right = {rx, ry};
    return c;
  };
  ContactSet s;
  s.contacts = {edges(rat(-7, 3), rat(2, 3), 3, rat(3, 1000000000), 3, rat(-3, 1000000000)),
                edges(rat(-22, 3), rat(399999997, 600000000), rat(-26249999991, 250000000), rat(-7200000021, 200000000),
                      rat(-20250000027, 250000000), rat(107999999919, 1000000000)),
                edges(rat(4, 3), rat(-7, 3), -2, 2, 2, 2)};
  // Contact 1 lies on the line of contact 0's left edge e = (3, 3·10⁻⁹), with −e inside F_1.
  const Wrench a = -boundary_wrenches(s)[0];
  const auto w = boundary_wrenches(s);
  REQUIRE(sgn(det(w[2], w[3], a)) == 0);
  const Triples want = brute(s);
  REQUIRE(want == Triples{{0, 1, 2}});
  EngineStats sr, sw, se;
  CHECK(fast_engine(s, CaseBMode::rows, &sr) == want);
  CHECK(fast_engine(s, CaseBMode::wholesale, &sw) == want);
  CHECK(sr.b_a1_row_mismatch == 1);  // counted, and the contact tested with every partner
  CHECK(sr.b_tested == 1);
  CHECK(sr.found[EngineStats::kSpan] == 1);
  CHECK(exact(s, CaseBMode::rows, &se) == want);
  CHECK(se.b_a1_row_mismatch == 0);
  CHECK(se.b_tested == 0);
  // The shadow names the decision: the A.1 row's signs (classes of the anchor's frame) disagree.
  const fast::ShadowReport r = fast::run_shadow(s, fast::kDefaultTolerance, false);
  CHECK(r.missing.empty());
  CHECK(r.extra.empty());
  REQUIRE(r.disagreements > 0);
  // The shadow names the decision: contact 1's classes in the anchor's frame (its side of Π_0,
  // sign det[w_1l, w_0l, w_0r]: 0 in doubles, 1 exactly); the split itself agrees.
  CHECK(r.kept[0].decision == Decision::kFrameClass);
  CHECK(r.kept[0].wrenches[0] / 2 == 1);
  CHECK(r.counts[static_cast<std::size_t>(Decision::kCaseBSplit)].decisions > 0);
  CHECK(r.counts[static_cast<std::size_t>(Decision::kCaseBSplit)].disagreements == 0);
}

TEST_CASE("tiny-mu anchor edges through contacts: fast rows = wholesale = exact on 1500 sets; exact never mistrusts") {
  fuzz::Rng g(21);
  std::size_t differ = 0, mistrusted = 0, in_ri = 0, exact_differ = 0;
  for (int r = 0; r < 1500; ++r) {
    int kind = 0;
    const ContactSet s = tiny_mu_edge_through_contact(g, &kind);
    in_ri += kind == 0;
    EngineStats sr, se;
    const Triples rows = fast_engine(s, CaseBMode::rows, &sr), whole = fast_engine(s, CaseBMode::wholesale);
    const Triples want = exact(s, CaseBMode::rows, &se);
    differ += rows != whole;
    mistrusted += sr.b_a1_row_mismatch + sr.b_arc_row_mismatch > 0;
    // The exact kernel: rows = wholesale = brute force, its rows agree with the split everywhere.
    CHECK(se.b_a1_row_mismatch == 0);
    CHECK(se.b_arc_row_mismatch == 0);
    CHECK(se.b_tested == 0);
    exact_differ += want != exact(s, CaseBMode::wholesale) || want != brute(s);
  }
  CHECK(differ == 0);  // the engine before the split: 199 of these 1500 sets differed (rows lost triples)
  CHECK(exact_differ == 0);
  CHECK(in_ri > 900);
  CHECK(mistrusted > 300);  // the double kernel's A.1 row does disagree with the split here
}

TEST_CASE("every fuzz family: exact rows agree with the split; fast rows = wholesale unless a shadow disagrees") {
  // For --engine fast the modes ask different questions (wholesale tests candidates that the rows
  // certify or never propose), so on a set where the double kernel answers some sign unlike the
  // exact one they may differ; if every sign of both runs is exact, both give the exact list. So
  // each difference comes with a disagreement of the shadow in one of the two modes.
  fuzz::Rng rng(1111);
  std::size_t differ = 0, sets = 0, exact_near = 0, rows_exact = 0, whole_exact = 0;
  std::map<std::string, std::size_t> by_family, first;
  const int per = sets_per_family();
  for (const auto& fam : fuzz::families()) {
    CAPTURE(fam.name);
    for (int rep = 0; rep < per; ++rep) {
      const fuzz::Generated g = fuzz::generate(fam, rng, fuzz::GenOptions{});
      ++sets;
      if (rep < 25) {
        EngineStats se;
        CHECK(exact(g.set, CaseBMode::rows, &se) == exact(g.set, CaseBMode::wholesale));
        CHECK(se.b_a1_row_mismatch == 0);
        CHECK(se.b_arc_row_mismatch == 0);
      }
      const Triples rows = fast_engine(g.set, CaseBMode::rows), whole = fast_engine(g.set, CaseBMode::wholesale);
      if (rows == whole) continue;
      ++differ;
      exact_near += fam.near;
      ++by_family[fam.name];
      const fast::ShadowReport r = fast::run_shadow(g.set, fast::kDefaultTolerance, false, CaseBMode::rows);
      const fast::ShadowReport w = fast::run_shadow(g.set, fast::kDefaultTolerance, false, CaseBMode::wholesale);
      CHECK(r.disagreements + w.disagreements > 0);
      const auto& named = r.disagreements ? r.kept : w.kept;
      if (!named.empty()) ++first[kDecisionNames[static_cast<unsigned>(named[0].decision)]];
      rows_exact += r.missing.empty() && r.extra.empty();
      whole_exact += w.missing.empty() && w.extra.empty();
    }
  }
  std::string text;
  for (const auto& [f, c] : by_family) text += " " + f + " " + std::to_string(c);
  for (const auto& [d, c] : first) text += "; first: " + d + " " + std::to_string(c);
  MESSAGE("fast rows != wholesale on " << differ << " of " << sets << " sets (rows = exact " << rows_exact
                                       << ", wholesale = exact " << whole_exact << "):" << text);
  // Measured (docs/fast.md): 0.1 % of the sets, all of them near- families.
  CHECK(differ * 200 < sets);
  CHECK(exact_near == differ);
}

TEST_CASE("issue 21.2: the colocated family (t copies of an anchor, t contacts on each edge line) costs no A.4 loop and no (c) test") {
  // Before: t³ A.4 row evaluations (8,000 at t = 20: the b2-iii double loop over F′_α × F′_β)
  // and t²(t − 1)/2 (c) exact tests (3,800: each copy's w_ir on the edge of E_l for every contact l
  // of the right edge line), all refused, K = 0.
  for (const std::size_t t : {std::size_t{1}, std::size_t{2}, std::size_t{7}, std::size_t{20}}) {
    CAPTURE(t);
    const ContactSet s = fuzz::colocated_edge_lines(t);
    EngineStats st, sw, sc;
    const Triples rows = exact(s, CaseBMode::rows, &st);
    CHECK(rows == brute(s));
    CHECK(rows.empty());
    CHECK(exact(s, CaseBMode::wholesale, &sw) == rows);
    CHECK(st.b_evaluations[static_cast<unsigned>(Condition::kA4)] == 0);
    CHECK(st.tested == 0);
    CHECK(st.candidates == 0);
    CHECK(st.inside_anchor == t * (t - 1) / 2);  // every later copy of each anchor left out
    CHECK(st.b_arc_row_mismatch == 0);
    CHECK(st.b_a1_row_mismatch == 0);
    // The (c) sweep in every mode: the same (empty) list, nothing tested.
    for (const CSweepMode m : {CSweepMode::scan, CSweepMode::tree}) {
      EnumerationOptions opt;
      opt.c_sweep = m;
      auto sink = make_triple_sink(GraspFormat::kCount, static_cast<std::uint32_t>(s.size()), 0);
      CHECK(exact_enumerate(WrenchTable(s), 1, *sink, [](std::string_view) {}, opt, &sc) == 0);
      CHECK(sc.tested == 0);
    }
  }
  // The antipodal variant: the c-th contacts of the two lines have antipodal wrenches p′ = −q′, so
  // A.4 holds exactly on those pairs (t per anchor) and the sorted list evaluates its row on
  // those only (before: t² per anchor); every {anchor, left, right} is FC (the other pairs by the
  // rule "a on F_l's boundary"): K = t³ + the triples of copies with FC pairs.
  for (const std::size_t t : {std::size_t{1}, std::size_t{3}, std::size_t{12}}) {
    CAPTURE(t);
    const ContactSet s = fuzz::colocated_edge_lines(t, true);
    EngineStats st;
    const Triples rows = exact(s, CaseBMode::rows, &st);
    CHECK(rows == brute(s));
    CHECK(exact(s, CaseBMode::wholesale) == rows);
    CHECK(rows.size() >= t * t * t);
    CHECK(st.b_evaluations[static_cast<unsigned>(Condition::kA4)] == t * t);
    CHECK(st.proposed[EngineStats::kB2iii] == t * t);
    CHECK(st.b_arc_row_mismatch == 0);
    CHECK(st.tested <= t * (t - 1) / 2);  // measured: t(t − 1)/2 boundary incidences, quadratic, not t³
  }
}
