// Pictures of a contact set as hand-written SVG: contacts, friction cones (wedges), indices and
// ids, one grasp, and the witness of its explanation (the separating plane's pivot and the edge
// lines through it, or the edge lines of exact zero determinants, e.g. a cone edge passing exactly
// through another contact). Coordinates are converted to double for drawing only.
#pragma once
#include <optional>
#include <string>

#include "exactgrasp/exact/contact.hpp"
#include "exactgrasp/verify/verify.hpp"

namespace exactgrasp {

struct DrawOptions {
  std::optional<Grasp> grasp;                // highlighted
  const GraspExplanation* explanation = nullptr;  // its witness (explain_grasp of the same grasp)
  std::string title;                         // first line of the caption
  unsigned index_base = 0;                   // contact labels: index + index_base (--one-based: 1)
};

// A complete SVG document (UTF-8, no external references).
std::string draw_svg(const ContactSet& set, const DrawOptions& options);

}  // namespace exactgrasp
