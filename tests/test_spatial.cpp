// The spatial model and the dimension-generic exact force-closure test (docs/spatial.md): the
// rational pyramid, soft fingers, invariance under the torque reference, the filtered test = the
// exact LP = the independent brute check, certificates, and at D = 3 the planar oracle's answers
// on every planar fuzz family.
#include <doctest/doctest.h>

#include <cstdlib>

#include "cli_support.hpp"
#include "exactgrasp/exact/oracle.hpp"
#include "exactgrasp/fuzz/generators.hpp"
#include "exactgrasp/spatial/enumerate.hpp"
#include "exactgrasp/spatial/force_closure.hpp"

using namespace exactgrasp;
using namespace exactgrasp::spatial;
using cli_test::sanitized;

namespace {

// a/b in lowest terms.
Q qq(long a, long b) {
  Q q(a, b);
  q.canonicalize();
  return q;
}

SpatialContact hard(Vec3 p, Vec3 n, Q mu, int m = 4, Q gamma = 0) {
  SpatialContact c;
  c.p = p;
  c.normal = n;
  c.edges = pyramid_edges(n, mu, m);
  c.gamma = gamma;
  return c;
}

SpatialSet set_of(std::vector<SpatialContact> cs) {
  SpatialSet s;
  s.contacts = std::move(cs);
  return s;
}

std::vector<ZVector<6>> primitives(const std::vector<Wrench6>& w) {
  std::vector<ZVector<6>> z;
  for (const auto& x : w) z.push_back(primitive<6>(x));
  return z;
}

// The three ways agree and the certificates hold; returns the verdict.
bool fc_all_ways(const std::vector<Wrench6>& w) {
  const auto z = primitives(w);
  const auto f = decide<6>(z, Method::filtered);
  const auto e = decide<6>(z, Method::exact_lp);
  const bool b = brute_positively_spans<6>(w);
  CHECK(f.fc == e.fc);
  CHECK(f.fc == b);
  CHECK_FALSE(check_decision<6>(f, z).has_value());
  CHECK_FALSE(check_decision<6>(e, z).has_value());
  return b;
}

}  // namespace

TEST_CASE("the rational pyramid: the standard 4-edge pyramid for axis normals, inscribed for any normal") {
  const auto e = pyramid_edges({0, 0, 1}, 1, 4);
  REQUIRE(e.size() == 4);
  CHECK(e[0] == Vec3{0, 1, 1});
  CHECK(e[1] == Vec3{-1, 0, 1});
  CHECK(e[2] == Vec3{0, -1, 1});
  CHECK(e[3] == Vec3{1, 0, 1});
  CHECK(pyramid_edges({0, 0, 5}, 0, 4) == std::vector<Vec3>{Vec3{0, 0, 5}});  // mu = 0: frictionless
  for (int m = kMinEdges; m <= 12; ++m)
    for (int j = 0; j < m; ++j) {
      const auto [c, s] = circle_point(j, m);
      CHECK(c * c + s * s == 1);
    }
  fuzz::Rng rng(7);
  for (int t = 0; t < 200; ++t) {
    // Each draw its own statement (an argument list leaves their order to the compiler), every
    // number canonical (GMP's operations require it: Q(15, 10) made results such as 0/2).
    const Q nx(rng.between(-9, 9)), ny(rng.between(-9, 9));
    const long za = rng.between(-9, 9), zb = 1 + static_cast<long>(rng.below(5));
    const Vec3 n{nx, ny, qq(za, zb)};
    if (is_zero(n)) continue;
    const Q mu = qq(rng.between(1, 20), 10);
    const int m = static_cast<int>(rng.between(3, 9));
    for (const auto& x : pyramid_edges(n, mu, m)) {
      // normal part exactly n, tangential part inside the circle of radius mu |n|
      const Vec3 tan{x[0] - n[0], x[1] - n[1], x[2] - n[2]};
      CHECK(dot(tan, n) == 0);
      CHECK(dot(tan, tan) <= mu * mu * dot(n, n));
    }
  }
  // The circle is touched for an axis normal: |t| = mu |n| exactly (tight, not just inside).
  for (const auto& x : pyramid_edges({3, 0, 0}, qq(1, 2), 4)) {
    const Vec3 t{x[0] - 3, x[1], x[2]};
    CHECK(dot(t, t) == qq(9, 4));
  }
}

TEST_CASE("known spatial grasps: hard pairs cannot resist torque about their line, soft pairs can") {
  // A cube [-1,1]^3 squeezed on two opposite faces, mu = 1/2.
  const auto a = hard({-1, 0, 0}, {1, 0, 0}, qq(1, 2)), b = hard({1, 0, 0}, {-1, 0, 0}, qq(1, 2));
  std::vector<Wrench6> w = contact_wrenches(a);
  for (const auto& x : contact_wrenches(b)) w.push_back(x);
  CHECK_FALSE(fc_all_ways(w));
  const auto z = primitives(w);
  const auto d = decide<6>(z);
  // the certificate: torque about the x axis, the line through both contacts (either sign)
  CHECK((d.normal == ZVector<6>{0, 0, 0, 1, 0, 0} || d.normal == ZVector<6>{0, 0, 0, -1, 0, 0}));
  // Soft fingers (gamma = 1/10): torsion about the normal closes the gap.
  const auto sa = hard({-1, 0, 0}, {1, 0, 0}, qq(1, 2), 4, qq(1, 10)), sb = hard({1, 0, 0}, {-1, 0, 0}, qq(1, 2), 4, qq(1, 10));
  std::vector<Wrench6> ws = contact_wrenches(sa);
  for (const auto& x : contact_wrenches(sb)) ws.push_back(x);
  CHECK(ws.size() == 16);
  CHECK(fc_all_ways(ws));
  // Just off the boundary: a soft pair with mu = 0 is not FC (no friction force across x).
  const auto fa = hard({-1, 0, 0}, {1, 0, 0}, 0, 4, qq(1, 10)), fb = hard({1, 0, 0}, {-1, 0, 0}, 0, 4, qq(1, 10));
  std::vector<Wrench6> wf = contact_wrenches(fa);
  for (const auto& x : contact_wrenches(fb)) wf.push_back(x);
  CHECK_FALSE(fc_all_ways(wf));
  // On the boundaries and just off them: gamma = 0 (hard) and mu = 0 are not FC, 2^-60 of either
  // (with the other positive) is.
  const Q tiny(1, mpz_class(1) << 60);
  const auto pair_fc = [&](const Q& mu, const Q& gamma) {
    std::vector<Wrench6> v = contact_wrenches(hard({-1, 0, 0}, {1, 0, 0}, mu, 4, gamma));
    for (const auto& x : contact_wrenches(hard({1, 0, 0}, {-1, 0, 0}, mu, 4, gamma))) v.push_back(x);
    return fc_all_ways(v);
  };
  CHECK_FALSE(pair_fc(qq(1, 2), 0));
  CHECK(pair_fc(qq(1, 2), tiny));
  CHECK_FALSE(pair_fc(0, qq(1, 10)));
  CHECK(pair_fc(tiny, qq(1, 10)));
  CHECK(pair_fc(tiny, tiny));
  // Three hard contacts on one line are not FC; moving the middle one off the line by 1/2^60 with
  // a normal that pins the torque makes a triple of a different set, still decided the same by all.
  const auto c1 = hard({-1, 0, 0}, {1, 0, 0}, 1), c2 = hard({1, 0, 0}, {-1, 0, 0}, 1), c3 = hard({0, 0, 0}, {0, 0, 1}, 1);
  std::vector<Wrench6> wl;
  for (const auto* c : {&c1, &c2, &c3})
    for (const auto& x : contact_wrenches(*c)) wl.push_back(x);
  CHECK_FALSE(fc_all_ways(wl));
}

TEST_CASE("force closure does not depend on the torque reference c or the scale rho > 0") {
  fuzz::Rng rng(11);
  int fc = 0, not_fc = 0;
  for (int t = 0; t < (sanitized() ? 20 : 120); ++t) {
    std::vector<SpatialContact> cs;
    for (int k = 0; k < 3; ++k) {
      Vec3 n{Q(rng.between(-2, 2)), Q(rng.between(-2, 2)), Q(rng.between(-2, 2))};
      if (is_zero(n)) n = {0, 0, 1};
      const Vec3 p{Q(rng.between(-3, 3)), Q(rng.between(-3, 3)), Q(rng.between(-3, 3))};
      const long mu2 = rng.between(0, 4), gamma5 = rng.between(0, 1);  // in this order
      cs.push_back(hard(p, n, qq(mu2, 2), 4, qq(gamma5, 5)));
    }
    const auto set = set_of(cs);
    const std::uint32_t g[3] = {0, 1, 2};
    const bool base = decide<6>(primitives(grasp_wrenches(set, g))).fc;
    const long cx = rng.between(-50, 50), cy = rng.between(-50, 50), cz = rng.between(-50, 50);
    const Vec3 c{qq(cx, 7), qq(cy, 3), Q(cz)};
    const long rn = rng.between(1, 1000), rd = rng.between(1, 1000);
    const Q rho = qq(rn, rd);  // canonical, drawn in a stated order
    CHECK(decide<6>(primitives(grasp_wrenches(set, g, c, rho))).fc == base);
    (base ? fc : not_fc)++;
  }
  CHECK(fc > 0);
  CHECK(not_fc > 0);
}

TEST_CASE("at D = 3 on planar wrenches the generic test gives exactly the planar oracle's answers") {
  // Every planar fuzz family (exact and near-degenerate), every triple and pair of each set.
  const int per_family = sanitized() ? 2 : 8;
  std::size_t sets = 0, grasps = 0, fc = 0;
  fuzz::Rng rng(2026);
  fuzz::GenOptions opt;
  opt.min_n = 3;
  opt.max_n = 7;
  for (const auto& family : fuzz::families())
    for (int k = 0; k < per_family; ++k) {
      const auto g = fuzz::generate(family, rng, opt);
      const WrenchTable table(g.set);
      ++sets;
      const auto n = static_cast<std::uint32_t>(g.set.size());
      for (std::uint32_t i = 0; i < n; ++i)
        for (std::uint32_t j = i + 1; j < n; ++j)
          for (std::uint32_t l = j; l <= n; ++l) {
            Grasp gr = l == j ? Grasp{i, j} : Grasp{i, j, l};
            if (l == n) continue;
            const auto w = grasp_wrenches(g.set, gr);
            std::vector<ZVector<3>> z;
            std::vector<QVector<3>> q;
            for (const auto& x : w) {
              q.push_back({x.x, x.y, x.t});
              z.push_back(primitive<3>(q.back()));
            }
            const bool planar = is_force_closure(table, gr);
            const auto d = decide<3>(z);
            CHECK_MESSAGE(d.fc == planar, family.name);
            CHECK(decide<3>(z, Method::exact_lp).fc == planar);
            if (gr.size() == 2 || (i + j + l) % 3 == 0) CHECK(brute_positively_spans<3>(q) == planar);
            ++grasps;
            fc += planar;
          }
    }
  MESSAGE("planar sets ", sets, ", grasps ", grasps, ", FC ", fc);
  CHECK(sets >= (sanitized() ? 80u : 300u));
  CHECK(fc > 0);
}

#include "exactgrasp/fuzz/spatial_families.hpp"

TEST_CASE("spatial families: the filtered test = the exact LP = the independent brute check") {
  // EXACTGRASP_SPATIAL_RUNS=N: N cases per family (default 40; 8 under the sanitizers).
  const char* env = std::getenv("EXACTGRASP_SPATIAL_RUNS");
  const long per_family = env ? std::atol(env) : (sanitized() ? 8 : 40);
  std::size_t grasps = 0, fc = 0, brute = 0, filtered = 0;
  for (const auto& family : fuzz::spatial_families()) {
    std::size_t family_fc = 0, family_grasps = 0;
    for (long k = 0; k < per_family; ++k) {
      fuzz::Rng rng(fuzz::case_seed(25, static_cast<std::uint64_t>(k) * 131 + family.name.size()));
      const std::size_t n = 2 + rng.below(3);
      const auto set = fuzz::generate_spatial(family, rng, n);
      const auto prepared = prepare(set);
      for (std::size_t fingers = 2; fingers <= n; ++fingers)
        for_each_grasp(prepared, fingers, [&](std::span<const std::uint32_t> g, const Decision<6>& d) {
          const auto z = grasp_primitive_wrenches(prepared, g);
          const auto e = decide<6>(z, Method::exact_lp);
          CHECK_MESSAGE(d.fc == e.fc, family.name, " case ", k);
          CHECK_FALSE(check_decision<6>(d, z).has_value());
          const auto w = grasp_wrenches(set, g);
          if (w.size() <= 12) {
            CHECK_MESSAGE(brute_positively_spans<6>(w) == d.fc, family.name, " case ", k);
            ++brute;
          }
          ++grasps;
          ++family_grasps;
          fc += d.fc;
          family_fc += d.fc;
          filtered += d.by_filter;
        });
    }
    MESSAGE(family.name, ": grasps ", family_grasps, " FC ", family_fc);
  }
  MESSAGE("spatial grasps ", grasps, " (brute-checked ", brute, "), FC ", fc, ", decided by the filter ", filtered);
  CHECK(fc > 0);
  CHECK(grasps - fc > 0);
  if (!env && !sanitized()) CHECK(grasps >= 2000);
}
