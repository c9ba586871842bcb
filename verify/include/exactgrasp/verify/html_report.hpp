// `exactgrasp verify --html FILE`: the verification as one self-contained HTML page, for a person
// to open instead of reading the text report.
//
// The page embeds the JSON report (write_json_report, exactly what `verify --json` prints) and,
// per explained difference, its picture (draw_svg, inline) and its certificate line; its inline
// script renders them generically: every top-level count, every summary group (an array of
// {reason, count, text}, or a number) and every field of a difference, including ones this file
// does not know, so that new reasons and fields appear without changing it. No network, no
// external resource: inline CSS, JS and SVG only.
//
// The page honours a URL fragment (or query) `kind=K&reason=R&q=TEXT&sort=COLUMN&dir=asc|desc`:
// the table shows only matching rows and is sorted so; it writes its state back to the fragment.
#pragma once
#include <iosfwd>
#include <string>

#include "exactgrasp/verify/report_writer.hpp"

namespace exactgrasp {

struct HtmlOptions {
  // Added to the contact indices of the pictures and of the grasps by which the page finds each
  // difference's picture and certificate: the base the JSON report's `grasp` arrays use.
  unsigned index_base = 0;
  // One inline SVG for each of the first max_pictures explained differences (a picture of a set
  // of a hundred contacts is about 40 KB: a thousand of them make a page too heavy to open).
  std::size_t max_pictures = 200;
  bool certificates = true; // one certificate per explained difference
};

// The page for a finished verification (v.finish() called). Returns the summary.
ReasonSummary write_html_report(std::ostream& os, const Verification& v, const ReportOptions& opt,
                                const HtmlOptions& html = {});

}  // namespace exactgrasp
