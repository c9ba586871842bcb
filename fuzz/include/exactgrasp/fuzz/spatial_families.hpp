// Spatial degenerate families (docs/fuzzing.md "Spatial families"): small spatial contact sets
// that sit exactly on the degeneracies float 3-D grasp code gets wrong, and near copies of them far
// below double precision. Deterministic for a seed (fuzz::Rng, integers and rationals only).
#pragma once
#include <string>
#include <vector>

#include "exactgrasp/fuzz/generators.hpp"
#include "exactgrasp/spatial/contact.hpp"

namespace exactgrasp::fuzz {

struct SpatialFamily {
  std::string name;
  std::string what;  // the degeneracy it hits
  spatial::SpatialSet (*make)(Rng&, std::size_t n);
};

// box-grid, axis-mu1, coplanar, collinear, antipodal, duplicated, sphere, soft, edges, and
// near-NAME for each (positions moved by about 2^-60 relative, a random sign per coordinate).
const std::vector<SpatialFamily>& spatial_families();
// One case of `family` with n contacts.
spatial::SpatialSet generate_spatial(const SpatialFamily& family, Rng& rng, std::size_t n);

}  // namespace exactgrasp::fuzz
