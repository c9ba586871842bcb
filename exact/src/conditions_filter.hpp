// Private: the interval filter shared by anchor_frame.cpp and conditions*.cpp.
//
// A filtered predicate is written once as a generic lambda over a number type NT (interval or
// exact rational). `filtered(prim, f)` runs f with CGAL::Interval_nt<false> under
// Protect_FPU_rounding; any sign the intervals cannot decide throws
// CGAL::Uncertain_conversion_exception and the exact GMP pass runs instead (and is counted).
#pragma once
#include <CGAL/Interval_nt.h>
#include <CGAL/Uncertain.h>
#include <CGAL/mpq_class.h>

#include "exactgrasp/exact/anchor_frame.hpp"
#include "exactgrasp/exact/conditions_stats.hpp"

namespace exactgrasp::detail {

using IA = CGAL::Interval_nt<false>;

template <class T>
struct NTTag {
  using type = T;
};

// Sign of a number; for an interval, throws Uncertain_conversion_exception if 0 is inside it
// and it is not the point [0, 0].
inline int sign_of(const IA& v) {
  const CGAL::Uncertain<CGAL::Sign> s = CGAL::sign(v);
  return static_cast<int>(s.make_certain());
}
inline int sign_of(const Q& v) { return sgn(v); }

template <class NT>
NT coord(const EWrench& w, int k);
template <>
inline IA coord<IA>(const EWrench& w, int k) {
  return IA(w.iv[static_cast<std::size_t>(k)].lo, w.iv[static_cast<std::size_t>(k)].hi);
}
template <>
inline Q coord<Q>(const EWrench& w, int k) {
  return k == 0 ? w.e.x : (k == 1 ? w.e.y : w.e.t);
}

template <class NT>
struct V3 {
  NT x, y, t;
};
template <class NT>
V3<NT> v3(const EWrench& w) {
  return {coord<NT>(w, 0), coord<NT>(w, 1), coord<NT>(w, 2)};
}
template <class NT>
V3<NT> cross3(const V3<NT>& a, const V3<NT>& b) {
  return {a.y * b.t - a.t * b.y, a.t * b.x - a.x * b.t, a.x * b.y - a.y * b.x};
}
template <class NT>
NT dot3(const V3<NT>& a, const V3<NT>& b) {
  return a.x * b.x + a.y * b.y + a.t * b.t;
}
template <class NT>
NT det3(const V3<NT>& a, const V3<NT>& b, const V3<NT>& c) {
  return dot3(cross3(a, b), c);
}

inline std::size_t slot(Prim p) { return static_cast<std::size_t>(p); }

// f(NTTag<NT>{}) → int. Interval first, exact if the interval pass could not decide.
template <class F>
int filtered(Prim p, F&& f) {
  PredicateStats& st = predicate_stats();
  ++st.calls[slot(p)];
  try {
    CGAL::Protect_FPU_rounding<true> guard;
    return f(NTTag<IA>{});
  } catch (const CGAL::Uncertain_conversion_exception&) {
  }
  ++st.exact[slot(p)];
  return f(NTTag<Q>{});
}

}  // namespace exactgrasp::detail
