// Spatial contact sets (docs/formats.md "Spatial contacts and grasps"): JSON with 3-vectors and
// plain text `x y z nx ny nz mu`, read with the planar readers' number grammar, limits and
// file:line:column field errors. Which files are spatial: contact_set_dimension().
#pragma once
#include <string>
#include <string_view>

#include "exactgrasp/exact/reader.hpp"
#include "exactgrasp/spatial/contact.hpp"

namespace exactgrasp::spatial {

struct SpatialReadOptions {
  ReadOptions base;                   // --as-double, the contact limit
  int edges_count = kDefaultEdges;    // the pyramid's edge count of a contact that gives none
};

// 3 if the text is a spatial contact set, else 2 (the planar reader then reads it, and reports
// whatever is wrong with it). The rule (unambiguous: no valid planar set is spatial):
//   JSON: the first contact's "p" is an array of 3 elements;
//   plain text: the first line with fields is a header naming a column "z", or has 7 fields.
// Every later contact must then be spatial too (else an error at it). Malformed JSON: 2.
int contact_set_dimension(std::string_view text, const std::string& name);
// The same for a file (read through read_file: its limits and errors).
int contact_file_dimension(const std::string& path);

// A spatial set from text (the format by the name, as read_contacts), ids unique.
//
// JSON: {"contacts": [{"p": [x, y, z], "n": [nx, ny, nz], "mu": m, "edges_count": k,
//                      "gamma": g, "id": "..."},
//                     {"p": [...], "edges": [[ex, ey, ez], ...], "n": [...], "gamma": g},
//                     {"p": [...], "n": [...], "frictionless": true}]}
//   "n" (nonzero) with "mu" (>= 0; 0 is frictionless) or with "frictionless": true, or explicit
//   "edges" (one or more nonzero vectors spanning a pointed cone; "n" optional with them, and then
//   every edge has e·n > 0). "edges_count" (an integer in [kMinEdges, kMaxEdges]) only with "mu".
//   "gamma" >= 0 (a soft finger if > 0) needs "n". Unknown or duplicate keys are errors.
// Plain text: `x y z nx ny nz mu` (7 fields), or a header naming x, y, z, nx, ny, nz, mu and
//   optionally id, edges_count, gamma, in any order.
SpatialSet read_spatial_contacts(std::string_view text, const std::string& name,
                                 const SpatialReadOptions& options = {});
SpatialSet read_spatial_contact_file(const std::string& path, const SpatialReadOptions& options = {});

}  // namespace exactgrasp::spatial
