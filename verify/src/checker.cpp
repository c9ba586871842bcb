#include "exactgrasp/verify/checker.hpp"

#include <set>
#include <stdexcept>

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
#include "sha256.h"
#include "exactgrasp/exact/error.hpp"
#include "exactgrasp/verify/prover.hpp"

namespace exactgrasp {

namespace {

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


// The core, built for one contact set: more than kCompleteMaxContacts contacts, or a table that
// cannot be allocated, is an InputError naming the numbers.
egc* new_core(const ContactSet& set, std::size_t arity, bool complete) {
  const Where where{set.source, 0, 0, ""};
  if (set.size() > kCompleteMaxContacts)
    throw InputError(where, std::to_string(set.size()) + " contacts: the checker takes at most " +
                                std::to_string(kCompleteMaxContacts) + " (2^20)");
  egc* c = egc_new(set.size(), static_cast<unsigned>(arity), complete ? 1 : 0);
  if (!c && complete)
    throw InputError(where, std::to_string(set.size()) + " contacts: out of memory for check --complete's table of " +
                                std::to_string(complete_check_bytes(set.size(), arity)) + " bytes (a byte per " +
                                (arity == 2 ? "pair" : "triple") + ")");
  if (!c) throw InputError(where, std::to_string(set.size()) + " contacts: out of memory for the checker");
  return c;
}

class CoreChecker {
 public:
  CoreChecker(const ContactSet& set, std::size_t arity, bool complete)
      : set_(set), arity_(arity), c_(new_core(set, arity, complete)) {
    for (std::size_t i = 0; i < set.size(); ++i) {
      const Contact& k = set.contacts[i];
      mpq_class q[6] = {k.p.x, k.p.y, k.left.x, k.left.y, k.right.x, k.right.y};
      __mpq_struct m[6];
      for (int j = 0; j < 6; ++j) m[j] = *q[j].get_mpq_t();
      if (const char* why = egc_contact(c_, i, m)) throw std::runtime_error(std::string("check: ") + why);
      raw_.push_back(wrench_of(k.left, k.p));
      raw_.push_back(wrench_of(k.right, k.p));
    }
  }
  ~CoreChecker() { egc_free(c_); }
  CoreChecker(const CoreChecker&) = delete;
  CoreChecker& operator=(const CoreChecker&) = delete;

  // One certificate line: nullptr if it holds, else why not (valid until the next call).
  const char* line(const Certificate& cert) {
    std::vector<unsigned long> g(cert.grasp.begin(), cert.grasp.end());
    bool in_range = true;
    for (auto c : cert.grasp) in_range &= c < set_.size();
    if (!cert.cover && g.size() != arity_) return "the grasp has the wrong number of contacts";
    if (!in_range) return "a contact index is out of range";
    if (cert.fc) {
      if (cert.lambda.size() != 2 * arity_) return "lambda does not have one entry per boundary wrench";
      std::vector<Q> hat;  // λ_k w_k = (λ_k w_k / ŵ_k) ŵ_k, per component any nonzero one
      for (std::size_t k = 0; k < cert.lambda.size(); ++k) {
        const std::size_t wi = 2 * cert.grasp[k / 2] + k % 2;
        const mpz_t* p = egc_wrench(c_, wi);
        const int j = mpz_sgn(p[0]) ? 0 : mpz_sgn(p[1]) ? 1 : 2;
        const Q& w = j == 0 ? raw_[wi].x : j == 1 ? raw_[wi].y : raw_[wi].t;
        hat.push_back(cert.lambda[k] * w / Q(mpz_class(p[j])));
      }
      auto z = integers(hat);
      const unsigned long basis[3] = {cert.basis[0], cert.basis[1], cert.basis[2]};
      std::vector<__mpz_struct> zz(z.size());
      for (std::size_t k = 0; k < z.size(); ++k) zz[k] = *z[k].get_mpz_t();
      return egc_fc(c_, g.data(), basis, zz.data());
    }
    auto v = integers({cert.normal.x, cert.normal.y, cert.normal.t});
    __mpz_struct vv[3];
    for (int k = 0; k < 3; ++k) vv[k] = *v[k].get_mpz_t();
    return egc_not_fc(c_, vv, g.data(), g.size(), cert.cover);
  }
  egc* core() { return c_; }

 private:
  const ContactSet& set_;
  std::size_t arity_;
  egc* c_;
  std::vector<Wrench> raw_;  // the wrenches as read, to rescale lambda to the core's wrenches
};

}  // namespace

std::uint64_t complete_check_bytes(std::size_t n, std::size_t arity) {
  const std::uint64_t m = n;  // n < 2^21: n (n - 1) (n - 2) < 2^63
  if (m < arity) return 1;
  return (arity == 2 ? m * (m - 1) / 2 : m * (m - 1) * (m - 2) / 6) + 1;
}

std::string contacts_sha256(const ContactSet& set) { return sha256_hex(Prover::canonical_contacts(set)); }

std::string sha256_hex(const std::string& text) {
  eg_sha256 s;
  eg_sha256_init(&s);
  eg_sha256_add(&s, text.data(), text.size());
  char hex[65];
  eg_sha256_hex(&s, hex);
  return hex;
}

std::string claim_text(const ContactSet& set, std::size_t arity) {
  return std::string(arity == 2 ? "pairs" : "triples") + " of " + std::to_string(set.size()) + " contacts, sha256 " +
         contacts_sha256(set);
}

std::vector<std::string> check_certificates(const ContactSet& set, const std::vector<Certificate>& certs,
                                            std::size_t arity) {
  CoreChecker core(set, arity, false);
  std::vector<std::string> out;
  out.reserve(certs.size());
  for (const auto& cert : certs) {
    const char* why = core.line(cert);
    out.emplace_back(why ? why : "");
  }
  return out;
}

CompleteCheck check_complete(const ContactSet& set, const std::vector<Certificate>& certs, std::size_t arity,
                             const std::vector<std::pair<Grasp, std::size_t>>* list) {
  CompleteCheck r;
  CoreChecker core(set, arity, true);
  for (const auto& cert : certs) {
    ++r.certificates;
    if (const char* why = core.line(cert))
      if (++r.fails <= 100) r.failures.push_back("fails line " + std::to_string(cert.line) + ": " + why);
  }
  if (list)
    for (const auto& [grasp, line] : *list) {
      std::vector<unsigned long> g(grasp.begin(), grasp.end());
      if (const char* why = egc_listed(core.core(), g.data())) {
        r.incomplete = "grasp list line " + std::to_string(line) + ": " + why;
        return r;
      }
    }
  if (const char* why = egc_finish(core.core(), list != nullptr)) r.incomplete = why;
  unsigned long long all, fc, nf;
  egc_counts(core.core(), &all, &fc, &nf);
  r.grasps = all, r.fc = fc, r.not_fc = nf;
  egc_work(core.core(), &r.covered_fresh, &r.covered_again);
  return r;
}

}  // namespace exactgrasp
