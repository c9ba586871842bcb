#include "exactgrasp/verify/prover.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "exactgrasp/exact/oracle.hpp"

namespace exactgrasp {

namespace {

using Z3 = std::array<mpz_class, 3>;

mpz_class det3(const Z3& a, const Z3& b, const Z3& c) {
  return a[0] * (b[1] * c[2] - b[2] * c[1]) - a[1] * (b[0] * c[2] - b[2] * c[0]) +
         a[2] * (b[0] * c[1] - b[1] * c[0]);
}

double det3d(const std::array<double, 3>& a, const std::array<double, 3>& b, const std::array<double, 3>& c) {
  return a[0] * (b[1] * c[2] - b[2] * c[1]) - a[1] * (b[0] * c[2] - b[2] * c[0]) +
         a[2] * (b[0] * c[1] - b[1] * c[0]);
}

// Divides by the gcd of the entries (all nonzero vectors here), keeping signs.
template <class It>
void remove_content(It first, It last) {
  mpz_class g = 0;
  for (It i = first; i != last; ++i) mpz_gcd(g.get_mpz_t(), g.get_mpz_t(), i->get_mpz_t());
  if (g > 1)
    for (It i = first; i != last; ++i) mpz_divexact(i->get_mpz_t(), i->get_mpz_t(), g.get_mpz_t());
}

// Rank of a grasp among all grasps of its arity (colexicographic: C(k,3) + C(j,2) + i).
std::uint64_t rank_of(const std::uint32_t* g, std::size_t arity) {
  std::uint64_t r = 0;
  for (std::size_t t = 0; t < arity; ++t) {
    std::uint64_t c = 1;  // C(g[t], t + 1)
    for (std::size_t s = 0; s <= t; ++s) c = c * (g[t] - s) / (s + 1);
    r += g[t] > t ? c : 0;
  }
  return r;
}

std::uint64_t choose(std::uint64_t n, std::size_t k) {
  std::uint64_t c = 1;
  for (std::size_t s = 0; s < k; ++s) c = n < k ? 0 : c * (n - s) / (s + 1);
  return c;
}

// Calls f(grasp) for every ascending `arity`-subset of `from` (arity 2 or 3).
template <class F>
void for_each_subset(const std::vector<std::uint32_t>& from, std::size_t arity, F&& f) {
  const std::size_t m = from.size();
  std::uint32_t g[3];
  for (std::size_t a = 0; a < m; ++a)
    for (std::size_t b = a + 1; b < m; ++b) {
      g[0] = from[a];
      g[1] = from[b];
      if (arity == 2) {
        f(g);
        continue;
      }
      for (std::size_t c = b + 1; c < m; ++c) {
        g[2] = from[c];
        f(g);
      }
    }
}

void append_list(std::string& s, const std::vector<std::uint32_t>& v, char sep) {
  for (std::size_t k = 0; k < v.size(); ++k) {
    if (k) s += sep;
    s += std::to_string(v[k]);
  }
}

}  // namespace

Prover::Prover(const ContactSet& set) : set_(set), table_(set) {
  for (std::size_t i = 0; i < table_.size(); ++i) {
    const Z3& p = table_.integer_wrench(i);
    const Wrench& w = table_.wrench(i);
    const Q& raw = sgn(p[0]) ? w.x : sgn(p[1]) ? w.y : w.t;
    const mpz_class& z = sgn(p[0]) ? p[0] : sgn(p[1]) ? p[1] : p[2];
    to_raw_.push_back(raw / Q(z));
    std::array<double, 3> u{};
    double len = 0;
    for (int k = 0; k < 3; ++k) {
      u[k] = mpz_get_d(p[k].get_mpz_t());
      len += u[k] * u[k];
    }
    len = std::sqrt(len);
    for (auto& x : u) x = len > 0 && std::isfinite(len) ? x / len : 0.0;
    unit_.push_back(u);
    length_.push_back(len);
  }
}

void Prover::set_plane(std::uint32_t a, std::uint32_t b, int sign, ProofLine& out) const {
  const Z3& u = table_.integer_wrench(a);
  const Z3& v = table_.integer_wrench(b);
  out.normal = {u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2], u[0] * v[1] - u[1] * v[0]};
  if (sign < 0)
    for (auto& z : out.normal) z = -z;
  remove_content(out.normal.begin(), out.normal.end());
}

void Prover::prove(std::span<const std::uint32_t> grasp, ProofLine& out) {
  const std::size_t m = 2 * grasp.size();
  if (grasp.empty() || m > 8) throw std::invalid_argument("prove: a grasp has 1 to 4 contacts");
  std::uint32_t w[8];
  for (std::size_t k = 0; k < grasp.size(); ++k) {
    if (grasp[k] >= contacts()) throw std::out_of_range("prove: contact index out of range");
    w[2 * k] = 2 * grasp[k];
    w[2 * k + 1] = 2 * grasp[k] + 1;
  }
  out.contacts.assign(grasp.begin(), grasp.end());
  out.lambda.clear();
  // Not FC iff some plane through two independent wrenches supports all of them, or they are
  // all on it (theory.md §2; the same search as the oracle's spans()).
  bool independent = false;
  for (std::size_t a = 0; a < m; ++a)
    for (std::size_t b = a + 1; b < m; ++b) {
      const auto ab = table_.pair(w[a], w[b]);
      bool pos = false, neg = false;
      for (std::size_t c = 0; c < m && !(pos && neg); ++c) {
        if (c == a || c == b) continue;
        const int s = table_.orient(ab, w[a], w[b], w[c]);
        pos |= s > 0;
        neg |= s < 0;
      }
      if (pos && neg) {
        independent = true;
        continue;
      }
      if (pos || neg || !table_.parallel(w[a], w[b])) {
        out.kind = ProofLine::not_fc;
        set_plane(w[a], w[b], neg ? -1 : 1, out);
        return;
      }
    }
  if (independent && solve_fc(w, m, out)) return;
  slow(grasp, out);
}

// FC: a positive double solution chooses the coefficients of all wrenches but three (rounded to
// integers); one exact Cramer solve on the best-conditioned basis gives the other three, and the
// certificate is kept only if all of them are exactly > 0.
bool Prover::solve_fc(const std::uint32_t* w, std::size_t m, ProofLine& out) const {
  double mu[8] = {0};
  double best = 0;
  std::size_t sb[3] = {0, 1, 2};
  for (std::size_t k = 0; k < m; ++k) {
    bool found = false;
    const std::array<double, 3> t = {-unit_[w[k]][0], -unit_[w[k]][1], -unit_[w[k]][2]};
    for (std::size_t a = 0; a < m && !found; ++a)
      for (std::size_t b = a + 1; b < m && !found; ++b)
        for (std::size_t c = b + 1; c < m && !found; ++c) {
          const auto &A = unit_[w[a]], &B = unit_[w[b]], &C = unit_[w[c]];
          const double d = det3d(A, B, C);
          if (std::fabs(d) > best) best = std::fabs(d), sb[0] = a, sb[1] = b, sb[2] = c;
          if (std::fabs(d) < 1e-12) continue;
          const double x = det3d(t, B, C) / d, y = det3d(A, t, C) / d, z = det3d(A, B, t) / d;
          if (x < 0 || y < 0 || z < 0) continue;
          mu[k] += 1, mu[a] += x, mu[b] += y, mu[c] += z;
          found = true;
        }
    if (!found) return false;
  }
  std::vector<std::size_t> rest;
  double least = 0;
  for (std::size_t i = 0; i < m; ++i) {
    if (i == sb[0] || i == sb[1] || i == sb[2]) continue;
    rest.push_back(i);
    const double l = mu[i] / length_[w[i]];
    if (!(l > 0) || !std::isfinite(l)) return false;
    least = rest.size() == 1 ? l : std::min(least, l);
  }
  const Z3 &A = table_.integer_wrench(w[sb[0]]), &B = table_.integer_wrench(w[sb[1]]), &C = table_.integer_wrench(w[sb[2]]);
  mpz_class d = det3(A, B, C);
  if (d == 0) return false;
  std::vector<mpz_class> lam(m);
  for (const double precision : {1.0, 64.0, 65536.0, 0x1p40}) {
    Z3 r = {mpz_class(0), mpz_class(0), mpz_class(0)};
    for (std::size_t i : rest) {
      const double v = std::nearbyint(mu[i] / length_[w[i]] / least * precision);
      if (!(v >= 1) || !std::isfinite(v)) return false;
      lam[i] = v;
      const Z3& u = table_.integer_wrench(w[i]);
      for (int k = 0; k < 3; ++k) r[k] -= lam[i] * u[k];
    }
    mpz_class x = det3(r, B, C), y = det3(A, r, C), z = det3(A, B, r);
    if (d < 0) x = -x, y = -y, z = -z;
    if (x <= 0 || y <= 0 || z <= 0) continue;
    const mpz_class ad = abs(d);
    for (std::size_t i : rest) lam[i] *= ad;
    lam[sb[0]] = x, lam[sb[1]] = y, lam[sb[2]] = z;
    remove_content(lam.begin(), lam.end());
    out.kind = ProofLine::fc;
    out.lambda = std::move(lam);
    // The reported basis: the lexicographically first independent triple of positions.
    for (std::size_t a = 0; a < m; ++a)
      for (std::size_t b = a + 1; b < m; ++b)
        for (std::size_t c = b + 1; c < m; ++c)
          if (table_.orient(w[a], w[b], w[c]) != 0) {
            out.basis = {static_cast<std::uint32_t>(a), static_cast<std::uint32_t>(b), static_cast<std::uint32_t>(c)};
            return true;
          }
    return false;  // unreachable: d ≠ 0
  }
  return false;
}

// The general exact certify of the oracle, rescaled to the primitive wrenches.
void Prover::slow(std::span<const std::uint32_t> grasp, ProofLine& out) {
  ++stats.slow;
  const Certificate c = certify(set_, Grasp(grasp.begin(), grasp.end()));
  out.contacts.assign(grasp.begin(), grasp.end());
  if (!c.fc) {
    out.kind = ProofLine::not_fc;
    const Wrench v = primitive_direction(c.normal);
    out.normal = {v.x.get_num(), v.y.get_num(), v.t.get_num()};
    return;
  }
  out.kind = ProofLine::fc;
  out.basis = c.basis;
  std::vector<Q> hat(c.lambda.size());
  for (std::size_t k = 0; k < hat.size(); ++k) hat[k] = c.lambda[k] * to_raw_[2 * grasp[k / 2] + k % 2];
  normalise_lambda(hat);
  out.lambda.clear();
  for (const auto& q : hat) out.lambda.push_back(q.get_num());
}

void Prover::support(std::uint32_t a, std::uint32_t b, int sign, std::vector<std::uint32_t>& out) const {
  out.clear();
  const auto ab = table_.pair(a, b);
  for (std::uint32_t c = 0; c < contacts(); ++c)
    if (sign * table_.orient(ab, a, b, 2 * c) >= 0 && sign * table_.orient(ab, a, b, 2 * c + 1) >= 0)
      out.push_back(c);
}

void Prover::prove_all(std::size_t arity, const std::function<void(const ProofLine&)>& out) {
  const auto n = static_cast<std::uint32_t>(contacts());
  ProofLine line;
  std::uint32_t g[3];
  for (g[0] = 0; g[0] < n; ++g[0])
    for (g[1] = g[0] + 1; g[1] < n; ++g[1]) {
      if (arity == 2) {
        prove({g, 2}, line);
        ++stats.grasps, ++(line.kind == ProofLine::fc ? stats.fc : stats.not_fc);
        out(line);
        continue;
      }
      for (g[2] = g[1] + 1; g[2] < n; ++g[2]) {
        prove({g, 3}, line);
        ++stats.grasps, ++(line.kind == ProofLine::fc ? stats.fc : stats.not_fc);
        out(line);
      }
    }
}

CoverCounts::CoverCounts(std::uint32_t n, std::size_t arity) : arity_(arity), count_(choose(n, arity), 0) {}

bool CoverCounts::proved(const std::uint32_t* g) const { return count_[rank_of(g, arity_)] > 0; }

void CoverCounts::mark(const ProofLine& l, int delta) {
  auto bump = [&](const std::uint32_t* g) {
    auto& c = count_[rank_of(g, arity_)];
    if (c != kSat) c = static_cast<std::uint16_t>(c + delta);
  };
  if (l.kind == ProofLine::not_fc) bump(l.contacts.data());
  else for_each_subset(l.contacts, arity_, bump);
}

std::vector<char> CoverCounts::prune(const std::vector<ProofLine>& lines) {
  std::vector<char> keep(lines.size(), 1);
  for (std::size_t k = lines.size(); k-- > 0;) {
    bool needed = false;
    if (lines[k].kind == ProofLine::not_fc)
      needed = count_[rank_of(lines[k].contacts.data(), arity_)] < 2;
    else
      for_each_subset(lines[k].contacts, arity_, [&](const std::uint32_t* g) { needed |= count_[rank_of(g, arity_)] < 2; });
    if (needed) continue;
    keep[k] = 0;
    mark(lines[k], -1);
  }
  return keep;
}

void Prover::prove_complete(std::size_t arity, const std::function<void(const ProofLine&)>& out, AnchorRange anchors) {
  const auto n = static_cast<std::uint32_t>(contacts());
  CoverCounts count(n, arity);
  std::vector<ProofLine> covers;
  ProofLine line;
  std::vector<std::uint32_t> best, s;
  auto cover_of = [&](const std::uint32_t* g) {
    // The largest support set among the planes through two of the grasp's wrenches that
    // support all of them.
    std::uint32_t w[6];
    for (std::size_t k = 0; k < arity; ++k) w[2 * k] = 2 * g[k], w[2 * k + 1] = 2 * g[k] + 1;
    const std::size_t m = 2 * arity;
    best.clear();
    std::uint32_t ba = 0, bb = 0;
    int bs = 0;
    for (std::size_t a = 0; a < m; ++a)
      for (std::size_t b = a + 1; b < m; ++b) {
        if (table_.parallel(w[a], w[b])) continue;
        const auto ab = table_.pair(w[a], w[b]);
        bool pos = false, neg = false;
        for (std::size_t c = 0; c < m; ++c) {
          const int sg = table_.orient(ab, w[a], w[b], w[c]);
          pos |= sg > 0;
          neg |= sg < 0;
        }
        for (const int sign : {1, -1}) {
          if ((sign > 0 && neg) || (sign < 0 && pos)) continue;
          support(w[a], w[b], sign, s);
          if (s.size() > best.size()) best.swap(s), ba = w[a], bb = w[b], bs = sign;
        }
      }
    if (bs == 0) return false;
    line.kind = ProofLine::cover;
    line.contacts = best;
    line.lambda.clear();
    set_plane(ba, bb, bs, line);
    return true;
  };
  std::uint32_t g[3];
  auto visit = [&](const std::uint32_t* gr) {
    ++stats.grasps;
    if (count.proved(gr)) {
      ++stats.not_fc;
      return;
    }
    prove({gr, arity}, line);
    if (line.kind == ProofLine::fc) {
      ++stats.fc;
      out(line);
      return;
    }
    ++stats.not_fc;
    cover_of(gr);  // false (rank ≤ 1): the grasp's own not-FC line stays
    count.mark(line, 1);
    covers.push_back(line);
  };
  // The shard's grasps: those whose smallest index is one of its anchors (all of them by default).
  const std::uint32_t end = std::min(anchors.end, n);
  for (g[0] = anchors.begin; g[0] < end; ++g[0])
    for (g[1] = g[0] + 1; g[1] < n; ++g[1]) {
      if (arity == 2) {
        visit(g);
        continue;
      }
      for (g[2] = g[1] + 1; g[2] < n; ++g[2]) visit(g);
    }
  // Prune, last first: a line every grasp of which another line also proves is dropped.
  const std::vector<char> keep = count.prune(covers);
  for (std::size_t k = 0; k < covers.size(); ++k)
    if (keep[k]) {
      ++stats.cover_lines;
      out(covers[k]);
    }
}

std::vector<const ProofPartLine*> merge_complete_parts(std::uint32_t n, std::size_t arity,
                                                       const std::vector<ProofPartLine>& lines) {
  std::vector<const ProofPartLine*> out;
  std::vector<ProofLine> covers;
  std::vector<const ProofPartLine*> cover_of;
  CoverCounts count(n, arity);
  for (const auto& l : lines) {
    if (l.kind == ProofLine::fc) {
      out.push_back(&l);
      continue;
    }
    ProofLine c;
    c.kind = l.kind;
    c.contacts = l.contacts;
    count.mark(c, 1);
    covers.push_back(std::move(c));
    cover_of.push_back(&l);
  }
  const std::vector<char> keep = count.prune(covers);
  for (std::size_t k = 0; k < covers.size(); ++k)
    if (keep[k]) out.push_back(cover_of[k]);
  return out;
}

std::string Prover::json_line(const ProofLine& l) const {
  std::string s;
  if (l.kind == ProofLine::fc) {
    std::vector<Q> raw(l.lambda.size());
    for (std::size_t k = 0; k < raw.size(); ++k) raw[k] = Q(l.lambda[k]) / to_raw_[2 * l.contacts[k / 2] + k % 2];
    normalise_lambda(raw);
    s = "{\"basis\":[" + std::to_string(l.basis[0]) + "," + std::to_string(l.basis[1]) + "," +
        std::to_string(l.basis[2]) + "],\"fc\":true,\"grasp\":[";
    append_list(s, l.contacts, ',');
    s += "],\"lambda\":[";
    for (std::size_t k = 0; k < raw.size(); ++k) s += (k ? ",\"" : "\"") + raw[k].get_str() + "\"";
    return s + "]}";
  }
  s = l.kind == ProofLine::cover ? "{\"contacts\":[" : "{\"fc\":false,\"grasp\":[";
  append_list(s, l.contacts, ',');
  s += l.kind == ProofLine::cover ? "],\"fc\":false,\"normal\":[\"" : "],\"normal\":[\"";
  return s + l.normal[0].get_str() + "\",\"" + l.normal[1].get_str() + "\",\"" + l.normal[2].get_str() + "\"]}";
}

std::string Prover::canonical_line(const ProofLine& l) {
  std::string s;
  if (l.kind == ProofLine::fc) {
    s = "f ";
    append_list(s, l.contacts, ' ');
    for (auto b : l.basis) s += " " + std::to_string(b);
    for (const auto& z : l.lambda) s += " " + z.get_str();
    return s;
  }
  s = l.kind == ProofLine::cover ? "s " : "n ";
  s += l.normal[0].get_str() + " " + l.normal[1].get_str() + " " + l.normal[2].get_str();
  if (l.kind == ProofLine::cover) s += " " + std::to_string(l.contacts.size());
  for (auto c : l.contacts) s += " " + std::to_string(c);
  return s;
}

std::string Prover::canonical_header(std::size_t arity) const {
  return "p " + std::to_string(arity) + " " + std::to_string(contacts());
}

std::string Prover::canonical_contacts(const ContactSet& set) {
  std::string s;
  for (const auto& c : set.contacts)
    s += c.p.x.get_str() + " " + c.p.y.get_str() + " " + c.left.x.get_str() + " " + c.left.y.get_str() + " " +
         c.right.x.get_str() + " " + c.right.y.get_str() + "\n";
  return s;
}

}  // namespace exactgrasp
