#include "exactgrasp/fuzz/generators.hpp"

#include <algorithm>
#include <stdexcept>
#include <vector>

namespace exactgrasp::fuzz {

namespace {
// num/den in lowest terms (mpq_class(num, den) does not canonicalize, and GMP needs canonical operands).
Q rat(std::int64_t num, std::int64_t den) {
  Q q{mpz_class(num), mpz_class(den)};
  q.canonicalize();
  return q;
}
}  // namespace

std::uint64_t Rng::below(std::uint64_t m) {
  const std::uint64_t limit = UINT64_MAX - UINT64_MAX % m;
  std::uint64_t x;
  do x = next();
  while (x >= limit);
  return x % m;
}

std::uint64_t case_seed(std::uint64_t seed, std::uint64_t index) {
  Rng r(seed * 0xd1b54a32d192ed03ULL + index);
  r.next();
  return r.next() ^ (index * 0x9e3779b97f4a7c15ULL);
}

ContactSet grid_rectangle(int width, int height, int per_unit, const Q& mu) {
  ContactSet s;
  s.source = "<grid rectangle>";
  const int W = width * per_unit, H = height * per_unit;
  auto add = [&](int x, int y, int nx, int ny) {
    s.contacts.push_back(contact_from_normal({rat(x, per_unit), rat(y, per_unit)}, {Q(nx), Q(ny)}, mu));
  };
  for (int x = 1; x < W; ++x) add(x, 0, 0, 1);   // bottom edge, normal up
  for (int y = 1; y < H; ++y) add(W, y, -1, 0);  // right edge, normal left
  for (int x = W - 1; x > 0; --x) add(x, H, 0, -1);
  for (int y = H - 1; y > 0; --y) add(0, y, 1, 0);
  for (auto& c : s.contacts) c.where.file = s.source;
  return s;
}

ContactSet colocated_edge_lines(std::size_t t, bool antipodal) {
  ContactSet s;
  s.source = "<colocated edge lines>";
  for (std::size_t c = 0; c < t; ++c) s.contacts.push_back(contact_from_normal({Q(0), Q(0)}, {Q(0), Q(1)}, Q(1)));
  for (std::size_t c = 1; c <= t; ++c) {  // on the line of f_l = (−1, 1), an edge along −f_l
    const auto x = static_cast<long>(c);
    if (antipodal) s.contacts.push_back(Contact{{Q(-x), Q(x)}, {Q(1), Q(-1)}, {Q(0), Q(-1)}, "", {}});
    else s.contacts.push_back(contact_from_normal({Q(-x), Q(x)}, {Q(0), Q(-1)}, Q(1)));
  }
  for (std::size_t c = 1; c <= t; ++c) {  // on the line of f_r = (1, 1), an edge along −f_r
    const auto x = static_cast<long>(c);
    if (antipodal) s.contacts.push_back(Contact{{Q(-x), Q(-x)}, {Q(-1), Q(-1)}, {Q(0), Q(1)}, "", {}});
    else s.contacts.push_back(contact_from_normal({Q(-x), Q(-x)}, {Q(0), Q(-1)}, Q(1)));
  }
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
    const Q t = rat(t0, 400000);  // t in [−2.5, 2.5]: angles in about (−136°, 136°)
    const Q r = rat(rng.between(800, 1200), 1000);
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
  if (h.size() < 3) h = {{Q(1), Q(0)}, {rat(-1, 2), Q(1)}, {rat(-1, 2), Q(-1)}};
  for (std::size_t k = 0; k < n; ++k) {
    const std::size_t e = rng.below(h.size());
    const Vec2& a = h[e];
    const Vec2& b = h[(e + 1) % h.size()];
    const Q t = rat(rng.between(1, resolution - 1), resolution);
    const Vec2 p{a.x + t * (b.x - a.x), a.y + t * (b.y - a.y)};
    const Vec2 inward{-(b.y - a.y), b.x - a.x};  // counter-clockwise polygon: left of the edge
    Contact c = contact_from_normal(p, inward, mu);
    c.where.file = s.source;
    s.contacts.push_back(c);
  }
  return s;
}

namespace {

Q pow2_inv(int bits) {
  mpz_class den;
  mpz_ui_pow_ui(den.get_mpz_t(), 2, static_cast<unsigned long>(bits));
  return Q(mpz_class(1), den);  // canonical: 1/2^bits
}

}  // namespace

ContactSet perturb(const ContactSet& set, Rng& rng, int bits) {
  ContactSet s = set;
  const Q eps = pow2_inv(bits);
  auto move = [&](Q& x) {
    const Q scale = sgn(x) == 0 ? Q(1) : abs(x);
    const Q off = scale * rat(rng.between(1, 1023), 1024) * eps;
    x += (rng.next() & 1) ? off : -off;
  };
  for (auto& c : s.contacts) {
    move(c.p.x);
    move(c.p.y);
  }
  return s;
}

Vec2 rotate(const Vec2& v, std::int64_t num, std::int64_t den) {
  const Q a(num), b(den);
  const Q c = b * b - a * a, s = 2 * a * b;
  return {c * v.x - s * v.y, s * v.x + c * v.y};
}

namespace {

Vec2 operator+(const Vec2& a, const Vec2& b) { return {a.x + b.x, a.y + b.y}; }
Vec2 operator-(const Vec2& a, const Vec2& b) { return {a.x - b.x, a.y - b.y}; }
Vec2 operator*(const Q& s, const Vec2& a) { return {s * a.x, s * a.y}; }
Vec2 neg(const Vec2& a) { return {-a.x, -a.y}; }
Vec2 force(const Wrench& w) { return {w.x, w.y}; }

// Small rationals: numerator in [-r·d, r·d], denominator d in [1, maxden].
Q small_q(Rng& g, std::int64_t r, std::int64_t maxden) {
  const std::int64_t d = g.between(1, maxden);
  return rat(g.between(-r * d, r * d), d);
}
Q small_pos(Rng& g, std::int64_t r, std::int64_t maxden) {
  const std::int64_t d = g.between(1, maxden);
  return rat(g.between(1, r * d), d);
}
Q nonzero_q(Rng& g, std::int64_t r, std::int64_t maxden) {
  const Q q = small_pos(g, r, maxden);
  return g.coin() ? q : Q(-q);
}
Vec2 small_point(Rng& g) { return {small_q(g, 3, 3), small_q(g, 3, 3)}; }
Vec2 small_dir(Rng& g) {
  for (;;) {
    Vec2 v{Q(g.between(-3, 3)), Q(g.between(-3, 3))};
    if (!is_zero(v)) return v;
  }
}
// Draws that once sat in one argument list, where C++ leaves their order unspecified: GCC drew
// them right to left, and the corpus and suite v1 were made so. Each is now drawn in that order
// explicitly, so every compiler makes the same cases ("case i is the same on every machine").
// num/den with den drawn first.
Q draw_rat(Rng& g, std::int64_t nlo, std::int64_t nhi, std::int64_t dlo, std::int64_t dhi) {
  const std::int64_t den = g.between(dlo, dhi);
  return rat(g.between(nlo, nhi), den);
}
// v rotated by the angle of (den + i·num)² (see rotate), num's sign `sign`, den drawn first.
Vec2 draw_rotate(Rng& g, const Vec2& v, int sign, std::int64_t nlo, std::int64_t nhi, std::int64_t dlo,
                 std::int64_t dhi) {
  const std::int64_t den = g.between(dlo, dhi);
  return rotate(v, sign * g.between(nlo, nhi), den);
}
// The friction coefficients a grid-sampled object is given.
Q nice_mu(Rng& g, bool allow_zero = true) {
  static const int num[] = {1, 1, 1, 1, 2, 3, 0};
  static const int den[] = {2, 1, 3, 4, 1, 4, 1};
  const std::size_t k = g.below(allow_zero ? 7 : 6);
  return rat(num[k], den[k]);
}

// A random frictional contact (μ > 0, or explicit edges spanning an angle in (0, π)).
Contact random_contact(Rng& g, bool frictional = true) {
  const Vec2 p = small_point(g);
  if (g.below(4) == 0) {
    // Explicit edges: a direction and a rotation of it by (0, π).
    const Vec2 r = small_dir(g);
    const Vec2 l = draw_rotate(g, r, 1, 1, 4, 1, 4);
    Contact c;
    c.p = p, c.left = l, c.right = r;
    return c;
  }
  const Q mu = frictional ? nice_mu(g, false) : nice_mu(g);  // drawn before the normal (see draw_rat)
  return contact_from_normal(p, small_dir(g), mu);
}

// Builder of a generated case: the constructed contacts, then filler, then a shuffle.
struct Builder {
  Rng& g;
  const GenOptions& o;
  Generated out;
  std::vector<std::uint32_t> roles;  // wrench indices before the shuffle
  std::int64_t moved = -1;

  std::uint32_t add(const Contact& c) {
    if (edge_problem(c.left, c.right)) throw std::logic_error("fuzz generator built an invalid contact");
    out.set.contacts.push_back(c);
    return static_cast<std::uint32_t>(out.set.contacts.size() - 1);
  }
  std::size_t size() const { return out.set.contacts.size(); }
  Wrench w(std::uint32_t c, int side) const {
    const Contact& k = out.set.contacts[c];
    return wrench_of(side == 0 ? k.left : k.right, k.p);
  }
  // filler: add random contacts up to a random size in [max(min_n, need, constructed),
  // max(max_n, that)]; without it (the sampled families) only up to min_n.
  Generated finish(const std::string& family, std::size_t need = 0, bool filler = true) {
    const std::size_t lo = std::max({o.min_n, need, size()});
    const std::size_t hi = std::max(o.max_n, lo);
    const std::size_t n =
        filler ? static_cast<std::size_t>(g.between(static_cast<std::int64_t>(lo), static_cast<std::int64_t>(hi))) : lo;
    while (size() < n) add(random_contact(g, g.below(5) != 0));
    // Shuffle (Fisher–Yates) so the constructed contacts take every role in the index order.
    std::vector<std::uint32_t> perm(size());
    for (std::uint32_t k = 0; k < perm.size(); ++k) perm[k] = k;
    for (std::size_t k = perm.size(); k > 1; --k) std::swap(perm[k - 1], perm[g.below(k)]);
    std::vector<Contact> shuffled(size());
    for (std::size_t k = 0; k < size(); ++k) shuffled[perm[k]] = out.set.contacts[k];
    out.set.contacts = std::move(shuffled);
    for (auto r : roles) out.roles.push_back(2 * perm[r / 2] + r % 2);
    if (moved >= 0) out.moved = perm[static_cast<std::size_t>(moved)];
    out.family = family;
    out.set.source = "<fuzz " + family + ">";
    for (auto& c : out.set.contacts) c.where = Where{out.set.source, 0, 0, ""};
    return std::move(out);
  }
};

// ---- The families ----

// b1-i, A.1: the line of action of the anchor's edge e passes through contact k, and −e lies
// strictly inside k's cone. Roles: {w_i(edge), w_kl, w_kr}.
Generated make_a1(Rng& g, const GenOptions& o) {
  Builder b{g, o, {}, {}, -1};
  const Contact ci = random_contact(g);
  const auto i = b.add(ci);
  const int side = g.coin() ? 0 : 1;
  const Vec2 e = side == 0 ? ci.left : ci.right;
  Contact ck;
  ck.p = ci.p + nonzero_q(g, 2, 3) * e;
  // −e rotated by (0, π/2) both ways: strictly inside a cone of angle < π.
  ck.left = draw_rotate(g, neg(e), 1, 1, 3, 4, 6);
  ck.right = draw_rotate(g, neg(e), -1, 1, 3, 4, 6);
  const auto k = b.add(ck);
  b.roles = {2 * i + static_cast<std::uint32_t>(side), 2 * k, 2 * k + 1};
  b.moved = k;
  b.out.line = e;
  return b.finish("a1");
}

// An anchor edge's line through contact k with −e NOT strictly inside F_k (the engine's
// a ∈ span(F_k) incidence without A.1): +e inside, −e outside, or F_k a ray along ±e.
// Roles: {w_i(edge), w_kl, w_kr}.
Generated make_edge_line(Rng& g, const GenOptions& o) {
  Builder b{g, o, {}, {}, -1};
  const Contact ci = random_contact(g);
  const auto i = b.add(ci);
  const int side = g.coin() ? 0 : 1;
  const Vec2 e = side == 0 ? ci.left : ci.right;
  Contact ck;
  ck.p = ci.p + nonzero_q(g, 2, 3) * e;
  switch (g.below(3)) {
    case 0:  // cone around +e
      ck.left = draw_rotate(g, e, 1, 1, 3, 4, 6);
      ck.right = draw_rotate(g, e, -1, 1, 3, 4, 6);
      break;
    case 1:  // a cone beside −e that does not contain it (counter-clockwise or clockwise of it)
      if (g.coin()) {
        ck.right = draw_rotate(g, neg(e), 1, 1, 3, 7, 9);
        ck.left = draw_rotate(g, ck.right, 1, 1, 3, 4, 6);
      } else {
        ck.left = draw_rotate(g, neg(e), -1, 1, 3, 7, 9);
        ck.right = draw_rotate(g, ck.left, -1, 1, 3, 4, 6);
      }
      break;
    default: {  // a frictionless contact along ±e
      const Vec2 d = g.coin() ? e : neg(e);
      ck.left = ck.right = Q(g.between(1, 3)) * d;
    }
  }
  const auto k = b.add(ck);
  b.roles = {2 * i + static_cast<std::uint32_t>(side), 2 * k, 2 * k + 1};
  b.moved = k;
  b.out.line = e;
  return b.finish("edge-line");
}

// b1-ii: −w_i(edge) = λ p + μ q, λ, μ > 0, p a boundary wrench of l, q of m (l ≠ m, p ∦ q).
// Roles: {w_i(edge), p, q, p′, q′}.
Generated make_b1ii(Rng& g, const GenOptions& o) {
  for (;;) {
    Builder b{g, o, {}, {}, -1};
    const Contact ci = random_contact(g);
    const auto i = b.add(ci);
    const int side = g.coin() ? 0 : 1;
    const Wrench a = -b.w(i, side);
    const auto l = b.add(random_contact(g));
    const int ps = g.coin() ? 0 : 1;
    const Wrench p = b.w(l, ps);
    const Q lambda = small_pos(g, 2, 3), mu = small_pos(g, 2, 3);
    const Wrench q = (1 / mu) * (a - lambda * p);
    if (sgn(q.x) == 0 && sgn(q.y) == 0) continue;
    if (is_zero(cross(p, q))) continue;
    const bool qs_left = g.coin();
    const auto m = b.add(contact_with_wrench(g, q, qs_left));
    const std::uint32_t qi = 2 * m + (qs_left ? 0u : 1u);
    b.roles = {2 * i + static_cast<std::uint32_t>(side), 2 * l + static_cast<std::uint32_t>(ps), qi,
               2 * l + static_cast<std::uint32_t>(1 - ps), qi ^ 1u};
    b.moved = m;
    b.out.line = force(q);
    return b.finish("b1ii");
  }
}

// b2-ii / A.3: −w_i(edge) coincides with a boundary wrench p of k (w_i(edge) and p antipodal):
// k on the edge's line with an edge along −e. Roles: {w_i(edge), p, p′}.
Generated make_a3(Rng& g, const GenOptions& o) {
  Builder b{g, o, {}, {}, -1};
  const Contact ci = random_contact(g);
  const auto i = b.add(ci);
  const int side = g.coin() ? 0 : 1;
  const Vec2 e = side == 0 ? ci.left : ci.right;
  const Vec2 p = ci.p + nonzero_q(g, 2, 3) * e;
  const Vec2 m = draw_rat(g, 1, 3, 1, 2) * neg(e);
  const Wrench pw = wrench_of(m, p);
  const bool left = g.coin();
  Contact ck = contact_with_wrench(g, pw, left);
  ck.p = p;  // keep the chosen point (contact_with_wrench picks another point of the same line)
  const auto k = b.add(ck);
  const std::uint32_t pi = 2 * k + (left ? 0u : 1u);
  b.roles = {2 * i + static_cast<std::uint32_t>(side), pi, pi ^ 1u};
  b.moved = k;
  b.out.line = e;
  return b.finish("a3");
}

// Integer points in [-r, r]², their convex hull (counter-clockwise, no collinear vertices).
std::vector<Vec2> random_convex(Rng& g, std::size_t want, std::int64_t r) {
  for (;;) {
    std::vector<std::pair<std::int64_t, std::int64_t>> pts;
    for (std::size_t k = 0; k < want + 3; ++k) {
      const std::int64_t y = g.between(-r, r);  // y first (see draw_rat)
      pts.emplace_back(g.between(-r, r), y);
    }
    std::sort(pts.begin(), pts.end());
    pts.erase(std::unique(pts.begin(), pts.end()), pts.end());
    if (pts.size() < 3) continue;
    auto cr = [](auto o, auto a, auto b) {
      return (a.first - o.first) * (b.second - o.second) - (a.second - o.second) * (b.first - o.first);
    };
    std::vector<std::pair<std::int64_t, std::int64_t>> h(2 * pts.size());
    std::size_t k = 0;
    for (std::size_t i = 0; i < pts.size(); ++i) {  // Andrew's monotone chain
      while (k >= 2 && cr(h[k - 2], h[k - 1], pts[i]) <= 0) --k;
      h[k++] = pts[i];
    }
    for (std::size_t i = pts.size() - 1, t = k + 1; i > 0; --i) {
      while (k >= t && cr(h[k - 2], h[k - 1], pts[i - 1]) <= 0) --k;
      h[k++] = pts[i - 1];
    }
    h.resize(k - 1);
    if (h.size() < 3) continue;
    while (h.size() > want && h.size() > 3) h.erase(h.begin() + static_cast<std::ptrdiff_t>(g.below(h.size())));
    std::vector<Vec2> v;
    for (auto [x, y] : h) v.push_back({Q(x), Q(y)});
    return v;
  }
}

// b2-iii / A.4: contacts at the corners of a convex polygon (a triangle half the time), each
// corner's cone exactly its interior angle (edges along the two sides, scaled): every edge of a
// corner is antipodal to an edge of a neighbour. Roles: {w_Vl, w_Pr, w_Vr, w_Nl} for one corner V
// with previous corner P and next corner N (w_Vl ~ −w_Pr, w_Vr ~ −w_Nl).
Generated make_a4(Rng& g, const GenOptions& o) {
  Builder b{g, o, {}, {}, -1};
  const std::size_t cap = std::max<std::size_t>(3, std::min<std::size_t>(o.max_n, 6));
  const std::size_t m = g.coin() ? 3 : static_cast<std::size_t>(g.between(3, static_cast<std::int64_t>(cap)));
  const std::vector<Vec2> v = random_convex(g, m, 3);
  const std::size_t h = v.size();
  for (std::size_t k = 0; k < h; ++k) {
    const Vec2& P = v[(k + h - 1) % h];
    const Vec2& N = v[(k + 1) % h];
    Contact c;
    c.p = v[k];
    c.right = Q(g.between(1, 2)) * (N - v[k]);
    c.left = Q(g.between(1, 2)) * (P - v[k]);
    b.add(c);
  }
  const auto V = static_cast<std::uint32_t>(g.below(h));
  const auto P = static_cast<std::uint32_t>((V + h - 1) % h), N = static_cast<std::uint32_t>((V + 1) % h);
  b.roles = {2 * V, 2 * P + 1, 2 * V + 1, 2 * N};
  b.moved = N;
  b.out.line = v[N] - v[V];
  return b.finish("a4", 3);
}

// Wrenches through the origin: lines of action through (0, 0) (torque τ = 0, dual points at
// infinity), sometimes a contact at the origin itself. Roles: every wrench with τ = 0 built so.
Generated make_origin(Rng& g, const GenOptions& o) {
  Builder b{g, o, {}, {}, -1};
  const std::size_t k = static_cast<std::size_t>(g.between(1, 3));
  for (std::size_t t = 0; t < k; ++t) {
    Contact c = random_contact(g);
    const bool left = g.coin();
    const Vec2 e = left ? c.left : c.right;
    c.p = (g.below(5) == 0) ? Vec2{Q(0), Q(0)} : small_pos(g, 2, 3) * e;
    if (g.coin()) c.p = neg(c.p);
    const auto id = b.add(c);
    b.roles.push_back(2 * id + (left ? 0u : 1u));
    if (is_zero(c.p)) b.roles.push_back(2 * id + (left ? 1u : 0u));
    if (b.moved < 0) b.moved = id, b.out.line = e;
  }
  return b.finish("origin");
}

// A wrench of contact j on the plane Π_i of F_i (det[w_il, w_ir, r] = 0, the V_M classes): inside
// the open sector S = SPAN+{−w_il, −w_ir} half the time (the engine's (b) source), else outside.
// Roles: {w_il, w_ir, r}.
Generated make_anchor_plane(Rng& g, const GenOptions& o) {
  for (;;) {
    Builder b{g, o, {}, {}, -1};
    const auto i = b.add(random_contact(g));
    const Wrench a = -b.w(i, 0), bb = -b.w(i, 1);
    const Q s = g.coin() ? small_pos(g, 2, 3) : nonzero_q(g, 2, 3);
    const Q t = g.coin() ? small_pos(g, 2, 3) : small_q(g, 2, 3);
    const Wrench r = s * a + t * bb;
    if (sgn(r.x) == 0 && sgn(r.y) == 0) continue;
    const bool left = g.coin();
    const auto j = b.add(contact_with_wrench(g, r, left));
    b.roles = {2 * i, 2 * i + 1, 2 * j + (left ? 0u : 1u)};
    b.moved = j;
    b.out.line = force(r);
    return b.finish("anchor-plane");
  }
}

// τ′ = 0 in the anchor frame (theory.md §4): r ∈ span{c, b − a}, c = b × a, a = −w_il,
// b = −w_ir — a dual point at infinity in the anchor's dual. Roles: {w_il, w_ir, r}.
Generated make_anchor_infinity(Rng& g, const GenOptions& o) {
  for (;;) {
    Builder b{g, o, {}, {}, -1};
    const auto i = b.add(random_contact(g));
    const Wrench a = -b.w(i, 0), bb = -b.w(i, 1);
    const Wrench c = cross(bb, a);
    const Wrench r = nonzero_q(g, 2, 3) * c + small_q(g, 2, 3) * (bb - a);
    if (sgn(r.x) == 0 && sgn(r.y) == 0) continue;
    const bool left = g.coin();
    const auto j = b.add(contact_with_wrench(g, r, left));
    b.roles = {2 * i, 2 * i + 1, 2 * j + (left ? 0u : 1u)};
    b.moved = j;
    b.out.line = force(r);
    return b.finish("anchor-infinity");
  }
}

// Equal α (beta: equal β): two wrenches u, v of two other contacts collinear with A (B) in the
// dual: det[u, v, a] = 0 with a = −w_il (beta: −w_ir). Roles: {w_i(edge), u, v}.
Generated make_equal_angle(Rng& g, const GenOptions& o, int side, const char* family) {
  for (;;) {
    Builder b{g, o, {}, {}, -1};
    const auto i = b.add(random_contact(g));
    const Wrench a = -b.w(i, side);
    const auto j = b.add(random_contact(g));
    const int us = g.coin() ? 0 : 1;
    const Wrench u = b.w(j, us);
    const Q su = nonzero_q(g, 2, 3);  // the right term first (see draw_rat)
    const Wrench v = nonzero_q(g, 2, 3) * a + su * u;
    if ((sgn(v.x) == 0 && sgn(v.y) == 0) || is_zero(cross(u, v))) continue;
    const bool left = g.coin();
    const auto m = b.add(contact_with_wrench(g, v, left));
    b.roles = {2 * i + static_cast<std::uint32_t>(side), 2 * j + static_cast<std::uint32_t>(us),
               2 * m + (left ? 0u : 1u)};
    b.moved = m;
    b.out.line = force(v);
    return b.finish(family);
  }
}
Generated make_equal_alpha(Rng& g, const GenOptions& o) { return make_equal_angle(g, o, 0, "equal-alpha"); }
Generated make_equal_beta(Rng& g, const GenOptions& o) { return make_equal_angle(g, o, 1, "equal-beta"); }

// Coincident dual points: a boundary wrench of m parallel to one of j (same line of action, same
// or opposite direction). Roles: {u, v}.
Generated make_parallel(Rng& g, const GenOptions& o) {
  Builder b{g, o, {}, {}, -1};
  const auto j = b.add(random_contact(g));
  const int us = g.coin() ? 0 : 1;
  const Wrench u = b.w(j, us);
  const Wrench v = nonzero_q(g, 2, 2) * u;
  const bool left = g.coin();
  const auto m = b.add(contact_with_wrench(g, v, left));
  b.roles = {2 * j + static_cast<std::uint32_t>(us), 2 * m + (left ? 0u : 1u)};
  b.moved = m;
  b.out.line = force(u);
  return b.finish("parallel");
}

// Duplicates: a contact repeated exactly, with its edges scaled, or at the same point with
// another cone. Roles: {w_cl, w_dl} of the first repeated pair (same point, same cone).
Generated make_duplicates(Rng& g, const GenOptions& o) {
  Builder b{g, o, {}, {}, -1};
  const std::size_t base = static_cast<std::size_t>(g.between(1, 3));
  for (std::size_t k = 0; k < base; ++k) b.add(random_contact(g, g.below(4) != 0));
  const auto c = static_cast<std::uint32_t>(g.below(base));
  Contact d = b.out.set.contacts[c];
  if (g.coin()) {
    const Q s = draw_rat(g, 2, 3, 1, 2);
    d.left = s * d.left, d.right = s * d.right;
  }
  const auto dd = b.add(d);
  b.roles = {2 * c, 2 * dd};
  b.moved = dd;
  b.out.line = d.left;
  const std::size_t extra = g.below(3);
  for (std::size_t k = 0; k < extra; ++k) {
    Contact e = b.out.set.contacts[g.below(b.size())];
    if (g.coin()) {
      const Contact other = random_contact(g);
      e.left = other.left, e.right = other.right;  // same point, another cone
    }
    b.add(e);
  }
  return b.finish("duplicates");
}

// μ = 0: frictionless contacts (rays) among frictional ones, or all of them.
// Roles: w_cl of every frictionless contact (w_cl = w_cr).
Generated make_mu0(Rng& g, const GenOptions& o) {
  Builder b{g, o, {}, {}, -1};
  const bool all = g.below(3) == 0;
  const std::size_t n = static_cast<std::size_t>(g.between(static_cast<std::int64_t>(std::max<std::size_t>(o.min_n, 3)),
                                                           static_cast<std::int64_t>(std::max<std::size_t>(o.max_n, 3))));
  for (std::size_t k = 0; k < n; ++k) {
    if (all || g.below(2) == 0) {
      const Vec2 nrm = small_dir(g);  // the normal before the point (see draw_rat)
      const auto id = b.add(contact_from_normal(small_point(g), nrm, Q(0)));
      b.roles.push_back(2 * id);
    } else {
      b.add(random_contact(g));
    }
  }
  if (b.roles.empty()) {
    const Vec2 nrm = small_dir(g);  // the normal before the point (see draw_rat)
    const auto id = b.add(contact_from_normal(small_point(g), nrm, Q(0)));
    b.roles.push_back(2 * id);
  }
  return b.finish("mu0", 0, false);
}

// Rank-deficient grasps: two or more contacts on one line of action (p + t d), their normals along
// ±d, frictionless, normals of several lengths and both senses, so
// wrenches of rank 1 and 2 where the margin LP's minimum lies on a face's edge (issue 26.0);
// half the time a second such line. The near copy moves the last contact off its line.
Generated make_line_of_action(Rng& g, const GenOptions& o) {
  Builder b{g, o, {}, {}, -1};
  const int lines = g.below(2) == 0 ? 1 : 2;
  for (int l = 0; l < lines; ++l) {
    const Vec2 p = small_point(g), d = small_dir(g);
    const std::size_t m = 2 + g.below(3);
    const Q mu(0);
    for (std::size_t k = 0; k < m; ++k) {
      const Q t(g.between(-3, 3));
      const std::int64_t len = g.between(1, 3);  // the length before its sign (see draw_rat)
      const Q s(len * (g.below(2) ? 1 : -1));
      const auto id = b.add(contact_from_normal({p.x + t * d.x, p.y + t * d.y}, {s * d.x, s * d.y}, mu));
      b.roles.push_back(2 * id);
      b.moved = id;
      b.out.line = d;
    }
  }
  return b.finish("line-of-action");
}

// Draws of a small grid before a grid family refines one to reach its n contacts.
constexpr int kGridTries = 64;

// Picks `n` of the contacts of a set (in order), at random.
void take_subset(Builder& b, const ContactSet& s, std::size_t n) {
  std::vector<std::size_t> idx(s.size());
  for (std::size_t k = 0; k < idx.size(); ++k) idx[k] = k;
  for (std::size_t k = idx.size(); k > 1; --k) std::swap(idx[k - 1], idx[b.g.below(k)]);
  idx.resize(std::min(n, idx.size()));
  std::sort(idx.begin(), idx.end());
  for (auto k : idx) b.add(s.contacts[k]);
}
std::size_t draw_n(Rng& g, const GenOptions& o) {
  const std::size_t lo = std::max<std::size_t>(o.min_n, 3);
  return static_cast<std::size_t>(g.between(static_cast<std::int64_t>(lo), static_cast<std::int64_t>(std::max(o.max_n, lo))));
}

// Grid-sampled rectangle: boundary grid points, axis-aligned normals, μ ∈ {1/2, 1, 1/3, …}.
Generated make_rectangle(Rng& g, const GenOptions& o) {
  Builder b{g, o, {}, {}, -1};
  const std::size_t n = draw_n(g, o);
  // Small grids first; when none of kGridTries has n points (n above the small grids' 26), the
  // last shape's grid is refined until it has: a rejection loop alone never ends for large n.
  for (int tries = 1;; ++tries) {
    // Drawn in the order the generator has always drawn them (the corpus and suite v1 depend on it).
    const Q mu = nice_mu(g);
    int per_unit = static_cast<int>(g.between(1, 3));
    const int h = static_cast<int>(g.between(1, 2)), w = static_cast<int>(g.between(1, 3));
    ContactSet s = grid_rectangle(w, h, per_unit, mu);
    if (s.size() < n && tries < kGridTries) continue;
    while (s.size() < n) s = grid_rectangle(w, h, ++per_unit, mu);
    take_subset(b, s, n);
    break;
  }
  return b.finish("rectangle", 0, false);
}

// Contacts on the boundary of a polygon with the given (counter-clockwise) integer vertices, at
// the grid points of step 1/per_unit strictly inside its edges, inward normals.
ContactSet grid_polygon(const std::vector<Vec2>& v, int per_unit, const Q& mu) {
  ContactSet s;
  for (std::size_t k = 0; k < v.size(); ++k) {
    const Vec2& a = v[k];
    const Vec2& c = v[(k + 1) % v.size()];
    const Vec2 d = c - a;
    const Vec2 inward{-d.y, d.x};
    // Lattice steps: the edge split into gcd(|dx|, |dy|)·per_unit parts.
    const mpz_class dx = abs(d.x.get_num()), dy = abs(d.y.get_num());
    mpz_class gg;
    mpz_gcd(gg.get_mpz_t(), dx.get_mpz_t(), dy.get_mpz_t());
    const long parts = gg.get_si() * per_unit;
    for (long t = 1; t < parts; ++t) s.contacts.push_back(contact_from_normal(a + rat(t, parts) * d, inward, mu));
  }
  return s;
}

// L-shaped object: grid points of its six sides (reflex corner included as a vertex).
Generated make_lshape(Rng& g, const GenOptions& o) {
  Builder b{g, o, {}, {}, -1};
  const std::size_t n = draw_n(g, o);
  // As make_rectangle: small grids first, then the last shape's grid refined until it has n points.
  for (int tries = 1;; ++tries) {
    const std::int64_t W = g.between(2, 3), H = g.between(2, 3), w = g.between(1, W - 1), h = g.between(1, H - 1);
    const std::vector<Vec2> v = {{Q(0), Q(0)}, {Q(W), Q(0)}, {Q(W), Q(h)}, {Q(w), Q(h)}, {Q(w), Q(H)}, {Q(0), Q(H)}};
    const Q mu = nice_mu(g);  // drawn before per_unit, as the generator always has
    int per_unit = static_cast<int>(g.between(1, 3));
    ContactSet s = grid_polygon(v, per_unit, mu);
    if (s.size() < n && tries < kGridTries) continue;
    while (s.size() < n) s = grid_polygon(v, ++per_unit, mu);
    take_subset(b, s, n);
    break;
  }
  return b.finish("lshape", 0, false);
}

// A convex polygon with small integer vertices; contacts at rational points of its edges.
Generated make_polygon(Rng& g, const GenOptions& o) {
  Builder b{g, o, {}, {}, -1};
  const std::vector<Vec2> v = random_convex(g, static_cast<std::size_t>(g.between(3, 6)), 3);
  const Q mu = nice_mu(g);
  const std::size_t n = draw_n(g, o);
  for (std::size_t k = 0; k < n; ++k) {
    const std::size_t e = g.below(v.size());
    const Vec2 d = v[(e + 1) % v.size()] - v[e];
    const std::int64_t den = g.between(2, 6);
    b.add(contact_from_normal(v[e] + rat(g.between(1, den - 1), den) * d, {-d.y, d.x}, mu));
  }
  return b.finish("polygon", 0, false);
}

// Rational points on a circle, ((1−t²)/(1+t²), 2t/(1+t²))·R about a rational centre, with inward
// radial normals (every normal through the centre), μ from the nice list.
Generated make_circle(Rng& g, const GenOptions& o) {
  Builder b{g, o, {}, {}, -1};
  const Vec2 centre = g.coin() ? Vec2{Q(0), Q(0)} : small_point(g);
  const Q R = draw_rat(g, 1, 3, 1, 2);
  const Q mu = nice_mu(g);
  const std::size_t n = draw_n(g, o);
  for (std::size_t k = 0; k < n; ++k) {
    const Q t = draw_rat(g, -6, 6, 1, 3);
    const Q d = 1 + t * t;
    Vec2 u{(1 - t * t) / d, 2 * t / d};
    if (g.below(8) == 0) u = neg(Vec2{Q(1), Q(0)});  // t = ∞
    b.add(contact_from_normal(centre + R * u, neg(u), mu));
  }
  return b.finish("circle", 0, false);
}

// Small integer positions, normals and μ, or explicit edges: coincidences of every kind.
Generated make_small_int(Rng& g, const GenOptions& o) {
  Builder b{g, o, {}, {}, -1};
  const Q mus[] = {Q(0), rat(1, 2), Q(1), Q(2), rat(1, 3)};
  const std::size_t n = draw_n(g, o);
  while (b.size() < n) {
    const Vec2 p{Q(g.between(-2, 2)), Q(g.between(-2, 2))};
    if (g.below(4) == 0) {
      const Vec2 l{Q(g.between(-2, 2)), Q(g.between(-2, 2))};
      const Vec2 r{Q(g.between(-2, 2)), Q(g.between(-2, 2))};
      if (edge_problem(l, r)) continue;
      Contact c;
      c.p = p, c.left = l, c.right = r;
      b.add(c);
    } else {
      const Vec2 nrm{Q(g.between(-1, 1)), Q(g.between(-1, 1))};
      if (is_zero(nrm)) continue;
      b.add(contact_from_normal(p, nrm, mus[g.below(5)]));
    }
  }
  return b.finish("small-int", 0, false);
}

// Generic: random rational points on a random convex polygon (equalities unlikely).
Generated make_generic(Rng& g, const GenOptions& o) {
  Builder b{g, o, {}, {}, -1};
  const std::size_t n = draw_n(g, o);
  const Q mu = rat(g.between(1, 10), 10);  // mu before the vertex count (see draw_rat)
  const ContactSet s = random_polygon(g, n, static_cast<std::size_t>(g.between(3, 7)), mu, 1009);
  for (const auto& c : s.contacts) b.add(c);
  return b.finish("generic", 0, false);
}

// The floating-point filter's limits (docs/filter.md "The constants"): contacts of a convex
// polygon with small integer vertices, each moved by an exact offset e/2^b (e odd, below 2^10)
// whose b puts its primitive integer wrench about the 200-bit filterable limit (kMaxBits: b in
// [192, 206]), or
// makes an anchor's frame row n (quadratic in the anchor's wrenches) straddle frame_sign's
// s < 2^1000 (b in [380, 420] against partners of up to 200 bits; b in [490, 520] against small
// partners, some rows past 2^1024 where the frame filter turns off); a quarter of the contacts
// nearly frictionless (μ = 2^-k, k in [20, 60]: w_il and w_ir nearly parallel, the frame nearly
// singular). No roles: the thresholds reached are checked in tests/test_fuzz_generators.cpp.
Generated make_filter_limits(Rng& g, const GenOptions& o) {
  Builder b{g, o, {}, {}, -1};
  // A polygon of small integer vertices and contacts at small rationals along its edges (as the
  // polygon family): the base wrenches have a few bits, so the offsets set their size.
  const std::vector<Vec2> v = random_convex(g, static_cast<std::size_t>(g.between(3, 6)), 3);
  const Q mu = nice_mu(g, false);
  const std::size_t n = draw_n(g, o);
  for (std::size_t k = 0; k < n; ++k) {
    const std::size_t e = g.below(v.size());
    const Vec2 d = v[(e + 1) % v.size()] - v[e];
    const std::int64_t den = g.between(2, 6);
    Contact c = contact_from_normal(v[e] + rat(g.between(1, den - 1), den) * d, {-d.y, d.x}, mu);
    const std::uint64_t kind = g.below(4);
    static const int lo[] = {0, 192, 380, 490}, hi[] = {0, 206, 420, 520};
    if (kind != 0) {
      const Q eps = pow2_inv(static_cast<int>(g.between(lo[kind], hi[kind])));
      const Q ex = rat(2 * g.between(-511, 511) + 1, 1) * eps;
      const Q ey = rat(2 * g.between(-511, 511) + 1, 1) * eps;
      c.p = c.p + Vec2{ex, ey};
    }
    if (g.below(4) == 0) {
      const Vec2 nrm = c.left + c.right;  // the edges are n ± μ n⊥
      c = contact_from_normal(c.p, nrm, pow2_inv(static_cast<int>(g.between(20, 60))));
    }
    b.add(c);
  }
  return b.finish("filter-limits", 0, false);
}

// Many exact incidences at any n (for large-n campaigns against the @anchors engines): contacts
// at lattice points of the boundary of the square [0, G]², drawn with repetition so that
// positions are shared, inward axis-aligned normals (a corner: one of its two sides' or the
// diagonal), μ in {0, 1/2, 1}: μ = 1's edge lines run along lattice diagonals through many other
// contacts (concurrent edge lines at every lattice point), μ = 0 makes frameless anchors.
// G ≈ n/8, so about two contacts share each position.
Generated make_incidences(Rng& g, const GenOptions& o) {
  Builder b{g, o, {}, {}, -1};
  const std::size_t n = draw_n(g, o);
  const std::int64_t G = std::max<std::int64_t>(2, static_cast<std::int64_t>(n / 8) + 1);
  static const int mu_num[] = {0, 1, 1, 1}, mu_den[] = {1, 2, 1, 1};
  for (std::size_t k = 0; k < n; ++k) {
    const std::int64_t side = static_cast<std::int64_t>(g.below(4));
    const std::int64_t t = g.between(0, G);
    // Counter-clockwise from the origin: bottom, right, top, left.
    const Vec2 p = side == 0   ? Vec2{Q(t), Q(0)}
                   : side == 1 ? Vec2{Q(G), Q(t)}
                   : side == 2 ? Vec2{Q(G - t), Q(G)}
                               : Vec2{Q(0), Q(G - t)};
    static const int nx[] = {0, -1, 0, 1}, ny[] = {1, 0, -1, 0};
    Vec2 nrm{Q(nx[side]), Q(ny[side])};
    const bool corner = t == 0 || t == G;
    if (corner && g.coin()) {
      // The corner also lies on the previous side (t = 0) or the next (t = G): the diagonal between.
      const std::int64_t other = t == 0 ? (side + 3) % 4 : (side + 1) % 4;
      nrm = Vec2{Q(nx[side] + nx[other]), Q(ny[side] + ny[other])};
    }
    const std::size_t m = g.below(4);
    b.add(contact_from_normal(p, nrm, rat(mu_num[m], mu_den[m])));
  }
  return b.finish("incidences", 0, false);
}

Generated make_near(Rng&, const GenOptions&) { return {}; }  // placeholder: generate() handles near-

}  // namespace

Contact contact_with_wrench(Rng& g, const Wrench& w, bool w_is_left) {
  const Vec2 f = force(w);
  // p0 × f = τ with p0 = τ/|f|² (f_y, −f_x); plus any multiple of f.
  const Q n2 = f.x * f.x + f.y * f.y;
  const Vec2 p0 = (w.t / n2) * Vec2{f.y, -f.x};
  Contact c;
  c.p = p0 + small_q(g, 2, 2) * f;
  const std::int64_t num = g.between(1, 4), den = g.between(1, 4);
  if (w_is_left) c.left = f, c.right = rotate(f, -num, den);
  else c.right = f, c.left = rotate(f, num, den);
  return c;
}

const std::vector<Family>& families() {
  static const std::vector<Family> list = [] {
    auto F = [](const char* name, const char* cond, const char* roles, Generated (*make)(Rng&, const GenOptions&)) {
      Family f;
      f.name = name, f.condition = cond, f.roles = roles, f.make = make;
      return f;
    };
    std::vector<Family> v = {
        F("a1", "b1-i (A.1): an anchor edge's line through contact k, the reversed edge strictly inside F_k",
         "w_i(edge), w_kl, w_kr", make_a1),
        F("b1ii", "b1-ii: the reversed anchor edge inside a mixed fan SPAN+{p, q} of two other contacts",
         "w_i(edge), p, q, p', q'", make_b1ii),
        F("a3", "b2-ii (A.3): the reversed anchor edge coincides with a boundary wrench of k (antipodal wrenches)",
         "w_i(edge), p, p'", make_a3),
        F("a4", "b2-iii (A.4): polygon corners, each cone exactly the interior angle (triangle-corner family)",
         "w_Vl, w_Pr, w_Vr, w_Nl", make_a4),
        F("edge-line", "(b) an anchor edge's line through contact k, reversed edge not inside F_k",
         "w_i(edge), w_kl, w_kr", make_edge_line),
        F("anchor-plane", "(b) a wrench on the anchor plane (V_M classes), inside -F_i half the time",
         "w_il, w_ir, r", make_anchor_plane),
        F("anchor-infinity", "tau' = 0 in the anchor frame: a dual point at infinity", "w_il, w_ir, r",
         make_anchor_infinity),
        F("origin", "wrenches through the origin (torque 0, dual points at infinity)", "every tau = 0 wrench",
         make_origin),
        F("equal-alpha", "equal alpha: two wrenches collinear with A in the dual", "w_il, u, v", make_equal_alpha),
        F("equal-beta", "equal beta: two wrenches collinear with B in the dual", "w_ir, u, v", make_equal_beta),
        F("parallel", "coincident dual points: parallel boundary wrenches of two contacts", "u, v", make_parallel),
        F("duplicates", "duplicate contacts (same point and cone, scaled edges, or another cone)", "w_cl, w_dl",
         make_duplicates),
        F("mu0", "frictionless contacts (mu = 0, the fan a ray)", "w_cl of each frictionless contact", make_mu0),
        F("line-of-action", "rank-deficient grasps: contacts on one line of action, normals along it (margin 0 on a face's edge)",
          "w_cl of each contact on a line", make_line_of_action),
        F("rectangle", "grid-sampled rectangle, axis-aligned normals, rational mu", "", make_rectangle),
        F("lshape", "grid-sampled L-shape", "", make_lshape),
        F("polygon", "rational points on a convex polygon with integer vertices", "", make_polygon),
        F("circle", "rational points on a circle, radial normals", "", make_circle),
        F("small-int", "small integer positions, normals, mu, explicit edges", "", make_small_int),
        F("generic", "random rational points on a random convex polygon (generic)", "", make_generic),
        F("filter-limits", "the filter's limits: 200-bit wrenches, frame rows about s = 2^1000, nearly frictionless frames",
          "", make_filter_limits),
        F("incidences", "many exact incidences at any n: shared lattice positions, concurrent edge lines, mu = 0",
          "", make_incidences),
    };
    const std::size_t exact = v.size();
    for (std::size_t k = 0; k < exact; ++k) {
      Family f = v[k];
      f.near = true;
      f.base = f.name;
      f.name = "near-" + f.name;
      f.condition = "near " + v[k].name + ": exact offsets of relative size 2^-30..2^-60 off the boundary";
      f.make = make_near;
      v.push_back(f);
    }
    return v;
  }();
  return list;
}

const Family* find_family(std::string_view name) {
  for (const auto& f : families())
    if (f.name == name) return &f;
  return nullptr;
}

Generated generate(const Family& family, Rng& rng, const GenOptions& options) {
  if (!family.near) return family.make(rng, options);
  const Family* base = find_family(family.base);
  Generated g = base->make(rng, options);
  const int bits = static_cast<int>(rng.between(30, 60));
  const int side = rng.coin() ? 1 : -1;
  Generated out = near_copy(g, rng, bits, side);
  out.family = family.name;
  out.set.source = "<fuzz " + family.name + ">";
  return out;
}

Generated near_copy(const Generated& g, Rng& rng, int bits, int side) {
  Generated out = g;
  out.near_bits = bits;
  const Q eps = pow2_inv(bits);
  if (g.family == "mu0") {
    // The frictionless contacts get μ = 2^-bits (a cone of angle about 2^(1-bits)).
    for (auto r : g.roles) {
      Contact& c = out.set.contacts[r / 2];
      const Vec2 n = c.left;
      c = contact_from_normal(c.p, n, eps);
      c.where = g.set.contacts[r / 2].where;
    }
    out.near_side = 1;
    return out;
  }
  if (g.moved < 0) {
    out.set = perturb(g.set, rng, bits);
    out.near_side = 0;
    return out;
  }
  Contact& c = out.set.contacts[static_cast<std::size_t>(g.moved)];
  Q scale = 1;
  for (const Q* x : {&c.p.x, &c.p.y})
    if (abs(*x) > scale) scale = abs(*x);
  const Q s = Q(side) * scale * eps;
  c.p = c.p + s * Vec2{-g.line.y, g.line.x};
  out.near_side = side;
  return out;
}

}  // namespace exactgrasp::fuzz
