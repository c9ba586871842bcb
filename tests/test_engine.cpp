// The output-sensitive engine equals the brute-force oracle: on every family of degenerate
// configurations, and on random small-integer configurations (which are degenerate everywhere).
// The cases that hold for every kernel are written once and run over the three models of
// EngineKernel (TEST_CASE_TEMPLATE): WrenchTable (exact), DoubleSigns (tolerance 0) and
// ShadowKernel, on sets whose signs doubles compute exactly (small integers, dyadic μ), so that
// the paths of kernels with a tolerance (no exact_signs) must give the brute force's triples too.
#include <doctest/doctest.h>

#include <algorithm>
#include <cstdlib>
#include <type_traits>

#include "exactgrasp/exact/exact_engine.hpp"
#include "exactgrasp/exact/oracle.hpp"
#include "exactgrasp/fast/double_brute.hpp"
#include "exactgrasp/fast/shadow.hpp"
#include "exactgrasp/fuzz/generators.hpp"

using namespace exactgrasp;

namespace {

using Triples = std::vector<std::array<std::uint32_t, 3>>;

Triples brute(const ContactSet& s) {
  Triples t;
  for_each_fc_triple(WrenchTable(s), [&](auto i, auto j, auto k) { t.push_back({i, j, k}); });
  return t;
}

// The engine over kernel K on s: WrenchTable (through exact_fc_triples); DoubleSigns with tolerance 0; ShadowKernel (the
// double kernel checked sign by sign against the exact one: on these sets it must never disagree).
template <class K>
Triples engine_over(const ContactSet& s, EngineStats* st = nullptr, CaseBMode mode = CaseBMode::rows) {
  Triples t;
  auto run = [&](const auto& kernel) {
    Engine<std::decay_t<decltype(kernel)>> e(kernel, mode);
    e.fc_triples([&](std::uint32_t i, std::uint32_t j, std::uint32_t k) { t.push_back({i, j, k}); });
    if (st) *st = e.stats;
  };
  if constexpr (std::is_same_v<K, fast::ShadowKernel>) {
    const fast::DoubleSigns f(s, 0);
    const WrenchTable x(s);
    const fast::ShadowKernel k(f, x);
    run(k);
    CHECK(k.total_disagreements() == 0);
  } else if constexpr (std::is_same_v<K, fast::DoubleSigns>) {
    run(fast::DoubleSigns(s, 0));
  } else {
    exact_fc_triples(WrenchTable(s), [&](auto i, auto j, auto k) { t.push_back({i, j, k}); }, st, mode);
  }
  return t;
}
Triples engine(const ContactSet& s, EngineStats* st = nullptr, CaseBMode mode = CaseBMode::rows) {
  return engine_over<WrenchTable>(s, st, mode);
}
// The same kernel's FC pairs.
template <class K>
std::vector<std::array<std::uint32_t, 2>> pairs_over(const ContactSet& s) {
  if constexpr (std::is_same_v<K, WrenchTable>) return exact_fc_pairs(WrenchTable(s));
  else if constexpr (std::is_same_v<K, fast::DoubleSigns>) return Engine<K>(fast::DoubleSigns(s, 0)).fc_pairs();
  else {
    const fast::DoubleSigns f(s, 0);
    const WrenchTable x(s);
    const fast::ShadowKernel k(f, x);
    auto pairs = Engine<K>(k).fc_pairs();
    CHECK(k.total_disagreements() == 0);
    return pairs;
  }
}

// Contacts with small integer positions, normals and μ ∈ {0, 1/2, 1, 2, 1/3}, or explicit edges:
// coincidences of every kind (equal positions, parallel edges, edges through other contacts).
// `dyadic`: 1/4 instead of 1/3, so that every wrench, and every sign the engine asks, is exact
// in doubles (the same draws otherwise).
ContactSet small_integer_set(fuzz::Rng& rng, std::size_t n, bool dyadic = false) {
  ContactSet s;
  const Q mus[] = {Q(0), Q(1, 2), Q(1), Q(2), dyadic ? Q(1, 4) : Q(1, 3)};
  while (s.size() < n) {
    const Vec2 p{Q(rng.between(-2, 2)), Q(rng.between(-2, 2))};
    if (rng.below(4) == 0) {
      const Vec2 l{Q(rng.between(-2, 2)), Q(rng.between(-2, 2))};
      const Vec2 r{Q(rng.between(-2, 2)), Q(rng.between(-2, 2))};
      if (edge_problem(l, r)) continue;
      Contact c;
      c.p = p, c.left = l, c.right = r;
      s.contacts.push_back(c);
    } else {
      const Vec2 nrm{Q(rng.between(-1, 1)), Q(rng.between(-1, 1))};
      if (is_zero(nrm)) continue;
      s.contacts.push_back(contact_from_normal(p, nrm, mus[rng.below(5)]));
    }
  }
  return s;
}

// A contact with explicit edges.
Contact edge(Q px, Q py, Q lx, Q ly, Q rx, Q ry) {
  Contact c;
  c.p = {px, py};
  c.left = {lx, ly};
  c.right = {rx, ry};
  return c;
}

std::size_t runs_from_env(std::size_t dflt) {
  if (const char* e = std::getenv("EXACTGRASP_ENGINE_RUNS")) return std::strtoul(e, nullptr, 10);
  return dflt;
}

}  // namespace

TEST_CASE("engine equals brute force on grid-sampled, polygonal, perturbed and corner sets") {
  fuzz::Rng rng(2026);
  std::vector<ContactSet> sets = {
      fuzz::grid_rectangle(2, 1, 2, Q(1, 2)), fuzz::grid_rectangle(2, 2, 2, Q(1)),
      fuzz::grid_rectangle(3, 2, 2, Q(1, 2)), fuzz::grid_rectangle(1, 1, 3, Q(0)),
      fuzz::grid_rectangle(2, 1, 3, Q(1, 3)), fuzz::random_polygon(rng, 12, 5, Q(1, 5)),
      fuzz::random_polygon(rng, 15, 4, Q(1)), fuzz::random_polygon(rng, 10, 3, Q(0))};
  sets.push_back(fuzz::perturb(sets[0], rng, 43));
  sets.push_back(fuzz::perturb(sets[1], rng, 60));
  for (const auto& s : sets) {
    EngineStats st;
    const Triples want = brute(s), got = engine(s, &st);
    CHECK(got == want);
    CHECK(st.triples == want.size());
    // Pairs too.
    CHECK(exact_fc_pairs(WrenchTable(s)) == fc_pairs(WrenchTable(s)));
  }
}

TEST_CASE("engine equals brute force across bitmap word boundaries (n = 63, 64, 65, 66, 129)") {
  // The candidate and pair bitmaps hold 64 contacts a word and (a)'s sweep 64 wrenches a word:
  // rows of one word, exactly one, one and a bit, and three.
  fuzz::Rng rng(64);
  std::vector<ContactSet> sets;
  for (std::size_t n : {63, 64, 65, 129}) sets.push_back(fuzz::random_polygon(rng, n, 6, Q(1, 4)));
  sets.push_back(fuzz::grid_rectangle(3, 2, 7, Q(1, 2)));  // 66 contacts, degenerate everywhere
  sets.push_back(fuzz::random_polygon(rng, 64, 12, Q(1)));  // many FC pairs
  for (const auto& s : sets) {
    CAPTURE(s.size());
    EngineStats st;
    const Triples want = brute(s), got = engine(s, &st);
    CHECK(got == want);
    CHECK(st.triples == want.size());
    CHECK(!want.empty());
  }
  CHECK(sets[4].size() == 66);
}

TEST_CASE_TEMPLATE("every kernel: the engine equals brute force across bitmap word boundaries on small-integer sets", K,
                   WrenchTable, fast::DoubleSigns, fast::ShadowKernel) {
  // Rows of one word, exactly one, one and a bit, and three (the candidate and pair bitmaps hold
  // 64 contacts a word), on sets degenerate everywhere (25 positions for up to 129 contacts).
  fuzz::Rng rng(6464);
  for (std::size_t n : {63, 64, 65, 129}) {
    CAPTURE(n);
    const ContactSet s = small_integer_set(rng, n, true);
    EngineStats st;
    const Triples want = brute(s);
    CHECK(engine_over<K>(s, &st) == want);
    CHECK(engine_over<K>(s, nullptr, CaseBMode::wholesale) == want);
    CHECK(st.triples == want.size());
    CHECK(!want.empty());
  }
}

TEST_CASE_TEMPLATE("engine equals brute force on random small-integer configurations", K, WrenchTable,
                   fast::DoubleSigns, fast::ShadowKernel) {
  fuzz::Rng rng(7);
  constexpr bool exact = std::is_same_v<K, WrenchTable>;
  const std::size_t runs = runs_from_env(1500);
  std::size_t fc_total = 0, degenerate_anchor_sets = 0, rule_holds = 0, rule_refuses = 0;
  for (std::size_t r = 0; r < runs; ++r) {
    const ContactSet s = small_integer_set(rng, 3 + rng.below(6), !exact);
    EngineStats st;
    const Triples want = brute(s), got = engine_over<K>(s, &st);
    fc_total += want.size();
    degenerate_anchor_sets += st.anchors_without_frame > 0;
    // The rule "a on F_l's boundary" is exercised both ways (its refusals include exact zeros).
    const std::uint64_t edge_evals = st.b_evaluations[static_cast<unsigned>(Condition::kEdge)];
    rule_holds += st.proposed[EngineStats::kEdge] > 0;
    rule_refuses += edge_evals > st.proposed[EngineStats::kEdge];
    if (st.anchors_without_frame == 0) CHECK(st.b_tested == 0);
    CHECK(st.b_a1_row_mismatch == 0);  // exact signs: the seed's rows agree with the geometric split
    CHECK(st.b_arc_row_mismatch == 0);
    if (got != want) {
      std::string text;
      for (const auto& c : s.contacts)
        text += c.p.x.get_str() + " " + c.p.y.get_str() + " " + c.left.x.get_str() + " " + c.left.y.get_str() +
                " " + c.right.x.get_str() + " " + c.right.y.get_str() + "\n";
      FAIL_CHECK("engine differs from brute force on run " << r << ":\n" << text);
      break;
    }
    CHECK(pairs_over<K>(s) == fc_pairs(WrenchTable(s)));
  }
  CHECK(fc_total > 0);
  CHECK(degenerate_anchor_sets > 0);
  CHECK(rule_holds > 0);
  CHECK(rule_refuses > 0);
}

TEST_CASE_TEMPLATE("triangle corners: cones exactly the interior angles, FC through the degenerate sources", K,
                   WrenchTable, fast::DoubleSigns, fast::ShadowKernel) {
  ContactSet s;
  s.contacts = {edge(0, 0, 0, 1, 1, 0), edge(4, 0, -1, 0, -4, 3), edge(0, 3, 4, -3, 0, -1)};
  EngineStats st;
  const Triples got = engine_over<K>(s, &st);
  CHECK(got == brute(s));
  REQUIRE(got.size() == 1);
  // Every anchor edge passes through another contact: found by the (b) span source only.
  CHECK(st.found[EngineStats::kCrossing] == 0);
  // Both anchor edges coincide with edges of the others, whose pairing wrenches are antipodal:
  // A.4 (b2-iii) reports it with no test; the former wholesale source tested it.
  CHECK(st.found[EngineStats::kB2iii] == 1);
  CHECK(st.tested == 0);
  EngineStats sw;
  CHECK(engine_over<K>(s, &sw, CaseBMode::wholesale) == got);
  CHECK(sw.found[EngineStats::kSpan] == 1);
  CHECK(sw.tested == 1);
}

TEST_CASE("Case (b) by rows equals the brute force and the wholesale source on every fuzz family") {
  fuzz::Rng rng(1111);
  std::size_t by_rows = 0, families = 0;
  for (const auto& fam : fuzz::families()) {
    CAPTURE(fam.name);
    ++families;
    for (int rep = 0; rep < 25; ++rep) {
      const fuzz::Generated g = fuzz::generate(fam, rng, fuzz::GenOptions{});
      EngineStats sr, sw;
      const Triples want = brute(g.set);
      CHECK(engine(g.set, &sr) == want);
      CHECK(engine(g.set, &sw, CaseBMode::wholesale) == want);
      CHECK(sr.b_arc_row_mismatch == 0);  // exact signs: every wrench of an arc satisfies its row
      CHECK(sr.b_a1_row_mismatch == 0);   // and A.1's row (C3's at-A class) agrees with the split
      CHECK(sr.b_tested <= sw.b_tested);
      // Rows: the (b) source tests nothing (anchors without a frame keep the wholesale proposals).
      if (sr.anchors_without_frame == 0) CHECK(sr.b_tested == 0);
      for (unsigned src : {EngineStats::kB1i, EngineStats::kB1ii, EngineStats::kB2ii, EngineStats::kB2iii})
        by_rows += sr.found[src];
    }
  }
  CHECK(families >= 10);
  CHECK(by_rows > 0);
}

TEST_CASE("Case (b) on grid-sampled rectangles: the rows find what the wholesale source tested, with no test") {
  for (const Q& mu : {Q(1), Q(1, 2)}) {
    const ContactSet s = fuzz::grid_rectangle(3, 2, 3, mu);
    CAPTURE(mu.get_str());
    EngineStats sr, sw;
    const Triples want = brute(s);
    CHECK(engine(s, &sr) == want);
    CHECK(engine(s, &sw, CaseBMode::wholesale) == want);
    CHECK(sr.b_row_evaluations > 0);
    CHECK(sr.found[EngineStats::kOnPlane] + sr.found[EngineStats::kB1i] + sr.found[EngineStats::kB2ii] > 0);
    // The wholesale source's tests were mostly refused; the rows' remainder is a small fraction.
    CHECK(sw.b_rejected > 10);
    CHECK(sr.b_tested == 0);  // no wasted exact test: every (b) row and rule is exact
  }
}

TEST_CASE_TEMPLATE("a on F_l's boundary beyond A.3 and A.4: FC only through -w_ir inside F_j + F_k, decided by the rule (pinned, C8)",
                   K, WrenchTable, fast::DoubleSigns, fast::ShadowKernel) {
  // Found by the random run below with the former tested remainder switched off: anchor 0's left
  // edge is a positive multiple of w_2r (a ∈ span(F_2), no A.1), A.3 sits on its boundary, and
  // the triple is FC only because −w_0r ∈ int(F_1 + F_2) — the beta (c) this engine does not
  // run. The projections along a of w_2l, w_0r, w_1l, w_1r positively span the plane (the rule
  // of docs/engine.md, lemma 2): reported with no exact test.
  ContactSet s;
  s.contacts = {edge(2, 1, 1, 2, 0, -2), edge(1, -2, 0, 2, 2, 0), edge(1, -1, Q(1, 2), -1, Q(-1, 2), -1)};
  EngineStats st;
  const Triples got = engine_over<K>(s, &st);
  REQUIRE(got == brute(s));
  REQUIRE(got.size() == 1);
  CHECK(st.only[EngineStats::kEdge] == 1);
  CHECK(st.found[EngineStats::kB2ii] == 0);
  CHECK(st.b_tested == 0);
  CHECK(st.tested == 0);
  EngineStats sw;
  CHECK(engine_over<K>(s, &sw, CaseBMode::wholesale) == got);
  CHECK(sw.only[EngineStats::kSpan] == 1);
  CHECK(sw.b_tested == 1);
}

TEST_CASE("the rule 'a on F_l's boundary' on and 2^-60 off its boundary, every contact moved both ways") {
  // The pinned C8 configuration sits on several boundaries at once: a ≡ w_2r exactly (moving
  // contact 0 or 2 puts a in RI(F_2), outside F_2 — lemma 3 — or off span(F_2)), and w_1l on A.3's
  // boundary (moving contact 1 makes A.3 hold strictly or fail). Each variant: rows = wholesale =
  // brute force, and the rows test nothing.
  const Q eps(1, mpz_class(1) << 60);
  std::size_t fc = 0, not_fc = 0, by_rule = 0;
  for (int c = -1; c < 3; ++c)
    for (int coord = 0; coord < 2; ++coord)
      for (int sign : {-1, 1}) {
        if (c < 0 && (coord || sign > 0)) continue;  // the exact configuration once
        ContactSet s;
        s.contacts = {edge(2, 1, 1, 2, 0, -2), edge(1, -2, 0, 2, 2, 0), edge(1, -1, Q(1, 2), -1, Q(-1, 2), -1)};
        if (c >= 0) (coord ? s.contacts[c].p.y : s.contacts[c].p.x) += sign * eps;
        CAPTURE(c);
        CAPTURE(coord);
        CAPTURE(sign);
        EngineStats sr, sw;
        const Triples want = brute(s);
        CHECK(engine(s, &sr) == want);
        CHECK(engine(s, &sw, CaseBMode::wholesale) == want);
        CHECK(sr.b_tested == 0);
        CHECK(sr.b_arc_row_mismatch == 0);
        CHECK(sr.b_a1_row_mismatch == 0);
        (want.empty() ? not_fc : fc) += 1;
        by_rule += sr.found[EngineStats::kEdge];
      }
  // The triple is FC through −w_0r ∈ int(F_1 + F_2), an open condition: every variant stays FC,
  // found by the rule where a stays on F_2's boundary and by another source where it does not.
  CHECK(fc == 13);
  CHECK(not_fc == 0);
  CHECK(by_rule > 0);
}

TEST_CASE("--stats: per-source counts agree with an independent count of the (a) condition and the pairs") {
  fuzz::Rng rng(31);
  std::vector<ContactSet> sets = {fuzz::grid_rectangle(2, 1, 2, Q(1, 2)), fuzz::grid_rectangle(3, 2, 2, Q(1, 2)),
                                  fuzz::random_polygon(rng, 14, 5, Q(1, 5)), fuzz::random_polygon(rng, 12, 4, Q(1))};
  for (int r = 0; r < 200; ++r) sets.push_back(small_integer_set(rng, 3 + rng.below(6)));
  std::uint64_t crossings_seen = 0, pair_triples_seen = 0;
  for (const auto& s : sets) {
    EngineStats st;
    const Triples got = engine(s, &st), want = brute(s);
    REQUIRE(got == want);  // the counts below come from the brute force's list
    const auto w = boundary_wrenches(s);
    const auto pairs = fc_pairs(WrenchTable(s));
    auto is_pair = [&](std::uint32_t a, std::uint32_t b) {
      if (a > b) std::swap(a, b);
      return std::find(pairs.begin(), pairs.end(), std::array<std::uint32_t, 2>{a, b}) != pairs.end();
    };
    // (a), straight from its definition on exact wrenches: u of one contact strictly above the
    // plane of F_i, v of the other strictly below, det[u, v, w_il] < 0 < det[u, v, w_ir].
    auto crossing = [&](std::uint32_t i, std::uint32_t j, std::uint32_t k) {
      const Wrench &il = w[2 * i], &ir = w[2 * i + 1];
      if (is_zero(cross(il, ir))) return false;  // no plane: (a) does not run
      for (int flip = 0; flip < 2; ++flip) {
        const std::uint32_t a = flip ? k : j, b = flip ? j : k;
        for (std::uint32_t x = 0; x < 2; ++x)
          for (std::uint32_t y = 0; y < 2; ++y) {
            const Wrench &u = w[2 * a + x], &v = w[2 * b + y];
            if (sgn(det(ir, il, u)) > 0 && sgn(det(ir, il, v)) < 0 && sgn(det(u, v, il)) < 0 && sgn(det(u, v, ir)) > 0)
              return true;
          }
      }
      return false;
    };
    std::uint64_t with_pair = 0, by_crossing = 0;
    for (const auto& [i, j, k] : want) {
      if (is_pair(i, j) || is_pair(i, k) || is_pair(j, k)) ++with_pair;
      else by_crossing += crossing(i, j, k);
    }
    const std::uint64_t K = want.size();
    CHECK(st.triples == K);
    CHECK(st.found[EngineStats::kPair] == with_pair);
    CHECK(st.only[EngineStats::kPair] == with_pair);
    CHECK(st.found[EngineStats::kCrossing] == by_crossing);
    // Every other FC triple was a candidate that survived; each was found by at least one source.
    CHECK(st.candidates - st.rejected == K - with_pair);
    CHECK(st.rejected <= st.tested);
    CHECK(st.tested <= st.candidates);
    std::uint64_t found = 0, only = 0;
    for (unsigned src = 0; src < EngineStats::kPair; ++src) {
      CHECK(st.only[src] <= st.found[src]);
      CHECK(st.found[src] <= st.proposed[src]);
      found += st.found[src];
      only += st.only[src];
    }
    CHECK(found >= K - with_pair);
    CHECK(only <= K - with_pair);
    crossings_seen += by_crossing;
    pair_triples_seen += with_pair;
  }
  CHECK(crossings_seen > 0);
  CHECK(pair_triples_seen > 0);
}

TEST_CASE("one anchor with more than 4096 wrenches below its plane: (a)'s summary words, against the brute force") {
  // Anchor 0 has the wrenches (1, 0, 0), (0, 1, 0): its plane is t = 0 and a wrench is below it
  // when t > 0. The other 2 × 2079 wrenches are below, except those of 20 contacts, chosen so that
  // their fans cross −F_0 with almost every wrench below (α and β prefixes of nearly all 4118
  // positions): the bitmap over β positions of (a)'s sweep is read through two summary words.
  {
    const int side = 1;
    fuzz::Rng rng(4097);
    std::vector<Wrench> w = {{Q(1), Q(0), Q(0)}, {Q(0), Q(1), Q(0)}};
    const std::size_t contacts = 2080, few = 20;
    while (w.size() < 2 * contacts) {
      if (w.size() / 2 <= few)
        w.push_back({Q(rng.between(-3, 3)), Q(side * rng.between(-120, -80)), Q(-side * rng.between(1, 3))});
      else {
        // Both wrenches of a contact close together: neighbours in the α and β orders, so that the
        // contacts at β positions past 4096 have no wrench before it to be found through.
        const Wrench v{Q(side * 100 * rng.between(-50, -1)), Q(100 * rng.between(-50, 50)), Q(side * 100 * rng.between(1, 50))};
        w.push_back(v);
        w.push_back(v + Wrench{Q(0), Q(1), Q(1)});
      }
    }
    const WrenchTable t(w);
    std::size_t majority = 0;
    for (std::size_t r = 2; r < w.size(); ++r) majority += sgn(w[r].t) == side;
    REQUIRE(majority > 4096);
    Engine<WrenchTable> e(t);
    Triples got;
    e.anchor_fc_triples(0, [&](std::uint32_t i, std::uint32_t j, std::uint32_t k) { got.push_back({i, j, k}); });
    // The brute force for the triples {0, j, k}.
    const auto n = static_cast<std::uint32_t>(contacts);
    std::vector<char> pair0(n, 0);
    for (std::uint32_t j = 1; j < n; ++j) pair0[j] = pair_spans(t, 0, j);
    // (a) straight from its definition: u of one contact strictly above the plane, v of the
    // other strictly below, det[u, v, w_0l] < 0 < det[u, v, w_0r].
    auto crossing = [&](std::uint32_t j, std::uint32_t k) {
      for (int flip = 0; flip < 2; ++flip)
        for (std::uint32_t x = 0; x < 2; ++x)
          for (std::uint32_t y = 0; y < 2; ++y) {
            const Wrench &u = w[2 * (flip ? k : j) + x], &v = w[2 * (flip ? j : k) + y];
            if (sgn(det(w[1], w[0], u)) > 0 && sgn(det(w[1], w[0], v)) < 0 && sgn(det(u, v, w[0])) < 0 &&
                sgn(det(u, v, w[1])) > 0)
              return true;
          }
      return false;
    };
    Triples want;
    std::uint64_t by_crossing = 0;
    for (std::uint32_t j = 1; j < n; ++j)
      for (std::uint32_t k = j + 1; k < n; ++k) {
        const std::uint32_t idx[6] = {0, 1, 2 * j, 2 * j + 1, 2 * k, 2 * k + 1};
        const bool with_pair = pair0[j] || pair0[k] || pair_spans(t, j, k);
        if (with_pair || spans(t, idx, 6)) want.push_back({0, j, k});
        // Only triples with a wrench of the few above the plane can cross it.
        if (!with_pair && (j <= few || k <= few) && crossing(j, k)) ++by_crossing;
      }
    CHECK(got == want);
    CHECK(want.size() > 1000);
    // (c) finds most of these too: the count catches a crossing (a) alone missed.
    CHECK(e.stats.found[EngineStats::kCrossing] == by_crossing);
    CHECK(by_crossing > 0);
  }
}

// ---- (c) by halfplane range reporting (docs/engine.md step 5, "Cost") ----
namespace {

Triples engine_c(const ContactSet& s, CSweepMode c, EngineStats* st = nullptr) {
  const WrenchTable t(s);
  Engine<WrenchTable> e(t);
  e.set_c_sweep(c);
  Triples out;
  e.fc_triples([&](std::uint32_t i, std::uint32_t j, std::uint32_t k) { out.push_back({i, j, k}); });
  if (st) *st = e.stats;
  return out;
}

// The worst case for the scan: every contact pushes from below (normals (−1…1, 5…9)),
// random rational positions; no FC triple, every arc long.
ContactSet below_set(fuzz::Rng& rng, std::size_t n, const Q& mu, std::int64_t range = 1000000) {
  ContactSet s;
  for (std::size_t i = 0; i < n; ++i) {
    const Vec2 p{Q(rng.between(-range, range), 1000), Q(rng.between(-range, range), 1000)};
    const Vec2 nrm{Q(rng.between(-1, 1)), Q(rng.between(5, 9))};
    s.contacts.push_back(contact_from_normal(p, nrm, mu));
  }
  return s;
}

// The tree and the scan report the same (l, wrench) incidences, so even the proposal counts agree.
void check_c_modes(const ContactSet& s, std::uint64_t* tree_queries = nullptr, const Triples* want = nullptr) {
  EngineStats ss, st;
  const Triples scan = engine_c(s, CSweepMode::scan, &ss);
  const Triples tree = engine_c(s, CSweepMode::tree, &st);
  CHECK(tree == scan);
  if (want) CHECK(scan == *want);
  CHECK(st.proposed[EngineStats::kCone] == ss.proposed[EngineStats::kCone]);
  CHECK(st.found[EngineStats::kCone] == ss.found[EngineStats::kCone]);
  CHECK(st.c_tree_abandoned == 0);  // forced: no budget
  CHECK(ss.c_tree_queries == 0);
  if (tree_queries) *tree_queries += st.c_tree_queries;
}

}  // namespace

TEST_CASE("(c) by halfplane range reporting equals the scan and the brute force on every fuzz family") {
  fuzz::Rng rng(1414);
  std::uint64_t queries = 0;
  for (const auto& fam : fuzz::families()) {
    CAPTURE(fam.name);
    for (int rep = 0; rep < 25; ++rep) {
      const fuzz::Generated g = fuzz::generate(fam, rng, fuzz::GenOptions{});
      const Triples want = brute(g.set);
      check_c_modes(g.set, &queries, &want);
    }
  }
  CHECK(queries > 1000);
}

TEST_CASE("(c) by halfplane range reporting on random small-integer configurations") {
  // Equal positions, μ = 0 (rays: binary searches on a run), explicit edges, wrenches on Π_i.
  fuzz::Rng rng(77);
  const std::size_t runs = runs_from_env(1500);
  std::uint64_t queries = 0;
  for (std::size_t r = 0; r < runs; ++r) {
    const ContactSet s = small_integer_set(rng, 3 + rng.below(10));
    const Triples want = brute(s);
    check_c_modes(s, &queries, &want);
  }
  CHECK(queries > 1000);
}

TEST_CASE("(c) by halfplane range reporting: an anchor whose later wrenches all lie on its plane") {
  // Found by EXACTGRASP_ENGINE_RUNS=100000 (run 52812): contacts 1–4 share a position, so for
  // anchor 1 every later wrench lies on Π_1 and the structure had no wrench off it to sort Π_1's
  // runs by; the ray of contact 2 then missed contact 3's wrench (3 proposals against the scan's
  // 4, the same triples). No triple of such an anchor is FC (six wrenches in one plane), so (c)
  // proposes nothing there, in both modes.
  ContactSet s;
  s.contacts.push_back(edge(Q(0), Q(0), Q(2), Q(-1), Q(-2), Q(-1)));
  s.contacts.push_back(edge(Q(-1), Q(1), Q(1, 2), Q(-1), Q(-1, 2), Q(-1)));
  s.contacts.push_back(edge(Q(-1), Q(1), Q(1), Q(-1), Q(1), Q(-1)));
  s.contacts.push_back(edge(Q(-1), Q(1), Q(-1), Q(-1), Q(-1), Q(1)));
  s.contacts.push_back(edge(Q(-1), Q(1), Q(-1), Q(0), Q(0), Q(1)));
  const Triples want = brute(s);
  check_c_modes(s, nullptr, &want);
  // Anchor 1 alone: nothing proposed by (c) (its later wrenches are all on Π_1).
  for (CSweepMode m : {CSweepMode::scan, CSweepMode::tree}) {
    const WrenchTable t(s);
    Engine<WrenchTable> e(t);
    e.set_c_sweep(m);
    Triples got;
    e.anchor_fc_triples(1, [&](std::uint32_t i, std::uint32_t j, std::uint32_t k) { got.push_back({i, j, k}); });
    CHECK(got.empty());
    CHECK(e.stats.proposed[EngineStats::kCone] == 0);
  }
  // Just off that boundary: contact 4 moved by 2^-60 either way, so its wrenches leave Π_1 and
  // anchor 1's (c) runs again; the structure must still agree with the scan and the brute force.
  const Q tiny = Q(1) / Q(mpz_class(1) << 60);
  for (const Q& d : {tiny, Q(-tiny)})
    for (int axis = 0; axis < 2; ++axis) {
      ContactSet t = s;
      (axis == 0 ? t.contacts[4].p.x : t.contacts[4].p.y) += d;
      const Triples want_t = brute(t);
      check_c_modes(t, nullptr, &want_t);
    }
}

TEST_CASE("(c) by halfplane range reporting: many wrenches on the anchor plane, long runs of equal direction") {
  // Grid-sampled rectangles: contacts share normals and lines, so runs of equal direction around
  // a are long and many wrenches lie on Π_i; the μ values make the fans' edges meet the grid.
  std::uint64_t queries = 0;
  for (const Q& mu : {Q(0), Q(1, 2), Q(1), Q(2), Q(1, 3)})
    for (int k : {2, 4, 6}) {
      const ContactSet s = fuzz::grid_rectangle(3, 2, k, mu);
      CAPTURE(mu.get_str());
      CAPTURE(k);
      const Triples want = brute(s);
      check_c_modes(s, &queries, &want);
    }
  // Small-integer positions on few lines with few normals: collinear wrenches everywhere.
  fuzz::Rng rng(4242);
  for (int r = 0; r < 60; ++r) {
    ContactSet s;
    const std::size_t n = 10 + rng.below(20);
    for (std::size_t c = 0; c < n; ++c) {
      const Vec2 p{Q(rng.between(-3, 3)), Q(rng.below(3) == 0 ? 0 : rng.between(-1, 1))};
      const Vec2 nrm{Q(rng.between(-1, 1)), Q(rng.between(1, 2))};
      const Q mus[] = {Q(0), Q(1, 2), Q(1)};
      s.contacts.push_back(contact_from_normal(p, nrm, mus[rng.below(3)]));
    }
    const Triples want = brute(s);
    check_c_modes(s, &queries, &want);
  }
  CHECK(queries > 100);
}

TEST_CASE("(c) by halfplane range reporting across the tree's node boundaries (the 'below' family)") {
  // Nodes of at most 8 points are scanned, larger ones hold a hull: sides of 1 … 80 wrenches
  // cover leaves only, one and two levels, and splits at every parity.
  fuzz::Rng rng(88);
  std::uint64_t queries = 0;
  for (std::size_t n = 3; n <= 40; ++n)
    for (const Q& mu : {Q(1, 2), Q(1, 5), Q(2)}) {
      const ContactSet s = below_set(rng, n, mu, n % 3 == 0 ? 3 : 1000000);  // small range: coincidences
      CAPTURE(n);
      if (n <= 16) {
        const Triples want = brute(s);
        check_c_modes(s, &queries, &want);
      } else {
        check_c_modes(s, &queries);
      }
    }
  CHECK(queries > 1000);
}

TEST_CASE("(c) adaptive: the 'below' family goes through the tree, the result is the scan's") {
  fuzz::Rng rng(5);
  const ContactSet s = below_set(rng, 300, Q(1, 2));
  EngineStats sa, ss;
  const Triples a = engine_c(s, CSweepMode::adaptive, &sa);
  const Triples sc = engine_c(s, CSweepMode::scan, &ss);
  CHECK(a == sc);
  CHECK(a.empty());  // all push from below: no FC triple
  CHECK(sa.c_tree_anchors > 0);
  CHECK(sa.c_tree_queries > 1000);
  CHECK(sa.proposed[EngineStats::kCone] == ss.proposed[EngineStats::kCone]);
  // The point of the structure: far fewer wrenches looked at than the scan's.
  CHECK(sa.wedge_scanned < ss.wedge_scanned);
  // A polygon with many FC triples: the budget sends output-heavy arcs back to the scan.
  const ContactSet poly = fuzz::random_polygon(rng, 200, 16, Q(1));
  EngineStats pa, ps;
  CHECK(engine_c(poly, CSweepMode::adaptive, &pa) == engine_c(poly, CSweepMode::scan, &ps));
  CHECK(pa.proposed[EngineStats::kCone] == ps.proposed[EngineStats::kCone]);
}
