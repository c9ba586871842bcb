// Contact-set generators: generic sets, grid-sampled (degenerate) sets, and exact perturbations.
// Deterministic for a given seed on every platform (no std:: distributions).
#pragma once
#include <cstdint>
#include <random>

#include "exactgrasp/exact/contact.hpp"

namespace exactgrasp::fuzz {

// A small deterministic generator: splitmix64.
class Rng {
 public:
  explicit Rng(std::uint64_t seed) : s_(seed) {}
  std::uint64_t next() {
    std::uint64_t z = (s_ += 0x9e3779b97f4a7c15ULL);
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
    return z ^ (z >> 31);
  }
  // Uniform in [0, m) (m > 0), by rejection: no modulo bias.
  std::uint64_t below(std::uint64_t m);
  // Uniform integer in [lo, hi].
  std::int64_t between(std::int64_t lo, std::int64_t hi) {
    return lo + static_cast<std::int64_t>(below(static_cast<std::uint64_t>(hi - lo) + 1));
  }

 private:
  std::uint64_t s_;
};

// Contacts at every grid point of step 1/`per_unit` on the boundary of the rectangle
// [0, width] × [0, height] (corners excluded), with axis-aligned inward normals and friction μ.
ContactSet grid_rectangle(int width, int height, int per_unit, const Q& mu);

// n contacts at random rational points (denominator `resolution`) on the edges of a convex
// polygon with `vertices` rational vertices near the unit circle, inward normals, friction μ.
// Generic: equalities among the case conditions are unlikely.
ContactSet random_polygon(Rng& rng, std::size_t n, std::size_t vertices, const Q& mu,
                          std::int64_t resolution = 1000003);

// Every position coordinate moved by an exact rational of relative size about 2^-bits
// (random sign): a near-degenerate copy whose truth may differ from the original's.
ContactSet perturb(const ContactSet& set, Rng& rng, int bits);

}  // namespace exactgrasp::fuzz
