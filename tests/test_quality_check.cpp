// verify --quality-column's core (verify/quality_check.hpp): |reported − eps| > EPS decided exactly
// on its boundary and 2^-60 off both sides, and the Kendall counts (inversions, exact ties,
// reported ties) equal a brute force over all pairs, on rational and algebraic values.
#include <doctest/doctest.h>

#include "exactgrasp/exact/oracle.hpp"
#include "exactgrasp/exact/wrench_table.hpp"
#include "exactgrasp/fuzz/generators.hpp"
#include "exactgrasp/verify/quality_check.hpp"

using namespace exactgrasp;

namespace {

ContactSet pair_set() {
  ContactSet s;
  s.contacts.push_back(contact_from_normal({0, 0}, {1, 0}, Q(1, 2)));
  s.contacts.push_back(contact_from_normal({2, 0}, {-1, 0}, Q(1, 2)));
  return s;
}

}  // namespace

TEST_CASE("quality_off: |reported - eps| = EPS exactly is within, 2^-60 beyond is off, both sides") {
  QualityParams p;
  p.center = {1, 0};
  const Quality q = grasp_quality(pair_set(), {0, 1}, p);  // eps = 1/3
  Q d = 1;
  for (int k = 0; k < 60; ++k) d /= 2;
  for (const Q& tol : {Q(0), Q(1, 1000)}) {
    CAPTURE(tol.get_str());
    const Q third(1, 3);
    CHECK_FALSE(quality_off(q.exact, Q(third + tol), tol));
    CHECK_FALSE(quality_off(q.exact, Q(third - tol), tol));
    CHECK(quality_off(q.exact, Q(third + tol + d), tol));
    CHECK(quality_off(q.exact, Q(third - tol - d), tol));
    CHECK_FALSE(quality_off(q.exact, Q(third + tol - d), tol) != (tol == 0));
  }
  // algebraic: eps = 2/(3 sqrt 5) is never a rational, so with EPS = 0 every report is off
  p.normalisation = ForceNormalisation::UnitEdge;
  const Quality a = grasp_quality(pair_set(), {0, 1}, p);
  CHECK(quality_off(a.exact, a.lower, 0));
  CHECK(quality_off(a.exact, a.upper, 0));
  CHECK_FALSE(quality_off(a.exact, a.lower, Q(a.upper - a.lower)));
}

TEST_CASE("Kendall counts equal a brute force over all pairs, with exact and reported ties") {
  std::size_t total_inv = 0, total_ties = 0, total_rties = 0;
  for (std::uint64_t seed = 1; seed <= 12; ++seed) {
    fuzz::Rng rng(seed);
    const fuzz::Family* fam = fuzz::find_family(seed % 2 ? "rectangle" : "generic");
    if (!fam) fam = &fuzz::families().front();
    fuzz::GenOptions o;
    o.min_n = 6;
    o.max_n = 8;
    const ContactSet set = fuzz::generate(*fam, rng, o).set;
    const WrenchTable t(set);
    std::vector<ReportedQuality> listed;
    std::size_t line = 0;
    const std::uint32_t n = static_cast<std::uint32_t>(set.size());
    for (std::uint32_t i = 0; i < n; ++i)
      for (std::uint32_t j = i + 1; j < n; ++j)
        for (std::uint32_t k = j + 1; k < n; ++k)
          if (is_force_closure(t, std::vector<std::uint32_t>{i, j, k}))
            listed.push_back({{i, j, k}, ++line, Q(static_cast<long>(rng.below(5)), 4)});  // many reported ties
    QualityParams p;
    p.normalisation = seed % 3 ? ForceNormalisation::None : ForceNormalisation::UnitNormal;
    const QualityCheck c = check_quality(set, listed, p, Q(1, 10));
    REQUIRE(c.rows.size() == listed.size());
    std::uint64_t inv = 0, ties = 0, rties = 0, off = 0;
    for (std::size_t a = 0; a < c.rows.size(); ++a) {
      off += c.rows[a].off;
      CHECK(c.rows[a].exact.fc);
      for (std::size_t b = a + 1; b < c.rows.size(); ++b) {
        const int e = c.rows[a].exact.exact.compare(c.rows[b].exact.exact);
        const int r = sgn(c.rows[a].listed.reported - c.rows[b].listed.reported);
        if (e == 0) ++ties;
        else if (r == 0) ++rties;
        else if (e != r) ++inv;
      }
    }
    CAPTURE(seed);
    CHECK(c.inversions == inv);
    CHECK(c.exact_ties == ties);
    CHECK(c.reported_ties == rties);
    CHECK(c.off == off);
    CHECK(c.pairs == listed.size() * (listed.size() - (listed.empty() ? 0 : 1)) / 2);
    total_inv += inv;
    total_ties += ties;
    total_rties += rties;
  }
  CHECK(total_inv > 0);
  CHECK(total_ties > 0);
  CHECK(total_rties > 0);
}
