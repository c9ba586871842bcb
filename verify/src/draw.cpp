#include "exactgrasp/verify/draw.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <set>
#include <string>
#include <vector>

namespace exactgrasp {
namespace {

std::string esc(const std::string& s) {
  std::string o;
  for (char c : s) {
    switch (c) {
      case '&': o += "&amp;"; break;
      case '<': o += "&lt;"; break;
      case '>': o += "&gt;"; break;
      case '"': o += "&quot;"; break;
      default:
        if (static_cast<unsigned char>(c) < 0x20) o += ' ';
        else o += c;
    }
  }
  return o;
}

// A caption line cut at spaces into lines of at most `width` characters (continuations indented),
// so that nothing runs off the picture. Counts UTF-8 characters, never splits one.
std::vector<std::string> wrap(const std::string& line, std::size_t width) {
  std::vector<std::string> out;
  std::string rest = line;
  const auto chars = [](const std::string& t, std::size_t end) {
    std::size_t n = 0;
    for (std::size_t k = 0; k < end && k < t.size(); ++k) n += (static_cast<unsigned char>(t[k]) & 0xC0) != 0x80;
    return n;
  };
  bool first = true;
  while (true) {
    const std::string prefix = first ? "" : "    ";
    const std::size_t room = width - prefix.size();
    if (chars(rest, rest.size()) <= room) {
      out.push_back(prefix + rest);
      return out;
    }
    // The last space within `room` characters; else the first space; else keep the line whole.
    std::size_t cut = std::string::npos;
    for (std::size_t k = 0; k < rest.size(); ++k)
      if (rest[k] == ' ') {
        if (chars(rest, k) <= room || cut == std::string::npos) cut = k;
        if (chars(rest, k) > room) break;
      }
    if (cut == std::string::npos || cut == 0) {
      out.push_back(prefix + rest);
      return out;
    }
    out.push_back(prefix + rest.substr(0, cut));
    rest = rest.substr(cut + 1);
    first = false;
  }
}

std::string num(double v) {
  char b[32];
  std::snprintf(b, sizeof b, "%.2f", v);
  return b;
}

// Characters per caption line at font-size 12 across the 800-pixel picture.
constexpr std::size_t kCaptionWidth = 118;

struct View {
  double minx, miny, scale, pad, height;
  double X(double x) const { return pad + (x - minx) * scale; }
  double Y(double y) const { return height - pad - (y - miny) * scale; }
};

struct P2 {
  double x, y;
};
P2 unit(const Vec2& v) {
  const double x = v.x.get_d(), y = v.y.get_d();
  const double n = std::hypot(x, y);
  return n > 0 ? P2{x / n, y / n} : P2{0, 0};
}

}  // namespace

std::string draw_svg(const ContactSet& set, const DrawOptions& opt) {
  const GraspExplanation* ex = opt.explanation;
  std::set<std::uint32_t> in_grasp;
  if (opt.grasp)
    for (auto c : *opt.grasp) in_grasp.insert(c);
  // Witness points (pivot of the separating plane, weakest pivot) in the plane.
  std::optional<P2> pivot;
  std::string pivot_label;
  if (ex && ex->plane && sgn(ex->plane->t) != 0) {
    pivot = P2{Q(-ex->plane->y / ex->plane->t).get_d(), Q(ex->plane->x / ex->plane->t).get_d()};
    pivot_label = "pivot of the separating plane";
  } else if (ex && ex->fc && sgn(ex->direction.t) != 0) {
    pivot = P2{Q(-ex->direction.y / ex->direction.t).get_d(), Q(ex->direction.x / ex->direction.t).get_d()};
    pivot_label = "weakest pivot";
  }
  double minx = 0, maxx = 1, miny = 0, maxy = 1;
  bool first = true;
  for (const auto& c : set.contacts) {
    const double x = c.p.x.get_d(), y = c.p.y.get_d();
    if (!std::isfinite(x) || !std::isfinite(y)) continue;
    if (first) minx = maxx = x, miny = maxy = y, first = false;
    minx = std::min(minx, x), maxx = std::max(maxx, x), miny = std::min(miny, y), maxy = std::max(maxy, y);
  }
  double span = std::max({maxx - minx, maxy - miny, 1e-9});
  if (pivot && std::isfinite(pivot->x) && std::isfinite(pivot->y) &&
      std::abs(pivot->x - (minx + maxx) / 2) < 2 * span && std::abs(pivot->y - (miny + maxy) / 2) < 2 * span) {
    minx = std::min(minx, pivot->x), maxx = std::max(maxx, pivot->x);
    miny = std::min(miny, pivot->y), maxy = std::max(maxy, pivot->y);
    span = std::max({maxx - minx, maxy - miny, 1e-9});
  }
  // Room for the cones around the points.
  const double L = 0.12 * span;
  minx -= 1.5 * L, maxx += 1.5 * L, miny -= 1.5 * L, maxy += 1.5 * L;
  span = std::max(maxx - minx, maxy - miny);
  const double size = 720, pad = 40;
  const View v{minx, miny, size / span, pad, size + 2 * pad};
  std::vector<std::string> caption;
  if (!opt.title.empty()) caption.push_back(opt.title);
  if (ex) {
    caption.push_back("reason " + ex->key + ": " + ex->reason);
    caption.push_back("margin " + ex->margin.get_str() + " (~" + to_decimal(ex->margin) + ")");
    for (const auto& d : ex->details) caption.push_back(d);
    for (const auto& c : ex->conditions) caption.push_back("condition " + c);
  }
  {
    std::vector<std::string> wrapped;
    for (const auto& line : caption)
      for (auto& part : wrap(line, kCaptionWidth)) wrapped.push_back(std::move(part));
    caption = std::move(wrapped);
  }
  const double W = size + 2 * pad;
  const double H = size + 2 * pad + 18.0 * static_cast<double>(caption.size()) + 10;
  std::string s;
  s += "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n";
  s += "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" + num(W) + "\" height=\"" + num(H) + "\" viewBox=\"0 0 " +
       num(W) + " " + num(H) + "\" font-family=\"sans-serif\" font-size=\"12\">\n";
  s += "<rect x=\"0\" y=\"0\" width=\"" + num(W) + "\" height=\"" + num(H) + "\" fill=\"white\"/>\n";
  s += "<clipPath id=\"view\"><rect x=\"0\" y=\"0\" width=\"" + num(W) + "\" height=\"" + num(size + 2 * pad) +
       "\"/></clipPath>\n";
  // Lines of action of the witness wrenches.
  const auto line_of = [&](std::uint32_t contact, bool right, const char* color, const std::string& label,
                           const char* dash) {
    const Contact& c = set.contacts[contact];
    const P2 d = unit(right ? c.right : c.left);
    const double x = c.p.x.get_d(), y = c.p.y.get_d(), far = 10 * span;
    s += "<line clip-path=\"url(#view)\" x1=\"" + num(v.X(x - far * d.x)) + "\" y1=\"" + num(v.Y(y - far * d.y)) +
         "\" x2=\"" + num(v.X(x + far * d.x)) + "\" y2=\"" + num(v.Y(y + far * d.y)) + "\" stroke=\"" + color +
         "\" stroke-width=\"1.5\" stroke-dasharray=\"" + dash + "\"><title>" + esc(label) + "</title></line>\n";
    // The label beside the edge, running away from the line's other labels at the same contact.
    const bool left = d.x < 0;
    s += "<text x=\"" + num(v.X(x + 1.3 * L * d.x) + (left ? -4 : 4)) + "\" y=\"" + num(v.Y(y + 1.3 * L * d.y) - 4) +
         "\" fill=\"" + color + "\"" + (left ? " text-anchor=\"end\"" : "") + ">" + esc(label) + "</text>\n";
  };
  if (ex && opt.grasp) {
    const Grasp& g = *opt.grasp;
    std::set<std::size_t> zero;
    for (const auto& t : ex->zero_dets) zero.insert(t.begin(), t.end());
    for (const auto& t : ex->parallel) zero.insert(t.begin(), t.end());
    const std::set<std::size_t> onp(ex->on_plane.begin(), ex->on_plane.end());
    for (std::size_t k : zero)
      if (!onp.count(k) && k / 2 < g.size()) line_of(g[k / 2], k % 2, "#d98200", wrench_name(g, k, opt.index_base), "6 3");
    for (std::size_t k : onp)
      if (k / 2 < g.size()) line_of(g[k / 2], k % 2, "#c00000", wrench_name(g, k, opt.index_base) + " (on the separating plane)", "8 4");
  }
  // Contacts and cones.
  for (std::size_t i = 0; i < set.size(); ++i) {
    const Contact& c = set.contacts[i];
    const double x = c.p.x.get_d(), y = c.p.y.get_d();
    const bool hi = in_grasp.count(static_cast<std::uint32_t>(i)) > 0;
    const P2 l = unit(c.left), r = unit(c.right);
    const char* fill = hi ? "#3a6ee8" : "#b0b0b0";
    if (std::abs(l.x - r.x) + std::abs(l.y - r.y) < 1e-12) {
      s += "<line x1=\"" + num(v.X(x)) + "\" y1=\"" + num(v.Y(y)) + "\" x2=\"" + num(v.X(x + L * l.x)) + "\" y2=\"" +
           num(v.Y(y + L * l.y)) + "\" stroke=\"" + fill + "\" stroke-width=\"2\"/>\n";
    } else {
      s += "<polygon points=\"" + num(v.X(x)) + "," + num(v.Y(y)) + " " + num(v.X(x + L * r.x)) + "," +
           num(v.Y(y + L * r.y)) + " " + num(v.X(x + L * l.x)) + "," + num(v.Y(y + L * l.y)) + "\" fill=\"" + fill +
           "\" fill-opacity=\"" + (hi ? "0.45" : "0.25") + "\" stroke=\"" + fill + "\"/>\n";
    }
    s += "<circle cx=\"" + num(v.X(x)) + "\" cy=\"" + num(v.Y(y)) + "\" r=\"" + (hi ? "4" : "3") + "\" fill=\"" +
         (hi ? "#1c3f99" : "#404040") + "\"><title>contact " + std::to_string(i + opt.index_base) + " at (" + esc(c.p.x.get_str()) +
         ", " + esc(c.p.y.get_str()) + ")</title></circle>\n";
    std::string label = std::to_string(i + opt.index_base) + (c.id.empty() ? "" : " (" + c.id + ")");
    s += "<text x=\"" + num(v.X(x) - 6 - 7.0 * static_cast<double>(label.size()) * (l.x + r.x > 0 ? 1 : 0)) +
         "\" y=\"" + num(v.Y(y) + (l.y + r.y > 0 ? 16 : -8)) + "\"" + (hi ? " font-weight=\"bold\"" : "") + ">" +
         esc(label) + "</text>\n";
  }
  if (pivot && std::isfinite(pivot->x) && std::isfinite(pivot->y)) {
    const double px = v.X(pivot->x), py = v.Y(pivot->y);
    const char* col = pivot_label == "weakest pivot" ? "#1a8f2a" : "#c00000";
    s += "<g clip-path=\"url(#view)\"><circle cx=\"" + num(px) + "\" cy=\"" + num(py) + "\" r=\"6\" fill=\"none\" stroke=\"" +
         col + "\" stroke-width=\"2\"/><line x1=\"" + num(px - 9) + "\" y1=\"" + num(py) + "\" x2=\"" + num(px + 9) +
         "\" y2=\"" + num(py) + "\" stroke=\"" + col + "\"/><line x1=\"" + num(px) + "\" y1=\"" + num(py - 9) +
         "\" x2=\"" + num(px) + "\" y2=\"" + num(py + 9) + "\" stroke=\"" + col + "\"/><text x=\"" + num(px + 10) +
         "\" y=\"" + num(py - 10) + "\" fill=\"" + col + "\">" + esc(pivot_label) + "</text></g>\n";
  } else if (ex && ex->plane && sgn(ex->plane->t) == 0) {
    const P2 d = unit({ex->plane->x, ex->plane->y});
    const double cx = W / 2, cy = pad + size / 2;
    s += "<line x1=\"" + num(cx) + "\" y1=\"" + num(cy) + "\" x2=\"" + num(cx + 80 * d.x) + "\" y2=\"" +
         num(cy - 80 * d.y) + "\" stroke=\"#c00000\" stroke-width=\"3\"/><text x=\"" + num(cx + 85 * d.x) + "\" y=\"" +
         num(cy - 85 * d.y) + "\" fill=\"#c00000\">free sliding direction</text>\n";
  }
  double ty = size + 2 * pad + 14;
  for (const auto& line : caption) {
    // SVG collapses leading spaces: a continuation is indented by its position instead.
    const bool continued = line.rfind("    ", 0) == 0;
    s += "<text class=\"caption\" x=\"" + std::string(continued ? "30" : "10") + "\" y=\"" + num(ty) + "\">" +
         esc(continued ? line.substr(4) : line) + "</text>\n";
    ty += 18;
  }
  s += "</svg>\n";
  return s;
}

}  // namespace exactgrasp
