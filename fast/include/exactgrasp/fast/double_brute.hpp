// The double sign kernel, and the brute force in doubles.
//
// DoubleSigns is a SignKernel (exact/brute_force.hpp, exact/engine.hpp) over the boundary wrenches
// rounded to double (Eigen 3-vectors). A determinant counts as zero when it is within `tolerance`
// of the sum of the absolute values of its six terms (a relative, scale-invariant test; 0 gives
// the plain sign of the double value). This is what a careful floating-point implementation does.
// `--engine fast` runs the output-sensitive engine on it, `--engine double-brute` the brute force;
// both are peers to compare against, never trusted: `--shadow` and `verify` show where they err.
#pragma once
#include <array>
#include <cmath>
#include <cstdint>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "exactgrasp/engine/engine.hpp"
#include "exactgrasp/engine/sign_kernel.hpp"
#include "exactgrasp/exact/contact.hpp"

namespace exactgrasp::fast {

// The default relative tolerance of the fast engine, justified in docs/fast.md: above the
// rounding noise of decimal input (|relative error| ~ 1e-15 for exactly degenerate data given as
// decimals), far below any genuine feature of a physical contact set.
inline constexpr double kDefaultTolerance = 1e-12;

// The EngineKernel in doubles (engine/sign_kernel.hpp documents its members): |det| within the
// tolerance counts as 0.
class DoubleSigns {
 public:
  using V = Eigen::Vector3d;
  struct Pair {
    V c;     // u × v
    V cabs;  // |u| ×₊ |v|: the cross product of absolute values with + in place of −
  };
  DoubleSigns(const ContactSet& set, double tolerance);

  std::size_t contacts() const { return w_.size() / 2; }
  const V& wrench(std::size_t a) const { return w_[a]; }
  double tolerance() const { return tol_; }

  Pair pair(std::size_t a, std::size_t b) const {
    const V& u = w_[a];
    const V& v = w_[b];
    const V& ua = abs_[a];
    const V& va = abs_[b];
    return {u.cross(v), V(ua.y() * va.z() + ua.z() * va.y(), ua.z() * va.x() + ua.x() * va.z(),
                          ua.x() * va.y() + ua.y() * va.x())};
  }
  // sign det[w_a, w_b, w_c], zero within tolerance × (sum of |terms|).
  int orient(const Pair& p, std::size_t, std::size_t, std::size_t c) const {
    const double d = p.c.dot(w_[c]);
    const double scale = tol_ * p.cabs.dot(abs_[c]);
    return d > scale ? 1 : d < -scale ? -1 : 0;
  }
  int orient(std::size_t a, std::size_t b, std::size_t c) const { return orient(pair(a, b), a, b, c); }
  // w_a × w_b = 0 within tolerance, component by component.
  bool parallel(std::size_t a, std::size_t b) const {
    const Pair p = pair(a, b);
    for (int k = 0; k < 3; ++k)
      if (std::abs(p.c[k]) > tol_ * p.cabs[k]) return false;
    return true;
  }
  // sign((w_p × w_r)·(w_p × w_q)), zero within tolerance.
  int coef_sign(std::size_t r, std::size_t p, std::size_t q) const {
    const Pair x = pair(p, r), y = pair(p, q);
    const double d = x.c.dot(y.c);
    const double scale = tol_ * x.cabs.dot(y.cabs);
    return d > scale ? 1 : d < -scale ? -1 : 0;
  }
  // sign(w_a · w_b), zero within tolerance × Σ|w_a,k||w_b,k| (asked of parallel wrenches only).
  int dot_sign(std::size_t a, std::size_t b) const {
    const double d = w_[a].dot(w_[b]);
    const double scale = tol_ * abs_[a].dot(abs_[b]);
    return d > scale ? 1 : d < -scale ? -1 : 0;
  }
  // The seed's dual sign of w_r in the frame of anchor (il, ir) (WrenchTable::frame_row): the sign
  // of n·w_r, n = c × (b − a), zero within tolerance × Σ|n_k||w_r,k| (|n| taken term by term).
  struct FrameRow {
    V n, nabs;
  };
  FrameRow frame_row(std::size_t il, std::size_t ir) const {
    const V a = -w_[il], b = -w_[ir];
    const V aa = abs_[il], ba = abs_[ir];
    const V c = b.cross(a);
    const V cabs(ba.y() * aa.z() + ba.z() * aa.y(), ba.z() * aa.x() + ba.x() * aa.z(), ba.x() * aa.y() + ba.y() * aa.x());
    const V d = b - a, dabs = aa + ba;
    return {c.cross(d), V(cabs.y() * dabs.z() + cabs.z() * dabs.y(), cabs.z() * dabs.x() + cabs.x() * dabs.z(),
                          cabs.x() * dabs.y() + cabs.y() * dabs.x())};
  }
  int frame_sign(const FrameRow& f, std::size_t r) const {
    const double d = f.n.dot(w_[r]);
    const double scale = tol_ * f.nabs.dot(abs_[r]);
    return d > scale ? 1 : d < -scale ? -1 : 0;
  }

 private:
  std::vector<V> w_, abs_;
  double tol_;
};
static_assert(EngineKernel<DoubleSigns>);

std::vector<std::array<std::uint32_t, 3>> double_fc_triples(const ContactSet& set, double tolerance);
std::vector<std::array<std::uint32_t, 2>> double_fc_pairs(const ContactSet& set, double tolerance);

}  // namespace exactgrasp::fast

// Engine<DoubleSigns> is compiled once, in fast_engine.cpp.
EXACTGRASP_ENGINE_INSTANTIATIONS(extern, ::exactgrasp::fast::DoubleSigns);
