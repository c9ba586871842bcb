// The boundary wrenches of a contact set, prepared for fast exact sign tests.
//
// Every sign the oracle needs is the sign of a triple product det[u, v, w] of three boundary
// wrenches. WrenchTable answers it with a static floating-point filter (error bound proved in
// docs/filter.md) and falls back to exact integer arithmetic when the filter cannot decide.
#pragma once
#include <array>
#include <cstdint>
#include <vector>

#include <gmpxx.h>

#include "exactgrasp/engine/sign_kernel.hpp"
#include "exactgrasp/exact/contact.hpp"
#include "exactgrasp/exact/filter_bounds.hpp"

namespace exactgrasp {

// How often a sign needed more than the static filter: the per-determinant filter decided it
// (`semi_static`), the three forces were parallel so the determinant is zero (`parallel_forces`),
// or exact integer arithmetic ran (`exact`). Counted off the fast path only.
struct FilterStats {
  std::uint64_t semi_static = 0;
  std::uint64_t parallel_forces = 0;
  std::uint64_t exact = 0;
};

// The exact EngineKernel (engine/sign_kernel.hpp documents the members it provides).
class WrenchTable {
 public:
  static constexpr bool exact_signs = true;  // every sign is exact (the engine may trust its orders)

  explicit WrenchTable(const ContactSet& set);
  explicit WrenchTable(std::vector<Wrench> wrenches);

  std::size_t size() const { return exact_.size(); }
  std::size_t contacts() const { return exact_.size() / 2; }
  // The exact wrench, as read (not scaled).
  const Wrench& wrench(std::size_t a) const { return exact_[a]; }
  // The primitive integer vector positively proportional to wrench a (coprime components).
  const std::array<mpz_class, 3>& integer_wrench(std::size_t a) const { return scaled_[a]; }

  // sign det[w_a, w_b, w_c]: +1, 0 or −1, always exact.
  int orient(std::size_t a, std::size_t b, std::size_t c) const { return orient(pair(a, b), a, b, c); }
  // Whether w_a × w_b = 0 (the two wrenches are parallel), exact. Filtered: a cross-product
  // component of the approximations that exceeds its error bound proves "not parallel".
  bool parallel(std::size_t a, std::size_t b) const {
    const Magnitude& u = magnitude_[a];
    const Magnitude& v = magnitude_[b];
    if (u.ok && v.ok) {
      const PairApprox p = pair(a, b);
      // |fl(u_y v_t − u_t v_y) − (u_y v_t − u_t v_y)| < kCrossErr (|ũ_y ṽ_t| + |ũ_t ṽ_y|) (docs/filter.md)
      for (int k = 0; k < 3; ++k) {
        const int i1 = (k + 1) % 3, i2 = (k + 2) % 3;
        const double bound = filter::kCrossErr * (u.abs[i1] * v.abs[i2] + u.abs[i2] * v.abs[i1]);
        if (p.c[k] > bound || p.c[k] < -bound) return false;
      }
    }
    return parallel_exact(a, b);
  }
  // For w_r in the plane of independent w_p, w_q (w_r = α w_p + β w_q): the sign of β, that is
  // sign((w_p × w_r)·(w_p × w_q)). Exact; meant for degenerate (coplanar) situations only.
  int coef_sign(std::size_t r, std::size_t p, std::size_t q) const;
  // sign(w_a · w_b), exact. The engine asks it of parallel wrenches only (+1: w_b a positive
  // multiple of w_a, −1: a negative one), where it does not depend on the units of force and torque.
  int dot_sign(std::size_t a, std::size_t b) const;

  // The seed's dual sign of w_r in the frame of the anchor with boundary wrenches w_il, w_ir
  // (docs/theory.md §3: the sign of t' in T r, +1 positive dual point, 0 at infinity, −1
  // negative). It is the sign of n·w_r for the frame's t' row n = c × (b − a) (a = −w_il,
  // b = −w_ir, c = b × a): a dot product, not an orientation, so it is a primitive of its own.
  // frame_row precomputes n per anchor (w_il, w_ir independent); frame_sign filters n·w_r in
  // doubles with a proved bound (docs/engine.md) and falls back to exact rationals.
  struct FrameRow {
    std::array<mpz_class, 3> n;  // exact: the primitive integer multiple of the t′ row
    double d[3];  // n rounded to double (|d_k − n_k| ≤ 2^-52 |n_k| when ok)
    bool ok;      // d finite and usable by the filter
  };
  FrameRow frame_row(std::size_t il, std::size_t ir) const;
  int frame_sign(const FrameRow& f, std::size_t r) const;

  // The filter's view of one pair: the approximate cross product fl(ũ × ṽ) (zero if either
  // wrench is not filterable).
  struct PairApprox {
    double c[3];
  };
  PairApprox pair(std::size_t a, std::size_t b) const {
    const Approx& u = approx_[a];
    const Approx& v = approx_[b];
    return {{u.v[1] * v.v[2] - u.v[2] * v.v[1], u.v[2] * v.v[0] - u.v[0] * v.v[2],
             u.v[0] * v.v[1] - u.v[1] * v.v[0]}};
  }
  // sign det[w_a, w_b, w_c] given the precomputed pair (a, b). Stages (docs/filter.md): a
  // static bound for the whole table, parallel forces, a per-determinant bound, exact integers.
  // A wrench that is not filterable has zero approximations, so d = 0 exactly, which is never
  // beyond the bound (≥ 0): the static stage never decides for it.
  int orient(const PairApprox& ab, std::size_t a, std::size_t b, std::size_t c) const {
    const Approx& w = approx_[c];
    const double d = ab.c[0] * w.v[0] + ab.c[1] * w.v[1] + ab.c[2] * w.v[2];
    if (d > static_bound_) return 1;
    if (d < -static_bound_) return -1;
    return orient_slow(d, a, b, c);
  }

  mutable FilterStats stats;

 private:
  // The hot part, 24 bytes a wrench: the double image of the primitive integer wrench, or three
  // zeros when it is not filterable.
  struct Approx {
    double v[3];
  };
  // The cold part, for the per-determinant bound and the parallel test.
  struct Magnitude {
    double abs[3];
    bool ok;  // filterable: every integer component has at most 200 bits
  };
  // The stages after the static one; d is the filter value fl(ab · w̃) the static stage computed.
  int orient_slow(double d, std::size_t a, std::size_t b, std::size_t c) const;
  int orient_exact(std::size_t a, std::size_t b, std::size_t c) const;
  bool parallel_exact(std::size_t a, std::size_t b) const;
  void prepare();

  std::vector<Wrench> exact_;
  std::vector<std::array<mpz_class, 3>> scaled_;  // primitive integer multiple of each wrench
  mutable mpz_class t0_, t1_, t2_;  // scratch for the exact path (a table is not shared between threads)
  std::vector<Approx> approx_;
  std::vector<Magnitude> magnitude_;
  // Exact class of each wrench's force direction (the line of (x, y)): equal ids mean parallel
  // forces. Three wrenches with parallel forces have a rank ≤ 1 force block, so det = 0 exactly:
  // the common exact zero of contacts sharing a normal (a polygon edge, a grid side).
  std::vector<std::uint32_t> force_line_;
  double static_bound_ = 0;  // 16u · fl(6 · max|x̃| · max|ỹ| · max|t̃|) over filterable wrenches
};

static_assert(EngineKernel<WrenchTable>);

}  // namespace exactgrasp
