// Pictures of a contact set as hand-written SVG.
//
// With a grasp, the view frames the grasp's contacts (and the witness point when it is near):
// the grasp's contacts and friction cones in colour, the other contacts that fall in the view and
// the hull of all contacts faint, for context; an overview of the whole set with the view's
// rectangle when the view is zoomed in. The witness of the verdict:
//   - not FC: the separating plane's pivot with the sense every cone edge turns the object about
//     it, the edge lines through it (on the plane) and the edge lines of exact zero determinants
//     (e.g. a cone edge passing exactly through another contact); or, for a plane through no
//     point, the free sliding direction;
//   - FC: the force balance of the certificate: each contact's force F_i = λ_l e_l + λ_r e_r
//     inside its cone, their lines of action (which meet in one point for three non-parallel
//     forces) and the force polygon F_0 + F_1 (+ F_2) = 0 closing.
// A legend and a scale bar beside the view; labels are placed so that their boxes do not overlap.
// Geometry is exact up to the picture: positions are taken relative to a grasp contact exactly,
// then converted to double for drawing only; every coordinate written is finite and inside the
// picture.
#pragma once
#include <optional>
#include <string>

#include "exactgrasp/exact/certificate.hpp"
#include "exactgrasp/exact/contact.hpp"
#include "exactgrasp/verify/verify.hpp"

namespace exactgrasp {

struct DrawOptions {
  std::optional<Grasp> grasp;                     // highlighted and framed
  const GraspExplanation* explanation = nullptr;  // its witness (explain_grasp of the same grasp)
  const Certificate* certificate = nullptr;       // FC grasps: the λ of the force balance
                                                  // (computed with certify() if absent)
  std::string title;                              // first line of the caption
  bool caption = true;                            // the explanation's lines below the picture
  unsigned index_base = 0;                        // added to every contact index shown (1: one-based)
  std::string id = "eg";                          // prefix of the SVG's internal ids (unique per page)
};

// A coordinate for an SVG: two decimals, clamped to ±1e6, and 0 for a value that is not finite
// (so no "inf" or "nan" reaches a file). Doubles only place pixels; they decide nothing.
std::string svg_number(double v);

// Text for XML/HTML content and attribute values: & < > " escaped, control characters as spaces,
// well-formed UTF-8 of XML characters only (ill-formed bytes, U+FFFE and U+FFFF become U+FFFD).
std::string xml_escape(const std::string& text);

// A complete SVG document (UTF-8, no external references).
std::string draw_svg(const ContactSet& set, const DrawOptions& options);

}  // namespace exactgrasp
