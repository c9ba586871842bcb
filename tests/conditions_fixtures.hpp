// Shared helpers for the anchor-frame / conditions / explain tests.
#pragma once
#include <cstdint>
#include <cstdlib>
#include <string>
#include <vector>

#include "exactgrasp/exact/conditions.hpp"
#include "exactgrasp/exact/contact.hpp"
#include "exactgrasp/exact/oracle.hpp"
#include "exactgrasp/exact/wrench_table.hpp"

namespace exactgrasp::testing {

inline Q q(long n, long d = 1) {
  Q r(n, d);
  r.canonicalize();
  return r;
}
inline Vec2 v2(const Q& x, const Q& y) { return {x, y}; }
inline Contact cn(const Q& px, const Q& py, const Q& nx, const Q& ny, const Q& mu) {
  return contact_from_normal({px, py}, {nx, ny}, mu);
}
inline Contact ce(const Vec2& p, const Vec2& left, const Vec2& right) {
  Contact c;
  c.p = p;
  c.left = left;
  c.right = right;
  return c;
}
inline ContactSet set_of(std::vector<Contact> c) {
  ContactSet s;
  s.contacts = std::move(c);
  s.source = "<test>";
  return s;
}
// 2^-k as an exact rational.
inline Q tiny(unsigned k) {
  mpz_class d = 1;
  d <<= k;
  return Q(mpz_class(1), d);
}

inline std::string text(const Contact& c) {
  return "p=(" + c.p.x.get_str() + "," + c.p.y.get_str() + ") l=(" + c.left.x.get_str() + "," +
         c.left.y.get_str() + ") r=(" + c.right.x.get_str() + "," + c.right.y.get_str() + ")";
}
inline std::string text(const ContactSet& s) {
  std::string out;
  for (std::size_t k = 0; k < s.size(); ++k) out += "  c" + std::to_string(k) + ": " + text(s.contacts[k]) + "\n";
  return out;
}

inline bool oracle_fc(const ContactSet& s, const Grasp& g) {
  const WrenchTable t(s);
  return is_force_closure(t, g);
}

// Exhaustive-test size, from EXACTGRASP_EXHAUSTIVE: "full" (big), "small"/unset (default).
inline bool exhaustive_full() {
  const char* e = std::getenv("EXACTGRASP_EXHAUSTIVE");
  return e && std::string(e) == "full";
}

// Thinning of the default exhaustive grids: 1 (every configuration) normally; 2 (every other
// contact of the "others" list, a quarter of the triples) under ASan/UBSan builds or with
// EXACTGRASP_EXHAUSTIVE=small, so the sanitizer run stays within a few minutes.
inline std::size_t exhaustive_stride() {
  const char* e = std::getenv("EXACTGRASP_EXHAUSTIVE");
  if (e && std::string(e) == "full") return 1;
  if (e && std::string(e) == "small") return 2;
#if defined(__SANITIZE_ADDRESS__)
  return 2;
#else
  return 1;
#endif
}

template <class T>
std::vector<T> thin(const std::vector<T>& v, std::size_t stride) {
  std::vector<T> out;
  for (std::size_t k = 0; k < v.size(); k += stride) out.push_back(v[k]);
  return out;
}

}  // namespace exactgrasp::testing
