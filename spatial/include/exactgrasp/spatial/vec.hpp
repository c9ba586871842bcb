// Exact vectors of Q^D and Z^D for spatial contacts and wrenches (docs/spatial.md).
#pragma once
#include <array>
#include <cstddef>

#include "exactgrasp/exact/rational.hpp"

namespace exactgrasp::spatial {

template <int D>
using QVector = std::array<Q, D>;
template <int D>
using ZVector = std::array<mpz_class, D>;
using Vec3 = QVector<3>;
using Wrench6 = QVector<6>;  // (f, τ/ρ): force then torque

// a·b.
template <class V>
typename V::value_type dot(const V& a, const V& b) {
  typename V::value_type s = a[0] * b[0];
  for (std::size_t k = 1; k < a.size(); ++k) s += a[k] * b[k];
  return s;
}
// a × b.
inline Vec3 cross(const Vec3& a, const Vec3& b) {
  return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}
// Whether every component is zero.
template <class V>
bool is_zero(const V& a) {
  for (const auto& x : a)
    if (sgn(x) != 0) return false;
  return true;
}

}  // namespace exactgrasp::spatial
