// Structural tests of `draw` pictures (verify/draw): the view frames the grasp's contacts, labels'
// boxes do not overlap, every coordinate is finite and inside the picture, the scale bar measures
// what it says, and the witness (pivot, sliding direction, force balance) sits where the exact
// geometry puts it. The SVG is parsed here with regular expressions, independently of draw.cpp.
#include <doctest/doctest.h>

#include <cmath>
#include <map>
#include <regex>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "exactgrasp/exact/oracle.hpp"
#include "exactgrasp/exact/reader.hpp"
#include "exactgrasp/verify/draw.hpp"
#include "exactgrasp/verify/verify.hpp"
#include "picture_fixtures.hpp"

using namespace exactgrasp;

namespace {

ContactSet grid_box() { return read_contacts(picture_fixtures::grid_box_text(), "grid-box"); }

// A 7-gon with integer vertices, three contacts per edge (at 1/4, 1/2, 3/4), mu = 1/3.
ContactSet polygon7() {
  const int v[7][2] = {{0, 0}, {6, -1}, {10, 2}, {11, 7}, {7, 11}, {2, 10}, {-2, 5}};
  std::string t;
  for (int k = 0; k < 7; ++k) {
    const int* a = v[k];
    const int* b = v[(k + 1) % 7];
    const int ex = b[0] - a[0], ey = b[1] - a[1];
    for (int q : {1, 2, 3})
      t += std::to_string(4 * a[0] + q * ex) + "/4 " + std::to_string(4 * a[1] + q * ey) + "/4 " +
           std::to_string(-ey) + " " + std::to_string(ex) + " 1/3\n";
  }
  return read_contacts(t, "polygon7");
}

struct P {
  double x, y;
};
struct Box {
  double x0, y0, x1, y1;
};

struct Parsed {
  double width = 0, height = 0;  // viewBox
  Box view{};                    // the view's rectangle
  std::vector<P> grasp_dots, all_dots;
  struct Label {
    std::string text;
    Box box;
  };
  std::vector<Label> labels;
  std::vector<std::array<P, 2>> action_lines;
  std::vector<P> witness_centres;  // centres of the witness markers' circles
  double scale_px = 0, scale_value = 0;
};

double attr(const std::string& tag, const std::string& name) {
  const std::regex re("\\s" + name + "=\"([^\"]*)\"");
  std::smatch m;
  REQUIRE_MESSAGE(std::regex_search(tag, m, re), name << " in " << tag);
  return std::stod(m[1]);
}

Parsed parse(const std::string& svg) {
  Parsed p;
  std::smatch m;
  REQUIRE(std::regex_search(svg, m, std::regex("viewBox=\"0 0 ([0-9.]+) ([0-9.]+)\"")));
  p.width = std::stod(m[1]);
  p.height = std::stod(m[2]);
  REQUIRE(std::regex_search(svg, m, std::regex("<rect class=\"view\"[^>]*>")));
  p.view = {attr(m[0], "x"), attr(m[0], "y"), attr(m[0], "x") + attr(m[0], "width"),
            attr(m[0], "y") + attr(m[0], "height")};
  const std::regex circle("<circle class=\"contact( grasp)?\"[^>]*>");
  for (auto it = std::sregex_iterator(svg.begin(), svg.end(), circle); it != std::sregex_iterator(); ++it) {
    const std::string tag = (*it)[0];
    const P c{attr(tag, "cx"), attr(tag, "cy")};
    p.all_dots.push_back(c);
    if ((*it)[1].matched) p.grasp_dots.push_back(c);
  }
  // Label boxes from the text's position and length at font-size 12: at most 7.4 px per character
  // (8.2 bold) wide, 10 px above the baseline and 3 below (DejaVu Sans, the Debian default).
  const std::regex label("<text class=\"label\"([^>]*)>([^<]*)</text>");
  for (auto it = std::sregex_iterator(svg.begin(), svg.end(), label); it != std::sregex_iterator(); ++it) {
    const std::string attrs = (*it)[1], text = (*it)[2];
    const bool bold = attrs.find("font-weight=\"bold\"") != std::string::npos;
    std::size_t chars = 0;
    for (unsigned char c : text) chars += (c & 0xC0) != 0x80;
    const double x = attr(attrs, "x"), y = attr(attrs, "y");
    p.labels.push_back({text, {x, y - 10, x + static_cast<double>(chars) * (bold ? 8.2 : 7.4), y + 3}});
  }
  const std::regex action("<line class=\"action-line\"[^>]*>");
  for (auto it = std::sregex_iterator(svg.begin(), svg.end(), action); it != std::sregex_iterator(); ++it) {
    const std::string tag = (*it)[0];
    p.action_lines.push_back({P{attr(tag, "x1"), attr(tag, "y1")}, P{attr(tag, "x2"), attr(tag, "y2")}});
  }
  const std::regex witness("<g class=\"witness\"><title>[^<]*</title><circle[^>]*>");
  for (auto it = std::sregex_iterator(svg.begin(), svg.end(), witness); it != std::sregex_iterator(); ++it) {
    const std::string tag = (*it)[0];
    const std::string c = tag.substr(tag.find("<circle"));
    p.witness_centres.push_back({attr(c, "cx"), attr(c, "cy")});
  }
  if (std::regex_search(svg, m, std::regex("<g class=\"scale\"><line ([^>]*)>.*?scale: ([0-9.e+-]+) "))) {
    const std::string tag = " " + std::string(m[1]);
    p.scale_px = attr(tag, "x2") - attr(tag, "x1");
    p.scale_value = std::stod(m[2]);
  }
  return p;
}

// Every number in a coordinate attribute is finite and inside the picture (a pixel of slack).
void check_coordinates(const std::string& svg, const Parsed& p) {
  CHECK_FALSE(std::regex_search(svg, std::regex("\\b(inf|nan)\\b", std::regex::icase)));
  const std::regex coord("\\s(x|y|x1|y1|x2|y2|cx|cy)=\"([^\"]*)\"");
  std::size_t count = 0;
  for (auto it = std::sregex_iterator(svg.begin(), svg.end(), coord); it != std::sregex_iterator(); ++it) {
    const double v = std::stod((*it)[2]);
    const bool horizontal = (*it)[1].str()[0] == 'x' || (*it)[1].str() == "cx";
    REQUIRE(std::isfinite(v));
    CHECK_MESSAGE(v >= -1, (*it)[0]);
    CHECK_MESSAGE(v <= (horizontal ? p.width : p.height) + 1, (*it)[0]);
    ++count;
  }
  const std::regex points("points=\"([^\"]*)\"");
  for (auto it = std::sregex_iterator(svg.begin(), svg.end(), points); it != std::sregex_iterator(); ++it) {
    std::string list = (*it)[1];
    for (char& c : list)
      if (c == ',') c = ' ';
    std::istringstream in(list);
    double x, y;
    while (in >> x >> y) {
      REQUIRE(std::isfinite(x));
      REQUIRE(std::isfinite(y));
      CHECK(x >= -1);
      CHECK(x <= p.width + 1);
      CHECK(y >= -1);
      CHECK(y <= p.height + 1);
      ++count;
    }
  }
  CHECK(count > 20);
}

void check_labels(const Parsed& p) {
  for (std::size_t a = 0; a < p.labels.size(); ++a) {
    const Box& x = p.labels[a].box;
    CHECK_MESSAGE(x.x0 >= 0, p.labels[a].text);
    CHECK_MESSAGE(x.y0 >= 0, p.labels[a].text);
    CHECK_MESSAGE(x.x1 <= p.width, p.labels[a].text);
    for (std::size_t b = a + 1; b < p.labels.size(); ++b) {
      const Box& y = p.labels[b].box;
      const bool apart = x.x1 <= y.x0 || y.x1 <= x.x0 || x.y1 <= y.y0 || y.y1 <= x.y0;
      CHECK_MESSAGE(apart, "labels '" << p.labels[a].text << "' and '" << p.labels[b].text << "' overlap");
    }
  }
}

// The view frames the grasp: its contacts are inside the view rectangle, away from its border,
// and spread over a good part of it (not crowded in a corner).
void check_framed(const Parsed& p, std::size_t grasp_size) {
  REQUIRE(p.grasp_dots.size() == grasp_size);
  double x0 = 1e9, y0 = 1e9, x1 = -1e9, y1 = -1e9;
  for (const P& d : p.grasp_dots) {
    CHECK(d.x >= p.view.x0 + 30);
    CHECK(d.x <= p.view.x1 - 30);
    CHECK(d.y >= p.view.y0 + 30);
    CHECK(d.y <= p.view.y1 - 30);
  }
  // The frame: the grasp's contacts and the witness point drawn in the view.
  std::vector<P> framed = p.grasp_dots;
  framed.insert(framed.end(), p.witness_centres.begin(), p.witness_centres.end());
  for (const P& d : framed)
    x0 = std::min(x0, d.x), y0 = std::min(y0, d.y), x1 = std::max(x1, d.x), y1 = std::max(y1, d.y);
  const double fill = std::max((x1 - x0) / (p.view.x1 - p.view.x0), (y1 - y0) / (p.view.y1 - p.view.y0));
  CHECK(fill > 0.5);
}

// Pixels per unit from two grasp contacts a, b (their exact positions).
double pixels_per_unit(const Parsed& p, const ContactSet& set, const Grasp& g, std::size_t a, std::size_t b) {
  const double dx = set.contacts[g[a]].p.x.get_d() - set.contacts[g[b]].p.x.get_d();
  const double dy = set.contacts[g[a]].p.y.get_d() - set.contacts[g[b]].p.y.get_d();
  return std::hypot(p.grasp_dots[a].x - p.grasp_dots[b].x, p.grasp_dots[a].y - p.grasp_dots[b].y) / std::hypot(dx, dy);
}

std::string draw(const ContactSet& set, const Grasp& g, const GraspExplanation& e) {
  DrawOptions opt;
  opt.grasp = g;
  opt.explanation = &e;
  opt.title = "test";
  return draw_svg(set, opt);
}

// Draws the grasp and runs the checks every picture must pass.
std::pair<std::string, Parsed> checked_picture(const ContactSet& set, const Grasp& g, const GraspExplanation& e) {
  std::string svg = draw(set, g, e);
  Parsed p = parse(svg);
  check_coordinates(svg, p);
  check_labels(p);
  check_framed(p, g.size());
  return {std::move(svg), std::move(p)};
}

}  // namespace

TEST_CASE("draw: a grasp crowded in a corner of a grid box is framed, labelled apart, with its pivot and a scale") {
  const ContactSet set = grid_box();
  // Contacts 14 (0.8, 0), 16 (0.9, 0), 19 (1, 0.1): not FC, the pivot is contact 14 itself, and
  // the left edge line of 19 runs through 14 across the whole box.
  const Grasp g{14, 16, 19};
  const GraspExplanation e = explain_grasp(set, g);
  REQUIRE_FALSE(e.fc);
  const auto [svg, p] = checked_picture(set, g, e);
  // Every grasp contact is labelled with its index.
  for (const char* t : {"14", "16", "19"})
    CHECK(std::any_of(p.labels.begin(), p.labels.end(), [&](const Parsed::Label& l) { return l.text == t; }));
  // The pivot (4/5, 0) is drawn on contact 14.
  REQUIRE(p.witness_centres.size() == 1);
  CHECK(std::abs(p.witness_centres[0].x - p.grasp_dots[0].x) < 0.02);
  CHECK(std::abs(p.witness_centres[0].y - p.grasp_dots[0].y) < 0.02);
  CHECK(svg.find("pivot (4/5, 0): every cone edge turns the object counter-clockwise") != std::string::npos);
  // The scale bar's length is its value in the view's pixels per unit (from two contacts).
  REQUIRE(p.scale_value > 0);
  const double ppu = pixels_per_unit(p, set, g, 0, 1);
  CHECK(std::abs(p.scale_px - p.scale_value * ppu) < 0.02);
  CHECK(p.scale_px <= 120);
  CHECK(p.scale_px >= 40);
  // Zoomed in: the overview shows where the view is.
  CHECK(svg.find("class=\"overview\"") != std::string::npos);
  // The other contacts are drawn only where they fall in the view (faint), not all 28.
  CHECK(p.all_dots.size() < set.size());
}

TEST_CASE("draw: the whole box grasp 8 15 27 (on the boundary): edge lines through the pivot, labels apart") {
  const ContactSet set = grid_box();
  const Grasp g{8, 15, 27};
  const GraspExplanation e = explain_grasp(set, g);
  REQUIRE(e.key == "on-boundary");
  const auto [svg, p] = checked_picture(set, g, e);
  // The pivot (4/5, 3/5) is contact 15: its marker is on 15's dot.
  REQUIRE(p.witness_centres.size() == 1);
  CHECK(std::abs(p.witness_centres[0].x - p.grasp_dots[1].x) < 0.02);
  CHECK(std::abs(p.witness_centres[0].y - p.grasp_dots[1].y) < 0.02);
  // The four wrenches on the plane are drawn and labelled.
  for (const char* w : {"w_8r", "w_15l", "w_15r", "w_27r"}) {
    CHECK(svg.find(std::string(w) + ": on the separating plane") != std::string::npos);
    CHECK(std::any_of(p.labels.begin(), p.labels.end(), [&](const Parsed::Label& l) { return l.text == w; }));
  }
  // One-based labels: every index shown is one more.
  DrawOptions opt;
  opt.grasp = g;
  opt.explanation = &e;
  opt.index_base = 1;
  const std::string one = draw_svg(set, opt);
  CHECK(one.find("w_9r: on the separating plane") != std::string::npos);
  const auto contact_labels = [](const Parsed& q, int shift) {
    std::set<int> out;
    for (const auto& l : q.labels)
      if (!l.text.empty() && l.text.find_first_not_of("0123456789") == std::string::npos)
        out.insert(std::stoi(l.text) + shift);
    return out;
  };
  CHECK(contact_labels(parse(one), 0) == contact_labels(p, 1));
  CHECK(contact_labels(p, 0).count(15) == 1);
}

TEST_CASE("draw: an FC grasp shows its force balance: forces in the cones, lines of action meeting, the polygon") {
  for (const auto& [set, g] : std::vector<std::pair<ContactSet, Grasp>>{{grid_box(), {13, 16, 19}},
                                                                        {polygon7(), {0, 9, 16}}}) {
    CAPTURE(set.source);
    const GraspExplanation e = explain_grasp(set, g);
    REQUIRE(e.fc);
    const auto [svg, p] = checked_picture(set, g, e);
    REQUIRE(p.action_lines.size() == 3);
    CHECK(svg.find("class=\"force-polygon\"") != std::string::npos);
    // The certificate's forces balance: the three lines of action pass through one point (the
    // balance marker, when it is in the view), each through its contact.
    for (std::size_t k = 0; k < 3; ++k) {
      const auto& [a, b] = p.action_lines[k];
      const auto dist = [&](const P& q) {
        return std::abs((b.x - a.x) * (q.y - a.y) - (b.y - a.y) * (q.x - a.x)) / std::hypot(b.x - a.x, b.y - a.y);
      };
      CHECK(dist(p.grasp_dots[k]) < 0.05);
      if (!p.witness_centres.empty()) CHECK(dist(p.witness_centres[0]) < 0.05);
    }
  }
}

TEST_CASE("draw: a polygon, pairs, a tiny grasp, huge coordinates, no grasp: always finite and framed") {
  const ContactSet poly = polygon7();
  for (const Grasp& g : {Grasp{1, 7, 14}, Grasp{0, 1, 2}, Grasp{3, 12}, Grasp{2, 9}}) {
    CAPTURE(g[0]);
    const GraspExplanation e = explain_grasp(poly, g);
    checked_picture(poly, g, e);
  }
  // Contacts 2^-60 apart next to (1, 1): the exact offsets keep them apart on the picture.
  const ContactSet tiny = read_contacts(
      "1 1 0 1 1/2\n1152921504606846977/1152921504606846976 1 0 1 1/2\n"
      "1 1152921504606846977/1152921504606846976 1 0 1/2\n5 5 -1 0 1/2\n",
      "tiny");
  {
    const Grasp g{0, 1, 2};
    const GraspExplanation e = explain_grasp(tiny, g);
    const auto [svg, p] = checked_picture(tiny, g, e);
    CHECK(pixels_per_unit(p, tiny, g, 0, 1) > 1e17);
  }
  // Coordinates near the double range, and beyond it: nothing infinite reaches the file.
  ContactSet huge = read_contacts("0 0 0 1 1\n1e300 0 -1 0 1\n0 1e300 1 -1 1\n", "huge");
  Q beyond = 1;
  for (int k = 0; k < 40; ++k) beyond *= Q(10000000000);  // 10^400: no double
  huge.contacts.push_back(contact_from_normal(Vec2{beyond, Q(1)}, Vec2{Q(0), Q(1)}, Q(1)));
  {
    const Grasp g{0, 1, 2};
    const GraspExplanation e = explain_grasp(huge, g);
    const std::string svg = draw(huge, g, e);
    check_coordinates(svg, parse(svg));
  }
  // Without a grasp every contact is drawn, framed as a whole.
  const std::string plain = draw_svg(poly, DrawOptions{});
  const Parsed p = parse(plain);
  check_coordinates(plain, p);
  check_labels(p);
  CHECK(p.all_dots.size() == poly.size());
  CHECK(p.labels.size() == poly.size());
}

TEST_CASE("draw: a plane through no point is drawn as the free sliding direction") {
  // Three contacts on one line, all pushing up: v = (0, -1, 0) up to scale separates (nothing
  // pulls the object down) if that is the certificate's plane.
  const ContactSet set = read_contacts("0 0 0 1 1/2\n1 0 0 1 1/2\n3 0 0 1 1/2\n", "line");
  const Grasp g{0, 1, 2};
  const GraspExplanation e = explain_grasp(set, g);
  REQUIRE(e.plane);
  const std::string svg = draw(set, g, e);
  check_coordinates(svg, parse(svg));
  if (sgn(e.plane->t) == 0) {
    CHECK(svg.find("free sliding direction") != std::string::npos);
  } else {
    CHECK(svg.find("class=\"turn\"") != std::string::npos);
  }
}
