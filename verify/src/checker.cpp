#include "exactgrasp/verify/checker.hpp"

#include <set>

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
