// Certificates (docs/formats.md): a proof that a grasp is, or is not, force closure.
// A plain data type: the oracle builds them, verify/ checks them without trusting the oracle.
#pragma once
#include <array>
#include <cstdint>
#include <vector>

#include "exactgrasp/exact/geometry.hpp"

namespace exactgrasp {

// A grasp: contact indices in ascending order (2 for a pair, 3 for a triple).
using Grasp = std::vector<std::uint32_t>;

// A certificate (docs/formats.md): proof of FC or of not FC for one grasp.
struct Certificate {
  Grasp grasp;
  bool fc = false;
  std::array<std::uint32_t, 3> basis{};  // positions (0 .. 2|grasp|−1) of 3 independent wrenches
  std::vector<Q> lambda;                  // fc: one λ > 0 per boundary wrench, Σ λ w = 0
  Wrench normal;                          // not fc: v ≠ 0 with v·w ≥ 0 for every wrench
  // not fc, a cover (docs/formats.md "Proofs"): `grasp` lists the contacts (ascending) of which
  // every grasp is proved not FC by `normal`.
  bool cover = false;
  std::size_t line = 0;  // where it was read (1-based), 0 if not read from a file
};

}  // namespace exactgrasp
