// Geometric forms of the case conditions and the per-anchor evaluation (conditions.hpp).
#include "exactgrasp/exact/conditions.hpp"

#include <algorithm>
#include <stdexcept>

#include "conditions_filter.hpp"
#include "exactgrasp/engine/brute_force.hpp"

namespace exactgrasp {

using detail::filtered;
using detail::sign_of;
using detail::v3;

const char* name(Version v) { return v == Version::alpha ? "alpha" : "beta"; }

std::string to_text(const Atom& a) {
  const char* rel = a.value > 0 ? "> 0" : (a.value < 0 ? "< 0" : "= 0");
  const char* need = "";
  switch (a.need) {
    case Need::pos: need = "> 0"; break;
    case Need::neg: need = "< 0"; break;
    case Need::zero: need = "= 0"; break;
    case Need::nonzero: need = "≠ 0"; break;
  }
  return a.what + " " + rel + (a.ok() ? "" : std::string(" (needs ") + need + ")");
}

bool CaseResult::on_boundary() const {
  if (geometric) return false;
  bool any_tight = false;
  for (const auto& a : atoms) {
    if (a.tight())
      any_tight = true;
    else if (!a.ok())
      return false;
  }
  return any_tight;
}

namespace geom {
namespace {

int d3(const EWrench& u, const EWrench& v, const EWrench& w) {
  return filtered(Prim::det3, [&](auto tag) {
    using NT = typename decltype(tag)::type;
    return sign_of(detail::det3(v3<NT>(u), v3<NT>(v), v3<NT>(w)));
  });
}
// sign (u1 × v1)·(u2 × v2)
int dot_cross(const EWrench& u1, const EWrench& v1, const EWrench& u2, const EWrench& v2) {
  return filtered(Prim::dot3, [&](auto tag) {
    using NT = typename decltype(tag)::type;
    return sign_of(detail::dot3(detail::cross3(v3<NT>(u1), v3<NT>(v1)),
                                detail::cross3(v3<NT>(u2), v3<NT>(v2))));
  });
}
int dot_sign(const EWrench& u, const EWrench& v) {
  return filtered(Prim::dot3, [&](auto tag) {
    using NT = typename decltype(tag)::type;
    return sign_of(detail::dot3(v3<NT>(u), v3<NT>(v)));
  });
}
// 1 if u × v ≠ 0, 0 if u × v = 0.
int cross_nonzero(const EWrench& u, const EWrench& v) {
  return filtered(Prim::cross_zero, [&](auto tag) {
    using NT = typename decltype(tag)::type;
    const auto c = detail::cross3(v3<NT>(u), v3<NT>(v));
    return (sign_of(c.x) != 0 || sign_of(c.y) != 0 || sign_of(c.t) != 0) ? 1 : 0;
  });
}

// Records atoms; without a trace, the caller stops at the first failed atom.
struct Rec {
  Trace* t;
  bool all = true;
  bool add(std::string what, int value, Need need) {
    Atom a{std::move(what), value, need};
    const bool ok = a.ok();
    all = all && ok;
    if (t) t->push_back(std::move(a));
    return ok || t != nullptr;  // keep going when tracing
  }
};

int same_sign(int x, int y) { return (x == 0 || y == 0) ? 0 : (x == y ? 1 : -1); }

}  // namespace

bool fan_crossing(const EWrench& a, const EWrench& b, const EWrench& p, const EWrench& q, Trace* t) {
  Rec r{t};
  const int abp = d3(a, b, p), abq = d3(a, b, q);
  if (!r.add("d[{a},{b},{p}]·d[{a},{b},{q}]", abp * abq, Need::neg)) return false;
  const int pqa = d3(p, q, a), pqb = d3(p, q, b);
  if (!r.add("d[{p},{q},{a}]·d[{p},{q},{b}]", pqa * pqb, Need::neg)) return false;
  r.add("sign d[{a},{b},{q}] = sign d[{p},{q},{a}]", same_sign(abq, pqa), Need::pos);
  return r.all;
}

bool in_relative_interior(const EWrench& a, const EWrench& p, const EWrench& q, Trace* t) {
  Rec r{t};
  if (!r.add("d[{p},{q},{a}]", d3(p, q, a), Need::zero)) return false;
  if (!r.add("({p}×{a})·({p}×{q})", dot_cross(p, a, p, q), Need::pos)) return false;
  r.add("({a}×{q})·({p}×{q})", dot_cross(a, q, p, q), Need::pos);
  return r.all;
}

bool beyond_plane(const EWrench& p, const EWrench& q, const EWrench& b, const EWrench& rr, Trace* t,
                  const char* rname) {
  Rec r{t};
  const int s1 = d3(p, q, rr);
  const int s2 = s1 == 0 && !t ? 0 : d3(p, q, b);
  r.add(std::string("d[{p},{q},") + rname + "]·d[{p},{q},{b}]", s1 * s2, Need::pos);
  return r.all;
}

bool coincides(const EWrench& a, const EWrench& p, Trace* t, const char* pname, const char* aname) {
  Rec r{t};
  if (!r.add(std::string(pname) + " × " + aname, cross_nonzero(p, a), Need::zero)) return false;
  r.add(std::string(pname) + "·" + aname, dot_sign(p, a), Need::pos);
  return r.all;
}

bool in_open_wedge(const EWrench& a, const EWrench& b, const EWrench& pp, const EWrench& rr, Trace* t) {
  Rec r{t};
  if (!r.add("d[{a},{b},{r}]·d[{a},{b},{p'}]", d3(a, b, rr) * d3(a, b, pp), Need::neg)) return false;
  r.add("d[{a},{p'},{r}]·d[{a},{p'},{b}]", d3(a, pp, rr) * d3(a, pp, b), Need::pos);
  return r.all;
}

bool antipodal_off_plane(const EWrench& a, const EWrench& b, const EWrench& pp, const EWrench& qq,
                         Trace* t) {
  Rec r{t};
  if (!r.add("{p'} × {q'}", cross_nonzero(pp, qq), Need::zero)) return false;
  if (!r.add("{p'}·{q'}", dot_sign(pp, qq), Need::neg)) return false;
  r.add("d[{a},{b},{p'}]", d3(a, b, pp), Need::nonzero);
  return r.all;
}

bool interior(const EWrench& a, std::span<const EWrench> W, Trace* t) {
  Rec r{t};
  const std::size_t m = W.size();
  bool rank3 = false;
  for (std::size_t x = 0; x < m && !rank3; ++x)
    for (std::size_t y = x + 1; y < m && !rank3; ++y)
      for (std::size_t z = y + 1; z < m && !rank3; ++z) rank3 = d3(W[x], W[y], W[z]) != 0;
  if (!r.add("rank of F_l ∪ F_m is 3", rank3 ? 1 : 0, Need::nonzero)) return false;
  if (!rank3) return false;
  for (std::size_t x = 0; x < m; ++x)
    for (std::size_t y = x + 1; y < m; ++y) {
      bool pos = false, neg = false;
      for (std::size_t z = 0; z < m; ++z) {
        if (z == x || z == y) continue;
        const int s = d3(W[x], W[y], W[z]);
        pos |= s > 0;
        neg |= s < 0;
      }
      if (pos == neg) continue;
      const int s = (pos ? 1 : -1) * d3(W[x], W[y], a);
      const std::string what = "{a} inside the facet plane of {w" + std::to_string(x) + "}, {w" +
                               std::to_string(y) + "}";
      if (!r.add(what, s, Need::pos)) return false;
    }
  return r.all;
}

namespace {
// The brute-force spanning test of brute_force.hpp over a handful of enclosed wrenches.
struct SmallKernel {
  std::span<const EWrench> w;
  struct Pair {};
  Pair pair(std::uint32_t, std::uint32_t) const { return {}; }
  int orient(const Pair&, std::uint32_t a, std::uint32_t b, std::uint32_t c) const {
    return d3(w[a], w[b], w[c]);
  }
  bool parallel(std::uint32_t a, std::uint32_t b) const { return cross_nonzero(w[a], w[b]) == 0; }
  std::size_t contacts() const { return w.size() / 2; }
};
static_assert(SignKernel<SmallKernel>);
}  // namespace

bool interior_by_spanning(const EWrench& a, std::span<const EWrench> W) {
  std::vector<EWrench> all(W.begin(), W.end());
  all.push_back(enclose(-a.e));
  std::vector<std::uint32_t> idx(all.size());
  for (std::size_t k = 0; k < idx.size(); ++k) idx[k] = static_cast<std::uint32_t>(k);
  return spans(SmallKernel{all}, idx.data(), idx.size());
}

}  // namespace geom

// ---------------------------------------------------------------------------------------------

namespace {

using K = ExactFrameKernel;

Grasp sorted_grasp(std::initializer_list<std::uint32_t> c) {
  Grasp g(c);
  std::sort(g.begin(), g.end());
  g.erase(std::unique(g.begin(), g.end()), g.end());
  return g;
}

void count(CaseResult& cr) {
  auto& st = predicate_stats();
  const auto k = static_cast<std::size_t>(cr.kind);
  ++st.evaluated[k];
  if (cr.geometric) ++st.held[k];
}

}  // namespace

std::vector<CaseResult> anchor_cases(std::span<const Wrench> w, std::uint32_t i,
                                     std::span<const std::uint32_t> others, bool trace) {
  if (others.empty() || others.size() > 2) throw std::invalid_argument("anchor_cases: 1 or 2 others");
  for (auto o : others)
    if (o == i || 2 * o + 1 >= w.size()) throw std::invalid_argument("anchor_cases: bad contact");
  if (2 * i + 1 >= w.size()) throw std::invalid_argument("anchor_cases: bad anchor");

  std::vector<CaseResult> out;
  const std::uint32_t il = 2 * i, ir = 2 * i + 1;
  const auto frame = AnchorFrame::make(w[il], w[ir]);
  // Enclosed wrenches and frame points, indexed by wrench index.
  std::vector<EWrench> ew(w.size());
  std::vector<FramePoint> fp(frame ? w.size() : 0);
  std::vector<std::uint32_t> ow;  // the others' wrench indices
  for (auto o : others)
    for (std::uint32_t x : {2 * o, 2 * o + 1}) {
      ow.push_back(x);
      ew[x] = enclose(w[x]);
      if (frame) fp[x] = frame->map(w[x]);
    }
  const EWrench A = enclose(-w[il]), B = enclose(-w[ir]);

  auto make = [&](CaseKind kind, Version v, std::vector<std::uint32_t> wit, Grasp g) {
    CaseResult cr;
    cr.kind = kind;
    cr.version = v;
    cr.anchor = i;
    cr.wrenches = std::move(wit);
    cr.grasp = std::move(g);
    cr.has_frame = frame.has_value();
    return cr;
  };
  auto finish = [&](CaseResult& cr) {
    count(cr);
    out.push_back(std::move(cr));
  };
  auto c_of = [](std::uint32_t x) { return x / 2; };

  // (a): every candidate fan among the others' wrenches.
  for (std::size_t s = 0; s < ow.size(); ++s)
    for (std::size_t u = s + 1; u < ow.size(); ++u) {
      const std::uint32_t p = ow[s], q = ow[u];
      auto cr = make(CaseKind::FanCrossing, Version::alpha, {p, q}, sorted_grasp({i, c_of(p), c_of(q)}));
      Trace* t = trace ? &cr.atoms : nullptr;
      cr.geometric = geom::fan_crossing(A, B, ew[p], ew[q], t);
      if (frame) {
        cr.seed = seed::crossing<K>(fp[p], fp[q], trace ? &cr.notes : nullptr);
        cr.literal = cr.seed;
      }
      finish(cr);
    }

  for (Version v : {Version::alpha, Version::beta}) {
    const EWrench& a = v == Version::alpha ? A : B;
    const EWrench& b = v == Version::alpha ? B : A;
    const seed::Ord<K> ord{v};

    for (std::size_t ko = 0; ko < others.size(); ++ko) {
      const std::uint32_t k = others[ko];
      const std::uint32_t p = 2 * k, q = 2 * k + 1;
      // b1-i: −w ∈ RI(F_k) and r of the third contact beyond the plane of F_k.
      if (others.size() == 2) {
        const std::uint32_t m = others[1 - ko];
        for (std::uint32_t r : {2 * m, 2 * m + 1}) {
          auto cr = make(CaseKind::CaseB1i, v, {p, q, r}, sorted_grasp({i, k, m}));
          Trace* t = trace ? &cr.atoms : nullptr;
          const bool a1 = geom::in_relative_interior(a, ew[p], ew[q], t);
          const bool a2 = (a1 || t) && geom::beyond_plane(ew[p], ew[q], b, ew[r], t);
          cr.geometric = a1 && a2;
          if (frame) {
            seed::Notes* ns = trace ? &cr.notes : nullptr;
            const auto line = seed::a1(ord, fp[p], fp[q], ns);
            cr.seed = line && seed::a2(ord, *line, fp[r], ns);
            cr.literal = line && seed::literal_a2(ord, *line, fp[r]);
          }
          finish(cr);
        }
        // b2-ii: a boundary wrench of F_k coincides with the anchor point, A.3 for r.
        for (std::uint32_t pc : {p, q}) {
          const std::uint32_t pp = pc ^ 1u;
          for (std::uint32_t r : {2 * m, 2 * m + 1}) {
            auto cr = make(CaseKind::CaseB2ii, v, {pc, pp, r}, sorted_grasp({i, k, m}));
            Trace* t = trace ? &cr.atoms : nullptr;
            const bool co = geom::coincides(a, ew[pc], t);
            const bool a3 = (co || t) && geom::in_open_wedge(a, b, ew[pp], ew[r], t);
            cr.geometric = co && a3;
            if (frame) {
              seed::Notes* ns = trace ? &cr.notes : nullptr;
              const bool at = ord.at_anchor(fp[pc]);
              cr.seed = at && seed::a3(ord, fp[pp], fp[r], ns);
              cr.literal = at && seed::literal_a3(ord, fp[pp], fp[r]);
            }
            finish(cr);
          }
        }
      }
    }
    if (others.size() != 2) continue;
    const std::uint32_t j = others[0], k = others[1];
    // b1-ii: mixed fans SPAN+{p, q}, p ∈ F_j, q ∈ F_k.
    for (std::uint32_t p : {2 * j, 2 * j + 1})
      for (std::uint32_t q : {2 * k, 2 * k + 1}) {
        const std::uint32_t pp = p ^ 1u, qq = q ^ 1u;
        auto cr = make(CaseKind::CaseB1ii, v, {p, q, pp, qq}, sorted_grasp({i, j, k}));
        Trace* t = trace ? &cr.atoms : nullptr;
        const bool a1 = geom::in_relative_interior(a, ew[p], ew[q], t);
        const bool a2p = (a1 || t) && geom::beyond_plane(ew[p], ew[q], b, ew[pp], t, "{p'}");
        const bool a2q = ((a1 && a2p) || t) && geom::beyond_plane(ew[p], ew[q], b, ew[qq], t, "{q'}");
        cr.geometric = a1 && a2p && a2q;
        if (frame) {
          seed::Notes* ns = trace ? &cr.notes : nullptr;
          const auto line = seed::a1(ord, fp[p], fp[q], ns);
          cr.seed = line && seed::a2(ord, *line, fp[pp], ns, "p'") && seed::a2(ord, *line, fp[qq], ns, "q'");
          cr.literal = line && seed::literal_a2(ord, *line, fp[pp]) && seed::literal_a2(ord, *line, fp[qq]);
        }
        finish(cr);
      }
    // b2-iii: p ∈ F_k coincides with the anchor point, q ∈ F_j with the other one, p′, q′
    // antipodal. The beta version is the alpha version with the two contacts exchanged, which
    // the loop over both orders already enumerates; it is evaluated for alpha only.
    if (v == Version::alpha)
      for (int order = 0; order < 2; ++order) {
        const std::uint32_t kk = order ? j : k, jj = order ? k : j;
        for (std::uint32_t p : {2 * kk, 2 * kk + 1})
          for (std::uint32_t q : {2 * jj, 2 * jj + 1}) {
            const std::uint32_t pp = p ^ 1u, qq = q ^ 1u;
            auto cr = make(CaseKind::CaseB2iii, v, {p, pp, q, qq}, sorted_grasp({i, j, k}));
            Trace* t = trace ? &cr.atoms : nullptr;
            const bool cp = geom::coincides(a, ew[p], t, "{p}", "{a}");
            const bool cq = (cp || t) && geom::coincides(b, ew[q], t, "{q}", "{b}");
            const bool a4 = ((cp && cq) || t) && geom::antipodal_off_plane(a, b, ew[pp], ew[qq], t);
            cr.geometric = cp && cq && a4;
            if (frame) {
              seed::Notes* ns = trace ? &cr.notes : nullptr;
              const bool at = ord.at_anchor(fp[p]) && ord.at_other(fp[q]);
              cr.seed = at && seed::a4(ord, fp[pp], fp[qq], ns);
              cr.literal = at && seed::a4(ord, fp[pp], fp[qq], nullptr, true);
            }
            finish(cr);
          }
      }
    // (c): the anchor's boundary wrench (negated) in the interior of SPAN+(F_j ∪ F_k).
    {
      auto cr = make(CaseKind::CaseC, v, {2 * j, 2 * j + 1, 2 * k, 2 * k + 1}, sorted_grasp({i, j, k}));
      const std::array<EWrench, 4> W{ew[2 * j], ew[2 * j + 1], ew[2 * k], ew[2 * k + 1]};
      cr.geometric = geom::interior(a, W, trace ? &cr.atoms : nullptr);
      if (frame) {
        const std::array<const FramePoint*, 4> P{&fp[2 * j], &fp[2 * j + 1], &fp[2 * k], &fp[2 * k + 1]};
        cr.seed = seed::interior<K>(ord, P, trace ? &cr.notes : nullptr);
        cr.literal = cr.seed;
      }
      finish(cr);
    }
  }
  return out;
}

std::vector<CaseResult> triple_cases(std::span<const Wrench> w, std::uint32_t i, std::uint32_t j,
                                     std::uint32_t k, bool trace) {
  std::vector<CaseResult> out;
  const std::uint32_t c[3] = {i, j, k};
  for (int s = 0; s < 3; ++s) {
    const std::uint32_t o[2] = {c[(s + 1) % 3], c[(s + 2) % 3]};
    auto part = anchor_cases(w, c[s], o, trace);
    for (auto& p : part) out.push_back(std::move(p));
  }
  return out;
}

bool triple_found(const std::vector<CaseResult>& cases) {
  return std::any_of(cases.begin(), cases.end(), [](const CaseResult& c) { return c.geometric; });
}

}  // namespace exactgrasp
