#include "exactgrasp/fuzz/spatial_families.hpp"

#include <array>

namespace exactgrasp::fuzz {

namespace {

using spatial::SpatialContact;
using spatial::SpatialSet;
using spatial::Vec3;

Q ratio(std::int64_t a, std::int64_t b) {
  Q q(a, b);
  q.canonicalize();
  return q;
}

SpatialContact pyramid(const Vec3& p, const Vec3& n, const Q& mu, int m = 4, const Q& gamma = 0) {
  SpatialContact c;
  c.p = p;
  c.normal = n;
  c.edges = spatial::pyramid_edges(n, mu, m);
  c.gamma = gamma;
  return c;
}

Q pick_mu(Rng& rng) {
  static const std::array<std::pair<int, int>, 5> kMu = {{{0, 1}, {1, 2}, {1, 1}, {1, 1}, {3, 2}}};
  const auto& m = kMu[rng.below(kMu.size())];
  return ratio(m.first, m.second);
}

// A contact on a face of the box [0,w]×[0,h]×[0,d] at a grid point of step 1/2, inward axis normal.
SpatialContact on_box(Rng& rng, const Q& mu) {
  const std::array<std::int64_t, 3> size = {2, 3, 4};
  const auto axis = rng.below(3);
  const bool high = rng.coin();
  Vec3 p, n{};
  for (std::size_t k = 0; k < 3; ++k) p[k] = ratio(rng.between(0, 2 * size[k]), 2);
  p[axis] = high ? Q(size[axis]) : Q(0);
  n[axis] = high ? -1 : 1;
  return pyramid(p, n, mu);
}

SpatialSet box_grid(Rng& rng, std::size_t n) {
  SpatialSet s;
  for (std::size_t i = 0; i < n; ++i) s.contacts.push_back(on_box(rng, pick_mu(rng)));
  return s;
}

SpatialSet axis_mu1(Rng& rng, std::size_t n) {
  SpatialSet s;
  for (std::size_t i = 0; i < n; ++i) s.contacts.push_back(on_box(rng, 1));
  return s;
}

Vec3 small_vec(Rng& rng, std::int64_t r) {
  Vec3 v{Q(rng.between(-r, r)), Q(rng.between(-r, r)), Q(rng.between(-r, r))};
  if (spatial::is_zero(v)) v[2] = 1;
  return v;
}

SpatialSet coplanar(Rng& rng, std::size_t n) {
  SpatialSet s;
  for (std::size_t i = 0; i < n; ++i) {
    Vec3 nrm = small_vec(rng, 2);
    if (rng.coin()) nrm[2] = 0;  // in the plane: the planar question's normals
    if (spatial::is_zero(nrm)) nrm[0] = 1;
    const Vec3 pos{Q(rng.between(-3, 3)), Q(rng.between(-3, 3)), 0};  // drawn before mu (a braced list is ordered,
    const Q mu = pick_mu(rng);                                          // an argument list is not)
    s.contacts.push_back(pyramid(pos, nrm, mu));
  }
  return s;
}

SpatialSet collinear(Rng& rng, std::size_t n) {
  SpatialSet s;
  const Vec3 dir = small_vec(rng, 2);
  for (std::size_t i = 0; i < n; ++i) {
    const Q t(rng.between(-3, 3));
    const Vec3 nrm = small_vec(rng, 2);  // the normal before mu: one statement each, in this order
    const Q mu = pick_mu(rng);
    s.contacts.push_back(pyramid({t * dir[0], t * dir[1], t * dir[2]}, nrm, mu));
  }
  return s;
}

SpatialSet antipodal(Rng& rng, std::size_t n) {
  SpatialSet s;
  while (s.contacts.size() < n) {
    const Vec3 p = small_vec(rng, 3), nrm = small_vec(rng, 2);
    const Q t(rng.between(1, 4));
    const Q mu = pick_mu(rng);
    s.contacts.push_back(pyramid(p, nrm, mu));
    if (s.contacts.size() < n)
      s.contacts.push_back(pyramid({p[0] + t * nrm[0], p[1] + t * nrm[1], p[2] + t * nrm[2]}, {-nrm[0], -nrm[1], -nrm[2]}, mu));
  }
  return s;
}

SpatialSet duplicated(Rng& rng, std::size_t n) {
  SpatialSet s = box_grid(rng, n > 1 ? n - 1 : 1);
  s.contacts.push_back(s.contacts[rng.below(s.contacts.size())]);
  return s;
}

// Rational points on the sphere of radius 1 from Pythagorean quadruples a² + b² + c² = d².
SpatialSet sphere(Rng& rng, std::size_t n) {
  static const std::array<std::array<int, 4>, 6> kQuad = {
      {{1, 2, 2, 3}, {2, 3, 6, 7}, {1, 4, 8, 9}, {4, 4, 7, 9}, {2, 6, 9, 11}, {2, 10, 11, 15}}};
  SpatialSet s;
  for (std::size_t i = 0; i < n; ++i) {
    auto q = kQuad[rng.below(kQuad.size())];
    std::array<std::int64_t, 3> v = {q[0], q[1], q[2]};
    for (std::size_t k = 0; k < 3; ++k) std::swap(v[k], v[rng.below(3)]);
    for (auto& x : v)
      if (rng.coin()) x = -x;
    const Vec3 p{ratio(v[0], q[3]), ratio(v[1], q[3]), ratio(v[2], q[3])};
    const Q mu = pick_mu(rng);  // mu before the edge count: one statement each, in this order
    const int edges = rng.coin() ? 4 : 3;
    s.contacts.push_back(pyramid(p, {-p[0], -p[1], -p[2]}, mu, edges));
  }
  return s;
}

SpatialSet soft(Rng& rng, std::size_t n) {
  SpatialSet s = rng.coin() ? box_grid(rng, n) : antipodal(rng, n);
  for (auto& c : s.contacts) {
    c.gamma = ratio(rng.between(0, 2), 10);
    if (rng.coin()) c.edges = spatial::pyramid_edges(c.normal, 0, 4);  // a frictionless soft finger
  }
  return s;
}

// Explicit edges: a random pointed cone of 1 to 4 integer edges around a normal.
SpatialSet edges(Rng& rng, std::size_t n) {
  SpatialSet s;
  for (std::size_t i = 0; i < n; ++i) {
    SpatialContact c;
    c.p = small_vec(rng, 3);
    c.normal = Vec3{0, 0, 0};
    c.normal[rng.below(3)] = rng.coin() ? 1 : -1;
    const auto m = 1 + rng.below(4);
    for (std::uint64_t k = 0; k < m; ++k) {
      Vec3 e = small_vec(rng, 1);
      for (std::size_t j = 0; j < 3; ++j) e[j] += 2 * c.normal[j];  // e·n >= 1: pointed
      c.edges.push_back(e);
    }
    s.contacts.push_back(c);
  }
  return s;
}

// The near copy: every position coordinate moved by ±2^-60 (relative to 1 for zero coordinates).
SpatialSet near(const SpatialSet& base, Rng& rng) {
  SpatialSet s = base;
  const Q tiny(1, mpz_class(1) << 60);
  for (auto& c : s.contacts)
    for (auto& x : c.p) {
      const Q scale = sgn(x) == 0 ? Q(1) : abs(x);
      x += (rng.coin() ? 1 : -1) * scale * tiny;
    }
  return s;
}

template <SpatialSet (*Base)(Rng&, std::size_t)>
SpatialSet near_of(Rng& rng, std::size_t n) {
  return near(Base(rng, n), rng);
}

}  // namespace

const std::vector<SpatialFamily>& spatial_families() {
  static const std::vector<SpatialFamily> kFamilies = {
      {"box-grid", "grid points on a box's faces, axis normals, mu in {0, 1/2, 1, 3/2}", box_grid},
      {"axis-mu1", "4-edge pyramids aligned with the axes at mu = 1 (edges at exactly 45 degrees)", axis_mu1},
      {"coplanar", "every contact in the plane z = 0", coplanar},
      {"collinear", "every contact on one line", collinear},
      {"antipodal", "pairs of exactly opposite contacts on a common normal line", antipodal},
      {"duplicated", "a contact repeated", duplicated},
      {"sphere", "rational points on the unit sphere (Pythagorean quadruples), normals to the centre", sphere},
      {"soft", "soft fingers (gamma in {0, 1/10, 1/5}), some frictionless", soft},
      {"edges", "explicit integer edges (1 to 4 per contact)", edges},
      {"near-box-grid", "box-grid moved by 2^-60", near_of<box_grid>},
      {"near-axis-mu1", "axis-mu1 moved by 2^-60", near_of<axis_mu1>},
      {"near-coplanar", "coplanar moved by 2^-60", near_of<coplanar>},
      {"near-collinear", "collinear moved by 2^-60", near_of<collinear>},
      {"near-antipodal", "antipodal moved by 2^-60", near_of<antipodal>},
      {"near-sphere", "sphere moved by 2^-60", near_of<sphere>},
  };
  return kFamilies;
}

SpatialSet generate_spatial(const SpatialFamily& family, Rng& rng, std::size_t n) { return family.make(rng, n); }

}  // namespace exactgrasp::fuzz
