#include "exactgrasp/verify/draw.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <set>
#include <string>
#include <vector>

#include "exactgrasp/exact/oracle.hpp"
#include "exactgrasp/exact/reader.hpp"

namespace exactgrasp {
std::string svg_number(double v) {
  if (!std::isfinite(v)) v = 0;
  v = std::clamp(v, -1e6, 1e6);
  char b[32];
  std::snprintf(b, sizeof b, "%.2f", v);
  return b;
}

namespace {

std::string esc(const std::string& s) { return xml_escape(s); }

std::size_t utf8_chars(const std::string& t, std::size_t end = std::string::npos) {
  std::size_t n = 0;
  for (std::size_t k = 0; k < end && k < t.size(); ++k) n += (static_cast<unsigned char>(t[k]) & 0xC0) != 0x80;
  return n;
}

// Advance widths of DejaVu Sans, Debian's sans-serif (wider than Helvetica or Liberation Sans),
// in thousandths of the font size, of ' ' .. '~' (measured in Chromium, rounded up).
constexpr std::array<unsigned short, 95> kAdvance = {
    318, 401, 460, 838, 637, 951, 780, 275, 391, 391, 500, 838, 318, 361, 318, 337, 637, 637, 637,  637,
    637, 637, 637, 637, 637, 637, 337, 337, 838, 838, 838, 531, 1000, 685, 687, 699, 771, 632, 576, 775,
    752, 295, 295, 656, 558, 863, 749, 788, 604, 788, 695, 635, 611, 732, 685, 989, 686, 611, 686, 391,
    337, 391, 838, 500, 500, 613, 635, 550, 635, 616, 353, 635, 634, 278, 278, 580, 278, 975, 634, 612,
    635, 635, 412, 521, 393, 634, 592, 818, 592, 592, 525, 637, 337, 637, 838};
// The advance of the character starting at t[k] (0 for a UTF-8 continuation byte): the table's
// for ASCII (a control character is drawn as a space), a wider one than any glyph of the
// project's texts (λ, Σ, −, ·, —, ≥, U+FFFD) for the rest.
unsigned advance(const std::string& t, std::size_t k) {
  const auto c = static_cast<unsigned char>(t[k]);
  if ((c & 0xC0U) == 0x80U) return 0;
  if (c < 0x20U) return kAdvance[0];
  return c < 0x7FU ? kAdvance[c - 0x20U] : 1050;
}

// The estimated width in pixels of text at font size `size`.
double text_px(const std::string& t, double size) {
  double w = 0;
  for (std::size_t k = 0; k < t.size(); ++k) w += advance(t, k);
  return w * size / 1000;
}

// A caption or legend line cut into lines at most `room` pixels wide at font size `size` (a
// continuation, marked by 4 leading spaces, has `indent` pixels less): at the last space that
// fits; a word wider than a line by itself (a number of many digits) is cut where it fills the
// line. Never splits a UTF-8 character; takes time linear in the line.
std::vector<std::string> wrap(const std::string& line, double room, double indent, double size) {
  std::vector<std::string> out;
  std::size_t at = 0;
  while (true) {
    const double avail = (out.empty() ? room : room - indent) * 1000 / size;  // in thousandths
    const std::string prefix = out.empty() ? "" : "    ";
    double w = 0;
    std::size_t k = at, space = std::string::npos, fill = at;
    for (; k < line.size(); ++k) {
      if (line[k] == ' ') space = k;  // what comes before it fits
      const unsigned a = advance(line, k);
      if (a && w + a > avail) break;
      if (a) fill = k;  // a character starts here and fits
      w += a;
    }
    if (k == line.size()) {
      out.push_back(prefix + line.substr(at));
      return out;
    }
    // The last space that fits, unless the word after it would not fit on a line of its own
    // either: then the line is filled up to the character that does not fit (at least one).
    std::size_t cut = space != std::string::npos && space > at ? space : at;
    if (cut != at) {
      double word = 0;
      for (std::size_t j = space + 1; j < line.size() && line[j] != ' ' && word <= (room - indent) * 1000 / size; ++j)
        word += advance(line, j);
      if (word > (room - indent) * 1000 / size) cut = at;
    }
    if (cut == at) {
      cut = fill + 1;
      while (cut < line.size() && advance(line, cut) == 0) ++cut;
    }
    out.push_back(prefix + line.substr(at, cut - at));
    at = cut < line.size() && line[cut] == ' ' ? cut + 1 : cut;
  }
}

std::string num(double v) { return svg_number(v); }

// Picture layout (pixels): the view on the left, a column for overview, legend and scale.
constexpr double kWidth = 800, kViewW = 620, kViewMaxH = 600, kMargin = 64;
constexpr double kSideX = 634, kSideW = 158;
// The caption (font-size 12) starts at x = 10, its continuations at 30; the legend's text
// (font-size 11) at kSideX + 24. Both end 6 pixels before the picture's right edge.
constexpr double kCaptionX = 10, kCaptionIndent = 20, kLegendX = kSideX + 24, kRightPad = 6;
// At most this many lines per caption entry: a 100,000-digit margin is cut, saying so.
constexpr std::size_t kCaptionMaxLines = 12;
// Estimated text extents at font-size 12 (DejaVu Sans / Helvetica-like: digits 7.6 px, letters
// narrower on average): used to keep labels apart.
constexpr double kCharW = 7.4, kBoldCharW = 8.2;

struct P2 {
  double x = 0, y = 0;
};
bool finite(const P2& p) { return std::isfinite(p.x) && std::isfinite(p.y); }
P2 unit(double x, double y) {
  const double n = std::hypot(x, y);
  return n > 0 && std::isfinite(n) ? P2{x / n, y / n} : P2{0, 0};
}
P2 unit(const Vec2& v) {
  // Scale first, so that huge or tiny exact components keep their direction in double.
  const double x = v.x.get_d(), y = v.y.get_d();
  if (std::isfinite(x) && std::isfinite(y) && (x != 0 || y != 0)) return unit(x, y);
  const Q m = sgn(v.x) * v.x > sgn(v.y) * v.y ? Q(sgn(v.x) * v.x) : Q(sgn(v.y) * v.y);
  if (sgn(m) == 0) return {0, 0};
  return unit(Q(v.x / m).get_d(), Q(v.y / m).get_d());
}

struct Box {
  double x0, y0, x1, y1;
};
bool overlap(const Box& a, const Box& b) { return a.x0 < b.x1 && b.x0 < a.x1 && a.y0 < b.y1 && b.y0 < a.y1; }
bool inside(const Box& a, const Box& area) {
  return a.x0 >= area.x0 && a.y0 >= area.y0 && a.x1 <= area.x1 && a.y1 <= area.y1;
}
double text_width(const std::string& s, bool bold) {
  return static_cast<double>(utf8_chars(s)) * (bold ? kBoldCharW : kCharW);
}
// The box of a label whose text starts at x with baseline y (font-size 12).
Box text_box(double x, double y, const std::string& s, bool bold) {
  return {x - 1, y - 10, x + text_width(s, bold) + 1, y + 3};
}

// Greedy label placement: each label takes the first candidate position whose box lies in the
// area and overlaps no box taken before (labels, contact dots, markers). The boxes are kept in a
// grid of 32-pixel cells, so that a candidate is compared only with the boxes of the cells it
// touches: first the labels placed (which do not overlap each other, so a cell holds a few), then
// the obstacles, the latest first, each distinct box once (thousands of co-located contacts are
// one box). Placement stays near-linear in the number of labels, with the same result as
// comparing every candidate with every box.
class LabelPlacer {
 public:
  explicit LabelPlacer(Box area)
      : area_(area), cols_(cells(area.x1 - area.x0)), rows_(cells(area.y1 - area.y0)), grid_(cols_ * rows_) {}
  void block(const Box& b) {
    if (blocked_.insert({b.x0, b.y0, b.x1, b.y1}).second) add(b, false);
  }
  // Candidates are box centres; returns the text's start and baseline.
  std::optional<P2> place(const std::vector<P2>& centres, const std::string& text, bool bold) {
    const double w = text_width(text, bold) + 2;
    for (const P2& c : centres) {
      if (!finite(c)) continue;
      const P2 at{c.x - w / 2 + 1, c.y + 3.5};
      const Box b = text_box(at.x, at.y, text, bold);
      if (!inside(b, area_) || taken(b)) continue;
      add(b, true);
      return at;
    }
    return std::nullopt;
  }
  // Centres around point p at growing distances, the directions nearest `prefer` first.
  static std::vector<P2> around(const P2& p, const P2& prefer, const std::string& text, bool bold,
                                std::initializer_list<double> radii) {
    const double w = text_width(text, bold) + 2, h = 13;
    std::vector<std::pair<double, P2>> dirs;
    for (int k = 0; k < 16; ++k) {
      const double a = k * 3.14159265358979323846 / 8;
      const P2 u{std::cos(a), std::sin(a)};
      dirs.push_back({-(u.x * prefer.x + u.y * prefer.y), u});
    }
    std::stable_sort(dirs.begin(), dirs.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
    std::vector<P2> out;
    for (double r : radii)
      for (const auto& [score, u] : dirs) {
        (void)score;
        // The box's extent along u, so that its nearest point is about r from p.
        const double ext = std::abs(u.x) * w / 2 + std::abs(u.y) * h / 2;
        out.push_back({p.x + (r + ext) * u.x, p.y + (r + ext) * u.y});
      }
    return out;
  }

 private:
  static constexpr double kCell = 32;
  static std::size_t cells(double extent) {
    return std::isfinite(extent) && extent > kCell ? static_cast<std::size_t>(std::ceil(extent / kCell)) : 1;
  }
  // The grid cell of a coordinate (clamped to the grid: boxes beyond the area share its border).
  static std::size_t cell(double v, double origin, std::size_t count) {
    const double k = std::floor((v - origin) / kCell);
    if (!(k > 0)) return 0;  // NaN too
    return k >= static_cast<double>(count - 1) ? count - 1 : static_cast<std::size_t>(k);
  }
  // Calls f(cell) for every cell the box touches.
  template <class F>
  void for_cells(const Box& b, F&& f) {
    const std::size_t c0 = cell(b.x0, area_.x0, cols_), c1 = cell(b.x1, area_.x0, cols_);
    const std::size_t r0 = cell(b.y0, area_.y0, rows_), r1 = cell(b.y1, area_.y0, rows_);
    for (std::size_t r = r0; r <= r1; ++r)
      for (std::size_t c = c0; c <= c1; ++c) f(grid_[r * cols_ + c]);
  }
  struct Cell {
    std::vector<std::size_t> labels, obstacles;  // the boxes touching the cell
  };
  void add(const Box& b, bool label) {
    const std::size_t k = boxes_.size();
    boxes_.push_back(b);
    for_cells(b, [&](Cell& in) { (label ? in.labels : in.obstacles).push_back(k); });
  }
  // Whether b overlaps a box taken: two overlapping boxes share a point, hence a cell.
  bool taken(const Box& b) {
    bool hit = false;
    const auto scan = [&](const std::vector<std::size_t>& in) {
      for (auto k = in.rbegin(); k != in.rend() && !hit; ++k) hit = overlap(boxes_[*k], b);
    };
    for_cells(b, [&](const Cell& in) { scan(in.labels); });
    for_cells(b, [&](const Cell& in) { scan(in.obstacles); });
    return hit;
  }

  Box area_;
  std::size_t cols_, rows_;
  std::vector<Cell> grid_;
  std::vector<Box> boxes_;
  std::set<std::array<double, 4>> blocked_;  // the obstacles, each once
};

// The part of the line p + t d (t real) inside the rectangle, if any (Liang–Barsky).
std::optional<std::pair<P2, P2>> clip_line(const P2& p, const P2& d, const Box& r) {
  double t0 = -1e300, t1 = 1e300;
  const double ps[4] = {-d.x, d.x, -d.y, d.y};
  const double qs[4] = {p.x - r.x0, r.x1 - p.x, p.y - r.y0, r.y1 - p.y};
  for (int k = 0; k < 4; ++k) {
    if (ps[k] == 0) {
      if (qs[k] < 0) return std::nullopt;
      continue;
    }
    const double t = qs[k] / ps[k];
    if (ps[k] < 0) t0 = std::max(t0, t);
    else t1 = std::min(t1, t);
  }
  if (!(t0 < t1)) return std::nullopt;
  return std::make_pair(P2{p.x + t0 * d.x, p.y + t0 * d.y}, P2{p.x + t1 * d.x, p.y + t1 * d.y});
}

// A convex polygon cut to a rectangle (Sutherland–Hodgman).
std::vector<P2> clip_polygon(std::vector<P2> poly, const Box& r) {
  const auto cut = [&](auto inside_f, auto cross_f) {
    std::vector<P2> out;
    for (std::size_t k = 0; k < poly.size(); ++k) {
      const P2 a = poly[k], b = poly[(k + 1) % poly.size()];
      const bool ia = inside_f(a), ib = inside_f(b);
      if (ia) out.push_back(a);
      if (ia != ib) out.push_back(cross_f(a, b));
    }
    poly = std::move(out);
  };
  const auto at_x = [](double x) {
    return [x](const P2& a, const P2& b) { return P2{x, a.y + (b.y - a.y) * (x - a.x) / (b.x - a.x)}; };
  };
  const auto at_y = [](double y) {
    return [y](const P2& a, const P2& b) { return P2{a.x + (b.x - a.x) * (y - a.y) / (b.y - a.y), y}; };
  };
  cut([&](const P2& a) { return a.x >= r.x0; }, at_x(r.x0));
  cut([&](const P2& a) { return a.x <= r.x1; }, at_x(r.x1));
  cut([&](const P2& a) { return a.y >= r.y0; }, at_y(r.y0));
  cut([&](const P2& a) { return a.y <= r.y1; }, at_y(r.y1));
  return poly;
}

// Convex hull (Andrew's monotone chain), counter-clockwise.
std::vector<P2> hull(std::vector<P2> p) {
  std::sort(p.begin(), p.end(), [](const P2& a, const P2& b) { return a.x != b.x ? a.x < b.x : a.y < b.y; });
  p.erase(std::unique(p.begin(), p.end(), [](const P2& a, const P2& b) { return a.x == b.x && a.y == b.y; }),
          p.end());
  if (p.size() < 3) return p;
  std::vector<P2> h(2 * p.size());
  std::size_t k = 0;
  const auto turn = [](const P2& o, const P2& a, const P2& b) {
    return (a.x - o.x) * (b.y - o.y) - (a.y - o.y) * (b.x - o.x);
  };
  for (std::size_t i = 0; i < p.size(); ++i) {
    while (k >= 2 && turn(h[k - 2], h[k - 1], p[i]) <= 0) --k;
    h[k++] = p[i];
  }
  for (std::size_t i = p.size() - 1, t = k + 1; i > 0; --i) {
    while (k >= t && turn(h[k - 2], h[k - 1], p[i - 1]) <= 0) --k;
    h[k++] = p[i - 1];
  }
  h.resize(k - 1);
  return h;
}

// 1, 2 or 5 times a power of ten, at most v.
double nice_below(double v) {
  const double e = std::pow(10.0, std::floor(std::log10(v)));
  for (double m : {5.0, 2.0, 1.0})
    if (m * e <= v) return m * e;
  return e;
}

std::string short_num(double v) {
  char b[32];
  std::snprintf(b, sizeof b, "%.4g", v);
  return b;
}
// An exact rational as written, or its decimal when long.
std::string short_q(const Q& q) {
  const std::string s = q.get_str();
  return s.size() <= 12 ? s : "~" + to_decimal(q, 4);
}

const char* const kGrasp = "#1c3f99";
const char* const kGraspFill = "#3a6ee8";
const char* const kPlane = "#c00000";
const char* const kZero = "#d98200";
const char* const kForce = "#1a8f2a";

// A label with a white halo, so that it stays legible over lines.
std::string label_text(const P2& at, const std::string& text, const char* color, bool bold, const char* extra = "") {
  return "<text class=\"label\" x=\"" + num(at.x) + "\" y=\"" + num(at.y) + "\" fill=\"" + color +
         "\" stroke=\"white\" stroke-width=\"3\" paint-order=\"stroke\"" + (bold ? " font-weight=\"bold\"" : "") +
         extra + ">" + esc(text) + "</text>\n";
}

std::string arrow(const P2& a, const P2& b, const char* color, double width, const std::string& title) {
  const P2 u = unit(b.x - a.x, b.y - a.y);
  const P2 n{-u.y, u.x};
  const double head = std::min(9.0, 0.5 * std::hypot(b.x - a.x, b.y - a.y));
  const P2 h1{b.x - head * u.x + 0.45 * head * n.x, b.y - head * u.y + 0.45 * head * n.y};
  const P2 h2{b.x - head * u.x - 0.45 * head * n.x, b.y - head * u.y - 0.45 * head * n.y};
  std::string s = "<g><title>" + esc(title) + "</title><line x1=\"" + num(a.x) + "\" y1=\"" + num(a.y) +
                  "\" x2=\"" + num(b.x - 0.6 * head * u.x) + "\" y2=\"" + num(b.y - 0.6 * head * u.y) +
                  "\" stroke=\"" + color + "\" stroke-width=\"" + num(width) + "\"/>";
  s += "<polygon points=\"" + num(b.x) + "," + num(b.y) + " " + num(h1.x) + "," + num(h1.y) + " " + num(h2.x) + "," +
       num(h2.y) + "\" fill=\"" + color + "\"/></g>\n";
  return s;
}

// The caption under the view (DrawOptions::caption): the title, the explanation's reason, margin,
// details and conditions, each wrapped to the picture's width; a line longer than
// kCaptionMaxLines wrapped lines is cut there and says how long it was.
std::vector<std::string> caption_lines(const DrawOptions& opt, const GraspExplanation* ex) {
  std::vector<std::string> caption;
  if (!opt.caption) return caption;
  if (!opt.title.empty()) caption.push_back(opt.title);
  if (ex) {
    caption.push_back("reason " + ex->key + ": " + ex->reason);
    caption.push_back("margin " + ex->margin.get_str() + " (~" + to_decimal(ex->margin) + ")");
    for (const auto& d : ex->details) caption.push_back(d);
    for (const auto& c : ex->conditions) caption.push_back("condition " + c);
  }
  std::vector<std::string> wrapped;
  const double room = kWidth - kRightPad - kCaptionX;
  for (const auto& line : caption) {
    std::vector<std::string> parts = wrap(line, room, kCaptionIndent, 12);
    if (parts.size() > kCaptionMaxLines) {
      // The first lines, the last one shortened to make room for saying that it was cut.
      const std::string note = " ... (cut: " + std::to_string(utf8_chars(line)) + " characters in all)";
      std::string last = parts[kCaptionMaxLines - 1].substr(4);  // a continuation, without its mark
      while (!last.empty() && text_px(last + note, 12) > room - kCaptionIndent)
        while (!last.empty()) {  // one UTF-8 character off the end: its continuation bytes, its lead
          const auto c = static_cast<unsigned char>(last.back());
          last.pop_back();
          if ((c & 0xC0U) != 0x80U) break;
        }
      parts.resize(kCaptionMaxLines);
      parts.back() = "    " + last + note;
    }
    for (auto& part : parts) wrapped.push_back(std::move(part));
  }
  return wrapped;
}

// The part of the plane the view shows, in offsets: the bounding box of `focus` (its finite
// points), at least 0.4 of its span in each direction (coincident contacts: a tenth of the whole
// set's extent, else 1), grown to hold the pivot and the balance point when they lie within a
// span of it.
struct Frame {
  double cx, cy, w, h;  // centre and size
};

Frame frame_of(const std::vector<P2>& focus, const std::vector<P2>& absolute, const std::optional<P2>& pivot,
               const std::optional<P2>& balance) {
  Box f{0, 0, 0, 0};
  bool have = false;
  for (const P2& p : focus) {
    if (!finite(p)) continue;
    if (!have) f = {p.x, p.y, p.x, p.y}, have = true;
    f = {std::min(f.x0, p.x), std::min(f.y0, p.y), std::max(f.x1, p.x), std::max(f.y1, p.y)};
  }
  double span = std::max(f.x1 - f.x0, f.y1 - f.y0);
  if (!(span > 0) || !std::isfinite(span)) {
    // Coincident contacts: a tenth of the whole set, else 1.
    double lo = 0, hi = 0;
    bool any = false;
    for (const P2& p : absolute)
      if (finite(p)) {
        lo = any ? std::min({lo, p.x, p.y}) : std::min(p.x, p.y);
        hi = any ? std::max({hi, p.x, p.y}) : std::max(p.x, p.y);
        any = true;
      }
    span = hi - lo > 0 && std::isfinite(hi - lo) ? 0.1 * (hi - lo) : 1.0;
  }
  const auto include_if_near = [&](const std::optional<P2>& w) {
    if (!w || !finite(*w)) return;
    const double dx = std::max({f.x0 - w->x, w->x - f.x1, 0.0}), dy = std::max({f.y0 - w->y, w->y - f.y1, 0.0});
    if (std::max(dx, dy) > span) return;
    f = {std::min(f.x0, w->x), std::min(f.y0, w->y), std::max(f.x1, w->x), std::max(f.y1, w->y)};
    span = std::max({span, f.x1 - f.x0, f.y1 - f.y0});
  };
  include_if_near(pivot);
  include_if_near(balance);
  return {(f.x0 + f.x1) / 2, (f.y0 + f.y1) / 2, std::max(f.x1 - f.x0, 0.4 * span), std::max(f.y1 - f.y0, 0.4 * span)};
}

// ---- The witness: what the picture shows of the verdict ----
// Not FC with v_t ≠ 0: the pivot (−v_y/v_t, v_x/v_t) of the separating plane v and its sense of
// turning; v_t = 0: the free sliding direction. FC: the certificate's contact forces
// F = λ_l e_l + λ_r e_r and where two of their lines of action meet (the balance point).
// Points are offsets from `ref` (exact, then in double).
struct Witness {
  std::optional<P2> pivot;   // not FC, v_t != 0
  int turn_sense = 0;        // +1 counter-clockwise, -1 clockwise
  std::optional<P2> slide;   // not FC, v_t = 0: the free direction
  std::vector<Vec2> forces;  // FC: F_i per grasp contact
  std::optional<P2> balance;  // FC: where the lines of action meet
  std::string pivot_text, balance_text;
};

Witness witness_of(const ContactSet& set, const Grasp& grasp, const GraspExplanation* ex, const DrawOptions& opt,
                   const Vec2& ref) {
  const auto offset = [&](const Q& x, const Q& y) { return P2{Q(x - ref.x).get_d(), Q(y - ref.y).get_d()}; };
  Witness w;
  std::optional<P2>& pivot = w.pivot;
  int& turn_sense = w.turn_sense;
  std::optional<P2>& slide = w.slide;
  std::vector<Vec2>& forces = w.forces;
  std::optional<P2>& balance = w.balance;
  std::string &pivot_text = w.pivot_text, &balance_text = w.balance_text;
  if (ex && ex->plane) {
    const Wrench& v = *ex->plane;
    if (sgn(v.t) != 0) {
      const Q qx = -v.y / v.t, qy = v.x / v.t;
      pivot = offset(qx, qy);
      turn_sense = sgn(v.t);
      pivot_text = "(" + short_q(qx) + ", " + short_q(qy) + ")";
    } else {
      slide = unit(Vec2{v.x, v.y});
    }
  } else if (ex && ex->fc) {
    const Certificate cert = opt.certificate && opt.certificate->fc ? *opt.certificate : certify(set, grasp);
    if (cert.fc && cert.lambda.size() == 2 * grasp.size()) {
      for (std::size_t k = 0; k < grasp.size(); ++k) {
        const Contact& c = set.contacts[grasp[k]];
        forces.push_back({cert.lambda[2 * k] * c.left.x + cert.lambda[2 * k + 1] * c.right.x,
                          cert.lambda[2 * k] * c.left.y + cert.lambda[2 * k + 1] * c.right.y});
      }
      // The lines of action p_a + t F_a and p_b + s F_b meet at t = (p_b - p_a) x F_b / (F_a x F_b).
      for (std::size_t a = 0; a < grasp.size() && !balance; ++a)
        for (std::size_t b = a + 1; b < grasp.size() && !balance; ++b) {
          const Q den = cross(forces[a], forces[b]);
          if (sgn(den) == 0) continue;
          const Vec2& pa = set.contacts[grasp[a]].p;
          const Vec2& pb = set.contacts[grasp[b]].p;
          const Q t = cross(Vec2{pb.x - pa.x, pb.y - pa.y}, forces[b]) / den;
          const Q bx = pa.x + t * forces[a].x, by = pa.y + t * forces[a].y;
          balance = offset(bx, by);
          balance_text = "(" + short_q(bx) + ", " + short_q(by) + ")";
        }
    }
  }
  return w;
}

}  // namespace

std::string xml_escape(const std::string& s) {
  const std::string u = valid_utf8(s);
  std::string o;
  for (std::size_t k = 0; k < u.size(); ++k) {
    const char c = u[k];
    switch (c) {
      case '&': o += "&amp;"; break;
      case '<': o += "&lt;"; break;
      case '>': o += "&gt;"; break;
      case '"': o += "&quot;"; break;
      default:
        if (static_cast<unsigned char>(c) < 0x20) {
          o += ' ';
        } else if (c == '\xEF' && k + 2 < u.size() && u[k + 1] == '\xBF' && (u[k + 2] == '\xBE' || u[k + 2] == '\xBF')) {
          o += "\xEF\xBF\xBD";  // U+FFFE and U+FFFF are not XML characters
          k += 2;
        } else {
          o += c;
        }
    }
  }
  return o;
}

std::string draw_svg(const ContactSet& set, const DrawOptions& opt) {
  const std::size_t n = set.size();
  const std::string& id = opt.id;
  const auto index_text = [&](std::uint32_t c) { return std::to_string(static_cast<std::uint64_t>(c) + opt.index_base); };
  Grasp grasp;
  if (opt.grasp && std::all_of(opt.grasp->begin(), opt.grasp->end(), [&](std::uint32_t c) { return c < n; }))
    grasp = *opt.grasp;
  const GraspExplanation* ex = grasp.empty() ? nullptr : opt.explanation;
  const std::set<std::uint32_t> in_grasp(grasp.begin(), grasp.end());
  const auto wname = [&](std::size_t k) {
    return "w_" + index_text(grasp[k / 2]) + (k % 2 ? "r" : "l");
  };

  // ---- Positions relative to a reference point, exactly, then in double ----
  const Vec2 ref = grasp.empty() ? (n ? set.contacts[0].p : Vec2{}) : set.contacts[grasp[0]].p;
  const double refx = ref.x.get_d(), refy = ref.y.get_d();
  const auto offset = [&](const Q& x, const Q& y) { return P2{Q(x - ref.x).get_d(), Q(y - ref.y).get_d()}; };
  std::vector<P2> absolute(n);  // for the overview and the hull (double, possibly not finite)
  for (std::size_t i = 0; i < n; ++i) absolute[i] = {set.contacts[i].p.x.get_d(), set.contacts[i].p.y.get_d()};

  // ---- The witness ----
  const Witness witness = witness_of(set, grasp, ex, opt, ref);
  const std::optional<P2>& pivot = witness.pivot;
  const int turn_sense = witness.turn_sense;
  const std::optional<P2>& slide = witness.slide;
  const std::vector<Vec2>& forces = witness.forces;
  const std::optional<P2>& balance = witness.balance;
  const std::string &pivot_text = witness.pivot_text, &balance_text = witness.balance_text;

  // ---- The frame: the grasp's contacts (all contacts without a grasp), the witness if near ----
  std::vector<P2> focus;
  if (!grasp.empty())
    for (auto c : grasp) focus.push_back(offset(set.contacts[c].p.x, set.contacts[c].p.y));
  else
    for (std::size_t i = 0; i < n; ++i) focus.push_back(offset(set.contacts[i].p.x, set.contacts[i].p.y));
  const Frame frame = frame_of(focus, absolute, pivot, balance);
  const double fw = frame.w, fh = frame.h, fcx = frame.cx, fcy = frame.cy;

  // ---- The side column's contents (its height bounds the view's) ----
  const bool fc_witness = !forces.empty();
  std::vector<std::pair<std::string, std::string>> legend;  // (symbol kind, text)
  double scale = std::min((kViewW - 2 * kMargin) / fw, (kViewMaxH - 2 * kMargin) / fh);
  if (!(scale > 0) || !std::isfinite(scale)) scale = 1;
  // View in offsets, for the context and the overview.
  const double half_w = kViewW / 2 / scale;
  std::set<std::size_t> on_plane, zero;
  if (ex) {
    for (const auto& t : ex->zero_dets) zero.insert(t.begin(), t.end());
    for (const auto& t : ex->parallel) zero.insert(t.begin(), t.end());
    on_plane.insert(ex->on_plane.begin(), ex->on_plane.end());
    for (std::size_t k : on_plane) zero.erase(k);
  }
  if (!grasp.empty()) {
    std::string g;
    for (auto c : grasp) g += " " + index_text(c);
    legend.push_back({"grasp", "grasp contacts" + g + " and their friction cones"});
  }
  legend.push_back({"faint", grasp.empty() ? "contacts, their friction cones and their hull"
                                           : "other contacts in the view, and the hull of all contacts"});
  if (!on_plane.empty()) legend.push_back({"plane", "cone edge lines on the separating plane"});
  if (!zero.empty()) legend.push_back({"zero", "cone edge lines of an exact zero determinant"});
  if (pivot)
    legend.push_back({"pivot", "pivot " + pivot_text + ": every cone edge turns the object " +
                                   (turn_sense > 0 ? "counter-clockwise" : "clockwise") +
                                   " about it or passes through it: not force closure"});
  if (slide) legend.push_back({"slide", "no cone edge resists sliding this way: not force closure"});
  if (fc_witness) {
    legend.push_back({"force", "contact forces F = λl el + λr er inside the cones (the certificate)"});
    legend.push_back({"action", "their lines of action"});
    if (balance)
      legend.push_back({"balance", "they meet at " + balance_text +
                                       ": the forces balance (ΣF = 0, no net torque), force closure"});
  }
  std::vector<std::vector<std::string>> legend_lines;
  double side_h = 10;
  const double overview_h = 112;
  side_h += overview_h + 14;
  for (const auto& [kind, text] : legend) {
    legend_lines.push_back(wrap(text, kWidth - kRightPad - kLegendX, 0, 11));
    side_h += 14.0 * static_cast<double>(legend_lines.back().size()) + 6;
  }
  side_h += 48;                         // scale bar
  if (fc_witness) side_h += 120 + 24;   // force polygon
  const double view_h = std::clamp(std::max(fh * scale + 2 * kMargin, side_h), 320.0, 1000.0);
  const double half_h = view_h / 2 / scale;
  const Box visible{fcx - half_w, fcy - half_h, fcx + half_w, fcy + half_h};  // offsets
  const auto X = [&](double ox) { return kViewW / 2 + (ox - fcx) * scale; };
  const auto Y = [&](double oy) { return view_h / 2 - (oy - fcy) * scale; };
  const auto px = [&](const P2& o) { return P2{X(o.x), Y(o.y)}; };
  const Box view_box{0, 0, kViewW, view_h};
  const auto in_view = [&](const P2& p, double slack) {
    return finite(p) && p.x >= -slack && p.x <= kViewW + slack && p.y >= -slack && p.y <= view_h + slack;
  };

  // ---- Caption ----
  const std::vector<std::string> caption = caption_lines(opt, ex);
  const double H = view_h + (caption.empty() ? 0 : 18.0 * static_cast<double>(caption.size()) + 14);

  std::string s;
  s += "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n";
  s += "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" + num(kWidth) + "\" height=\"" + num(H) +
       "\" viewBox=\"0 0 " + num(kWidth) + " " + num(H) + "\" font-family=\"sans-serif\" font-size=\"12\">\n";
  s += "<rect x=\"0\" y=\"0\" width=\"" + num(kWidth) + "\" height=\"" + num(H) + "\" fill=\"white\"/>\n";
  s += "<clipPath id=\"" + id + "-view\"><rect x=\"0\" y=\"0\" width=\"" + num(kViewW) + "\" height=\"" +
       num(view_h) + "\"/></clipPath>\n";
  s += "<rect class=\"view\" x=\"0.5\" y=\"0.5\" width=\"" + num(kViewW - 1) + "\" height=\"" + num(view_h - 1) +
       "\" fill=\"none\" stroke=\"#dddddd\"/>\n";

  // ---- Context: the hull of all contacts, cut to the view ----
  std::vector<P2> finite_abs;
  for (const P2& p : absolute)
    if (finite(p)) finite_abs.push_back(p);
  const std::vector<P2> all_hull = hull(finite_abs);
  if (all_hull.size() >= 3) {
    std::vector<P2> rel;
    for (const P2& p : all_hull) rel.push_back({p.x - refx, p.y - refy});
    const std::vector<P2> cut = clip_polygon(rel, visible);
    if (cut.size() >= 3 && std::all_of(cut.begin(), cut.end(), [](const P2& p) { return finite(p); })) {
      s += "<polygon class=\"hull\" clip-path=\"url(#" + id + "-view)\" points=\"";
      for (const P2& p : cut) s += num(X(p.x)) + "," + num(Y(p.y)) + " ";
      s += "\" fill=\"#f3f3f3\" stroke=\"#cccccc\"/>\n";
    }
  }

  LabelPlacer labels(Box{2, 2, kViewW - 2, view_h - 2});
  struct Pending {
    P2 at, away;
    std::string text;
    const char* color;
    bool bold, must;
  };
  std::vector<Pending> contact_labels;
  // ---- Contacts and cones: the faint ones in view first, then the grasp's ----
  const double cone_faint = 30, cone_grasp = 46;
  std::string faint_svg, grasp_svg;
  for (std::size_t i = 0; i < n; ++i) {
    const bool hi = in_grasp.count(static_cast<std::uint32_t>(i)) > 0;
    const Contact& c = set.contacts[i];
    // Cheap rejection in double of contacts far outside the view, then the exact offset.
    if (!hi && finite(absolute[i])) {
      const double ox = absolute[i].x - refx, oy = absolute[i].y - refy;
      const double slack = 1e-9 * (std::abs(absolute[i].x) + std::abs(refx) + std::abs(absolute[i].y) + std::abs(refy));
      if (std::abs(ox - fcx) > 1.2 * half_w + slack || std::abs(oy - fcy) > 1.2 * half_h + slack) continue;
    }
    const P2 p = px(offset(c.p.x, c.p.y));
    if (!in_view(p, hi ? 1e5 : 0)) continue;
    const P2 l = unit(c.left), r = unit(c.right);
    const double L = hi ? cone_grasp : cone_faint;
    std::string& out = hi ? grasp_svg : faint_svg;
    const char* stroke = hi ? kGraspFill : "#b8b8b8";
    const std::string clip = hi ? "" : " clip-path=\"url(#" + id + "-view)\"";
    if (std::abs(l.x - r.x) + std::abs(l.y - r.y) < 1e-12) {
      out += "<line" + clip + " x1=\"" + num(p.x) + "\" y1=\"" + num(p.y) + "\" x2=\"" + num(p.x + L * l.x) +
             "\" y2=\"" + num(p.y - L * l.y) + "\" stroke=\"" + stroke + "\" stroke-width=\"2\"/>\n";
    } else {
      out += "<polygon class=\"cone\"" + clip + " points=\"" + num(p.x) + "," + num(p.y) + " " + num(p.x + L * r.x) +
             "," + num(p.y - L * r.y) + " " + num(p.x + L * l.x) + "," + num(p.y - L * l.y) + "\" fill=\"" + stroke +
             "\" fill-opacity=\"" + (hi ? "0.45" : "0.3") + "\" stroke=\"" + stroke + "\"/>\n";
    }
    out += std::string("<circle class=\"") + (hi ? "contact grasp" : "contact") + "\" cx=\"" + num(p.x) +
           "\" cy=\"" + num(p.y) + "\" r=\"" + (hi ? "4" : "3") + "\" fill=\"" + (hi ? kGrasp : "#707070") +
           "\"><title>contact " + index_text(static_cast<std::uint32_t>(i)) + " at (" + esc(c.p.x.get_str()) +
           ", " + esc(c.p.y.get_str()) + ")</title></circle>\n";
    labels.block({p.x - 5, p.y - 5, p.x + 5, p.y + 5});
    // The label away from the cone (outside the object, usually).
    contact_labels.push_back({p, unit(-(l.x + r.x), -(l.y + r.y)),
                              index_text(static_cast<std::uint32_t>(i)) + (c.id.empty() ? "" : " (" + c.id + ")"),
                              hi ? kGrasp : "#606060", hi, hi});
  }
  s += faint_svg;

  // ---- Lines of the witness wrenches: on the separating plane, exact zeros ----
  struct EdgeLabel {
    std::pair<P2, P2> seg;
    std::string text;
    const char* color;
  };
  std::vector<EdgeLabel> edge_labels;
  const auto edge_line = [&](std::size_t k, const char* color, const char* dash, const std::string& what) {
    const Contact& c = set.contacts[grasp[k / 2]];
    const P2 d = unit(k % 2 ? c.right : c.left);
    const P2 p = px(offset(c.p.x, c.p.y));
    const auto seg = clip_line(p, P2{d.x, -d.y}, view_box);
    if (!seg) return;
    s += "<line class=\"edge-line\" x1=\"" + num(seg->first.x) + "\" y1=\"" + num(seg->first.y) + "\" x2=\"" +
         num(seg->second.x) + "\" y2=\"" + num(seg->second.y) + "\" stroke=\"" + color +
         "\" stroke-width=\"1.5\" stroke-dasharray=\"" + dash + "\"><title>" + esc(wname(k) + ": " + what) +
         "</title></line>\n";
    edge_labels.push_back({*seg, wname(k), color});
  };
  if (ex) {
    for (std::size_t k : zero)
      if (k / 2 < grasp.size()) edge_line(k, kZero, "6 3", "in an exact zero determinant");
    for (std::size_t k : on_plane)
      if (k / 2 < grasp.size()) edge_line(k, kPlane, "8 4", "on the separating plane (through the pivot)");
  }
  // FC: the lines of action of the contact forces.
  double fmax = 0;
  for (const Vec2& F : forces) {
    const double m = std::hypot(F.x.get_d(), F.y.get_d());
    if (std::isfinite(m)) fmax = std::max(fmax, m);
  }
  for (std::size_t k = 0; k < forces.size(); ++k) {
    const P2 d = unit(forces[k]);
    const Contact& c = set.contacts[grasp[k]];
    const P2 p = px(offset(c.p.x, c.p.y));
    if (const auto seg = clip_line(p, P2{d.x, -d.y}, view_box))
      s += "<line class=\"action-line\" x1=\"" + num(seg->first.x) + "\" y1=\"" + num(seg->first.y) + "\" x2=\"" +
           num(seg->second.x) + "\" y2=\"" + num(seg->second.y) + "\" stroke=\"" + kForce +
           "\" stroke-width=\"1\" stroke-dasharray=\"2 3\"><title>line of action of F_" + index_text(grasp[k]) +
           "</title></line>\n";
  }
  s += grasp_svg;
  // FC: the forces themselves, at most 70 pixels, from the contact into the cone.
  for (std::size_t k = 0; k < forces.size(); ++k) {
    const Contact& c = set.contacts[grasp[k]];
    const P2 p = px(offset(c.p.x, c.p.y));
    const P2 d = unit(forces[k]);
    const double m = std::hypot(forces[k].x.get_d(), forces[k].y.get_d());
    const double len = fmax > 0 && std::isfinite(m) ? std::max(18.0, 70 * m / fmax) : 40;
    const P2 e{p.x + len * d.x, p.y - len * d.y};
    s += arrow(p, e, kForce, 2.5, "F_" + index_text(grasp[k]) + " = (" + forces[k].x.get_str() + ", " +
                                      forces[k].y.get_str() + ")");
    labels.block({std::min(p.x, e.x) - 2, std::min(p.y, e.y) - 2, std::max(p.x, e.x) + 2, std::max(p.y, e.y) + 2});
  }

  // ---- Witness markers ----
  const auto marker = [&](const P2& o, const char* color, const std::string& title, const std::string& text) {
    const P2 p = px(o);
    s += "<g class=\"witness\"><title>" + esc(title) + "</title><circle cx=\"" + num(p.x) + "\" cy=\"" + num(p.y) +
         "\" r=\"6\" fill=\"none\" stroke=\"" + color + "\" stroke-width=\"2\"/><line x1=\"" + num(p.x - 9) +
         "\" y1=\"" + num(p.y) + "\" x2=\"" + num(p.x + 9) + "\" y2=\"" + num(p.y) + "\" stroke=\"" + color +
         "\"/><line x1=\"" + num(p.x) + "\" y1=\"" + num(p.y - 9) + "\" x2=\"" + num(p.x) + "\" y2=\"" +
         num(p.y + 9) + "\" stroke=\"" + color + "\"/></g>\n";
    labels.block({p.x - 10, p.y - 10, p.x + 10, p.y + 10});
    contact_labels.push_back(Pending{p, P2{0.7, 0.7}, text, color, false, true});
  };
  // A witness off the view: an arrow at the border pointing to it.
  const auto off_view = [&](const P2& o, const char* color, const std::string& text) {
    const P2 c{kViewW / 2, view_h / 2};
    const P2 p = px(o);
    const P2 d = unit(p.x - c.x, p.y - c.y);
    const Box inner{24, 24, kViewW - 24, view_h - 24};
    const auto seg = clip_line(c, d, inner);
    if (!seg) return;
    // The end of the segment in direction d.
    const P2 tip = (seg->second.x - c.x) * d.x + (seg->second.y - c.y) * d.y > 0 ? seg->second : seg->first;
    const P2 tail{tip.x - 40 * d.x, tip.y - 40 * d.y};
    s += "<g class=\"witness\">" + arrow(tail, tip, color, 2, text) + "</g>\n";
    labels.block({std::min(tail.x, tip.x) - 2, std::min(tail.y, tip.y) - 2, std::max(tail.x, tip.x) + 2,
                  std::max(tail.y, tip.y) + 2});
    contact_labels.push_back(Pending{tail, P2{-d.x, d.y}, text, color, false, true});
  };
  if (pivot && finite(*pivot)) {
    const P2 p = px(*pivot);
    if (in_view(p, -12)) {
      marker(*pivot, kPlane, "pivot " + pivot_text, "pivot");
      // The sense every edge turns the object about the pivot: an arc of 270 degrees, arrowed.
      std::string pts;
      const double r = 17, a0 = 0.6;
      P2 last{}, before{};
      for (int k = 0; k <= 18; ++k) {
        const double a = a0 + turn_sense * k * (1.5 * 3.14159265358979323846 / 18);
        before = last;
        last = {p.x + r * std::cos(a), p.y - r * std::sin(a)};
        pts += num(last.x) + "," + num(last.y) + " ";
      }
      s += "<polyline class=\"turn\" points=\"" + pts + "\" fill=\"none\" stroke=\"" + kPlane +
           "\" stroke-width=\"1.5\"/>\n" + arrow(before, last, kPlane, 1.5, turn_sense > 0 ? "counter-clockwise" : "clockwise");
      labels.block({p.x - r - 4, p.y - r - 4, p.x + r + 4, p.y + r + 4});
    } else {
      off_view(*pivot, kPlane, "to the pivot");
    }
  }
  if (slide && (slide->x != 0 || slide->y != 0)) {
    P2 c{0, 0};
    for (const P2& o : focus) c = {c.x + o.x / static_cast<double>(focus.size()), c.y + o.y / static_cast<double>(focus.size())};
    const P2 a = px(c), b{a.x + 80 * slide->x, a.y - 80 * slide->y};
    s += "<g class=\"witness\">" + arrow(a, b, kPlane, 3, "free sliding direction") + "</g>\n";
    labels.block({std::min(a.x, b.x) - 2, std::min(a.y, b.y) - 2, std::max(a.x, b.x) + 2, std::max(a.y, b.y) + 2});
    contact_labels.push_back(Pending{b, *slide, "free sliding direction", kPlane, false, true});
  }
  if (balance && finite(*balance)) {
    if (in_view(px(*balance), -12))
      marker(*balance, kForce, "the lines of action meet at " + balance_text, "balance");
    else
      off_view(*balance, kForce, "to where the lines meet");
  }

  // ---- Labels: the grasp's and the witness's first (always placed), then the edge lines', then
  // the faint contacts' where there is room ----
  std::stable_sort(contact_labels.begin(), contact_labels.end(),
                   [](const Pending& a, const Pending& b) { return a.must > b.must; });
  const auto put = [&](const Pending& q, std::initializer_list<double> radii) {
    const P2 prefer{q.away.x, -q.away.y};  // pixel space
    if (const auto at = labels.place(LabelPlacer::around(q.at, prefer, q.text, q.bold, radii), q.text, q.bold)) {
      s += label_text(*at, q.text, q.color, q.bold);
      return true;
    }
    return false;
  };
  for (const Pending& q : contact_labels)
    if (q.must && !put(q, {3, 10, 20, 34, 52, 76, 110})) {
      // Nowhere free (very crowded): leave the label to the contact's tooltip and the legend.
    }
  for (const EdgeLabel& e : edge_labels) {
    const P2 a = e.seg.first, b = e.seg.second;
    const P2 u = unit(b.x - a.x, b.y - a.y), nrm{-u.y, u.x};
    const double w = text_width(e.text, false) + 2;
    const double ext = std::abs(nrm.x) * w / 2 + std::abs(nrm.y) * 13 / 2 + 3;
    std::vector<P2> cands;
    for (double t : {0.1, 0.9, 0.25, 0.75, 0.4, 0.6, 0.05, 0.95, 0.5})
      for (double side : {1.0, -1.0})
        cands.push_back({a.x + t * (b.x - a.x) + side * ext * nrm.x, a.y + t * (b.y - a.y) + side * ext * nrm.y});
    if (const auto at = labels.place(cands, e.text, false)) s += label_text(*at, e.text, e.color, false);
  }
  for (const Pending& q : contact_labels)
    if (!q.must) put(q, {3, 9});

  // ---- The side column: overview, legend, scale bar, force polygon ----
  double sy = 10;
  {
    // Overview: every finite contact, the hull, the view's rectangle (only when zoomed in).
    Box all{0, 0, 0, 0};
    bool any = false;
    for (const P2& p : finite_abs) {
      if (!any) all = {p.x, p.y, p.x, p.y}, any = true;
      all = {std::min(all.x0, p.x), std::min(all.y0, p.y), std::max(all.x1, p.x), std::max(all.y1, p.y)};
    }
    const Box vis_abs{visible.x0 + refx, visible.y0 + refy, visible.x1 + refx, visible.y1 + refy};
    const bool zoomed = any && !(vis_abs.x0 <= all.x0 && vis_abs.y0 <= all.y0 && vis_abs.x1 >= all.x1 &&
                                 vis_abs.y1 >= all.y1);
    if (zoomed) {
      const double ow = kSideW, oh = overview_h - 16;
      const double aw = std::max(all.x1 - all.x0, 1e-300), ah = std::max(all.y1 - all.y0, 1e-300);
      const double os = std::min((ow - 16) / aw, (oh - 16) / ah);
      const double ox0 = kSideX + ow / 2 - (all.x0 + all.x1) / 2 * os, oy0 = sy + 16 + oh / 2 + (all.y0 + all.y1) / 2 * os;
      const auto OX = [&](double x) { return ox0 + x * os; };
      const auto OY = [&](double y) { return oy0 - y * os; };
      const Box obox{kSideX, sy + 16, kSideX + ow, sy + 16 + oh};
      s += "<g class=\"overview\"><text x=\"" + num(kSideX) + "\" y=\"" + num(sy + 11) +
           "\" font-size=\"11\" fill=\"#555555\">overview (the view in red)</text>\n";
      s += "<rect x=\"" + num(obox.x0) + "\" y=\"" + num(obox.y0) + "\" width=\"" + num(ow) + "\" height=\"" + num(oh) +
           "\" fill=\"white\" stroke=\"#cccccc\"/>\n";
      if (all_hull.size() >= 3) {
        s += "<polygon points=\"";
        for (const P2& p : all_hull) s += num(OX(p.x)) + "," + num(OY(p.y)) + " ";
        s += "\" fill=\"#f3f3f3\" stroke=\"#bbbbbb\"/>\n";
      }
      // Every contact as a dot would be n elements per picture: only the hull, and the grasp.
      for (auto c : grasp)
        if (finite(absolute[c]))
          s += "<circle cx=\"" + num(OX(absolute[c].x)) + "\" cy=\"" + num(OY(absolute[c].y)) + "\" r=\"2\" fill=\"" +
               kGrasp + "\"/>\n";
      const std::vector<P2> r = clip_polygon({{vis_abs.x0, vis_abs.y0}, {vis_abs.x1, vis_abs.y0},
                                              {vis_abs.x1, vis_abs.y1}, {vis_abs.x0, vis_abs.y1}},
                                             Box{all.x0 - 8 / os, all.y0 - 8 / os, all.x1 + 8 / os, all.y1 + 8 / os});
      if (r.size() >= 3 && (vis_abs.x1 - vis_abs.x0) * os >= 6 && (vis_abs.y1 - vis_abs.y0) * os >= 6) {
        s += "<polygon points=\"";
        for (const P2& p : r) s += num(OX(p.x)) + "," + num(OY(p.y)) + " ";
        s += "\" fill=\"none\" stroke=\"" + std::string(kPlane) + "\" stroke-width=\"1.2\"/>\n";
      } else if (r.size() >= 3) {
        // A view too small to see at this scale: a ring around it.
        const double cx = OX((vis_abs.x0 + vis_abs.x1) / 2), cy = OY((vis_abs.y0 + vis_abs.y1) / 2);
        s += "<circle cx=\"" + num(cx) + "\" cy=\"" + num(cy) + "\" r=\"6\" fill=\"none\" stroke=\"" +
             std::string(kPlane) + "\" stroke-width=\"1.2\"/>\n";
      }
      s += "</g>\n";
    }
    sy += overview_h + 14;
  }
  for (std::size_t k = 0; k < legend.size(); ++k) {
    const std::string& kind = legend[k].first;
    const double cy = sy + 5;
    const double x0 = kSideX, x1 = kSideX + 22;
    s += "<g class=\"legend\"><title>" + esc(legend[k].second) + "</title>\n";
    if (kind == "grasp")
      s += "<polygon points=\"" + num(x0 + 3) + "," + num(cy + 6) + " " + num(x0 + 19) + "," + num(cy + 6) + " " +
           num(x0 + 11) + "," + num(cy - 6) + "\" fill=\"" + kGraspFill + "\" fill-opacity=\"0.45\" stroke=\"" +
           kGraspFill + "\"/><circle cx=\"" + num(x0 + 11) + "\" cy=\"" + num(cy + 6) + "\" r=\"3\" fill=\"" + kGrasp +
           "\"/>\n";
    else if (kind == "faint")
      s += "<rect x=\"" + num(x0 + 2) + "\" y=\"" + num(cy - 5) + "\" width=\"18\" height=\"11\" fill=\"#f3f3f3\" "
           "stroke=\"#cccccc\"/><circle cx=\"" + num(x0 + 11) + "\" cy=\"" + num(cy) + "\" r=\"2.5\" fill=\"#707070\"/>\n";
    else if (kind == "plane" || kind == "zero" || kind == "action")
      s += "<line x1=\"" + num(x0) + "\" y1=\"" + num(cy) + "\" x2=\"" + num(x1 - 2) + "\" y2=\"" + num(cy) +
           "\" stroke=\"" + (kind == "plane" ? kPlane : kind == "zero" ? kZero : kForce) + "\" stroke-width=\"1.5\" "
           "stroke-dasharray=\"" + (kind == "plane" ? "8 4" : kind == "zero" ? "6 3" : "2 3") + "\"/>\n";
    else if (kind == "pivot" || kind == "balance")
      s += "<circle cx=\"" + num(x0 + 11) + "\" cy=\"" + num(cy) + "\" r=\"5\" fill=\"none\" stroke=\"" +
           (kind == "pivot" ? kPlane : kForce) + "\" stroke-width=\"2\"/>\n";
    else if (kind == "slide" || kind == "force")
      s += arrow({x0 + 1, cy}, {x1 - 2, cy}, kind == "slide" ? kPlane : kForce, 2, kind);
    double ty = sy + 9;
    for (const auto& line : legend_lines[k]) {
      const bool continued = line.rfind("    ", 0) == 0;
      s += "<text class=\"legend\" x=\"" + num(x1 + 2) + "\" y=\"" + num(ty) + "\" font-size=\"11\">" +
           esc(continued ? line.substr(4) : line) + "</text>\n";
      ty += 14;
    }
    s += "</g>\n";
    sy += 14.0 * static_cast<double>(legend_lines[k].size()) + 6;
  }
  {
    // Scale bar: a round length of at most 120 pixels.
    const double world = nice_below(120 / scale);
    const double len = world * scale;
    if (std::isfinite(len) && len > 0) {
      const double y = sy + 26;
      s += "<g class=\"scale\"><line x1=\"" + num(kSideX) + "\" y1=\"" + num(y) + "\" x2=\"" + num(kSideX + len) +
           "\" y2=\"" + num(y) + "\" stroke=\"black\" stroke-width=\"2\"/><line x1=\"" + num(kSideX) + "\" y1=\"" +
           num(y - 5) + "\" x2=\"" + num(kSideX) + "\" y2=\"" + num(y + 5) + "\" stroke=\"black\"/><line x1=\"" +
           num(kSideX + len) + "\" y1=\"" + num(y - 5) + "\" x2=\"" + num(kSideX + len) + "\" y2=\"" + num(y + 5) +
           "\" stroke=\"black\"/><text x=\"" + num(kSideX) + "\" y=\"" + num(y - 9) + "\" font-size=\"11\">scale: " +
           esc(short_num(world)) + " (contact units)</text></g>\n";
    }
    sy += 48;
  }
  if (fc_witness) {
    // The force polygon: F_0, F_1, ... head to tail, closing (ΣF = 0).
    std::vector<P2> fd;
    for (const Vec2& F : forces) fd.push_back(fmax > 0 ? P2{F.x.get_d() / fmax, F.y.get_d() / fmax} : P2{0, 0});
    std::vector<P2> pts{{0, 0}};
    for (const P2& d : fd) pts.push_back({pts.back().x + d.x, pts.back().y + d.y});
    Box b{0, 0, 0, 0};
    for (const P2& p : pts) b = {std::min(b.x0, p.x), std::min(b.y0, p.y), std::max(b.x1, p.x), std::max(b.y1, p.y)};
    const double ps = std::min((kSideW - 30) / std::max(b.x1 - b.x0, 1e-9), (120 - 30) / std::max(b.y1 - b.y0, 1e-9));
    const double ox = kSideX + kSideW / 2 - (b.x0 + b.x1) / 2 * ps, oy = sy + 16 + 60 + (b.y0 + b.y1) / 2 * ps;
    s += "<g class=\"force-polygon\"><text x=\"" + num(kSideX) + "\" y=\"" + num(sy + 11) +
         "\" font-size=\"11\" fill=\"#555555\">force polygon: ΣF = 0</text>\n";
    LabelPlacer side(Box{kSideX - 4, sy + 14, kWidth - 2, sy + 16 + 126});
    std::vector<std::pair<P2, P2>> segs;
    for (std::size_t k = 0; k + 1 < pts.size(); ++k) {
      const P2 a{ox + pts[k].x * ps, oy - pts[k].y * ps}, e{ox + pts[k + 1].x * ps, oy - pts[k + 1].y * ps};
      if (!finite(a) || !finite(e)) continue;
      s += arrow(a, e, kForce, 2, "F_" + index_text(grasp[k]));
      segs.push_back({a, e});
      side.block({std::min(a.x, e.x) - 1, std::min(a.y, e.y) - 1, std::max(a.x, e.x) + 1, std::max(a.y, e.y) + 1});
    }
    for (std::size_t k = 0; k < segs.size(); ++k) {
      const auto& [a, e] = segs[k];
      const std::string t = "F_" + index_text(grasp[k]);
      const P2 m{(a.x + e.x) / 2, (a.y + e.y) / 2};
      if (const auto at = side.place(LabelPlacer::around(m, unit(e.y - a.y, a.x - e.x), t, false, {8, 16, 28, 44}), t, false))
        s += label_text(*at, t, kForce, false);
    }
    s += "</g>\n";
  }

  // ---- Caption ----
  double ty = view_h + 18;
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
