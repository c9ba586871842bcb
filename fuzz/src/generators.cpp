#include "exactgrasp/fuzz/generators.hpp"

#include <algorithm>
#include <vector>

namespace exactgrasp::fuzz {

std::uint64_t Rng::below(std::uint64_t m) {
  const std::uint64_t limit = UINT64_MAX - UINT64_MAX % m;
  std::uint64_t x;
  do x = next();
  while (x >= limit);
  return x % m;
}

ContactSet grid_rectangle(int width, int height, int per_unit, const Q& mu) {
  ContactSet s;
  s.source = "<grid rectangle>";
  const int W = width * per_unit, H = height * per_unit;
  auto add = [&](int x, int y, int nx, int ny) {
    s.contacts.push_back(contact_from_normal({Q(x, per_unit), Q(y, per_unit)}, {Q(nx), Q(ny)}, mu));
  };
  for (int x = 1; x < W; ++x) add(x, 0, 0, 1);   // bottom edge, normal up
  for (int y = 1; y < H; ++y) add(W, y, -1, 0);  // right edge, normal left
  for (int x = W - 1; x > 0; --x) add(x, H, 0, -1);
  for (int y = H - 1; y > 0; --y) add(0, y, 1, 0);
  for (auto& c : s.contacts) c.where.file = s.source;
  return s;
}

ContactSet random_polygon(Rng& rng, std::size_t n, std::size_t vertices, const Q& mu, std::int64_t resolution) {
  // Vertices: rational points at increasing angles, on a circle-ish radius in [0.8, 1.2].
  // Use the rational parametrisation of the circle ((1−t²)/(1+t²), 2t/(1+t²)) for direction.
  std::vector<Vec2> v;
  std::vector<std::int64_t> ts;
  for (std::size_t k = 0; k < vertices; ++k) ts.push_back(rng.between(-1000000, 1000000));
  std::sort(ts.begin(), ts.end());
  ts.erase(std::unique(ts.begin(), ts.end()), ts.end());
  for (auto t0 : ts) {
    const Q t(t0, 400000);  // t in [−2.5, 2.5]: angles in about (−136°, 136°)
    const Q r(rng.between(800, 1200), 1000);
    const Q d = 1 + t * t;
    v.push_back({r * (1 - t * t) / d, r * 2 * t / d});
  }
  // Keep the convex hull (points sorted by angle; drop reflex vertices).
  std::vector<Vec2> h;
  for (const auto& p : v) {
    while (h.size() >= 2) {
      const Vec2& a = h[h.size() - 2];
      const Vec2& b = h.back();
      if (sgn(cross(Vec2{b.x - a.x, b.y - a.y}, Vec2{p.x - b.x, p.y - b.y})) > 0) break;
      h.pop_back();
    }
    h.push_back(p);
  }
  // Close the polygon: drop trailing/leading vertices that make the wrap-around reflex.
  auto reflex = [&](const Vec2& a, const Vec2& b, const Vec2& c) {
    return sgn(cross(Vec2{b.x - a.x, b.y - a.y}, Vec2{c.x - b.x, c.y - b.y})) <= 0;
  };
  bool changed = true;
  while (changed && h.size() > 3) {
    changed = false;
    if (reflex(h[h.size() - 2], h.back(), h[0])) h.pop_back(), changed = true;
    else if (reflex(h.back(), h[0], h[1])) h.erase(h.begin()), changed = true;
  }
  ContactSet s;
  s.source = "<random polygon>";
  if (h.size() < 3) h = {{Q(1), Q(0)}, {Q(-1, 2), Q(1)}, {Q(-1, 2), Q(-1)}};
  for (std::size_t k = 0; k < n; ++k) {
    const std::size_t e = rng.below(h.size());
    const Vec2& a = h[e];
    const Vec2& b = h[(e + 1) % h.size()];
    const Q t(rng.between(1, resolution - 1), resolution);
    const Vec2 p{a.x + t * (b.x - a.x), a.y + t * (b.y - a.y)};
    const Vec2 inward{-(b.y - a.y), b.x - a.x};  // counter-clockwise polygon: left of the edge
    Contact c = contact_from_normal(p, inward, mu);
    c.where.file = s.source;
    s.contacts.push_back(c);
  }
  return s;
}

ContactSet perturb(const ContactSet& set, Rng& rng, int bits) {
  ContactSet s = set;
  mpz_class den;
  mpz_ui_pow_ui(den.get_mpz_t(), 2, static_cast<unsigned long>(bits));
  auto move = [&](Q& x) {
    const Q scale = sgn(x) == 0 ? Q(1) : abs(x);
    const Q off = scale * Q(rng.between(1, 1023), 1024) / Q(den);
    x += (rng.next() & 1) ? off : -off;
  };
  for (auto& c : s.contacts) {
    move(c.p.x);
    move(c.p.y);
  }
  return s;
}

}  // namespace exactgrasp::fuzz
