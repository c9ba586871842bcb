#include "exactgrasp/exact/grasp_prover.hpp"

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

}  // namespace

GraspProver::GraspProver(const WrenchTable& table) : table_(table) {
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

void GraspProver::set_plane(std::uint32_t a, std::uint32_t b, int sign, ProofLine& out) const {
  const Z3& u = table_.integer_wrench(a);
  const Z3& v = table_.integer_wrench(b);
  out.normal = {u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2], u[0] * v[1] - u[1] * v[0]};
  if (sign < 0)
    for (auto& z : out.normal) z = -z;
  remove_content(out.normal.begin(), out.normal.end());
}

void GraspProver::prove(std::span<const std::uint32_t> grasp, ProofLine& out) {
  const std::size_t m = 2 * grasp.size();
  if (grasp.empty() || m > 8) throw std::invalid_argument("prove: a grasp has 1 to 4 contacts");
  std::uint32_t w[8];
  for (std::size_t k = 0; k < grasp.size(); ++k) {
    if (grasp[k] >= table_.contacts()) throw std::out_of_range("prove: contact index out of range");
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
  prove_slow(grasp, out);
}

// FC: a positive double solution chooses the coefficients of all wrenches but three (rounded to
// integers); one exact Cramer solve on the best-conditioned basis gives the other three, and the
// certificate is kept only if all of them are exactly > 0.
bool GraspProver::solve_fc(const std::uint32_t* w, std::size_t m, ProofLine& out) const {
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

// The exact construction (certify_wrenches) on the grasp's wrenches as read, rescaled to ŵ.
void GraspProver::prove_slow(std::span<const std::uint32_t> grasp, ProofLine& out) {
  ++slow;
  std::vector<Wrench> w;
  for (const std::uint32_t c : grasp) {
    w.push_back(table_.wrench(2 * std::size_t{c}));
    w.push_back(table_.wrench(2 * std::size_t{c} + 1));
  }
  const Certificate c = certify_wrenches(w);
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

Certificate GraspProver::certificate(const ProofLine& l) const {
  Certificate c;
  c.grasp.assign(l.contacts.begin(), l.contacts.end());
  c.fc = l.kind == ProofLine::fc;
  if (c.fc) {
    c.basis = l.basis;
    c.lambda.resize(l.lambda.size());
    for (std::size_t k = 0; k < l.lambda.size(); ++k) c.lambda[k] = Q(l.lambda[k]) / to_raw_[2 * l.contacts[k / 2] + k % 2];
    normalise_lambda(c.lambda);
  } else {
    c.normal = {Q(l.normal[0]), Q(l.normal[1]), Q(l.normal[2])};
  }
  return c;
}

}  // namespace exactgrasp
