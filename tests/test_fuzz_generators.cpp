// Each generator family really produces its degeneracy: the exact predicate of the condition it
// is named after holds on every case (det = 0 for A.1, antipodal wrenches for A.3/A.4, …), its
// near- copy is off the boundary, on both sides across seeds, by an offset of the stated size;
// every number is canonical, every contact valid, and the cases are the same on every platform.
#include <doctest/doctest.h>

#include <cstdlib>
#include <map>
#include <set>

#include "exactgrasp/exact/reader.hpp"
#include "exactgrasp/exact/wrench_table.hpp"
#include "exactgrasp/fuzz/campaign.hpp"
#include "exactgrasp/fuzz/corpus.hpp"
#include "exactgrasp/fuzz/generators.hpp"

using namespace exactgrasp;
using fuzz::Generated;

// Update (with the value the test prints) only when a generator is changed on purpose.
#define GOLDEN_HASH "de18702110e86b7f"  // with the filter-limits and incidences families (issue 21)

namespace {

std::size_t seeds() {
  if (const char* e = std::getenv("EXACTGRASP_FUZZ_SEEDS")) return std::strtoul(e, nullptr, 10);
  return 150;
}

bool canonical(const Q& q) {
  Q c = q;
  c.canonicalize();
  return c.get_num() == q.get_num() && c.get_den() == q.get_den();
}

struct W {
  std::vector<Wrench> w;
  explicit W(const ContactSet& s) : w(boundary_wrenches(s)) {}
  const Wrench& operator[](std::uint32_t i) const { return w[i]; }
};

bool parallel(const Wrench& a, const Wrench& b) { return is_zero(cross(a, b)); }
// a = λp + μq with λ, μ > 0 and p, q independent.
bool in_ri(const Wrench& a, const Wrench& p, const Wrench& q) {
  const Wrench pq = cross(p, q);
  return !is_zero(pq) && sgn(det(p, q, a)) == 0 && sgn(dot(cross(p, a), pq)) > 0 && sgn(dot(cross(a, q), pq)) > 0;
}
std::uint32_t contact(std::uint32_t w) { return w / 2; }

// The exact predicate of a family's degeneracy, on its roles. Returns the sign of the quantity a
// near- copy moves off zero (for the side check), in `key`.
bool predicate(const Generated& g, int* key = nullptr) {
  const W w(g.set);
  const auto& r = g.roles;
  const std::string& f = g.family.rfind("near-", 0) == 0 ? g.family.substr(5) : g.family;
  int k = 0;
  bool ok = false;
  if (f == "a1") {
    const Wrench a = -w[r[0]];
    k = sgn(det(w[r[1]], w[r[2]], w[r[0]]));
    ok = contact(r[0]) != contact(r[1]) && in_ri(a, w[r[1]], w[r[2]]);
  } else if (f == "edge-line") {
    const bool ray = parallel(w[r[1]], w[r[2]]);
    k = ray ? (parallel(w[r[1]], w[r[0]]) ? 0 : 1) : sgn(det(w[r[1]], w[r[2]], w[r[0]]));
    ok = k == 0 && contact(r[0]) != contact(r[1]) && !in_ri(-w[r[0]], w[r[1]], w[r[2]]);
  } else if (f == "b1ii") {
    k = sgn(det(w[r[1]], w[r[2]], -w[r[0]]));
    ok = in_ri(-w[r[0]], w[r[1]], w[r[2]]) && contact(r[1]) != contact(r[2]) && contact(r[0]) != contact(r[1]) &&
         contact(r[0]) != contact(r[2]) && contact(r[3]) == contact(r[1]) && r[3] != r[1] &&
         contact(r[4]) == contact(r[2]) && r[4] != r[2];
  } else if (f == "a3") {
    ok = contact(r[0]) != contact(r[1]) && parallel(w[r[0]], w[r[1]]) && sgn(dot(w[r[0]], w[r[1]])) < 0;
    k = ok ? 0 : 1;
  } else if (f == "a4") {
    ok = contact(r[0]) == contact(r[2]) && contact(r[1]) != contact(r[0]) && contact(r[3]) != contact(r[0]) &&
         parallel(w[r[0]], w[r[1]]) && sgn(dot(w[r[0]], w[r[1]])) < 0 && parallel(w[r[2]], w[r[3]]) &&
         sgn(dot(w[r[2]], w[r[3]])) < 0;
    k = ok ? 0 : 1;
    // Each corner's cone is exactly its interior angle: the other corners lie on its edges' rays.
  } else if (f == "origin") {
    ok = !r.empty();
    for (auto x : r) ok = ok && sgn(w[x].t) == 0;
    k = sgn(w[r[0]].t);
  } else if (f == "anchor-plane") {
    k = sgn(det(w[r[0]], w[r[1]], w[r[2]]));
    ok = k == 0 && contact(r[0]) == contact(r[1]) && contact(r[2]) != contact(r[0]) && !parallel(w[r[0]], w[r[1]]);
  } else if (f == "anchor-infinity") {
    const Wrench a = -w[r[0]], b = -w[r[1]], c = cross(b, a);
    k = sgn(det(c, b - a, w[r[2]]));
    ok = k == 0 && !is_zero(c) && contact(r[2]) != contact(r[0]);
  } else if (f == "equal-alpha" || f == "equal-beta") {
    k = sgn(det(w[r[1]], w[r[2]], -w[r[0]]));
    ok = k == 0 && (r[0] % 2 == (f == "equal-alpha" ? 0u : 1u)) && contact(r[0]) != contact(r[1]) &&
         contact(r[1]) != contact(r[2]) && contact(r[0]) != contact(r[2]) && !parallel(w[r[1]], w[r[2]]);
  } else if (f == "parallel") {
    ok = contact(r[0]) != contact(r[1]) && parallel(w[r[0]], w[r[1]]);
    k = ok ? 0 : 1;
  } else if (f == "duplicates") {
    const Contact& c = g.set.contacts[contact(r[0])];
    const Contact& d = g.set.contacts[contact(r[1])];
    ok = contact(r[0]) != contact(r[1]) && c.p == d.p && sgn(cross(c.left, d.left)) == 0 && sgn(dot(c.left, d.left)) > 0 &&
         sgn(cross(c.right, d.right)) == 0 && sgn(dot(c.right, d.right)) > 0;
    k = ok ? 0 : 1;
  } else if (f == "mu0") {
    ok = !r.empty();
    for (auto x : r) ok = ok && g.set.contacts[contact(x)].left == g.set.contacts[contact(x)].right;
    k = ok ? 0 : 1;
  } else if (f == "line-of-action") {
    // Every role's wrench has another role's on its line of action (parallel in R^3), and the
    // contacts of the roles carry normals along that line (w_l parallel to w_r).
    ok = r.size() >= 2;
    for (auto x : r) {
      bool partner = false;
      for (auto y : r) partner |= contact(y) != contact(x) && parallel(w[x], w[y]);
      ok = ok && partner && parallel(w[x], w[x ^ 1u]);
    }
    k = ok ? 0 : 1;
  } else {
    ok = r.empty();  // grid-sampled and generic families carry no roles
  }
  if (key) *key = k;
  return ok;
}

void check_valid(const Generated& g, const fuzz::GenOptions& o) {
  REQUIRE(g.set.size() >= o.min_n);
  for (const auto& c : g.set.contacts) {
    CHECK_FALSE(edge_problem(c.left, c.right));
    for (const Q* q : {&c.p.x, &c.p.y, &c.left.x, &c.left.y, &c.right.x, &c.right.y}) CHECK(canonical(*q));
  }
  for (auto r : g.roles) CHECK(r < 2 * g.set.size());
}

}  // namespace

TEST_CASE("every exact family hits its degeneracy on every case") {
  const fuzz::GenOptions o;
  std::map<std::string, std::size_t> inside_sector;
  for (const auto& fam : fuzz::families()) {
    if (fam.near) continue;
    CAPTURE(fam.name);
    std::size_t max_n = 0, min_n = 1000;
    for (std::size_t s = 0; s < seeds(); ++s) {
      fuzz::Rng rng(1000 + s);
      const Generated g = fuzz::generate(fam, rng, o);
      CAPTURE(s);
      CHECK(g.family == fam.name);
      check_valid(g, o);
      CHECK(predicate(g));
      max_n = std::max(max_n, g.set.size());
      min_n = std::min(min_n, g.set.size());
      if (fam.name == "anchor-plane") {
        // r = s·(−w_il) + t·(−w_ir); inside the open sector when both are > 0 (half the cases).
        const W w(g.set);
        const auto& r = g.roles;
        const Wrench x = w[r[2]];
        const int s1 = sgn(dot(cross(x, -w[r[1]]), cross(-w[r[0]], -w[r[1]])));
        const int s2 = sgn(dot(cross(-w[r[0]], x), cross(-w[r[0]], -w[r[1]])));
        if (s1 > 0 && s2 > 0) ++inside_sector[fam.name];
      }
    }
    CHECK(max_n <= 8);
    CHECK(min_n <= 4);  // sizes vary
  }
  CHECK(inside_sector["anchor-plane"] > seeds() / 5);
  CHECK(inside_sector["anchor-plane"] < seeds());
}

TEST_CASE("a4: every corner's cone is exactly its interior angle") {
  const fuzz::Family* fam = fuzz::find_family("a4");
  REQUIRE(fam);
  std::size_t triangles = 0;
  for (std::size_t s = 0; s < seeds(); ++s) {
    fuzz::Rng rng(77 + s);
    const fuzz::GenOptions o{3, 3};
    const Generated g = fuzz::generate(*fam, rng, o);
    if (g.set.size() != 3) continue;
    ++triangles;
    // A triangle: each corner's edges point at the two other corners.
    for (std::size_t c = 0; c < 3; ++c) {
      const Contact& k = g.set.contacts[c];
      int hits = 0;
      for (std::size_t d = 0; d < 3; ++d) {
        if (d == c) continue;
        const Vec2 to{g.set.contacts[d].p.x - k.p.x, g.set.contacts[d].p.y - k.p.y};
        for (const Vec2* e : {&k.left, &k.right})
          if (sgn(cross(*e, to)) == 0 && sgn(dot(*e, to)) > 0) ++hits;
      }
      CHECK(hits == 2);
    }
  }
  CHECK(triangles > seeds() / 2);
}

TEST_CASE("near- copies are off the boundary, on both sides, by the stated exact offset") {
  const fuzz::GenOptions o;
  for (const auto& fam : fuzz::families()) {
    if (!fam.near) continue;
    CAPTURE(fam.name);
    const fuzz::Family* base = fuzz::find_family(fam.base);
    REQUIRE(base);
    std::set<int> keys, sides;
    std::size_t off = 0, total = 0;
    for (std::size_t s = 0; s < seeds(); ++s) {
      fuzz::Rng r1(5000 + s), r2(5000 + s);
      const Generated g = fuzz::generate(fam, r1, o);
      const Generated e = fuzz::generate(*base, r2, o);  // the same draws come first
      check_valid(g, o);
      CHECK(g.near_bits >= 30);
      CHECK(g.near_bits <= 60);
      REQUIRE(g.set.size() == e.set.size());
      if (e.roles.empty()) continue;
      ++total;
      int key = 0;
      if (!predicate(g, &key)) ++off;
      keys.insert(key);
      sides.insert(g.near_side);
      if (g.moved >= 0 && fam.base != "mu0") {
        // Exactly side · scale · 2^-bits · perp(line), scale = max(1, |x|, |y|) of the old position.
        const Vec2& p = e.set.contacts[static_cast<std::size_t>(e.moved)].p;
        const Vec2& q = g.set.contacts[static_cast<std::size_t>(g.moved)].p;
        Q scale = 1;
        for (const Q* x : {&p.x, &p.y})
          if (abs(*x) > scale) scale = abs(*x);
        mpz_class den;
        mpz_ui_pow_ui(den.get_mpz_t(), 2, static_cast<unsigned long>(g.near_bits));
        const Q eps = Q(g.near_side) * scale / Q(den);
        CHECK(q.x - p.x == -eps * e.line.y);
        CHECK(q.y - p.y == eps * e.line.x);
      }
    }
    if (total == 0) continue;
    // Off the degeneracy (almost) always: anchor-infinity and the equal-angle families may keep
    // their zero when the move happens to be parallel to the relevant plane.
    CHECK(off * 10 >= total * 9);
    if (fam.base == "a1" || fam.base == "b1ii" || fam.base == "anchor-plane" || fam.base == "origin") {
      CHECK(keys.count(1) == 1);  // both sides of the boundary
      CHECK(keys.count(-1) == 1);
    }
    if (fam.base != "mu0") CHECK(sides.size() == 2);
  }
}

TEST_CASE("generators are deterministic and platform-independent") {
  // The canonical text of the first case of every family, seed 1: a fixed hash (integers and
  // rationals only, fuzz::Rng only, so every platform produces these bytes).
  const fuzz::GenOptions o;
  std::string all;
  for (std::uint64_t i = 0; i < fuzz::families().size(); ++i) {
    const Generated a = fuzz::campaign_case({}, 1, i, o), b = fuzz::campaign_case({}, 1, i, o);
    CHECK(fuzz::canonical_json(a.set) == fuzz::canonical_json(b.set));
    CHECK(a.family == fuzz::families()[i].name);
    all += fuzz::canonical_json(a.set);
  }
  MESSAGE("golden hash " << fuzz::hex16(fuzz::content_hash(all)));
  CHECK(fuzz::hex16(fuzz::content_hash(all)) == GOLDEN_HASH);
  // Different seeds give different cases.
  CHECK(fuzz::canonical_json(fuzz::campaign_case({}, 1, 0, o).set) !=
        fuzz::canonical_json(fuzz::campaign_case({}, 2, 0, o).set));
}

TEST_CASE("the canonical JSON reads back as the same contact set") {
  const fuzz::GenOptions o;
  for (std::uint64_t i = 0; i < 2 * fuzz::families().size(); ++i) {
    const Generated g = fuzz::campaign_case({}, 9, i, o);
    const std::string json = fuzz::canonical_json(g.set);
    const ContactSet back = read_contacts(json, "case.json");
    REQUIRE(back.size() == g.set.size());
    for (std::size_t k = 0; k < back.size(); ++k) {
      CHECK(back.contacts[k].p == g.set.contacts[k].p);
      CHECK(back.contacts[k].left == g.set.contacts[k].left);
      CHECK(back.contacts[k].right == g.set.contacts[k].right);
    }
    const ContactSet text = read_contacts(fuzz::canonical_text(g.set), "case.txt");
    REQUIRE(text.size() == g.set.size());
    for (std::size_t k = 0; k < text.size(); ++k) CHECK(text.contacts[k].left == g.set.contacts[k].left);
  }
}

TEST_CASE("every family reaches large n, and ends: grid families refine their grid") {
  // A rejection loop that waits for a small grid with n points never ended for n > 26 (the
  // rectangle) or n > 30 (the L-shape): `fuzz --max-n 40` hung, and SIGTERM waited for it.
  for (const std::size_t n : {27u, 31u, 60u, 200u}) {
    fuzz::GenOptions o;
    o.min_n = o.max_n = n;
    for (const auto& fam : fuzz::families()) {
      const bool grid = fam.name == "rectangle" || fam.name == "lshape";
      if (n == 200 && !grid) continue;  // the grid families only, at the largest size
      CAPTURE(fam.name);
      CAPTURE(n);
      for (std::uint64_t s = 0; s < 3; ++s) {
        fuzz::Rng rng(7000 + s);
        const Generated g = fuzz::generate(fam, rng, o);
        check_valid(g, o);
        if (grid) CHECK(g.set.size() == n);
      }
    }
  }
}

TEST_CASE("grid families are grid-sampled") {
  const fuzz::GenOptions o;
  for (std::size_t s = 0; s < 40; ++s) {
    fuzz::Rng r1(s), r2(s), r3(s);
    const Generated rect = fuzz::generate(*fuzz::find_family("rectangle"), r1, o);
    for (const auto& c : rect.set.contacts) {
      // Axis-aligned inward normal n = (left + right) / 2 and μ rational: positions on a 1/k grid.
      const Vec2 n{(c.left.x + c.right.x) / 2, (c.left.y + c.right.y) / 2};
      CHECK((sgn(n.x) == 0) != (sgn(n.y) == 0));
      CHECK(c.p.x.get_den() <= 3);
      CHECK(c.p.y.get_den() <= 3);
    }
    const Generated circ = fuzz::generate(*fuzz::find_family("circle"), r2, o);
    // All on one circle: the same distance² from the centre, which every normal passes through.
    const Contact& c0 = circ.set.contacts[0];
    const Vec2 n0{c0.left.x + c0.right.x, c0.left.y + c0.right.y};
    for (const auto& c : circ.set.contacts) {
      const Vec2 n{c.left.x + c.right.x, c.left.y + c.right.y};
      // centre = p + t n for both: solve with the first contact's normal line; check concurrency.
      if (sgn(cross(n, n0)) == 0) continue;
      const Vec2 d{c.p.x - c0.p.x, c.p.y - c0.p.y};
      const Q t = cross(d, n) / cross(n0, n);
      const Vec2 centre{c0.p.x + t * n0.x, c0.p.y + t * n0.y};
      const Vec2 u{c.p.x - centre.x, c.p.y - centre.y}, u0{c0.p.x - centre.x, c0.p.y - centre.y};
      CHECK(dot(u, u) == dot(u0, u0));
    }
  }
}

namespace {
// Bits of the primitive integer vector of w (the filter's view, WrenchTable: a positive multiple
// of w with coprime integer components): its largest component's size in bits.
std::array<mpz_class, 3> primitive_of(const Wrench& w) {
  mpz_class l = 1;
  for (const Q* q : {&w.x, &w.y, &w.t}) mpz_lcm(l.get_mpz_t(), l.get_mpz_t(), q->get_den_mpz_t());
  std::array<mpz_class, 3> v{w.x.get_num() * (l / w.x.get_den()), w.y.get_num() * (l / w.y.get_den()),
                             w.t.get_num() * (l / w.t.get_den())};
  mpz_class g = 0;
  for (const auto& z : v) mpz_gcd(g.get_mpz_t(), g.get_mpz_t(), z.get_mpz_t());
  if (g > 1)
    for (auto& z : v) z /= g;
  return v;
}
std::size_t bits(const std::array<mpz_class, 3>& v) {
  std::size_t b = 0;
  for (const auto& z : v) b = std::max(b, mpz_sgn(z.get_mpz_t()) == 0 ? 0 : mpz_sizeinbase(z.get_mpz_t(), 2));
  return b;
}
}  // namespace

TEST_CASE("filter-limits reaches both sides of every filter threshold") {
  // kMaxBits = 200 (a filterable component), frame_sign's s < 2^1000 with both operands
  // filterable, a frame row n too large for a double (2^1024), and nearly frictionless frames.
  const fuzz::Family* fam = fuzz::find_family("filter-limits");
  REQUIRE(fam);
  fuzz::GenOptions o;
  o.min_n = 6, o.max_n = 12;
  std::size_t at_limit = 0, over_limit = 0, s_below = 0, s_above = 0, row_huge = 0, near_frictionless = 0;
  for (std::uint64_t seed = 0; seed < 60; ++seed) {
    fuzz::Rng rng(5000 + seed);
    const Generated g = fuzz::generate(*fam, rng, o);
    check_valid(g, o);
    const std::vector<Wrench> w = boundary_wrenches(g.set);
    std::vector<std::size_t> wb;
    for (const auto& x : w) wb.push_back(bits(primitive_of(x)));
    for (auto b : wb) {
      if (b >= 190 && b <= 200) ++at_limit;
      if (b > 200 && b <= 215) ++over_limit;
    }
    const WrenchTable t(g.set);
    for (std::size_t i = 0; i < g.set.size(); ++i) {
      const Contact& c = g.set.contacts[i];
      // μ = 2^-k: the edges' cross product is tiny against their product of lengths.
      const Q cr = cross(c.left, c.right), l2 = dot(c.left, c.left);
      if (sgn(cr) != 0 && abs(cr) * (mpz_class(1) << 19) < l2) ++near_frictionless;
      const auto f = t.frame_row(2 * i, 2 * i + 1);
      if (!f.ok) {
        if (bits(f.n) > 1024) ++row_huge;
        continue;
      }
      for (std::size_t r = 0; r < w.size(); ++r) {
        if (wb[r] > 200) continue;
        const auto v = primitive_of(w[r]);
        mpz_class sum = 0;
        for (int k = 0; k < 3; ++k) sum += abs(f.n[k]) * abs(v[k]);
        const std::size_t sb = mpz_sgn(sum.get_mpz_t()) == 0 ? 0 : mpz_sizeinbase(sum.get_mpz_t(), 2);
        if (sb >= 990 && sb <= 1000) ++s_below;
        if (sb > 1001 && sb <= 1010) ++s_above;
        // frame_sign on the exact path and the filter's agree (the same sign either way).
        int e = sgn(f.n[0] * v[0] + f.n[1] * v[1] + f.n[2] * v[2]);
        CHECK(t.frame_sign(f, r) == e);
      }
    }
  }
  CHECK(at_limit > 10);
  CHECK(over_limit > 10);
  CHECK(s_below > 10);
  CHECK(s_above > 10);
  CHECK(row_huge > 0);
  CHECK(near_frictionless > 10);
}

TEST_CASE("incidences: shared positions, frameless contacts and edge lines through other contacts, at any n") {
  const fuzz::Family* fam = fuzz::find_family("incidences");
  REQUIRE(fam);
  for (const std::size_t n : {8u, 40u, 1000u}) {
    CAPTURE(n);
    fuzz::GenOptions o;
    o.min_n = o.max_n = n;
    fuzz::Rng rng(77 + n);
    const Generated g = fuzz::generate(*fam, rng, o);
    check_valid(g, o);
    REQUIRE(g.set.size() == n);
    std::size_t shared = 0, frameless = 0, through = 0;
    const auto& cs = g.set.contacts;
    for (std::size_t i = 0; i < n; ++i) {
      if (cs[i].left == cs[i].right || sgn(cross(cs[i].left, cs[i].right)) == 0) ++frameless;
      for (std::size_t j = 0; j < n && (n < 100 || j < 100); ++j) {
        if (j == i) continue;
        if (cs[i].p == cs[j].p) ++shared;
        // j lies on the line of action of i's left edge.
        else if (sgn(cross(cs[i].left, Vec2{cs[j].p.x - cs[i].p.x, cs[j].p.y - cs[i].p.y})) == 0) ++through;
      }
    }
    CHECK(shared > 0);
    CHECK(frameless > 0);
    CHECK(through > n / 4);
  }
}
