// `exactgrasp quality --draw FILE.svg`: a picture of what the Ferrari–Canny epsilon means
// (docs/quality.md): the grasp's wrench space (f_x, f_y, τ/ρ) in three orthographic projections,
// each with the projected hull, its points, the closest facet and the inscribed ball, whose
// projection is a disc of radius eps about the origin in every view; the numbers in a legend.
// Every number in the legend is the exact one (Quality); doubles only place pixels.
#pragma once
#include <string>

#include "exactgrasp/exact/quality.hpp"

namespace exactgrasp {

struct QualityDrawOptions {
  std::string title;       // the picture's first line (escaped when written)
  unsigned index_base = 0; // added to every contact number shown
};

// A complete SVG document (UTF-8, no external references) for `q = grasp_quality(set, grasp, params)`.
std::string draw_quality_svg(const ContactSet& set, const Grasp& grasp, const QualityParams& params, const Quality& q,
                             const QualityDrawOptions& options = {});

}  // namespace exactgrasp
