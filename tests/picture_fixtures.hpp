// Contact sets for the picture tests (test_draw, test_html_report), as contact-file text.
#pragma once
#include <string>

namespace picture_fixtures {

// A 1 x 0.6 box sampled on a 0.1 grid (issue 12's case), inward normals, mu = 1/2. Contact order:
// bottom x = 0.1..0.9 and top alternating (0..17), then left and right y = 0.1..0.5 (18..27).
inline std::string grid_box_text() {
  std::string t;
  for (int i = 1; i <= 9; ++i) {
    t += "0." + std::to_string(i) + " 0 0 1 1/2\n";
    t += "0." + std::to_string(i) + " 0.6 0 -1 1/2\n";
  }
  for (int j = 1; j <= 5; ++j) {
    t += "0 0." + std::to_string(j) + " 1 0 1/2\n";
    t += "1 0." + std::to_string(j) + " -1 0 1/2\n";
  }
  return t;
}

}  // namespace picture_fixtures
