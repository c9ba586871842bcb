// Spatial certificates as text (docs/formats.md "Spatial contacts and grasps"): JSON lines and the
// canonical form exactgrasp-check reads (proofcheck/spatial_core.h), and the canonical contacts.
#pragma once
#include <cstdint>
#include <span>
#include <string>

#include "exactgrasp/spatial/contact.hpp"
#include "exactgrasp/spatial/force_closure.hpp"

namespace exactgrasp::spatial {

// One line per contact, `x y z nx ny nz gamma m e1x e1y e1z … emx emy emz` (rationals in lowest
// terms, single spaces, "\n" after every line): the contact file exactgrasp-check reads.
std::string canonical_contacts(const SpatialSet& set);

// `p6 ARITY N`, the canonical proof's header.
std::string canonical_header(std::size_t arity, std::size_t n);
// `f g… b0 … b5 λ…` or `n v0 … v5 g…` (no newline).
std::string canonical_line(std::span<const std::uint32_t> grasp, const Decision<6>& d);
// {"grasp": [...], "fc": true, "basis": [6 positions], "lambda": [...]} or
// {"grasp": [...], "fc": false, "normal": [6 integers]} (no newline).
std::string json_line(std::span<const std::uint32_t> grasp, const Decision<6>& d);

}  // namespace exactgrasp::spatial
