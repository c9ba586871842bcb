// Exact planar vectors and wrenches (theory.md §1).
#pragma once
#include "exactgrasp/exact/rational.hpp"

namespace exactgrasp {

struct Vec2 {
  Q x, y;
  friend bool operator==(const Vec2&, const Vec2&) = default;
};

// A wrench (f_x, f_y, torque about the origin), or any vector of Q³.
struct Wrench {
  Q x, y, t;
  friend bool operator==(const Wrench&, const Wrench&) = default;
};

inline Q cross(const Vec2& a, const Vec2& b) { return a.x * b.y - a.y * b.x; }
inline Q dot(const Vec2& a, const Vec2& b) { return a.x * b.x + a.y * b.y; }
inline bool is_zero(const Vec2& a) { return sgn(a.x) == 0 && sgn(a.y) == 0; }

inline Wrench operator-(const Wrench& a) { return {-a.x, -a.y, -a.t}; }
inline Wrench operator+(const Wrench& a, const Wrench& b) { return {a.x + b.x, a.y + b.y, a.t + b.t}; }
inline Wrench operator-(const Wrench& a, const Wrench& b) { return {a.x - b.x, a.y - b.y, a.t - b.t}; }
inline Wrench operator*(const Q& s, const Wrench& a) { return {s * a.x, s * a.y, s * a.t}; }
inline Q dot(const Wrench& a, const Wrench& b) { return a.x * b.x + a.y * b.y + a.t * b.t; }
inline Wrench cross(const Wrench& a, const Wrench& b) {
  return {a.y * b.t - a.t * b.y, a.t * b.x - a.x * b.t, a.x * b.y - a.y * b.x};
}
// Triple product d[a,b,c] = (a × b)·c = det[a|b|c].
inline Q det(const Wrench& a, const Wrench& b, const Wrench& c) { return dot(cross(a, b), c); }
inline bool is_zero(const Wrench& a) { return sgn(a.x) == 0 && sgn(a.y) == 0 && sgn(a.t) == 0; }

// The wrench of force f applied at p: (f_x, f_y, p_x f_y − p_y f_x).
inline Wrench wrench_of(const Vec2& f, const Vec2& p) { return {f.x, f.y, p.x * f.y - p.y * f.x}; }

}  // namespace exactgrasp
