// exactgrasp quality --draw: the wrench space with the inscribed ball (verify/quality_draw.hpp).
#include "exactgrasp/verify/quality_draw.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <optional>
#include <vector>

#include "exactgrasp/verify/draw.hpp"

namespace exactgrasp {
namespace {

using P3d = std::array<double, 3>;

// A pixel coordinate, as draw.cpp writes them.
std::string px(double v) { return svg_number(v); }

// The pixel convex hull of 2-D points (Andrew's monotone chain), counter-clockwise: the outline
// drawn for a projection of the hull (pixels only: nothing is decided from it).
std::vector<std::array<double, 2>> outline(std::vector<std::array<double, 2>> p) {
  std::sort(p.begin(), p.end());
  p.erase(std::unique(p.begin(), p.end()), p.end());
  if (p.size() < 3) return p;
  const auto turn = [](const auto& o, const auto& a, const auto& b) {
    return (a[0] - o[0]) * (b[1] - o[1]) - (a[1] - o[1]) * (b[0] - o[0]);
  };
  std::vector<std::array<double, 2>> h(2 * p.size());
  std::size_t k = 0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    while (k >= 2 && turn(h[k - 2], h[k - 1], p[i]) <= 0) --k;
    h[k++] = p[i];
  }
  for (std::size_t i = p.size() - 1, t = k + 1; i-- > 0;) {
    while (k >= t && turn(h[k - 2], h[k - 1], p[i]) <= 0) --k;
    h[k++] = p[i];
  }
  h.resize(k - 1);
  return h;
}

constexpr double kPanel = 280;   // each view's square, pixels
constexpr double kGap = 20;
constexpr double kTop = 50;      // title lines above the views
constexpr double kWidth = 3 * kPanel + 4 * kGap;
const char* const kAxis[3] = {"f_x", "f_y", "\xcf\x84/\xcf\x81"};  // τ/ρ

}  // namespace

std::string draw_quality_svg(const ContactSet& set, const Grasp& grasp, const QualityParams& params, const Quality& q,
                             const QualityDrawOptions& options) {
  const std::vector<P3d> pts = quality_points_approx(set, grasp, params);
  double extent = 0;
  for (const auto& p : pts)
    for (double c : p) extent = std::max(extent, std::abs(c));
  if (!(extent > 0) || !std::isfinite(extent)) extent = 1;
  // One scale for the three views: the ball is a disc of the same radius in each.
  const double scale = (kPanel / 2 - 24) / extent;
  const double eps = Q((q.lower + q.upper) / 2).get_d();
  const std::string lower = fixed_decimal(q.lower, params.digits), upper = fixed_decimal(q.upper, params.digits);

  // The legend, every number exact.
  std::vector<std::string> legend;
  legend.push_back("metric eps_" + std::string(metric_name(params.metric)) + ", parameters " + quality_parameters_text(params));
  if (!q.fc) {
    legend.push_back("not force closure: the origin is not strictly inside the hull, eps = 0 (no ball)");
  } else {
    std::string e = q.eps ? "eps = " + q.eps->get_str() : std::string();
    if (q.rational) e += std::string(e.empty() ? "" : ", ") + "eps^2 = " + q.eps2.get_str();
    e += std::string(e.empty() ? "" : ", ") + "eps in [" + lower + ", " + upper + "]" +
         (q.rational ? "" : " (certified by exact algebraic comparisons)");
    legend.push_back(e);
    std::string f = "closest facet (red): " + quality_point_name(grasp, params.metric, q.facet[0], options.index_base) + ", " +
                    quality_point_name(grasp, params.metric, q.facet[1], options.index_base) + ", " +
                    quality_point_name(grasp, params.metric, q.facet[2], options.index_base);
    if (q.rational)
      f += " on the plane (" + q.normal.x.get_str() + ", " + q.normal.y.get_str() + ", " + q.normal.t.get_str() +
           ").w = " + q.offset.get_str();
    legend.push_back(f);
    if (params.metric == QualityMetric::Linf) legend.push_back("A, B, C in the views: the facet's three points, in that order");
    legend.push_back("green: the largest ball about the origin inside the hull (radius eps), in every view a disc of "
                     "radius eps = " + px(eps * scale) + " px;");
    legend.push_back("the green dot: where the ball touches the closest facet (eps along the facet's unit normal)");
  }
  legend.push_back("blue: the hull of the " + std::to_string(pts.size()) + " wrench points, projected; scale " +
                   px(scale) + " px per unit");

  const double height = kTop + kPanel + 24 + 18.0 * static_cast<double>(legend.size()) + 16;
  std::string s = "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n";
  s += "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" + px(kWidth) + "\" height=\"" + px(height) +
       "\" viewBox=\"0 0 " + px(kWidth) + " " + px(height) + "\" font-family=\"sans-serif\" font-size=\"12\">\n";
  s += "<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n";
  s += "<text x=\"" + px(kGap) + "\" y=\"22\" font-size=\"15\" font-weight=\"bold\">" + xml_escape(options.title) + "</text>\n";
  s += "<text x=\"" + px(kGap) + "\" y=\"40\" fill=\"#444\">the grasp wrench space (f_x, f_y, " + kAxis[2] +
       ") in three orthographic projections; origin at each view's centre</text>\n";

  // The facet's foot point: eps along the facet's unit normal (in doubles, for the dot only).
  std::optional<P3d> foot;
  if (q.fc) {
    const P3d &a = pts[q.facet[0]], &b = pts[q.facet[1]], &c = pts[q.facet[2]];
    const P3d u{b[0] - a[0], b[1] - a[1], b[2] - a[2]}, v{c[0] - a[0], c[1] - a[1], c[2] - a[2]};
    const P3d n{u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2], u[0] * v[1] - u[1] * v[0]};
    const double n2 = n[0] * n[0] + n[1] * n[1] + n[2] * n[2];
    if (n2 > 0) {
      const double h = (n[0] * a[0] + n[1] * a[1] + n[2] * a[2]) / n2;
      foot = P3d{h * n[0], h * n[1], h * n[2]};
    }
  }
  const int axes[3][2] = {{0, 1}, {0, 2}, {1, 2}};
  for (int v = 0; v < 3; ++v) {
    const int ax = axes[v][0], ay = axes[v][1];
    const double x0 = kGap + v * (kPanel + kGap), y0 = kTop;
    const double cx = x0 + kPanel / 2, cy = y0 + kPanel / 2;
    const auto X = [&](const P3d& p) { return cx + scale * p[static_cast<std::size_t>(ax)]; };
    const auto Y = [&](const P3d& p) { return cy - scale * p[static_cast<std::size_t>(ay)]; };
    s += "<g class=\"view\" id=\"view-" + std::to_string(v) + "\" data-axes=\"" + kAxis[ax] + " " + kAxis[ay] +
         "\" data-origin=\"" + px(cx) + " " + px(cy) + "\" data-scale=\"" + px(scale) + "\">\n";
    s += "<rect x=\"" + px(x0) + "\" y=\"" + px(y0) + "\" width=\"" + px(kPanel) + "\" height=\"" + px(kPanel) +
         "\" fill=\"none\" stroke=\"#ccc\"/>\n";
    s += "<line x1=\"" + px(x0) + "\" y1=\"" + px(cy) + "\" x2=\"" + px(x0 + kPanel) + "\" y2=\"" + px(cy) +
         "\" stroke=\"#bbb\" stroke-dasharray=\"3 3\"/>\n";
    s += "<line x1=\"" + px(cx) + "\" y1=\"" + px(y0) + "\" x2=\"" + px(cx) + "\" y2=\"" + px(y0 + kPanel) +
         "\" stroke=\"#bbb\" stroke-dasharray=\"3 3\"/>\n";
    s += "<text x=\"" + px(x0 + kPanel - 4) + "\" y=\"" + px(cy - 4) + "\" text-anchor=\"end\" fill=\"#666\">" + kAxis[ax] +
         "</text>\n";
    s += "<text x=\"" + px(cx + 4) + "\" y=\"" + px(y0 + 14) + "\" fill=\"#666\">" + kAxis[ay] + "</text>\n";
    std::vector<std::array<double, 2>> flat;
    for (const auto& p : pts) flat.push_back({X(p), Y(p)});
    std::string poly;
    for (const auto& p : outline(flat)) poly += (poly.empty() ? "" : " ") + px(p[0]) + "," + px(p[1]);
    s += "<polygon class=\"hull\" points=\"" + poly + "\" fill=\"#dbe8fb\" fill-opacity=\"0.7\" stroke=\"#3a6fc4\"/>\n";
    if (q.fc) {
      std::string tri;
      for (auto k : q.facet) tri += (tri.empty() ? "" : " ") + px(X(pts[k])) + "," + px(Y(pts[k]));
      s += "<polygon class=\"facet\" points=\"" + tri + "\" fill=\"#e33\" fill-opacity=\"0.35\" stroke=\"#c00\" stroke-width=\"1.5\"/>\n";
      s += "<circle class=\"ball\" cx=\"" + px(cx) + "\" cy=\"" + px(cy) + "\" r=\"" + px(eps * scale) +
           "\" fill=\"#3c3\" fill-opacity=\"0.25\" stroke=\"#080\" stroke-width=\"1.5\"/>\n";
      if (foot) {
        s += "<line x1=\"" + px(cx) + "\" y1=\"" + px(cy) + "\" x2=\"" + px(X(*foot)) + "\" y2=\"" + px(Y(*foot)) +
             "\" stroke=\"#080\"/>\n";
        s += "<circle class=\"foot\" cx=\"" + px(X(*foot)) + "\" cy=\"" + px(Y(*foot)) + "\" r=\"3\" fill=\"#080\"/>\n";
      }
    }
    for (std::size_t k = 0; k < pts.size(); ++k) {
      const bool on_facet = q.fc && std::find(q.facet.begin(), q.facet.end(), k) != q.facet.end();
      const std::string name = quality_point_name(grasp, params.metric, k, options.index_base);
      s += "<circle class=\"point\" data-name=\"" + xml_escape(name) + "\" cx=\"" + px(X(pts[k])) + "\" cy=\"" +
           px(Y(pts[k])) + "\" r=\"2.5\" fill=\"" + (on_facet ? "#c00" : "#1f4f9c") + "\"/>\n";
      // labels: every point by name for L1 (2 a contact); for Linf (3^m points, long names) the
      // facet's points only, as A, B, C (named in the legend)
      std::string label = name;
      if (params.metric == QualityMetric::Linf) {
        if (!on_facet) continue;
        label = std::string(1, static_cast<char>('A' + (std::find(q.facet.begin(), q.facet.end(), k) - q.facet.begin())));
      }
      s += "<text x=\"" + px(X(pts[k]) + 4) + "\" y=\"" + px(Y(pts[k]) - 4) + "\" font-size=\"10\" fill=\"" +
           (on_facet ? "#a00" : "#1f4f9c") + "\">" + xml_escape(label) + "</text>\n";
    }
    s += "<circle class=\"origin\" cx=\"" + px(cx) + "\" cy=\"" + px(cy) + "\" r=\"2\" fill=\"black\"/>\n</g>\n";
  }
  double y = kTop + kPanel + 24;
  s += "<g class=\"legend\">\n";
  for (const auto& line : legend) {
    s += "<text x=\"" + px(kGap) + "\" y=\"" + px(y) + "\">" + xml_escape(line) + "</text>\n";
    y += 18;
  }
  s += "</g>\n</svg>\n";
  return s;
}

}  // namespace exactgrasp
