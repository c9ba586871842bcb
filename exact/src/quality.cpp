// The Ferrari–Canny epsilon, exactly (docs/quality.md): the wrench points of a grasp in rationals or,
// where a square root is irrational, in CORE::Expr; the hull path (CGAL convex_hull_3 over a filtered
// exact kernel) and the independent oracle (support function over every candidate facet normal).
#include "exactgrasp/exact/quality.hpp"

#include <CGAL/CORE_Expr.h>
#include <CGAL/Lazy_kernel.h>
#include <CGAL/Filtered_kernel.h>
#include <CGAL/Simple_cartesian.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/convex_hull_3.h>
#include <CGAL/gmpxx.h>

#include <algorithm>
#include <cstdint>
#include <stdexcept>
#include <type_traits>

namespace exactgrasp {

// eps² = h2 / n2: rational (h2 = eps², n2 = 1, `rational`) or algebraic.
struct ExactEps::Rep {
  bool rational = true;
  Q eps2;
  CORE::Expr h2, n2;
  Q lower, upper;  // lower <= eps <= upper (the certified enclosure): decides most comparisons
  // The closest facet's plane as the wrench points spanning it (with the set and parameters): two
  // values with one key are the distance of the origin to one plane, equal without an Expr test
  // (a tie proved exactly costs CORE a separation bound, seconds on large rationals).
  std::string facet_key;
};

namespace {

using Expr = CORE::Expr;

// n/d, canonical (mpq_class(n, d) is not).
Q fraction(const mpz_class& n, const mpz_class& d) {
  Q q(n, d);
  q.canonicalize();
  return q;
}

// A rational's square root if it is rational.
std::optional<Q> rational_sqrt(const Q& q) {
  if (sgn(q) < 0 || !mpz_perfect_square_p(q.get_num_mpz_t()) || !mpz_perfect_square_p(q.get_den_mpz_t()))
    return std::nullopt;
  mpz_class n, d;
  mpz_sqrt(n.get_mpz_t(), q.get_num_mpz_t());
  mpz_sqrt(d.get_mpz_t(), q.get_den_mpz_t());
  return fraction(n, d);
}

// Thrown by the rational pass when a square root is irrational: the Expr pass runs instead.
struct Irrational {};

// The number-type operations the templates need, for Q and Expr.
Q lift(const Q& q, const Q*) { return q; }
Expr lift(const Q& q, const Expr*) { return Expr(CORE::BigRat(q.get_mpq_t())); }
Q nt_sqrt(const Q& q) {
  auto r = rational_sqrt(q);
  if (!r) throw Irrational{};
  return *r;
}
Expr nt_sqrt(const Expr& e) { return CORE::sqrt(e); }
int nt_sign(const Q& q) { return sgn(q); }
int nt_sign(const Expr& e) { return e.sign(); }

template <class NT>
NT lift_as(const Q& q) {
  return lift(q, static_cast<const NT*>(nullptr));
}

template <class NT>
struct P3 {
  NT x, y, t;
};
template <class NT>
P3<NT> sub(const P3<NT>& a, const P3<NT>& b) {
  return {a.x - b.x, a.y - b.y, a.t - b.t};
}
template <class NT>
P3<NT> add(const P3<NT>& a, const P3<NT>& b) {
  return {a.x + b.x, a.y + b.y, a.t + b.t};
}
template <class NT>
P3<NT> cross3(const P3<NT>& a, const P3<NT>& b) {
  return {a.y * b.t - a.t * b.y, a.t * b.x - a.x * b.t, a.x * b.y - a.y * b.x};
}
template <class NT>
NT dot3(const P3<NT>& a, const P3<NT>& b) {
  return a.x * b.x + a.y * b.y + a.t * b.t;
}
template <class NT>
bool is_zero3(const P3<NT>& a) {
  return nt_sign(a.x) == 0 && nt_sign(a.y) == 0 && nt_sign(a.t) == 0;
}

// The scales s_l, s_r of a contact's two edges: the normalised forces are s·e (docs/quality.md "The
// force normalisation"). Each is one square root of a rational where possible (a small Expr: its
// exact zero tests stay cheap), and the two are one shared value when the edges have equal length.
template <class NT>
std::array<NT, 2> edge_scales(const Contact& c, ForceNormalisation norm) {
  const Q ll = dot(c.left, c.left), rr = dot(c.right, c.right);
  switch (norm) {
    case ForceNormalisation::None:
      return {NT(1), NT(1)};
    case ForceNormalisation::UnitEdge: {
      const NT sl = nt_sqrt(lift_as<NT>(1 / ll));
      return {sl, ll == rr ? sl : nt_sqrt(lift_as<NT>(1 / rr))};
    }
    case ForceNormalisation::UnitNormal: {
      // n̂ ∝ b, the bisector of the unit edges; f = e / (e·n̂) = e·|b| / (e·b), e·b > 0 (cone < π).
      if (ll == rr) {  // every n, μ contact: b = l + r, and s_l = s_r = |b| / (l·b)
        const Vec2 b{c.left.x + c.right.x, c.left.y + c.right.y};
        const Q lb = dot(c.left, b);
        const NT s = nt_sqrt(lift_as<NT>(dot(b, b) / (lb * lb)));
        return {s, s};
      }
      // b = |r| l + |l| r ∝ t l + r with t = |r|/|l| = sqrt(rr/ll): rational wherever the forces are
      // (docs/quality.md "What is exact"), one square root fewer than l/|l| + r/|r|.
      const NT t = nt_sqrt(lift_as<NT>(rr / ll));
      const NT bx = t * lift_as<NT>(c.left.x) + lift_as<NT>(c.right.x);
      const NT by = t * lift_as<NT>(c.left.y) + lift_as<NT>(c.right.y);
      const NT bl = nt_sqrt(bx * bx + by * by);
      return {bl / (lift_as<NT>(c.left.x) * bx + lift_as<NT>(c.left.y) * by),
              bl / (lift_as<NT>(c.right.x) * bx + lift_as<NT>(c.right.y) * by)};
    }
  }
  throw std::logic_error("unknown force normalisation");
}

// The points whose hull is the grasp wrench space: L1 the 2m boundary wrenches (w_{g0,l}, w_{g0,r},
// …); Linf the 3^m sums with one summand per contact (0, w_l or w_r; the first contact's the most
// significant base-3 digit). `wrenches` receives the 2m boundary wrenches.
template <class NT>
std::vector<P3<NT>> quality_points(const ContactSet& set, const Grasp& grasp, const QualityParams& params,
                                   std::vector<P3<NT>>& wrenches) {
  const NT rho = params.max_radius ? nt_sqrt(lift_as<NT>(max_radius_squared(set, params.center)))
                                   : lift_as<NT>(params.torque_scale);
  wrenches.clear();
  for (auto g : grasp) {
    const Contact& c = set.contacts.at(g);
    const auto s = edge_scales<NT>(c, params.normalisation);
    const Vec2 d{c.p.x - params.center.x, c.p.y - params.center.y};
    for (int k = 0; k < 2; ++k) {
      const Vec2& e = k == 0 ? c.left : c.right;
      const NT& sk = s[static_cast<std::size_t>(k)];
      // s·(e_x, e_y, (d × e)/ρ): the torque is linear in the force
      const NT t = params.max_radius ? NT(lift_as<NT>(cross(d, e)) * sk / rho)
                                     : NT(lift_as<NT>(Q(cross(d, e) / params.torque_scale)) * sk);
      wrenches.push_back({lift_as<NT>(e.x) * sk, lift_as<NT>(e.y) * sk, t});
    }
  }
  if (params.metric == QualityMetric::L1) return wrenches;
  std::vector<P3<NT>> sums{{NT(0), NT(0), NT(0)}};
  for (std::size_t c = 0; c < grasp.size(); ++c) {
    std::vector<P3<NT>> next;
    for (const auto& s : sums) {
      next.push_back(s);
      next.push_back(add(s, wrenches[2 * c]));
      next.push_back(add(s, wrenches[2 * c + 1]));
    }
    sums = std::move(next);
  }
  return sums;
}

// eps² as h²/n2 with its facet; fc = false when the origin is not strictly inside.
template <class NT>
struct EpsResult {
  bool fc = false;
  NT h, n2;  // the closest facet's offset h > 0 and |N|² (N outward)
  P3<NT> normal;
  std::array<std::size_t, 3> facet{};
};

// Whether h1/√n1 < h2/√n2 for h1, h2 >= 0 (exact: on squares).
template <class NT>
bool closer(const NT& h1, const NT& n1, const NT& h2, const NT& n2) {
  return nt_sign(h1 * h1 * n2 - h2 * h2 * n1) < 0;
}

// Whether two points are copies of one another (shared Expr representations); false for other kernels.
template <class Point>
bool same_object(const Point& a, const Point& b) {
  if constexpr (std::is_same_v<std::decay_t<decltype(a.x())>, Expr>)
    return &a.x().getRep() == &b.x().getRep() && &a.y().getRep() == &b.y().getRep() &&
           &a.z().getRep() == &b.z().getRep();
  else
    return false;
}

// Whether the points span R³ affinely (a full-dimensional hull).
template <class NT>
bool full_dimensional(const std::vector<P3<NT>>& pts) {
  for (std::size_t i = 1; i < pts.size(); ++i)
    for (std::size_t j = i + 1; j < pts.size(); ++j) {
      const P3<NT> n = cross3(sub(pts[i], pts[0]), sub(pts[j], pts[0]));
      if (is_zero3(n)) continue;
      for (std::size_t k = 1; k < pts.size(); ++k)
        if (nt_sign(dot3(n, sub(pts[k], pts[0]))) != 0) return true;
      return false;  // every point is on the plane of pts[0], pts[i], pts[j]
    }
  return false;
}

// The hull's boundary as outward triangles of point indices (CGAL's convex_hull_3 over kernel K,
// exact predicates; coplanar faces triangulated); empty when the points do not span R³.
template <class NT, class K>
std::vector<std::array<std::size_t, 3>> hull_triangles(const std::vector<P3<NT>>& pts) {
  std::vector<std::array<std::size_t, 3>> out;
  if (!full_dimensional(pts)) return out;
  using Point = typename K::Point_3;
  std::vector<Point> cp;
  cp.reserve(pts.size());
  using FT = typename K::FT;
  for (const auto& p : pts) cp.emplace_back(FT(p.x), FT(p.y), FT(p.t));
  CGAL::Surface_mesh<Point> mesh;
  CGAL::convex_hull_3(cp.begin(), cp.end(), mesh);
  const auto index_of = [&](const Point& q) {
    // The hull's points are copies of the input's: for Expr the same shared representation, found
    // without an exact zero test (which costs a separation bound); else by exact equality.
    for (std::size_t k = 0; k < cp.size(); ++k)
      if (same_object(cp[k], q)) return k;
    for (std::size_t k = 0; k < cp.size(); ++k)
      if (cp[k] == q) return k;
    throw std::logic_error("quality: a hull vertex is not an input point");
  };
  for (auto f : mesh.faces()) {
    std::array<std::size_t, 3> v{};
    std::size_t n = 0;
    for (auto vd : CGAL::vertices_around_face(mesh.halfedge(f), mesh)) {
      if (n == 3) throw std::logic_error("quality: a hull face is not a triangle");
      v[n++] = index_of(mesh.point(vd));
    }
    if (n != 3) throw std::logic_error("quality: a hull face is not a triangle");
    out.push_back(v);
  }
  return out;
}

// eps from the hull's triangles: every facet's distance exactly.
template <class NT>
EpsResult<NT> facets_eps(const std::vector<P3<NT>>& pts, const std::vector<std::array<std::size_t, 3>>& facets) {
  EpsResult<NT> best;
  bool first = true;
  for (const auto& v : facets) {
    const P3<NT> normal = cross3(sub(pts[v[1]], pts[v[0]]), sub(pts[v[2]], pts[v[0]]));  // outward
    const NT h = dot3(normal, pts[v[0]]);
    if (nt_sign(h) <= 0) return EpsResult<NT>{};  // the origin is on this facet's plane or beyond
    const NT n2 = dot3(normal, normal);
    if (first || closer(h, n2, best.h, best.n2)) best = {true, h, n2, normal, v};
    first = false;
  }
  return best;
}

// The hull path: every facet of hull_triangles exactly.
template <class NT, class K>
EpsResult<NT> hull_eps(const std::vector<P3<NT>>& pts) {
  return facets_eps(pts, hull_triangles<NT, K>(pts));
}

// The oracle: eps = max(0, min_u h(u)/|u|) over every candidate facet normal u (both signs).
template <class NT>
EpsResult<NT> oracle_eps(const std::vector<P3<NT>>& pts, const std::vector<P3<NT>>& wrenches,
                         QualityMetric metric) {
  std::vector<P3<NT>> candidates;
  if (metric == QualityMetric::L1) {
    for (std::size_t i = 0; i < pts.size(); ++i)
      for (std::size_t j = i + 1; j < pts.size(); ++j)
        for (std::size_t k = j + 1; k < pts.size(); ++k)
          candidates.push_back(cross3(sub(pts[j], pts[i]), sub(pts[k], pts[i])));
  } else {
    std::vector<P3<NT>> edges;
    for (std::size_t c = 0; 2 * c < wrenches.size(); ++c) {
      edges.push_back(wrenches[2 * c]);
      edges.push_back(wrenches[2 * c + 1]);
      edges.push_back(sub(wrenches[2 * c + 1], wrenches[2 * c]));
    }
    for (std::size_t a = 0; a < edges.size(); ++a)
      for (std::size_t b = a + 1; b < edges.size(); ++b) candidates.push_back(cross3(edges[a], edges[b]));
  }
  const auto support = [&](const P3<NT>& u) {
    if (metric == QualityMetric::L1) {
      NT h = dot3(u, pts[0]);
      for (const auto& p : pts) {
        NT d = dot3(u, p);
        if (nt_sign(d - h) > 0) h = d;
      }
      return h;
    }
    NT h(0);
    for (std::size_t c = 0; 2 * c < wrenches.size(); ++c) {
      NT m(0);
      for (int s = 0; s < 2; ++s) {
        NT d = dot3(u, wrenches[2 * c + static_cast<std::size_t>(s)]);
        if (nt_sign(d - m) > 0) m = d;
      }
      h = h + m;
    }
    return h;
  };
  EpsResult<NT> best;
  bool first = true;
  for (const auto& c : candidates) {
    if (is_zero3(c)) continue;
    for (int s = 0; s < 2; ++s) {
      const P3<NT> u = s == 0 ? c : P3<NT>{-c.x, -c.y, -c.t};
      const NT h = support(u);
      if (nt_sign(h) <= 0) return EpsResult<NT>{};
      const NT n2 = dot3(u, u);
      if (first || closer(h, n2, best.h, best.n2)) best = {true, h, n2, u, {}};
      first = false;
    }
  }
  return best;  // no candidate: the points are collinear, not fc
}

// 10^d as an integer.
mpz_class pow10(int d) {
  mpz_class p;
  mpz_ui_pow_ui(p.get_mpz_t(), 10, static_cast<unsigned long>(d));
  return p;
}

// The fields every value has; false (eps = 0 exactly, nothing more to fill) for a grasp that is
// not force closure.
bool fill_common(Quality& q, bool rational, bool fc, int digits) {
  q.rational = rational;
  q.digits = digits;
  q.fc = fc;
  if (fc) return true;
  q.eps2 = 0;
  q.eps = Q(0);
  q.lower = q.upper = 0;
  return false;
}

// Fills the value fields from an exact rational eps² = h²/n2.
void fill_rational(Quality& q, const EpsResult<Q>& r, int digits) {
  if (!fill_common(q, true, r.fc, digits)) return;
  q.eps2 = r.h * r.h / r.n2;
  q.eps = rational_sqrt(q.eps2);
  q.exact.rep = std::make_shared<const ExactEps::Rep>(ExactEps::Rep{true, q.eps2, Expr(), Expr(), Q(0), Q(0), std::string()});
  q.normal = {r.normal.x, r.normal.y, r.normal.t};
  q.offset = r.h;
  q.facet = r.facet;
  // k = floor(10^D eps) = floor(sqrt(floor(10^{2D} eps²))).
  const mpz_class scale = pow10(digits);
  const Q scaled = q.eps2 * Q(scale * scale);
  mpz_class fl, k;
  mpz_fdiv_q(fl.get_mpz_t(), scaled.get_num_mpz_t(), scaled.get_den_mpz_t());
  mpz_sqrt(k.get_mpz_t(), fl.get_mpz_t());
  q.lower = q.eps ? *q.eps : fraction(k, scale);
  q.upper = q.eps ? *q.eps : fraction(k + 1, scale);
  q.approx = q.eps ? q.eps->get_d() : Q((q.lower + q.upper) / 2).get_d();
}

// Fills the value fields from an algebraic eps = h/√n2: the enclosure proved by exact comparisons.
void fill_algebraic(Quality& q, const EpsResult<Expr>& r, int digits) {
  if (!fill_common(q, false, r.fc, digits)) return;
  q.facet = r.facet;
  const mpz_class scale = pow10(digits);
  const Expr s2 = lift_as<Expr>(Q(scale * scale));
  const Expr target = r.h * r.h * s2;  // k² n2 <= target < (k+1)² n2 defines k = floor(10^D eps)
  const Expr approx = r.h * lift_as<Expr>(Q(scale)) / CORE::sqrt(r.n2);
  const CORE::BigRat a = approx.approx(CORE::extLong(64 + 4 * static_cast<long>(digits)), CORE::extLong(8))
                             .BigFloatValue()
                             .BigRatValue();
  mpz_class k;
  mpz_fdiv_q(k.get_mpz_t(), mpq_numref(a.get_mp()), mpq_denref(a.get_mp()));
  if (k < 0) k = 0;
  const auto sq = [&](const mpz_class& m) { return lift_as<Expr>(Q(m * m)) * r.n2; };
  while (sq(k) > target) --k;
  while (sq(k + 1) <= target) ++k;
  q.lower = fraction(k, scale);
  const bool exact = sq(k) == target;
  q.upper = exact ? q.lower : fraction(k + 1, scale);
  if (exact) q.eps = q.lower;
  q.exact.rep = std::make_shared<const ExactEps::Rep>(ExactEps::Rep{false, Q(0), r.h * r.h, r.n2, q.lower, q.upper, std::string()});
  q.approx = Q((q.lower + q.upper) / 2).get_d();
}

using RationalKernel = CGAL::Filtered_kernel<CGAL::Simple_cartesian<mpq_class>>;
using AlgebraicKernel = CGAL::Lazy_kernel<CGAL::Simple_cartesian<Expr>>;

void check_params(const ContactSet& set, const Grasp& grasp, const QualityParams& params) {
  if (!params.max_radius && sgn(params.torque_scale) <= 0)
    throw std::invalid_argument("the torque scale must be > 0");
  if (params.digits < 0 || params.digits > 1000) throw std::invalid_argument("digits must be in 0 … 1000");
  if (grasp.empty()) throw std::invalid_argument("a grasp has at least one contact");
  if (params.metric == QualityMetric::Linf && grasp.size() > 8)
    throw std::invalid_argument("Linf: at most 8 contacts (3^m hull points)");
  for (auto g : grasp)
    if (g >= set.size()) throw std::invalid_argument("contact index out of range");
  if (params.max_radius && sgn(max_radius_squared(set, params.center)) == 0)
    throw std::invalid_argument("max-radius: every contact is at the center (radius 0)");
}

// Either computation (`oracle`), rational first, algebraic if a square root is irrational.
Quality compute(const ContactSet& set, const Grasp& grasp, const QualityParams& params, bool oracle) {
  check_params(set, grasp, params);
  Quality q;
  try {
    std::vector<P3<Q>> w;
    const auto pts = quality_points<Q>(set, grasp, params, w);
    q.points = pts.size();
    fill_rational(q, oracle ? oracle_eps(pts, w, params.metric) : hull_eps<Q, RationalKernel>(pts), params.digits);
  } catch (const Irrational&) {
    std::vector<P3<Expr>> w;
    const auto pts = quality_points<Expr>(set, grasp, params, w);
    q.points = pts.size();
    fill_algebraic(q, oracle ? oracle_eps(pts, w, params.metric) : hull_eps<Expr, AlgebraicKernel>(pts),
                   params.digits);
    if (q.fc && !oracle) {
      // The facet's three points as sorted sums of boundary forces (each by its contact's exact
      // position and edge: the key is the points' content, not their names; zero summands dropped).
      const auto force_text = [&](std::size_t c, std::size_t side) {
        const Contact& ct = set.contacts[grasp[c]];
        const Vec2& e = side == 0 ? ct.left : ct.right;
        const Vec2& o = side == 0 ? ct.right : ct.left;  // the normalisation reads both edges
        return ct.p.x.get_str() + "," + ct.p.y.get_str() + "," + e.x.get_str() + "," + e.y.get_str() + "," +
               o.x.get_str() + "," + o.y.get_str() + "," + std::to_string(side);
      };
      std::vector<std::string> points;
      for (auto k : q.facet) {
        std::vector<std::string> terms;
        if (params.metric == QualityMetric::L1) {
          terms.push_back(force_text(k / 2, k % 2));
        } else {
          std::size_t rest = k;
          for (std::size_t c = grasp.size(); c-- > 0;) {
            if (rest % 3) terms.push_back(force_text(c, rest % 3 - 1));
            rest /= 3;
          }
        }
        std::sort(terms.begin(), terms.end());
        std::string joined;
        for (const auto& t : terms) joined += t + "+";
        points.push_back(joined);
      }
      std::sort(points.begin(), points.end());
      std::string key = std::string(metric_name(params.metric)) + "|" + quality_parameters_text(params);
      if (params.max_radius) key += "|rho2=" + max_radius_squared(set, params.center).get_str();  // ρ is the set's
      for (const auto& pt : points) key += "|" + pt;
      auto rep = std::make_shared<ExactEps::Rep>(*q.exact.rep);
      rep->facet_key = key;
      q.exact.rep = rep;
    }
  }
  return q;
}

}  // namespace

namespace {

// The primitive integer vector positively proportional to the rationals v (v != 0).
std::array<mpz_class, 4> primitive(const std::array<Q, 4>& v) {
  mpz_class l = 1, g = 0;
  for (const auto& x : v) mpz_lcm(l.get_mpz_t(), l.get_mpz_t(), x.get_den_mpz_t());
  std::array<mpz_class, 4> out;
  for (std::size_t k = 0; k < 4; ++k) {
    out[k] = v[k].get_num() * (l / v[k].get_den());
    mpz_gcd(g.get_mpz_t(), g.get_mpz_t(), out[k].get_mpz_t());
  }
  for (auto& x : out) x /= g;
  return out;
}

// A plane N·x = 0 through the origin with every point on its closed side N·x <= 0, for points that
// do not span R³ with the origin strictly inside their hull (a grasp that is not force closure):
// a hull facet with offset <= 0 when the points span R³, else a normal of their affine hull.
P3<Q> separating_normal(const std::vector<P3<Q>>& pts, const std::vector<std::array<std::size_t, 3>>& facets) {
  for (const auto& v : facets) {
    const P3<Q> n = cross3(sub(pts[v[1]], pts[v[0]]), sub(pts[v[2]], pts[v[0]]));
    if (sgn(dot3(n, pts[v[0]])) <= 0) return n;  // N·x <= h <= 0
  }
  const P3<Q>& p0 = pts[0];
  const P3<Q> zero{Q(0), Q(0), Q(0)};
  P3<Q> d1 = zero;
  for (const auto& p : pts)
    if (!is_zero3(sub(p, p0))) {
      d1 = sub(p, p0);
      break;
    }
  if (is_zero3(d1)) return is_zero3(p0) ? P3<Q>{Q(1), Q(0), Q(0)} : P3<Q>{-p0.x, -p0.y, -p0.t};  // one point
  for (const auto& p : pts) {
    const P3<Q> n = cross3(d1, sub(p, p0));
    if (is_zero3(n)) continue;
    return sgn(dot3(n, p0)) > 0 ? P3<Q>{-n.x, -n.y, -n.t} : n;  // a plane: N·x = N·p0 for every point
  }
  // collinear: a normal of the line and of p0 (N·x = 0 on the whole line)
  const P3<Q> n = cross3(d1, p0);
  if (!is_zero3(n)) return n;
  for (const P3<Q>& e : {P3<Q>{Q(1), Q(0), Q(0)}, P3<Q>{Q(0), Q(1), Q(0)}, P3<Q>{Q(0), Q(0), Q(1)}}) {
    const P3<Q> m = cross3(d1, e);
    if (!is_zero3(m)) return m;
  }
  throw std::logic_error("quality: no separating plane");
}

// The hull's boundary triangulated canonically, whatever CGAL's triangulation of coplanar faces
// (which follows its memory layout): the triangles grouped by plane into the hull's faces, each
// face's corners (its convex polygon, by gift wrapping from the lexicographically least point,
// collinear points dropped) in outward counter-clockwise order from the least index, then a fan,
// the triangles sorted. Every ridge is one segment between two corners in both of its faces.
std::vector<std::array<std::size_t, 3>> canonical_triangles(const std::vector<P3<Q>>& pts,
                                                            const std::vector<std::array<std::size_t, 3>>& tris) {
  std::vector<std::pair<std::array<Q, 4>, std::vector<std::size_t>>> faces;  // plane (N/|N|_1 scaled, h) and points
  for (const auto& v : tris) {
    const P3<Q> n = cross3(sub(pts[v[1]], pts[v[0]]), sub(pts[v[2]], pts[v[0]]));
    const Q h = dot3(n, pts[v[0]]);
    const Q norm = abs(n.x) + abs(n.y) + abs(n.t);  // scale: one plane, one key
    const std::array<Q, 4> key{n.x / norm, n.y / norm, n.t / norm, h / norm};
    auto it = std::find_if(faces.begin(), faces.end(), [&](const auto& f) { return f.first == key; });
    if (it == faces.end()) it = faces.insert(faces.end(), {key, {}});
    for (auto k : v)
      if (std::find(it->second.begin(), it->second.end(), k) == it->second.end()) it->second.push_back(k);
  }
  std::vector<std::array<std::size_t, 3>> out;
  for (const auto& [key, idx] : faces) {
    const P3<Q> n{key[0], key[1], key[2]};
    // sign of n·((b − a) × (c − a)): > 0 when a, b, c turn counter-clockwise seen from outside
    const auto orient = [&](std::size_t a, std::size_t b, std::size_t c) {
      return sgn(dot3(n, cross3(sub(pts[b], pts[a]), sub(pts[c], pts[a]))));
    };
    const auto less = [&](std::size_t a, std::size_t b) {
      const P3<Q>& p = pts[a];
      const P3<Q>& q = pts[b];
      return p.x != q.x ? p.x < q.x : p.y != q.y ? p.y < q.y : p.t < q.t;
    };
    const auto dist2 = [&](std::size_t a, std::size_t b) { return dot3(sub(pts[b], pts[a]), sub(pts[b], pts[a])); };
    const std::size_t start = *std::min_element(idx.begin(), idx.end(), less);
    std::vector<std::size_t> corners{start};
    for (std::size_t cur = start;;) {
      std::size_t next = cur;
      for (auto c : idx) {
        if (c == cur || is_zero3(sub(pts[c], pts[cur]))) continue;
        if (next == cur) {
          next = c;
          continue;
        }
        const int o = orient(cur, next, c);
        if (o < 0 || (o == 0 && dist2(cur, c) > dist2(cur, next))) next = c;  // c is to the right, or farther on the line
      }
      if (next == start || next == cur) break;
      corners.push_back(next);
      cur = next;
      if (corners.size() > idx.size()) throw std::logic_error("quality: a hull face is not convex");
    }
    if (corners.size() < 3) throw std::logic_error("quality: a hull face has fewer than three corners");
    std::rotate(corners.begin(), std::min_element(corners.begin(), corners.end()), corners.end());
    for (std::size_t k = 1; k + 1 < corners.size(); ++k) out.push_back({corners[0], corners[k], corners[k + 1]});
  }
  std::sort(out.begin(), out.end());
  return out;
}

}  // namespace

QualityCertificate quality_certificate(const ContactSet& set, const Grasp& grasp, const QualityParams& params) {
  check_params(set, grasp, params);
  for (auto g : grasp) {
    try {
      edge_scales<Q>(set.contacts[g], params.normalisation);
    } catch (const Irrational&) {
      throw QualityNotRational(g, std::string("its ") + (params.normalisation == ForceNormalisation::UnitEdge ? "unit edges" : "unit normal") +
                                      " (--normalise " + normalisation_name(params.normalisation) + ") " +
                                      (params.normalisation == ForceNormalisation::UnitEdge ? "need" : "needs") + " the square root of a rational that is not a square: the wrenches are "
                                      "irrational and no quality certificate exists (--normalise none, or edges of rational length)");
    }
  }
  if (params.max_radius && !rational_sqrt(max_radius_squared(set, params.center)))
    throw QualityNotRational(set.size(), "--torque-scale max-radius: the largest squared distance from the center to a "
                                         "contact is not a rational square: the torque scale is irrational and no quality "
                                         "certificate exists (give --torque-scale R)");
  std::vector<P3<Q>> w;
  const auto pts = quality_points<Q>(set, grasp, params, w);
  QualityCertificate c;
  c.facets = hull_triangles<Q, RationalKernel>(pts);
  if (!c.facets.empty()) c.facets = canonical_triangles(pts, c.facets);
  const EpsResult<Q> r = facets_eps(pts, c.facets);
  P3<Q> normal;
  Q offset = 0;
  if (r.fc) {
    c.eps2 = r.h * r.h / r.n2;
    normal = r.normal;
    offset = r.h;
  } else {
    normal = separating_normal(pts, c.facets);
    c.facets.clear();
  }
  const auto z = primitive({normal.x, normal.y, normal.t, offset});
  c.normal = {z[0], z[1], z[2]};
  c.offset = z[3];
  return c;
}

std::string quality_certificate_header(std::size_t arity, std::size_t n, const QualityParams& params) {
  return "q " + std::to_string(arity) + " " + std::to_string(n) + " " + metric_name(params.metric) + " " +
         params.center.x.get_str() + " " + params.center.y.get_str() + " " +
         (params.max_radius ? std::string("max-radius") : params.torque_scale.get_str()) + " " +
         normalisation_name(params.normalisation);
}

std::string quality_certificate_line(const Grasp& grasp, const QualityCertificate& cert) {
  std::string s = "e";
  for (auto g : grasp) s += " " + std::to_string(g);
  s += " " + cert.eps2.get_str();
  for (const auto& z : cert.normal) s += " " + z.get_str();
  s += " " + cert.offset.get_str() + " " + std::to_string(cert.facets.size());
  for (const auto& f : cert.facets)
    for (auto k : f) s += " " + std::to_string(k);
  return s;
}

int ExactEps::compare(const ExactEps& other) const {
  const Rep zero;
  const Rep& a = rep ? *rep : zero;
  const Rep& b = other.rep ? *other.rep : zero;
  if (a.rational && b.rational) return sgn(a.eps2 - b.eps2);
  // An algebraic value's enclosure decides when it is apart from the other value (exact bounds).
  const auto below = [](const Rep& x, const Rep& y) {  // eps_x < eps_y proved by x's upper bound
    return !x.rational && (y.rational ? x.upper * x.upper < y.eps2 : x.upper < y.lower && !y.rational);
  };
  const auto above = [](const Rep& x, const Rep& y) {  // eps_x > eps_y proved by x's lower bound
    return !x.rational && (y.rational ? x.lower * x.lower > y.eps2 : x.lower > y.upper && !y.rational);
  };
  if (below(a, b) || above(b, a)) return -1;
  if (above(a, b) || below(b, a)) return 1;
  if (!a.facet_key.empty() && a.facet_key == b.facet_key) return 0;
  const auto h2 = [](const Rep& x) { return x.rational ? lift_as<Expr>(x.eps2) : x.h2; };
  const auto n2 = [](const Rep& x) { return x.rational ? Expr(1) : x.n2; };
  return (h2(a) * n2(b) - h2(b) * n2(a)).sign();
}

int ExactEps::compare(const Q& r) const {
  if (sgn(r) < 0) return 1;
  ExactEps other;
  other.rep = std::make_shared<const Rep>(Rep{true, r * r, Expr(), Expr(), Q(0), Q(0), std::string()});
  return compare(other);
}

Quality grasp_quality(const ContactSet& set, const Grasp& grasp, const QualityParams& params) {
  return compute(set, grasp, params, false);
}

Quality grasp_quality_oracle(const ContactSet& set, const Grasp& grasp, const QualityParams& params) {
  return compute(set, grasp, params, true);
}

std::vector<std::size_t> rank_by_quality(const ContactSet& set, const std::vector<Grasp>& grasps,
                                         const QualityParams& params, const std::optional<Q>& min,
                                         const std::optional<std::uint64_t>& top, std::vector<Quality>* values) {
  std::vector<std::size_t> kept;
  std::vector<Quality> q;
  for (std::size_t k = 0; k < grasps.size(); ++k) {
    Quality v = grasp_quality(set, grasps[k], params);
    if (min && v.exact.compare(*min) < 0) continue;
    kept.push_back(k);
    q.push_back(std::move(v));
  }
  std::vector<std::size_t> order(kept.size());
  for (std::size_t k = 0; k < order.size(); ++k) order[k] = k;
  if (top) {
    std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return q[a].exact.compare(q[b].exact) > 0; });
    if (order.size() > *top) order.resize(static_cast<std::size_t>(*top));
  }
  std::vector<std::size_t> out;
  for (auto k : order) {
    out.push_back(kept[k]);
    if (values) values->push_back(q[k]);
  }
  return out;
}

std::vector<std::array<double, 3>> quality_points_approx(const ContactSet& set, const Grasp& grasp,
                                                         const QualityParams& params) {
  check_params(set, grasp, params);
  std::vector<std::array<double, 3>> out;
  try {
    std::vector<P3<Q>> w;
    for (const auto& p : quality_points<Q>(set, grasp, params, w)) out.push_back({p.x.get_d(), p.y.get_d(), p.t.get_d()});
  } catch (const Irrational&) {
    out.clear();
    std::vector<P3<Expr>> w;
    for (const auto& p : quality_points<Expr>(set, grasp, params, w))
      out.push_back({p.x.doubleValue(), p.y.doubleValue(), p.t.doubleValue()});
  }
  return out;
}

std::string quality_point_name(const Grasp& grasp, QualityMetric metric, std::size_t k, unsigned index_base) {
  const auto wrench = [&](std::size_t c, std::size_t side) {
    return "w_" + std::to_string(std::uint64_t{grasp.at(c)} + index_base) + (side == 0 ? "l" : "r");
  };
  if (metric == QualityMetric::L1) return wrench(k / 2, k % 2);
  std::vector<std::size_t> digit(grasp.size());
  for (std::size_t c = grasp.size(); c-- > 0;) {
    digit[c] = k % 3;
    k /= 3;
  }
  std::string s;
  for (std::size_t c = 0; c < grasp.size(); ++c)
    s += (c ? "+" : "") + (digit[c] == 0 ? std::string("0") : wrench(c, digit[c] - 1));
  return s;
}

Q max_radius_squared(const ContactSet& set, const Vec2& center) {
  Q best = 0;
  for (const auto& c : set.contacts) {
    const Vec2 d{c.p.x - center.x, c.p.y - center.y};
    const Q r2 = dot(d, d);
    if (r2 > best) best = r2;
  }
  return best;
}

std::string quality_parameters_text(const QualityParams& p) {
  return "center (" + p.center.x.get_str() + ", " + p.center.y.get_str() + "), torque scale " +
         (p.max_radius ? std::string("max-radius") : p.torque_scale.get_str()) + ", normalise " +
         normalisation_name(p.normalisation);
}

std::string fixed_decimal(const Q& q, int digits) {
  mpz_class scale;
  mpz_ui_pow_ui(scale.get_mpz_t(), 10, static_cast<unsigned long>(digits));
  const Q scaled = q * Q(scale);
  mpz_class k;
  mpz_fdiv_q(k.get_mpz_t(), scaled.get_num_mpz_t(), scaled.get_den_mpz_t());
  std::string s = k.get_str();
  const bool negative = !s.empty() && s[0] == '-';
  if (negative) s.erase(0, 1);
  if (digits == 0) return (negative ? "-" : "") + s;
  if (s.size() <= static_cast<std::size_t>(digits)) s.insert(0, static_cast<std::size_t>(digits) + 1 - s.size(), '0');
  s.insert(s.size() - static_cast<std::size_t>(digits), ".");
  return (negative ? "-" : "") + s;
}

const char* metric_name(QualityMetric m) { return m == QualityMetric::L1 ? "L1" : "Linf"; }

const char* normalisation_name(ForceNormalisation n) {
  switch (n) {
    case ForceNormalisation::None:
      return "none";
    case ForceNormalisation::UnitEdge:
      return "edge";
    case ForceNormalisation::UnitNormal:
      return "normal";
  }
  return "?";
}

}  // namespace exactgrasp
