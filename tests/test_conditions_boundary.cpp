// Every condition exactly on its boundary and one exact rational step (2^-60) off it on both
// sides: the geometric and the seed form must agree, the truth value must be the constructed one,
// and a condition that holds must name an FC grasp (brute-force oracle on the wrenches).
//
// Wrenches are written by their image in the frame of the anchor a = (0,−1,1), b = (0,1,1)
// (anchor boundary wrenches w_0l = −a, w_0r = −b; then c = (2,0,0) and M = [c | (b−a)/2 | (a+b)/2]
// maps an image (x, y, t) to the wrench (2x, y, t)); in image coordinates A = (0,−1), B = (0,1).
// Each scenario is also run mirrored (w_0l and w_0r exchanged), where the beta version must give
// the same answer.
#include <doctest/doctest.h>

#include <map>

#include "conditions_fixtures.hpp"

using namespace exactgrasp;
using namespace exactgrasp::testing;

namespace {

Wrench I(const Q& x, const Q& y, const Q& t) { return {2 * x, y, t}; }  // wrench of an image
Wrench Iw(const Wrench& i) { return I(i.x, i.y, i.t); }
const Wrench kA{0, -1, 1}, kB{0, 1, 1};  // images of a and b

const Q& eps() {
  static const Q e = tiny(60);
  return e;
}

// Finds the instance with the given kind, version and witnesses among the anchor-0 cases.
const CaseResult* find(const std::vector<CaseResult>& cs, CaseKind k, Version v,
                       const std::vector<std::uint32_t>& wit) {
  for (const auto& c : cs)
    if (c.kind == k && c.version == v && c.wrenches == wit) return &c;
  return nullptr;
}

int n_checked = 0;

// The six wrenches w_0l, w_0r, w_1l, w_1r, w_2l, w_2r given by images (rest of the anchor fixed).
// Evaluates the instance (alpha on the configuration, beta on the mirrored one) and checks it.
void check(const std::array<Wrench, 4>& others_img, CaseKind k, const std::vector<std::uint32_t>& wit,
           bool expected, bool expect_boundary, const std::string& what) {
  for (Version v : {Version::alpha, Version::beta}) {
    std::vector<Wrench> w = {-Iw(kA), -Iw(kB)};
    if (v == Version::beta) std::swap(w[0], w[1]);
    for (const auto& o : others_img) w.push_back(Iw(o));
    const std::uint32_t others[2] = {1, 2};
    const auto cs = anchor_cases(w, 0, others, true);
    // (a) has no version; b2-iii's beta version is the alpha version with the two contacts
    // exchanged (conditions.hpp), so the mirrored configuration is found under alpha.
    std::vector<std::uint32_t> key = wit;
    Version kv = v;
    if (k == CaseKind::FanCrossing) kv = Version::alpha;
    if (k == CaseKind::CaseB2iii && v == Version::beta) {
      kv = Version::alpha;
      key = {wit[2], wit[3], wit[0], wit[1]};
    }
    const CaseResult* c = find(cs, k, kv, key);
    const std::string vname = name(v);
    INFO(what << " [" << vname << "]");
    REQUIRE(c != nullptr);
    CHECK(c->has_frame);
    CHECK(c->geometric == expected);
    CHECK(c->seed == expected);
    if (expect_boundary) CHECK(c->on_boundary());
    if (!expect_boundary && !expected) CHECK_FALSE(c->on_boundary());
    if (expected) {
      std::vector<Wrench> g;
      for (auto x : c->grasp) {
        g.push_back(w[2 * x]);
        g.push_back(w[2 * x + 1]);
      }
      CHECK(positively_spans(g));
    }
    ++n_checked;
  }
}

// One representative image per class among the points of the plane n·x = 0 with |coords| ≤ 3,
// optionally restricted to x' of a given sign.
std::map<std::string, Wrench> plane_points(const Wrench& n, int x_sign = 2) {
  std::map<std::string, Wrench> out;
  for (int x = -3; x <= 3; ++x)
    for (int y = -3; y <= 3; ++y)
      for (int t = -3; t <= 3; ++t) {
        const Wrench r{x, y, t};
        if (is_zero(r) || sgn(dot(n, r)) != 0 || x == 0) continue;
        if (x_sign != 2 && sgn(Q(x)) != x_sign) continue;
        const std::string key = to_text(classify_image(r));
        out.emplace(key, r);
      }
  return out;
}

// A step along u off the plane n·x = 0 towards the side where n·x has sign σ, keeping t (so a
// point at infinity stays at infinity) and x (so the side stays).
Wrench step(const Wrench& n, int sigma) {
  if (sgn(n.y) != 0) return {0, sigma * n.y, 0};
  return {0, 0, sigma * n.t};
}

}  // namespace

TEST_CASE("boundary (a): the candidate fan's line through A, through B, and the same-side ray") {
  const Q& e = eps();
  const Wrench fill{0, 0, 1};
  // p ∈ V_R^+ (1,0), q ∈ V_L^+ (−1,−2): the line p q passes exactly through A.
  for (int s : {-1, 0, 1}) {
    const Wrench qq{-1, Q(-2) + s * e, 1};
    check({Wrench{1, 0, 1}, qq, fill, fill}, CaseKind::FanCrossing, {2, 3}, s > 0, s == 0,
          "(a) through A, step " + std::to_string(s));
  }
  // Through B: q = (−1, 2): line y = 1 − x.
  for (int s : {-1, 0, 1}) {
    const Wrench qq{-1, Q(2) + s * e, 1};
    check({Wrench{1, 0, 1}, qq, fill, fill}, CaseKind::FanCrossing, {2, 3}, s < 0, s == 0,
          "(a) through B, step " + std::to_string(s));
  }
  // q ∈ V_L^0: direction (−1, −1) from p = (1, 0) hits A exactly.
  for (int s : {-1, 0, 1}) {
    const Wrench qq{-1, Q(-1) + s * e, 0};
    check({Wrench{1, 0, 1}, qq, fill, fill}, CaseKind::FanCrossing, {2, 3}, s > 0, s == 0,
          "(a) V_L^0 through A, step " + std::to_string(s));
  }
  // p ∈ V_R^+ (1,0), q ∈ V_R^− at dual (2, 1): the ray from p away from q ends exactly at A.
  for (int s : {-1, 0, 1}) {
    const Wrench qq{-2, Q(-1) - s * e, -1};  // dual (2, 1 + s e)
    check({Wrench{1, 0, 1}, qq, fill, fill}, CaseKind::FanCrossing, {2, 3}, s < 0, s == 0,
          "(a) same side, step " + std::to_string(s));
  }
  // Mixed fan (w_1l, w_2l) through A.
  for (int s : {-1, 0, 1}) {
    const Wrench qq{-1, Q(-2) + s * e, 1};
    check({Wrench{1, 0, 1}, fill, qq, fill}, CaseKind::FanCrossing, {2, 4}, s > 0, s == 0,
          "(a) mixed through A, step " + std::to_string(s));
  }
}

TEST_CASE("boundary A.1 + A.2 (b1-i and b1-ii): r on the plane of F_k, every class") {
  const Q& e = eps();
  const Wrench p{1, 0, 1}, qq{-1, -2, 1};  // A in the relative interior of SPAN+{p, q}
  const Wrench n = cross(p, qq);           // plane of F_1
  const int sigma = sgn(dot(n, kB));       // b's side: r must have sign(n·r) = σ
  const Wrench u = step(n, sigma);
  const auto pts = plane_points(n);
  CHECK(pts.size() >= 6);
  const Wrench good{-1, 2, 1};
  REQUIRE(sgn(dot(n, good)) == sigma);
  for (const auto& [cls, r0] : pts) {
    for (int s : {-1, 0, 1}) {
      const Wrench r = r0 + (s * e) * u;
      const std::string what = "A.2 r ∈ " + cls + " step " + std::to_string(s);
      check({p, qq, r, good}, CaseKind::CaseB1i, {2, 3, 4}, s > 0, s == 0, "b1-i " + what);
      // b1-ii: mixed fan SPAN+{p, q} with p ∈ F_1 = {p, r}, q ∈ F_2 = {q, good}.
      check({p, r, qq, good}, CaseKind::CaseB1ii, {2, 4, 3, 5}, s > 0, s == 0, "b1-ii " + what);
    }
  }
  // A.2 rows V_M: r on the axis above A (α_r = 0) or below (α_r = π); at A itself (boundary).
  for (int s : {-1, 0, 1}) {
    const Wrench r = kA + (s * e) * kB;
    check({p, qq, r, good}, CaseKind::CaseB1i, {2, 3, 4}, s > 0, s == 0, "A.2 V_M^+ near A");
    check({p, qq, -r, good}, CaseKind::CaseB1i, {2, 3, 4}, s < 0, s == 0, "A.2 V_M^- near A");
  }
  check({p, qq, Wrench{0, 1, 0}, good}, CaseKind::CaseB1i, {2, 3, 4}, true, false, "A.2 V_M^0 up");
  check({p, qq, Wrench{0, -1, 0}, good}, CaseKind::CaseB1i, {2, 3, 4}, false, false, "A.2 V_M^0 down");
  // A.1 itself: an equality (A exactly on the segment); off it by 2^-60 it fails on both sides.
  for (int s : {-1, 1}) {
    const Wrench q2{-1, Q(-2) + s * e, 1};
    check({p, q2, good, good}, CaseKind::CaseB1i, {2, 3, 4}, false, false, "A.1 off by a step");
  }
  // A.1 rows 5–6: p ∈ V_R^+ and q ∈ V_R^− on one ray from A, p nearer (dual (1,0) and (2,1)).
  const Wrench qn{-2, -1, -1};
  const Wrench n2 = cross(p, qn);
  const int sigma2 = sgn(dot(n2, kB));
  const auto pts2 = plane_points(n2);
  for (const auto& [cls, r0] : pts2)
    for (int s : {-1, 0, 1}) {
      const Wrench r = r0 + (s * e) * step(n2, sigma2);
      check({p, qn, r, good}, CaseKind::CaseB1i, {2, 3, 4}, s > 0, s == 0,
            "A.1 same-side row, A.2 r ∈ " + cls + " step " + std::to_string(s));
    }
  // … and with q nearer to A than p (β_p > β_q): A not in the span.
  check({Wrench{-2, -1, -1} , Wrench{1, 0, 1} , good, good}, CaseKind::CaseB1i, {2, 3, 4},
        sgn(dot(cross(Wrench{-2, -1, -1}, Wrench{1, 0, 1}), good)) ==
            sgn(dot(cross(Wrench{-2, -1, -1}, Wrench{1, 0, 1}), kB)),
        false, "A.1 unordered labelling");
}

TEST_CASE("boundary A.3 (b2-ii): both walls of the wedge, every class of p' and r") {
  const Q& e = eps();
  const Wrench pa = 2 * kA;  // coincides with A
  const Wrench pps[] = {{-1, 0, 1}, {1, 0, 1}, {-1, 2, 0}, {1, 2, 0}, {1, 1, -1}, {-1, 1, -1},
                        {-1, -3, 1}, {2, -1, -1}};
  const Wrench fill{0, 0, 1};
  int walls = 0;
  for (const auto& pp : pps) {
    const int xp = sgn(pp.x);
    const Wrench n2 = cross(kA, pp);  // plane of F_k (through a and p')
    const int sigma = sgn(dot(n2, kB));
    // Wall 1: r on the plane of F_k, strictly opposite p' across the plane of F_i.
    for (const auto& [cls, r0] : plane_points(n2, -xp))
      for (int s : {-1, 0, 1}) {
        const Wrench r = r0 + (s * e) * step(n2, sigma);
        check({pa, pp, r, fill}, CaseKind::CaseB2ii, {2, 3, 4}, s > 0, s == 0,
              "A.3 wall F_k: p' ∈ " + to_text(classify_image(pp)) + ", r ∈ " + cls + " step " +
                  std::to_string(s));
        ++walls;
      }
    // Wall 2: r on the plane of F_i (x = 0), strictly on b's side of the plane of F_k.
    for (int y = -2; y <= 2; ++y)
      for (int t = -2; t <= 2; ++t) {
        const Wrench r0{0, y, t};
        if (is_zero(r0) || sgn(dot(n2, r0)) != sigma || classify_image(r0).on_A) continue;
        for (int s : {-1, 0, 1}) {
          const Wrench r = r0 + Wrench{Q(-xp * s) * e, 0, 0};
          check({pa, pp, r, fill}, CaseKind::CaseB2ii, {2, 3, 4}, s > 0, s == 0,
                "A.3 wall F_i: p' ∈ " + to_text(classify_image(pp)) + " step " + std::to_string(s));
          ++walls;
        }
      }
    // Coincidence itself is an equality: p off A by a step fails on both sides.
    for (int s : {-1, 1}) {
      const Wrench r = Wrench{-Q(xp), 0, 1} + Wrench{0, 3 * sigma * sgn(n2.y), 0};
      check({pa + Wrench{s * e, 0, 0}, pp, r, fill}, CaseKind::CaseB2ii, {2, 3, 4}, false, false,
            "A.3 p off A");
    }
  }
  CHECK(walls > 100);
}

TEST_CASE("boundary A.4 (b2-iii): antipodal p', q' exactly, off by a step, and coplanar") {
  const Q& e = eps();
  const Wrench pa = 2 * kA, qb = 3 * kB;
  const Wrench pps[] = {{-1, 0, 1}, {1, 0, 1}, {-1, 2, 0}, {1, 2, 0}, {1, 1, -1}, {-1, 1, -1}};
  for (const auto& pp : pps) {
    const std::string c = to_text(classify_image(pp));
    check({pa, pp, qb, -2 * pp}, CaseKind::CaseB2iii, {2, 3, 4, 5}, true, false, "A.4 p' ∈ " + c);
    for (int s : {-1, 1}) {
      for (const Wrench& v : {Wrench{1, 0, 0}, Wrench{0, 1, 0}, Wrench{0, 0, 1}}) {
        check({pa, pp, qb, -2 * pp + (s * e) * v}, CaseKind::CaseB2iii, {2, 3, 4, 5}, false, false,
              "A.4 off antipodal, p' ∈ " + c);
      }
    }
  }
  // p' on the plane of F_i (V_M): all six wrenches coplanar, not FC.
  check({pa, Wrench{0, 1, 2}, qb, Wrench{0, -1, -2}}, CaseKind::CaseB2iii, {2, 3, 4, 5}, false, true,
        "A.4 coplanar");
  // Literal A.4 misses p' negative, q' positive (erratum E3): the corrected form holds.
  {
    std::vector<Wrench> w = {-Iw(kA), -Iw(kB), Iw(pa), Iw(Wrench{1, 1, -1}), Iw(qb), Iw(Wrench{-1, -1, 1})};
    const std::uint32_t o[2] = {1, 2};
    const auto cs = anchor_cases(w, 0, o);
    const CaseResult* c = find(cs, CaseKind::CaseB2iii, Version::alpha, {2, 3, 4, 5});
    REQUIRE(c);
    CHECK(c->geometric);
    CHECK(c->seed);
    CHECK_FALSE(c->literal);
  }
}

TEST_CASE("boundary (c): -w_0l on a facet of SPAN+(F_1 ∪ F_2), then a step inside and outside") {
  const Q& e = eps();
  // Raw wrenches: u1, u2 span a facet whose relative interior contains a; u3, u4 on its inner side.
  const Wrench u1{1, -1, 1}, u2{-1, -1, 1}, u3{1, 2, 1}, u4{-1, 1, 2};
  const Wrench b{0, 1, 1};
  for (int s : {-1, 0, 1}) {
    const Wrench a = Wrench{0, -1, 1} + (s * e) * Wrench{0, 1, 1};
    for (Version v : {Version::alpha, Version::beta}) {
      std::vector<Wrench> w = {-a, -b, u1, u2, u3, u4};
      if (v == Version::beta) std::swap(w[0], w[1]);
      const std::uint32_t o[2] = {1, 2};
      const auto cs = anchor_cases(w, 0, o, true);
      const CaseResult* c = find(cs, CaseKind::CaseC, v, {2, 3, 4, 5});
      REQUIRE(c);
      INFO("step " << s << " " << name(v));
      CHECK(c->geometric == (s > 0));
      CHECK(c->seed == (s > 0));
      CHECK(c->on_boundary() == (s == 0));
      std::vector<EWrench> W = {enclose(u1), enclose(u2), enclose(u3), enclose(u4)};
      CHECK(geom::interior_by_spanning(enclose(a), W) == (s > 0));
      CHECK(positively_spans(std::vector<Wrench>{-a, u1, u2, u3, u4}) == (s > 0));
    }
  }
}

TEST_CASE("boundary tests ran") { CHECK(n_checked > 0); }
