#include "exactgrasp/exact/oracle.hpp"

#include "exactgrasp/engine/brute_force.hpp"
#include "exactgrasp/exact/grasp_prover.hpp"

#include <stdexcept>

namespace exactgrasp {
bool positively_spans(std::span<const Wrench> w) {
  const WrenchTable t(std::vector<Wrench>(w.begin(), w.end()));
  std::vector<std::uint32_t> idx(w.size());
  for (std::size_t k = 0; k < idx.size(); ++k) idx[k] = static_cast<std::uint32_t>(k);
  return spans(t, idx.data(), idx.size());
}

bool is_force_closure(const WrenchTable& table, std::span<const std::uint32_t> contacts) {
  std::vector<std::uint32_t> idx;
  idx.reserve(2 * contacts.size());
  for (auto c : contacts) {
    if (c >= table.contacts()) throw std::out_of_range("contact index out of range");
    idx.push_back(2 * c);
    idx.push_back(2 * c + 1);
  }
  return spans(table, idx.data(), idx.size());
}

std::vector<std::array<std::uint32_t, 2>> fc_pairs(const WrenchTable& table) {
  return brute_fc_pairs(table);
}

void for_each_fc_triple(const WrenchTable& table,
                        const std::function<void(std::uint32_t, std::uint32_t, std::uint32_t)>& out) {
  brute_fc_triples(table, out);
}

std::vector<Wrench> grasp_wrenches(const ContactSet& set, const Grasp& grasp) {
  std::vector<Wrench> w;
  w.reserve(2 * grasp.size());
  for (auto c : grasp) {
    if (c >= set.size()) throw std::out_of_range("contact index out of range");
    const Fan f = fan_of(set.contacts[c]);
    w.push_back(f.l);
    w.push_back(f.r);
  }
  return w;
}

// Scales λ by a positive rational so that the entries are coprime integers (same certificate).
void normalise_lambda(std::vector<Q>& lambda) {
  mpz_class l = 1, g = 0;
  for (const auto& q : lambda) mpz_lcm(l.get_mpz_t(), l.get_mpz_t(), q.get_den_mpz_t());
  for (auto& q : lambda) {
    q *= l;
    mpz_gcd(g.get_mpz_t(), g.get_mpz_t(), q.get_num_mpz_t());
  }
  if (g > 1)
    for (auto& q : lambda) q /= g;
}

// Divides a nonzero vector by the gcd of its (integer-scaled) components, keeping direction.
Wrench primitive_direction(const Wrench& v) {
  mpz_class l = 1, g = 0;
  for (const Q* q : {&v.x, &v.y, &v.t}) mpz_lcm(l.get_mpz_t(), l.get_mpz_t(), q->get_den_mpz_t());
  Wrench s = Q(l) * v;
  for (const Q* q : {&s.x, &s.y, &s.t}) mpz_gcd(g.get_mpz_t(), g.get_mpz_t(), q->get_num_mpz_t());
  return g > 1 ? Q(1, 1) / Q(g) * s : s;
}

Certificate certify_wrenches(std::span<const Wrench> w) {
  Certificate cert;
  const std::size_t m = w.size();
  if (m == 0) throw std::invalid_argument("certify: empty grasp");
  // Not FC: a supporting plane through two independent members, or (rank ≤ 1) any plane
  // containing the common line.
  bool found_pair = false;
  for (std::size_t a = 0; a < m && !found_pair; ++a)
    for (std::size_t b = a + 1; b < m && !found_pair; ++b) {
      const Wrench n = cross(w[a], w[b]);
      if (is_zero(n)) continue;
      bool pos = false, neg = false;
      for (std::size_t c = 0; c < m; ++c) {
        const int s = sgn(dot(n, w[c]));
        pos |= s > 0;
        neg |= s < 0;
      }
      if (pos && neg) continue;
      cert.fc = false;
      cert.normal = primitive_direction(neg ? -n : n);
      return cert;
    }
  bool independent = false;
  for (std::size_t a = 0; a < m && !independent; ++a)
    for (std::size_t b = a + 1; b < m && !independent; ++b)
      if (!is_zero(cross(w[a], w[b]))) independent = true;
  if (!independent) {
    // Every wrench on the line of w[0] (wrenches are never zero): any normal of that line.
    const Wrench& u = w[0];
    Wrench e{Q(1), Q(0), Q(0)};
    if (is_zero(cross(u, e))) e = {Q(0), Q(1), Q(0)};
    cert.fc = false;
    cert.normal = primitive_direction(cross(u, e));
    return cert;
  }
  // FC: −w_m as a nonnegative combination of three independent members, for every m; the sum
  // of these identities has every coefficient ≥ 1 (theory.md §2).
  cert.fc = true;
  cert.lambda.assign(m, Q(0));
  bool have_basis = false;
  for (std::size_t k = 0; k < m; ++k) {
    bool done = false;
    const Wrench target = -w[k];
    for (std::size_t a = 0; a < m && !done; ++a)
      for (std::size_t b = a + 1; b < m && !done; ++b)
        for (std::size_t c = b + 1; c < m && !done; ++c) {
          const Q d = det(w[a], w[b], w[c]);
          if (sgn(d) == 0) continue;
          if (!have_basis) {
            cert.basis = {static_cast<std::uint32_t>(a), static_cast<std::uint32_t>(b),
                          static_cast<std::uint32_t>(c)};
            have_basis = true;
          }
          const Q x = det(target, w[b], w[c]) / d;
          const Q y = det(w[a], target, w[c]) / d;
          const Q z = det(w[a], w[b], target) / d;
          if (sgn(x) < 0 || sgn(y) < 0 || sgn(z) < 0) continue;
          cert.lambda[k] += 1;
          cert.lambda[a] += x;
          cert.lambda[b] += y;
          cert.lambda[c] += z;
          done = true;
        }
    // Unreachable when the set positively spans (Carathéodory); fail loudly if it ever is.
    if (!done) throw std::logic_error("certify: spanning set without a simplicial cone for -w");
  }
  normalise_lambda(cert.lambda);
  return cert;
}

Certificate certify(const ContactSet& set, const Grasp& grasp) {
  // GraspProver's certificate (the one `exactgrasp certify` writes), on the grasp's contacts
  // alone: every step of it reads only the grasp's own wrenches, so it is the same as on the set.
  ContactSet sub;
  std::vector<std::uint32_t> local;
  for (const auto c : grasp) {
    if (c >= set.size()) throw std::out_of_range("contact index out of range");
    local.push_back(static_cast<std::uint32_t>(sub.contacts.size()));
    sub.contacts.push_back(set.contacts[c]);
  }
  if (grasp.empty()) throw std::invalid_argument("certify: empty grasp");
  if (grasp.size() > 4) {  // beyond the prover's grasps (1 to 4 contacts): the exact construction
    Certificate c = certify_wrenches(grasp_wrenches(set, grasp));
    c.grasp = grasp;
    return c;
  }
  const WrenchTable table(sub);
  GraspProver prover(table);
  ProofLine line;
  prover.prove(local, line);
  Certificate c = prover.certificate(line);
  c.grasp = grasp;
  return c;
}

}  // namespace exactgrasp
