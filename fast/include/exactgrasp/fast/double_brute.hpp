// Brute-force force closure in plain doubles: the exact oracle's algorithm (exact/brute_force.hpp)
// instantiated with a double sign kernel, each sign taken from a double determinant compared
// against ±tolerance. This is what a typical implementation does; it is the baseline the filtered
// exact oracle is benchmarked against, and a peer whose mistakes the verifier must explain.
#pragma once
#include <array>
#include <cmath>
#include <cstdint>
#include <vector>

#include "exactgrasp/exact/contact.hpp"

namespace exactgrasp::fast {

// A SignKernel (exact/brute_force.hpp) over boundary wrenches rounded to double.
class DoubleSigns {
 public:
  struct W {
    double x, y, t;
  };
  struct Pair {
    double c[3];
  };
  // |det| <= tolerance counts as zero; 0 gives the plain sign of the double determinant.
  DoubleSigns(const ContactSet& set, double tolerance);

  std::size_t contacts() const { return w_.size() / 2; }
  Pair pair(std::size_t a, std::size_t b) const {
    const W& u = w_[a];
    const W& v = w_[b];
    return {{u.y * v.t - u.t * v.y, u.t * v.x - u.x * v.t, u.x * v.y - u.y * v.x}};
  }
  int orient(const Pair& p, std::size_t, std::size_t, std::size_t c) const {
    const W& w = w_[c];
    const double d = p.c[0] * w.x + p.c[1] * w.y + p.c[2] * w.t;
    return d > tol_ ? 1 : d < -tol_ ? -1 : 0;
  }
  bool parallel(std::size_t a, std::size_t b) const {
    const Pair p = pair(a, b);
    return std::abs(p.c[0]) + std::abs(p.c[1]) + std::abs(p.c[2]) <= tol_;
  }
  int orient(std::size_t a, std::size_t b, std::size_t c) const { return orient(pair(a, b), a, b, c); }
  // sign((w_p × w_r)·(w_p × w_q)), |.| <= tolerance counted as zero.
  int coef_sign(std::size_t r, std::size_t p, std::size_t q) const {
    const Pair x = pair(p, r), y = pair(p, q);
    const double d = x.c[0] * y.c[0] + x.c[1] * y.c[1] + x.c[2] * y.c[2];
    return d > tol_ ? 1 : d < -tol_ ? -1 : 0;
  }

 private:
  std::vector<W> w_;
  double tol_;
};

std::vector<std::array<std::uint32_t, 3>> double_fc_triples(const ContactSet& set, double tolerance);
std::vector<std::array<std::uint32_t, 2>> double_fc_pairs(const ContactSet& set, double tolerance);

}  // namespace exactgrasp::fast
