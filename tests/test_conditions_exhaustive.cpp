// Exhaustive agreement of the two forms of every case condition, sufficiency against the
// brute-force oracle, and the completeness gap of the union of all cases.
//
// Grid (default): contact 0 at (0,0) with normal (1,0); contacts 1, 2 anywhere on {-1,0,1}² with
// one of 8 normals (axis and diagonal); every μ ∈ {0, 1/2, 1}; contacts 1 ≤ 2 unordered.
// Translating and rotating by 90° are linear maps of wrench space with det 1, which preserve every
// sign every condition depends on, so fixing contact 0 loses nothing.
// EXACTGRASP_EXHAUSTIVE=full: {-2..2}², 8 normals, μ ∈ {0, 1/2, 1, 2}.
// EXACTGRASP_EXHAUSTIVE=small (and ASan builds by default): every other "other" contact.
#include <doctest/doctest.h>

#include <chrono>
#include <cstdio>
#include <map>
#include <random>

#include "conditions_fixtures.hpp"

using namespace exactgrasp;
using namespace exactgrasp::testing;

namespace {

struct Grid {
  std::vector<Vec2> pos;
  std::vector<Vec2> normals;
  std::vector<Q> mus;
};

Grid grid(bool full) {
  Grid g;
  const int R = full ? 2 : 1;
  for (int x = -R; x <= R; ++x)
    for (int y = -R; y <= R; ++y) g.pos.push_back({Q(x), Q(y)});
  for (int x = -1; x <= 1; ++x)
    for (int y = -1; y <= 1; ++y)
      if (x || y) g.normals.push_back({Q(x), Q(y)});
  g.mus = {Q(0), Q(1, 2), Q(1)};
  if (full) g.mus.push_back(Q(2));
  return g;
}

std::vector<Contact> all_contacts(const Grid& g) {
  std::vector<Contact> out;
  for (const auto& p : g.pos)
    for (const auto& n : g.normals)
      for (const auto& mu : g.mus) out.push_back(contact_from_normal(p, n, mu));
  return out;
}

struct Tally {
  std::uint64_t instances = 0, geometric = 0, seed_mismatch = 0, literal_mismatch = 0,
                insufficient = 0, no_frame = 0;
  std::string first_seed_mismatch, first_literal_mismatch, first_insufficient;
};

std::string describe(const CaseResult& c) {
  std::string s = std::string(name(c.kind)) + " " + name(c.version) + " anchor " +
                  std::to_string(c.anchor) + " wrenches";
  for (auto x : c.wrenches) s += " " + std::to_string(x);
  s += " geometric " + std::to_string(c.geometric) + " seed " + std::to_string(c.seed) +
       " literal " + std::to_string(c.literal);
  return s;
}

}  // namespace

struct Report {
  std::map<CaseKind, Tally> tally;
  std::uint64_t configs = 0, fc = 0, gap = 0;
};

Report run(const char* label, const std::vector<Contact>& firsts, const std::vector<Contact>& others) {
  predicate_stats().reset();

  std::map<CaseKind, Tally> tally;
  std::uint64_t configs = 0, fc = 0, found = 0, gap = 0, found_not_fc = 0, spanning_mismatch = 0;
  std::uint64_t gap_frictionless = 0;
  std::vector<std::string> gap_examples;
  const auto t0 = std::chrono::steady_clock::now();

  for (const auto& c0 : firsts)
    for (std::size_t s = 0; s < others.size(); ++s)
      for (std::size_t u = s; u < others.size(); ++u) {
        const ContactSet set = set_of({c0, others[s], others[u]});
        const auto w = boundary_wrenches(set);
        ++configs;
        const auto cases = triple_cases(w, 0, 1, 2);
        const WrenchTable table(w);
        for (const auto& c : cases) {
          Tally& t = tally[c.kind];
          ++t.instances;
          t.geometric += c.geometric;
          if (!c.has_frame) {
            ++t.no_frame;
          } else {
            if (c.seed != c.geometric) {
              if (t.seed_mismatch++ == 0) t.first_seed_mismatch = describe(c) + "\n" + text(set);
            }
            if (c.literal != c.geometric) {
              if (t.literal_mismatch++ == 0) t.first_literal_mismatch = describe(c) + "\n" + text(set);
            }
          }
          if (c.geometric && !is_force_closure(table, c.grasp)) {
            if (t.insufficient++ == 0) t.first_insufficient = describe(c) + "\n" + text(set);
          }
          if (c.kind == CaseKind::CaseC) {
            const std::uint32_t a_idx = 2 * c.anchor + (c.version == Version::alpha ? 0u : 1u);
            std::vector<EWrench> W;
            for (auto x : c.wrenches) W.push_back(enclose(w[x]));
            if (geom::interior_by_spanning(enclose(-w[a_idx]), W) != c.geometric) ++spanning_mismatch;
          }
        }
        const std::uint32_t tri[3] = {0, 1, 2};
        const bool is_fc = is_force_closure(table, tri);
        const bool is_found = triple_found(cases);
        fc += is_fc;
        found += is_found;
        if (is_found && !is_fc) ++found_not_fc;
        if (is_fc && !is_found) {
          ++gap;
          bool frictionless = false;
          for (const auto& c : set.contacts) frictionless |= sgn(cross(c.right, c.left)) == 0;
          gap_frictionless += frictionless;
          if (gap_examples.size() < 6) gap_examples.push_back(text(set));
        }
      }
  const double secs =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();

  std::printf("exhaustive triples (%s): %llu configurations in %.1f s\n", label,
              static_cast<unsigned long long>(configs), secs);
  for (const auto& [k, t] : tally) {
    std::printf("  %-11s instances %9llu hold %8llu no-frame %8llu seed≠geom %llu literal≠geom %llu "
                "insufficient %llu\n",
                name(k), static_cast<unsigned long long>(t.instances),
                static_cast<unsigned long long>(t.geometric), static_cast<unsigned long long>(t.no_frame),
                static_cast<unsigned long long>(t.seed_mismatch),
                static_cast<unsigned long long>(t.literal_mismatch),
                static_cast<unsigned long long>(t.insufficient));
    if (t.seed_mismatch) std::printf("    first seed mismatch: %s", t.first_seed_mismatch.c_str());
    if (t.literal_mismatch) std::printf("    first literal mismatch: %s", t.first_literal_mismatch.c_str());
    if (t.insufficient) std::printf("    first insufficient: %s", t.first_insufficient.c_str());
  }
  std::printf("  FC triples %llu, found by some case %llu, NOT found (completeness gap) %llu "
              "(%llu of them with a frictionless contact)\n",
              static_cast<unsigned long long>(fc), static_cast<unsigned long long>(found),
              static_cast<unsigned long long>(gap), static_cast<unsigned long long>(gap_frictionless));
  for (const auto& e : gap_examples) std::printf("  gap example:\n%s", e.c_str());
  std::printf("%s", predicate_stats().to_text().c_str());

  for (const auto& [k, t] : tally) {
    INFO(name(k));
    CHECK(t.seed_mismatch == 0);
    CHECK(t.insufficient == 0);
  }
  CHECK(found_not_fc == 0);
  CHECK(spanning_mismatch == 0);
  return {tally, configs, fc, gap};
}

// Contacts with explicit edges whose directions are multiples of 45°: cones of 0°, 45°, 90°, 135°
// (the triangle-corner and other A.4 configurations need cone angles no rational μ on these
// normals gives).
std::vector<Contact> edge_contacts(const std::vector<Vec2>& pos, bool first_only) {
  const Vec2 dirs[8] = {{1, 0}, {1, 1}, {0, 1}, {-1, 1}, {-1, 0}, {-1, -1}, {0, -1}, {1, -1}};
  std::vector<Contact> out;
  for (const auto& p : pos)
    for (int r = 0; r < (first_only ? 2 : 8); ++r)
      for (int ang = 0; ang < 4; ++ang) {
        Contact c;
        c.p = p;
        c.right = dirs[r];
        c.left = dirs[(r + ang) % 8];
        out.push_back(c);
      }
  return out;
}

TEST_CASE("exhaustive triples: normals with mu in {0, 1/2, 1}") {
  const bool full = exhaustive_full();
  const Grid g = grid(full);
  std::vector<Contact> firsts;
  for (const auto& mu : g.mus) firsts.push_back(contact_from_normal({0, 0}, {1, 0}, mu));
  const std::size_t stride = exhaustive_stride();
  const Report r = run(full ? "normal/mu grid, full" : (stride > 1 ? "normal/mu grid, thinned" : "normal/mu grid"),
                       firsts, thin(all_contacts(g), stride));
  // The literal seed formulas are wrong somewhere (docs/seed-errata.md): these must be nonzero.
  CHECK(r.tally.at(CaseKind::CaseB1i).literal_mismatch > 0);
  CHECK(r.tally.at(CaseKind::CaseB2ii).literal_mismatch > 0);
}

TEST_CASE("exhaustive triples: explicit edges at multiples of 45 degrees") {
  const bool full = exhaustive_full();
  std::vector<Vec2> pos;
  const int lo = full ? -1 : 0;
  for (int x = lo; x <= 1; ++x)
    for (int y = lo; y <= 1; ++y) pos.push_back({Q(x), Q(y)});
  // Thinned (sanitizer) run: drop the position (1,1), keep every edge type (the triangle
  // corners (0,0), (1,0), (0,1) and their A.4 configurations stay).
  const bool thinned = !full && exhaustive_stride() > 1;
  if (thinned) pos.pop_back();
  const Report r = run(full ? "45-degree edge grid, full" : (thinned ? "45-degree edge grid, thinned" : "45-degree edge grid"),
                       edge_contacts({{Q(0), Q(0)}}, true), edge_contacts(pos, false));
  CHECK(r.tally.at(CaseKind::CaseB2iii).geometric > 0);
  CHECK(r.tally.at(CaseKind::CaseB2iii).literal_mismatch > 0);
}

TEST_CASE("exhaustive: (a) both forms and FC pairs (pairs)") {
  const Grid g = grid(true);
  const auto others = all_contacts(g);
  std::uint64_t n = 0, mismatch = 0, fc = 0, found = 0, wrong = 0;
  for (const auto& mu : g.mus) {
    const Contact c0 = contact_from_normal({0, 0}, {1, 0}, mu);
    for (const auto& c1 : others) {
      const ContactSet set = set_of({c0, c1});
      const auto w = boundary_wrenches(set);
      const WrenchTable table(w);
      const std::uint32_t pr[2] = {0, 1};
      const bool is_fc = is_force_closure(table, pr);
      bool is_found = false;
      for (std::uint32_t i = 0; i < 2; ++i) {
        const std::uint32_t o[1] = {1 - i};
        for (const auto& c : anchor_cases(w, i, o)) {
          ++n;
          if (c.has_frame && c.seed != c.geometric) ++mismatch;
          is_found |= c.geometric;
        }
      }
      fc += is_fc;
      found += is_found;
      wrong += is_found != is_fc;
    }
  }
  std::printf("exhaustive pairs: %llu (a) instances, FC pairs %llu, found %llu\n",
              static_cast<unsigned long long>(n), static_cast<unsigned long long>(fc),
              static_cast<unsigned long long>(found));
  CHECK(mismatch == 0);
  CHECK(fc > 0);
  // (a) on a contact fan is complete for pairs: FC pair ⟺ −F_i and F_k cross properly.
  CHECK(wrong == 0);
}

TEST_CASE("random rational triples: forms agree, sufficiency, completeness gap") {
  std::mt19937_64 rng(20240607);
  std::uniform_int_distribution<int> coord(-6, 6), den(1, 4), nrm(-3, 3), mu_pick(0, 6);
  const Q mus[7] = {Q(0), Q(1, 3), Q(1, 2), Q(1), Q(2), Q(3, 2), Q(1, 5)};
  const int n = exhaustive_full() ? 200000 : (exhaustive_stride() > 1 ? 5000 : 20000);
  std::uint64_t mismatch = 0, insufficient = 0, fc = 0, gap = 0, wrong = 0;
  std::string first_gap;
  for (int it = 0; it < n; ++it) {
    std::vector<Contact> cs;
    while (cs.size() < 3) {
      Vec2 nn{Q(nrm(rng)), Q(nrm(rng))};
      if (is_zero(nn)) continue;
      Q px(coord(rng), den(rng)), py(coord(rng), den(rng));
      px.canonicalize();
      py.canonicalize();
      cs.push_back(contact_from_normal({px, py}, nn, mus[mu_pick(rng)]));
    }
    const ContactSet set = set_of(cs);
    const auto w = boundary_wrenches(set);
    const WrenchTable table(w);
    const auto cases = triple_cases(w, 0, 1, 2);
    for (const auto& c : cases) {
      if (c.has_frame && c.seed != c.geometric) ++mismatch;
      if (c.geometric && !is_force_closure(table, c.grasp)) ++insufficient;
    }
    const std::uint32_t tri[3] = {0, 1, 2};
    const bool is_fc = is_force_closure(table, tri), is_found = triple_found(cases);
    fc += is_fc;
    wrong += is_found && !is_fc;
    if (is_fc && !is_found && gap++ == 0) first_gap = text(set);
  }
  std::printf("random rational triples: %d, FC %llu, completeness gap %llu\n%s", n,
              static_cast<unsigned long long>(fc), static_cast<unsigned long long>(gap), first_gap.c_str());
  CHECK(mismatch == 0);
  CHECK(insufficient == 0);
  CHECK(wrong == 0);
  CHECK(fc > 0);
}
