#include "exactgrasp/exact/wrench_table.hpp"

#include "exactgrasp/exact/anchor_frame.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <utility>

// The filter's proof (docs/filter.md) assumes IEEE binary64 arithmetic with round-to-nearest.
#if defined(__FAST_MATH__) || (defined(__FINITE_MATH_ONLY__) && __FINITE_MATH_ONLY__)
#error "exactgrasp's floating-point filter needs IEEE arithmetic: do not build it with -ffast-math"
#endif

namespace exactgrasp {
namespace {

using filter::kMaxBits;

// The primitive integer vector s·w (s > 0 rational): same signs of every triple product.
std::array<mpz_class, 3> primitive(const Wrench& w) {
  mpz_class l = 1;
  for (const Q* q : {&w.x, &w.y, &w.t}) mpz_lcm(l.get_mpz_t(), l.get_mpz_t(), q->get_den_mpz_t());
  std::array<mpz_class, 3> v;
  v[0] = w.x.get_num() * (l / w.x.get_den());
  v[1] = w.y.get_num() * (l / w.y.get_den());
  v[2] = w.t.get_num() * (l / w.t.get_den());
  mpz_class g = 0;
  for (const auto& z : v) mpz_gcd(g.get_mpz_t(), g.get_mpz_t(), z.get_mpz_t());
  if (g > 1)
    for (auto& z : v) mpz_divexact(z.get_mpz_t(), z.get_mpz_t(), g.get_mpz_t());
  return v;
}

// The line of the force (x, y) of an integer wrench as a canonical primitive pair: divided by
// gcd(x, y), first nonzero component positive. (0, 0) for a zero force.
std::pair<mpz_class, mpz_class> force_line(const std::array<mpz_class, 3>& v) {
  mpz_class g;
  mpz_gcd(g.get_mpz_t(), v[0].get_mpz_t(), v[1].get_mpz_t());
  if (g == 0) return {mpz_class(0), mpz_class(0)};
  mpz_class x = v[0] / g, y = v[1] / g;
  if (x < 0 || (x == 0 && y < 0)) x = -x, y = -y;
  return {x, y};
}

}  // namespace

WrenchTable::WrenchTable(const ContactSet& set) : exact_(boundary_wrenches(set)) { prepare(); }
WrenchTable::WrenchTable(std::vector<Wrench> wrenches) : exact_(std::move(wrenches)) { prepare(); }

void WrenchTable::prepare() {
  scaled_.reserve(exact_.size());
  approx_.reserve(exact_.size());
  magnitude_.reserve(exact_.size());
  force_line_.reserve(exact_.size());
  std::map<std::pair<mpz_class, mpz_class>, std::uint32_t> lines;
  for (const auto& w : exact_) {
    scaled_.push_back(primitive(w));
    auto line = force_line(scaled_.back());
    // Line ids are < size(); a zero force (parallel to every force) gets a class of its own above.
    if (line.first == 0 && line.second == 0)
      force_line_.push_back(static_cast<std::uint32_t>(exact_.size() + force_line_.size()));
    else
      force_line_.push_back(lines.emplace(std::move(line), static_cast<std::uint32_t>(lines.size())).first->second);
    Approx a{};
    Magnitude g{};
    g.ok = true;
    for (const mpz_class& z : scaled_.back())
      if (mpz_sizeinbase(z.get_mpz_t(), 2) > kMaxBits) g.ok = false;
    for (std::size_t k = 0; k < 3; ++k) {
      // mpz_get_d truncates: |fl(z) − z| < 2^-52 |z| (exact for |z| < 2^53).
      a.v[k] = g.ok ? mpz_get_d(scaled_.back()[k].get_mpz_t()) : 0.0;
      g.abs[k] = g.ok ? std::fabs(a.v[k]) : 0.0;
    }
    approx_.push_back(a);
    magnitude_.push_back(g);
  }
  double m[3] = {0, 0, 0};
  for (const auto& g : magnitude_)
    if (g.ok)
      for (int k = 0; k < 3; ++k) m[k] = std::max(m[k], g.abs[k]);
  // Every term of a determinant is at most max|x̃|·max|ỹ|·max|t̃| (one factor per component),
  // so the per-determinant bound 16u·P̃ is at most this (docs/filter.md, static stage).
  static_bound_ = filter::kOrientErr * (6 * m[0] * m[1] * m[2]) * filter::kStaticSlack;
}

int WrenchTable::orient_slow(double d, std::size_t a, std::size_t b, std::size_t c) const {
  // Three parallel forces: the 3 × 2 force block has rank ≤ 1, the determinant is exactly zero.
  if (force_line_[a] == force_line_[b] && force_line_[b] == force_line_[c]) {
    ++stats.parallel_forces;
    return 0;
  }
  const Magnitude& u = magnitude_[a];
  const Magnitude& v = magnitude_[b];
  const Magnitude& w = magnitude_[c];
  if (u.ok && v.ok && w.ok) {
    const double perm = (u.abs[1] * v.abs[2] + u.abs[2] * v.abs[1]) * w.abs[0] +
                        (u.abs[2] * v.abs[0] + u.abs[0] * v.abs[2]) * w.abs[1] +
                        (u.abs[0] * v.abs[1] + u.abs[1] * v.abs[0]) * w.abs[2];
    ++stats.semi_static;
    // perm == 0: every term of the determinant has an exactly zero factor.
    if (perm == 0) return 0;
    const double bound = filter::kOrientErr * perm;
    if (d > bound) return 1;
    if (d < -bound) return -1;
    --stats.semi_static;
  }
  ++stats.exact;
  return orient_exact(a, b, c);
}

int WrenchTable::orient_exact(std::size_t a, std::size_t b, std::size_t c) const {
  const auto& u = scaled_[a];
  const auto& v = scaled_[b];
  const auto& w = scaled_[c];
  // det = (u_y v_t − u_t v_y) w_x + (u_t v_x − u_x v_t) w_y + (u_x v_y − u_y v_x) w_t, in scratch
  // integers (no allocation once they have grown).
  mpz_mul(t0_.get_mpz_t(), u[1].get_mpz_t(), v[2].get_mpz_t());
  mpz_submul(t0_.get_mpz_t(), u[2].get_mpz_t(), v[1].get_mpz_t());
  mpz_mul(t1_.get_mpz_t(), t0_.get_mpz_t(), w[0].get_mpz_t());
  mpz_mul(t0_.get_mpz_t(), u[2].get_mpz_t(), v[0].get_mpz_t());
  mpz_submul(t0_.get_mpz_t(), u[0].get_mpz_t(), v[2].get_mpz_t());
  mpz_addmul(t1_.get_mpz_t(), t0_.get_mpz_t(), w[1].get_mpz_t());
  mpz_mul(t0_.get_mpz_t(), u[0].get_mpz_t(), v[1].get_mpz_t());
  mpz_submul(t0_.get_mpz_t(), u[1].get_mpz_t(), v[0].get_mpz_t());
  mpz_addmul(t1_.get_mpz_t(), t0_.get_mpz_t(), w[2].get_mpz_t());
  return mpz_sgn(t1_.get_mpz_t());
}

bool WrenchTable::parallel_exact(std::size_t a, std::size_t b) const {
  const auto& u = scaled_[a];
  const auto& v = scaled_[b];
  for (int k = 0; k < 3; ++k) {
    const int i1 = (k + 1) % 3, i2 = (k + 2) % 3;
    mpz_mul(t0_.get_mpz_t(), u[i1].get_mpz_t(), v[i2].get_mpz_t());
    mpz_mul(t2_.get_mpz_t(), u[i2].get_mpz_t(), v[i1].get_mpz_t());
    if (mpz_cmp(t0_.get_mpz_t(), t2_.get_mpz_t()) != 0) return false;
  }
  return true;
}

int WrenchTable::coef_sign(std::size_t r, std::size_t p, std::size_t q) const {
  const auto cr = [&](const std::array<mpz_class, 3>& u, const std::array<mpz_class, 3>& v) {
    return std::array<mpz_class, 3>{u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2], u[0] * v[1] - u[1] * v[0]};
  };
  const auto x = cr(scaled_[p], scaled_[r]);
  const auto y = cr(scaled_[p], scaled_[q]);
  return sgn(mpz_class(x[0] * y[0] + x[1] * y[1] + x[2] * y[2]));
}

int WrenchTable::dot_sign(std::size_t a, std::size_t b) const {
  const auto& u = scaled_[a];
  const auto& v = scaled_[b];
  return sgn(mpz_class(u[0] * v[0] + u[1] * v[1] + u[2] * v[2]));
}

WrenchTable::FrameRow WrenchTable::frame_row(std::size_t il, std::size_t ir) const {
  FrameRow f{};
  const auto frame = AnchorFrame::make(exact_[il], exact_[ir]);
  if (!frame) return f;  // no frame: never asked (the engine runs (b) rows for frame anchors only)
  f.n = primitive(frame->t_row());  // a positive multiple: the same signs
  f.ok = true;
  for (int k = 0; k < 3; ++k) {
    f.d[k] = mpz_get_d(f.n[k].get_mpz_t());  // truncation: relative error < 2^-52 in the normal range
    if (!std::isfinite(f.d[k])) f.ok = false;
  }
  return f;
}

int WrenchTable::frame_sign(const FrameRow& f, std::size_t r) const {
  const Magnitude& m = magnitude_[r];
  if (f.ok && m.ok) {
    // ṽ = approx_[r] and d truncate the integers v (a positive multiple of w_r) and n (relative
    // error < 2u a component): |fl(d·ṽ) − n·v| < 8u·s, a 2^10-th of the bound used; s in
    // (kFrameMin, kFrameMax): nonzero, and no product overflows (docs/filter.md, frame_sign).
    const Approx& w = approx_[r];
    const double d = f.d[0] * w.v[0] + f.d[1] * w.v[1] + f.d[2] * w.v[2];
    const double s = std::fabs(f.d[0]) * m.abs[0] + std::fabs(f.d[1]) * m.abs[1] + std::fabs(f.d[2]) * m.abs[2];
    if (s > filter::kFrameMin && s < filter::kFrameMax) {
      const double bound = filter::kFrameErr * s;
      if (d > bound) return 1;
      if (d < -bound) return -1;
    }
  }
  ++stats.exact;
  const auto& v = scaled_[r];  // a positive multiple of w_r
  mpz_mul(t0_.get_mpz_t(), f.n[0].get_mpz_t(), v[0].get_mpz_t());
  mpz_addmul(t0_.get_mpz_t(), f.n[1].get_mpz_t(), v[1].get_mpz_t());
  mpz_addmul(t0_.get_mpz_t(), f.n[2].get_mpz_t(), v[2].get_mpz_t());
  return mpz_sgn(t0_.get_mpz_t());
}

}  // namespace exactgrasp
