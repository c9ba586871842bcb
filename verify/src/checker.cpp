#include "exactgrasp/verify/checker.hpp"

#include <set>
#include <stdexcept>

#include "exactgrasp/exact/error.hpp"

namespace exactgrasp {

std::string check_certificate(const ContactSet& set, const Certificate& cert) {
  const auto& g = cert.grasp;
  if (g.empty()) return "the grasp is empty";
  std::set<std::uint32_t> seen;
  for (auto c : g) {
    if (c >= set.size()) return "contact index " + std::to_string(c) + " is out of range";
    if (!seen.insert(c).second) return "contact index " + std::to_string(c) + " is repeated";
  }
  // The boundary wrenches in certificate order: w_{g0,l}, w_{g0,r}, w_{g1,l}, …
  std::vector<Wrench> w;
  for (auto c : g) {
    const Contact& k = set.contacts[c];
    w.push_back(wrench_of(k.left, k.p));
    w.push_back(wrench_of(k.right, k.p));
  }
  if (cert.fc) {
    if (cert.lambda.size() != w.size())
      return "lambda has " + std::to_string(cert.lambda.size()) + " entries, the grasp has " +
             std::to_string(w.size()) + " boundary wrenches";
    Wrench sum{Q(0), Q(0), Q(0)};
    for (std::size_t k = 0; k < w.size(); ++k) {
      if (sgn(cert.lambda[k]) <= 0) return "lambda[" + std::to_string(k) + "] is not > 0";
      sum = sum + cert.lambda[k] * w[k];
    }
    if (!is_zero(sum))
      return "sum of lambda*w is (" + sum.x.get_str() + ", " + sum.y.get_str() + ", " +
             sum.t.get_str() + "), not 0";
    const auto& b = cert.basis;
    for (auto k : b)
      if (k >= w.size()) return "basis position " + std::to_string(k) + " is out of range";
    if (sgn(det(w[b[0]], w[b[1]], w[b[2]])) == 0) return "the basis wrenches are dependent";
    return "";
  }
  if (is_zero(cert.normal)) return "the normal is the zero vector";
  for (std::size_t k = 0; k < w.size(); ++k)
    if (sgn(dot(cert.normal, w[k])) < 0)
      return "normal . w[" + std::to_string(k) + "] < 0: the plane cuts that wrench";
  return "";
}

}  // namespace exactgrasp

#include "check_core.h"

namespace exactgrasp {

namespace {

struct Core {
  egc* c;
  ~Core() { egc_free(c); }
};

// The primitive integers of a positive multiple of q[0..n) (lcm of denominators, then gcd).
std::vector<mpz_class> integers(const std::vector<Q>& q) {
  mpz_class l = 1, g = 0;
  for (const auto& x : q) mpz_lcm(l.get_mpz_t(), l.get_mpz_t(), x.get_den_mpz_t());
  std::vector<mpz_class> z;
  for (const auto& x : q) {
    z.push_back(x.get_num() * (l / x.get_den()));
    mpz_gcd(g.get_mpz_t(), g.get_mpz_t(), z.back().get_mpz_t());
  }
  if (g > 1)
    for (auto& x : z) mpz_divexact(x.get_mpz_t(), x.get_mpz_t(), g.get_mpz_t());
  return z;
}

}  // namespace

std::uint64_t complete_check_bytes(std::size_t n, std::size_t arity) {
  const std::uint64_t m = n;  // n < 2^21: n (n - 1) (n - 2) < 2^63
  if (m < arity) return 1;
  return (arity == 2 ? m * (m - 1) / 2 : m * (m - 1) * (m - 2) / 6) + 1;
}

CompleteCheck check_complete(const ContactSet& set, const std::vector<Certificate>& certs, std::size_t arity,
                             const std::vector<std::pair<Grasp, std::size_t>>* list) {
  CompleteCheck r;
  const Where where{set.source, 0, 0, ""};
  if (set.size() > kCompleteMaxContacts)
    throw InputError(where, std::to_string(set.size()) + " contacts: check --complete takes at most " +
                                std::to_string(kCompleteMaxContacts) + " (2^20)");
  Core core{egc_new(set.size(), static_cast<unsigned>(arity), 1)};
  if (!core.c)
    throw InputError(where, std::to_string(set.size()) + " contacts: out of memory for check --complete's table of " +
                                std::to_string(complete_check_bytes(set.size(), arity)) + " bytes (a byte per " +
                                (arity == 2 ? "pair" : "triple") + ")");
  std::vector<Wrench> raw;  // the wrenches as read, to rescale lambda to the core's wrenches
  for (std::size_t i = 0; i < set.size(); ++i) {
    const Contact& k = set.contacts[i];
    mpq_class q[6] = {k.p.x, k.p.y, k.left.x, k.left.y, k.right.x, k.right.y};
    __mpq_struct m[6];
    for (int j = 0; j < 6; ++j) m[j] = *q[j].get_mpq_t();
    if (const char* why = egc_contact(core.c, i, m)) throw std::runtime_error(std::string("check --complete: ") + why);
    raw.push_back(wrench_of(k.left, k.p));
    raw.push_back(wrench_of(k.right, k.p));
  }
  auto fail = [&](std::size_t line, const char* why) {
    if (++r.fails <= 100) r.failures.push_back("fails line " + std::to_string(line) + ": " + why);
  };
  for (const auto& cert : certs) {
    ++r.certificates;
    std::vector<unsigned long> g(cert.grasp.begin(), cert.grasp.end());
    const char* why = nullptr;
    bool in_range = true;
    for (auto c : cert.grasp) in_range &= c < set.size();
    if (!cert.cover && g.size() != arity) {
      why = "the grasp has the wrong number of contacts";
    } else if (!in_range) {
      why = "a contact index is out of range";
    } else if (cert.fc) {
      std::vector<Q> hat;  // λ_k w_k = (λ_k w_k / ŵ_k) ŵ_k, per component any nonzero one
      for (std::size_t k = 0; k < cert.lambda.size(); ++k) {
        const std::size_t wi = 2 * cert.grasp[k / 2] + k % 2;
        const mpz_t* p = egc_wrench(core.c, wi);
        const int j = mpz_sgn(p[0]) ? 0 : mpz_sgn(p[1]) ? 1 : 2;
        const Q& w = j == 0 ? raw[wi].x : j == 1 ? raw[wi].y : raw[wi].t;
        hat.push_back(cert.lambda[k] * w / Q(mpz_class(p[j])));
      }
      auto z = integers(hat);
      const unsigned long basis[3] = {cert.basis[0], cert.basis[1], cert.basis[2]};
      std::vector<__mpz_struct> zz(z.size());
      for (std::size_t k = 0; k < z.size(); ++k) zz[k] = *z[k].get_mpz_t();
      why = egc_fc(core.c, g.data(), basis, zz.data());
    } else {
      auto v = integers({cert.normal.x, cert.normal.y, cert.normal.t});
      __mpz_struct vv[3];
      for (int k = 0; k < 3; ++k) vv[k] = *v[k].get_mpz_t();
      why = egc_not_fc(core.c, vv, g.data(), g.size(), cert.cover);
    }
    if (why) fail(cert.line, why);
  }
  if (list)
    for (const auto& [grasp, line] : *list) {
      std::vector<unsigned long> g(grasp.begin(), grasp.end());
      if (const char* why = egc_listed(core.c, g.data())) {
        r.incomplete = "grasp list line " + std::to_string(line) + ": " + why;
        return r;
      }
    }
  if (const char* why = egc_finish(core.c, list != nullptr)) r.incomplete = why;
  unsigned long long all, fc, nf;
  egc_counts(core.c, &all, &fc, &nf);
  r.grasps = all, r.fc = fc, r.not_fc = nf;
  return r;
}

}  // namespace exactgrasp
