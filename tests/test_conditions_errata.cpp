// Pins every seed erratum of docs/seed-errata.md with its smallest known configuration: the
// literal reading of the seed formula disagrees with the geometric form there, the corrected seed
// form agrees, and the brute-force oracle says which one is right.
//
// The "search" test case (skipped by default; run with --no-skip) re-derives the examples from the
// default exhaustive grid.
#include <doctest/doctest.h>

#include <cstdio>
#include <map>

#include "conditions_fixtures.hpp"

using namespace exactgrasp;
using namespace exactgrasp::testing;

namespace {

const CaseResult* find(const std::vector<CaseResult>& cs, CaseKind k, Version v, std::uint32_t anchor,
                       const std::vector<std::uint32_t>& wit) {
  for (const auto& c : cs)
    if (c.kind == k && c.version == v && c.anchor == anchor && c.wrenches == wit) return &c;
  return nullptr;
}

struct Pin {
  const char* id;
  ContactSet set;
  CaseKind kind;
  Version version;
  std::uint32_t anchor;
  std::vector<std::uint32_t> wit;
  bool truth;  // the geometric (and corrected seed) verdict; the literal reading says !truth
};

Contact E(long px, long py, long lx, long ly, long rx, long ry) {
  return ce({q(px), q(py)}, {q(lx), q(ly)}, {q(rx), q(ry)});
}

}  // namespace

TEST_CASE("seed errata pins") {
  // Found by the search below on the default grid (first example of each kind).
  const std::vector<Pin> pins = {
      // E1: A.2's "α_p" read literally when the A.1 row's p is in V_R: a missed FC triple …
      {"E1-missed", set_of({E(0, 0, 1, 0, 1, 0), E(-1, -1, 0, -1, -1, 0), E(0, -1, 1, 1, 1, -1)}),
       CaseKind::CaseB1i, Version::beta, 1, {4, 5, 0}, true},
      // … and a triple the literal formula declares FC that is not.
      {"E1-unsound", set_of({E(0, 0, 1, 0, 1, 0), E(-1, 0, 0, -1, -1, 0), E(0, 1, 0, 1, 1, 1)}),
       CaseKind::CaseB1i, Version::beta, 2, {2, 3, 0}, false},
      {"E1-unsound-b1ii", set_of({E(0, 0, 1, 0, 1, 0), E(-1, -1, -1, 1, 1, 1), E(-1, 1, -1, -1, -1, 1)}),
       CaseKind::CaseB1ii, Version::alpha, 2, {0, 2, 1, 3}, false},
      // E2: A.3 puts r on the same side of the plane of F_i as p′.
      {"E2-unsound", set_of({E(0, 0, 1, 0, 1, 0), E(-1, -1, 1, 1, 1, 0), E(0, -1, -1, 0, 0, 1)}),
       CaseKind::CaseB2ii, Version::beta, 1, {4, 5, 0}, false},
      {"E2-missed", set_of({E(0, 0, 1, 0, 1, 0), E(-1, -1, 0, 1, 1, 1), E(1, 1, -1, -1, -1, 1)}),
       CaseKind::CaseB2ii, Version::beta, 1, {4, 5, 0}, true},
      // E3: A.4 lists only p′ positive / q′ negative.
      {"E3-missed", set_of({E(0, 0, 1, 1, 1, 0), E(-1, -1, 0, -1, -1, -1), E(-1, 0, -1, 0, 0, 1)}),
       CaseKind::CaseB2iii, Version::alpha, 1, {5, 4, 0, 1}, true},
  };
  for (const auto& pin : pins) {
    INFO(pin.id << "\n" << text(pin.set));
    const auto w = boundary_wrenches(pin.set);
    std::uint32_t others[2], n = 0;
    for (std::uint32_t c = 0; c < 3; ++c)
      if (c != pin.anchor) others[n++] = c;
    const auto cs = anchor_cases(w, pin.anchor, others);
    const CaseResult* c = find(cs, pin.kind, pin.version, pin.anchor, pin.wit);
    REQUIRE(c != nullptr);
    CHECK(c->geometric == pin.truth);
    CHECK(c->seed == pin.truth);
    CHECK(c->literal == !pin.truth);
    // The oracle on the grasp the condition names: FC when the condition truly holds; when only
    // the literal reading holds, the named grasp is not FC (the literal formula is unsound) —
    // except that another case may make it FC, which is then not the literal condition's merit.
    if (pin.truth) CHECK(oracle_fc(pin.set, c->grasp));
    if (!pin.truth) CHECK_FALSE(oracle_fc(pin.set, c->grasp));  // the literal reading is unsound
  }
}

TEST_CASE("search for errata examples" * doctest::skip()) {
  std::vector<Contact> all;
  const Vec2 dirs[8] = {{1, 0}, {1, 1}, {0, 1}, {-1, 1}, {-1, 0}, {-1, -1}, {0, -1}, {1, -1}};
  for (int x = -1; x <= 1; ++x)
    for (int y = -1; y <= 1; ++y)
      for (int r = 0; r < 8; ++r)
        for (int a = 0; a < 3; ++a) {
          Contact c;
          c.p = {Q(x), Q(y)};
          c.right = dirs[r];
          c.left = dirs[(r + a) % 8];
          all.push_back(c);
        }
  Contact c0;
  c0.p = {0, 0};
  std::map<std::string, int> seen;
  for (int r0 = 0; r0 < 2; ++r0)
    for (int a0 = 0; a0 < 3; ++a0) {
      c0.right = dirs[r0];
      c0.left = dirs[(r0 + a0) % 8];
      for (std::size_t s = 0; s < all.size(); ++s)
        for (std::size_t u = s; u < all.size(); ++u) {
          const ContactSet set = set_of({c0, all[s], all[u]});
          const auto w = boundary_wrenches(set);
          for (const auto& c : triple_cases(w, 0, 1, 2)) {
            if (!c.has_frame || c.literal == c.geometric) continue;
            const bool fc = oracle_fc(set, c.grasp);
            const std::string key = std::string(name(c.kind)) + (c.literal ? " literal-true" : " literal-false") +
                                    (fc ? " fc" : " not-fc");
            if (seen[key]++) continue;
            std::printf("%s: %s %s anchor %u wrenches", key.c_str(), name(c.kind), name(c.version), c.anchor);
            for (auto x : c.wrenches) std::printf(" %u", x);
            std::printf("\n%s", text(set).c_str());
          }
        }
    }
}
