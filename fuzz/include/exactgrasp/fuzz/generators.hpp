// Contact-set generators: generic sets, grid-sampled (degenerate) sets, constructors that hit each
// case condition of the thesis algorithm exactly, and exact near-degenerate perturbations.
// Deterministic for a given seed on every platform: integers and rationals only, fuzz::Rng only
// (no std:: distributions, no floating point). docs/fuzzing.md lists the families.
#pragma once
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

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
  bool coin() { return (next() & 1) != 0; }

 private:
  std::uint64_t s_;
};

// The seed of case `index` of a campaign with seed `seed` (a mix of both: cases are independent).
std::uint64_t case_seed(std::uint64_t seed, std::uint64_t index);

// Contacts at every grid point of step 1/`per_unit` on the boundary of the rectangle
// [0, width] × [0, height] (corners excluded), with axis-aligned inward normals and friction μ.
ContactSet grid_rectangle(int width, int height, int per_unit, const Q& mu);

// Issue 21's colocated family, n = 3t: t copies of one anchor (the origin, normal (0, 1), μ = 1:
// edges f_l = (−1, 1), f_r = (1, 1)), then t contacts at c·(−1, 1) on the line of f_l with an edge
// along −f_l (their wrench is −w_0l) and t at −c·(1, 1) on the line of f_r with an edge along −f_r
// (c = 1 … t). Normal (0, −1), μ = 1: no FC triple, and no two of the other wrenches antipodal.
// `antipodal`: the other edges are (0, −1) and (0, 1) instead, so that the c-th contacts of the two
// lines have antipodal wrenches (A.4) and every triple {anchor, left, right} is FC.
ContactSet colocated_edge_lines(std::size_t t, bool antipodal = false);

// n contacts at random rational points (denominator `resolution`) on the edges of a convex
// polygon with `vertices` rational vertices near the unit circle, inward normals, friction μ.
// Generic: equalities among the case conditions are unlikely.
ContactSet random_polygon(Rng& rng, std::size_t n, std::size_t vertices, const Q& mu,
                          std::int64_t resolution = 1000003);

// Every position coordinate moved by an exact rational of relative size about 2^-bits
// (random sign): a near-degenerate copy whose truth may differ from the original's.
ContactSet perturb(const ContactSet& set, Rng& rng, int bits);

// ---- Families of (degenerate) contact sets ----

struct GenOptions {
  std::size_t min_n = 3;  // contacts per set, drawn in [min_n, max_n] (a family may need more)
  std::size_t max_n = 8;
};

// A generated case. `roles` are boundary-wrench indices (2c = w_cl, 2c+1 = w_cr, after the final
// shuffle of the contacts) of the wrenches the degeneracy is about; their meaning per family is
// listed with the family (families() below, docs/fuzzing.md) and checked in tests/test_fuzz_generators.cpp.
struct Generated {
  ContactSet set;
  std::string family;
  std::vector<std::uint32_t> roles;
  // The contact whose placement makes the degeneracy (−1: none) and the force direction whose line
  // it sits on: a near-degenerate copy moves that contact across the line, perpendicular to it.
  std::int64_t moved = -1;
  Vec2 line;
  int near_bits = 0;  // 0: exact degeneracy; else the offset's relative size is 2^-near_bits
  int near_side = 0;  // ±1: the side of the boundary the offset went to (0: exact, or mixed)
};

struct Family {
  std::string name;       // selectable with --family NAME
  std::string condition;  // the case condition (theory.md §5) or degeneracy it hits
  std::string roles;      // what Generated::roles holds
  Generated (*make)(Rng&, const GenOptions&);
  bool near = false;      // a near-degenerate copy of `base`
  std::string base;
};

// Every family: the exact ones, then "near-NAME" for each (exact rational offsets of relative size
// 2^-30 … 2^-60 on a random side of the boundary).
const std::vector<Family>& families();
// nullptr if unknown.
const Family* find_family(std::string_view name);
// One case of a family (the near- variants included), deterministic in the Rng's state.
Generated generate(const Family& family, Rng& rng, const GenOptions& options);

// The near-degenerate copy of an exact case: the `moved` contact shifted by side·2^-bits (relative)
// perpendicular to `line`, or, for cases without one, every position perturbed (perturb()); for
// the μ = 0 family, the frictionless contacts get μ = 2^-bits instead.
Generated near_copy(const Generated& g, Rng& rng, int bits, int side);

// Integer rotation of v by the angle 2·atan(num/den) (den > 0), scaled by num² + den²: exact,
// so rational directions stay rational. num/den in (0, 1) rotates by (0, π/2) counter-clockwise;
// negative num rotates clockwise.
Vec2 rotate(const Vec2& v, std::int64_t num, std::int64_t den);

// A contact one of whose boundary wrenches is exactly `w` (force part nonzero): the position is a
// rational point on w's line of action; the other edge is `w`'s force rotated by an angle in
// (0, π) (counter-clockwise if `w` is the right edge, clockwise if it is the left edge).
Contact contact_with_wrench(Rng& rng, const Wrench& w, bool w_is_left);

}  // namespace exactgrasp::fuzz
