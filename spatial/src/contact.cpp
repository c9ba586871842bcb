#include "exactgrasp/spatial/contact.hpp"

#include <mpfr.h>

#include <cstdlib>
#include <stdexcept>

namespace exactgrasp::spatial {

std::pair<Q, Q> circle_point(int j, int m) {
  j %= m;
  if ((4 * j) % m == 0) {  // a quarter turn: exact
    switch ((4 * j) / m) {
      case 0: return {Q(1), Q(0)};
      case 1: return {Q(0), Q(1)};
      case 2: return {Q(-1), Q(0)};
      default: return {Q(0), Q(-1)};
    }
  }
  // t = tan(θ/2) = tan(πj/m), rounded to the nearest multiple of 2^-16 from a 128-bit MPFR value
  // (each MPFR step is correctly rounded: the same t on every platform).
  mpfr_t x;
  mpfr_init2(x, 128);
  mpfr_const_pi(x, MPFR_RNDN);
  mpfr_mul_ui(x, x, static_cast<unsigned long>(j), MPFR_RNDN);
  mpfr_div_ui(x, x, static_cast<unsigned long>(m), MPFR_RNDN);
  mpfr_tan(x, x, MPFR_RNDN);
  mpfr_mul_2ui(x, x, 16, MPFR_RNDN);
  mpz_class k;
  mpfr_get_z(k.get_mpz_t(), x, MPFR_RNDN);
  mpfr_clear(x);
  Q t(k, mpz_class(1) << 16);
  t.canonicalize();
  const Q d = 1 + t * t;
  return {(1 - t * t) / d, 2 * t / d};
}

std::vector<Vec3> pyramid_edges(const Vec3& n, const Q& mu, int m) {
  if (is_zero(n) || sgn(mu) < 0 || m < kMinEdges || m > kMaxEdges)
    throw std::invalid_argument("pyramid_edges: n = 0, mu < 0 or an edge count out of range");
  if (sgn(mu) == 0) return {n};
  std::size_t a = 0;  // the axis of smallest |n_a|, the first on ties
  for (std::size_t k = 1; k < 3; ++k)
    if (abs(n[k]) < abs(n[a])) a = k;
  Vec3 axis{};
  axis[a] = 1;
  const Vec3 u = cross(n, axis);
  const Q l1 = abs(n[0]) + abs(n[1]) + abs(n[2]);
  Vec3 v = cross(n, u);
  for (auto& x : v) x /= l1;
  std::vector<Vec3> edges;
  edges.reserve(static_cast<std::size_t>(m));
  for (int j = 0; j < m; ++j) {
    const auto [c, s] = circle_point(j, m);
    Vec3 e;
    for (std::size_t k = 0; k < 3; ++k) e[k] = n[k] + mu * (c * u[k] + s * v[k]);
    edges.push_back(e);
  }
  return edges;
}

std::vector<Wrench6> contact_wrenches(const SpatialContact& c, const Vec3& center, const Q& rho) {
  if (sgn(rho) <= 0) throw std::invalid_argument("contact_wrenches: rho must be > 0");
  const Vec3 r{c.p[0] - center[0], c.p[1] - center[1], c.p[2] - center[2]};
  const bool soft = sgn(c.gamma) > 0;
  const Q nn = soft ? dot(c.normal, c.normal) : Q(1);
  std::vector<Wrench6> w;
  w.reserve(generator_count(c));
  for (const auto& e : c.edges) {
    const Vec3 tau = cross(r, e);
    if (!soft) {
      w.push_back({e[0], e[1], e[2], tau[0] / rho, tau[1] / rho, tau[2] / rho});
      continue;
    }
    const Q k = c.gamma * dot(e, c.normal) / nn;  // gamma times the normal part's length over |n|
    for (int s : {1, -1})
      w.push_back({e[0], e[1], e[2], (tau[0] + s * k * c.normal[0]) / rho,
                   (tau[1] + s * k * c.normal[1]) / rho, (tau[2] + s * k * c.normal[2]) / rho});
  }
  return w;
}

std::vector<Wrench6> grasp_wrenches(const SpatialSet& set, std::span<const std::uint32_t> grasp,
                                    const Vec3& center, const Q& rho) {
  std::vector<Wrench6> w;
  for (auto i : grasp) {
    if (i >= set.size()) throw std::out_of_range("grasp_wrenches: contact index out of range");
    const auto c = contact_wrenches(set.contacts[i], center, rho);
    w.insert(w.end(), c.begin(), c.end());
  }
  return w;
}

}  // namespace exactgrasp::spatial
