// exactgrasp quality --draw FILE.svg (docs/formats.md "quality", docs/quality.md "The picture"):
// three projections of the wrench space, each point where its exact wrench puts it, the ball's
// disc of radius eps to the pixel, the closest facet, the exact numbers in the legend; well-formed
// XML with every label escaped; bad --draw paths exit 2 without a file.
#include <doctest/doctest.h>

#include <cmath>
#include <map>
#include <regex>

#include "cli_support.hpp"
#include "exactgrasp/exact/quality.hpp"
#include "exactgrasp/exact/reader.hpp"

using namespace cli_test;
using exactgrasp::Q;

namespace {

// The antipodal pair of tests/test_quality.cpp and a third contact above it.
const char* kPair = "0 0 1 0 1/2\n2 0 -1 0 1/2\n1 1 0 -1 1/2\n";

std::string attr(const std::string& tag, const std::string& name) {
  std::smatch m;
  return std::regex_search(tag, m, std::regex(" " + name + "=\"([^\"]*)\"")) ? std::string(m[1]) : std::string();
}

std::vector<std::string> tags(const std::string& text, const std::string& pattern) {
  std::vector<std::string> out;
  const std::regex re(pattern);
  for (auto it = std::sregex_iterator(text.begin(), text.end(), re); it != std::sregex_iterator(); ++it)
    out.push_back((*it)[0]);
  return out;
}

// "" when the file parses as XML (Debian's python3 expat), else the complaint.
std::string xml_problem(const TempDir& d, const std::string& file) {
  d.write("parse.py", "import sys, xml.etree.ElementTree as ET\ntry:\n    ET.parse(sys.argv[1])\nexcept Exception as e:\n"
                      "    print(e)\n");
  const Result r = run_in(d.path(), {"parse.py", file}, 60, std::string(), "/usr/bin/python3");
  REQUIRE_MESSAGE((r.exited() && r.status == 0), r);
  return r.out;
}

Result expect(const TempDir& dir, const std::vector<std::string>& args, int status) {
  Result r = run_in(dir, args, default_timeout() * 4);
  CLI_REQUIRE_CLEAN(r);
  REQUIRE_MESSAGE(r.status == status, r);
  return r;
}

}  // namespace

TEST_CASE("quality --draw: every point where its exact wrench puts it, the ball's radius eps to the pixel") {
  TempDir dir;
  dir.write("p.txt", kPair);
  const exactgrasp::ContactSet set = exactgrasp::read_contacts(kPair, "p.txt");
  exactgrasp::QualityParams params;
  params.normalisation = exactgrasp::ForceNormalisation::None;
  params.center = {Q(1), Q(0)};
  const exactgrasp::Quality q = exactgrasp::grasp_quality(set, {0, 1, 2}, params);
  REQUIRE(q.fc);
  REQUIRE(q.rational);
  const std::vector<std::string> args = {"quality", "--normalise", "none", "--center", "1", "0", "p.txt", "0", "1", "2"};
  std::vector<std::string> dargs = args;
  dargs.insert(dargs.begin() + 1, {"--draw", "q.svg"});
  CHECK(expect(dir, dargs, 0).out == expect(dir, args, 0).out);  // stdout unchanged by --draw
  const std::string svg = dir.read("q.svg");
  CHECK(xml_problem(dir, "q.svg").empty());
  CHECK(starts_with(svg, "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<svg xmlns=\"http://www.w3.org/2000/svg\""));
  CHECK_FALSE(contains(svg, "href"));
  // the exact wrenches, (e_x, e_y, (p - center) x e), named w_<contact><l|r>
  std::map<std::string, std::array<double, 3>> wrench;
  for (std::size_t c = 0; c < 3; ++c)
    for (int side = 0; side < 2; ++side) {
      const auto& ct = set.contacts[c];
      const exactgrasp::Vec2& e = side == 0 ? ct.left : ct.right;
      const Q t = (ct.p.x - 1) * e.y - ct.p.y * e.x;
      wrench["w_" + std::to_string(c) + (side == 0 ? "l" : "r")] = {e.x.get_d(), e.y.get_d(), t.get_d()};
    }
  const std::vector<std::string> views = tags(svg, "<g class=\"view\"[^>]*>[^]*?</g>");
  REQUIRE(views.size() == 3);
  const int axes[3][2] = {{0, 1}, {0, 2}, {1, 2}};
  const double eps = q.eps ? q.eps->get_d() : q.lower.get_d();
  for (int v = 0; v < 3; ++v) {
    CAPTURE(v);
    const std::string head = views[v].substr(0, views[v].find('>'));
    const double scale = std::stod(attr(head, "data-scale"));
    const std::string origin = attr(head, "data-origin");
    const double ox = std::stod(origin), oy = std::stod(origin.substr(origin.find(' ')));
    CHECK(scale > 10);
    // the ball: one disc about the origin of radius eps (exact 1/.. as a double) to the pixel
    const auto balls = tags(views[v], "<circle class=\"ball\"[^>]*>");
    REQUIRE(balls.size() == 1);
    CHECK(std::abs(std::stod(attr(balls[0], "r")) - eps * scale) <= 0.01);
    CHECK(std::abs(std::stod(attr(balls[0], "cx")) - ox) <= 0.01);
    CHECK(std::abs(std::stod(attr(balls[0], "cy")) - oy) <= 0.01);
    // every point where its wrench's two coordinates put it (y up)
    const auto points = tags(views[v], "<circle class=\"point\"[^>]*>");
    REQUIRE(points.size() == 6);
    std::map<std::string, std::pair<double, double>> at;
    for (const auto& p : points) {
      const std::string name = attr(p, "data-name");
      REQUIRE(wrench.count(name));
      const auto& w = wrench[name];
      const double x = std::stod(attr(p, "cx")), y = std::stod(attr(p, "cy"));
      CHECK(std::abs(x - (ox + scale * w[static_cast<std::size_t>(axes[v][0])])) <= 0.01);
      CHECK(std::abs(y - (oy - scale * w[static_cast<std::size_t>(axes[v][1])])) <= 0.01);
      at[name] = {x, y};
    }
    // the closest facet: the triangle of the three points the library names
    const auto facet = tags(views[v], "<polygon class=\"facet\"[^>]*>");
    REQUIRE(facet.size() == 1);
    std::string expected;
    for (auto k : q.facet) {
      const auto& p = at[exactgrasp::quality_point_name({0, 1, 2}, params.metric, k)];
      char b[64];
      std::snprintf(b, sizeof b, "%.2f,%.2f", p.first, p.second);
      expected += (expected.empty() ? "" : " ") + std::string(b);
    }
    CHECK(attr(facet[0], "points") == expected);
    CHECK(tags(views[v], "<polygon class=\"hull\"[^>]*>").size() == 1);
  }
  // the legend: the exact numbers
  CHECK(contains(svg, ">metric eps_L1, parameters " + exactgrasp::quality_parameters_text(params) + "<"));
  CHECK(contains(svg, "eps^2 = " + q.eps2.get_str()));
  CHECK(contains(svg, "eps in [" + exactgrasp::fixed_decimal(q.lower, 20) + ", " + exactgrasp::fixed_decimal(q.upper, 20) + "]"));
  CHECK(contains(svg, "on the plane (" + q.normal.x.get_str() + ", " + q.normal.y.get_str() + ", " + q.normal.t.get_str() +
                          ").w = " + q.offset.get_str()));
}

TEST_CASE("quality --draw: square roots (an enclosure), Linf, a grasp that is not FC, escaping, bad paths") {
  TempDir dir;
  dir.write("p&<.txt", kPair);  // a name to escape in the title
  // square-root wrenches: the legend shows the certified enclosure, the disc its lower end
  expect(dir, {"quality", "--draw", "a.svg", "--normalise", "edge", "p&<.txt", "0", "1", "2"}, 0);
  const std::string a = dir.read("a.svg");
  CHECK(xml_problem(dir, "a.svg").empty());
  CHECK(contains(a, "quality L1 of grasp 0 1 2 (p&amp;&lt;.txt)"));
  CHECK_FALSE(contains(a, "p&<"));
  const exactgrasp::ContactSet set = exactgrasp::read_contacts(kPair, "p.txt");
  exactgrasp::QualityParams params;
  params.normalisation = exactgrasp::ForceNormalisation::UnitEdge;  // |n ± μ n⊥| = sqrt(5)/2
  const exactgrasp::Quality q = exactgrasp::grasp_quality(set, {0, 1, 2}, params);
  REQUIRE_FALSE(q.rational);
  CHECK(contains(a, "eps in [" + exactgrasp::fixed_decimal(q.lower, 20) + ", " + exactgrasp::fixed_decimal(q.upper, 20) +
                        "] (certified by exact algebraic comparisons)"));
  CHECK_FALSE(contains(a, "eps^2 ="));
  const auto ball = tags(a, "<circle class=\"ball\"[^>]*>");
  REQUIRE(ball.size() == 3);
  const std::string head = tags(a, "<g class=\"view\"[^>]*>")[0];
  CHECK(std::abs(std::stod(attr(ball[0], "r")) - q.lower.get_d() * std::stod(attr(head, "data-scale"))) <= 0.01);
  // Linf: 27 points a view, the facet's labelled; one-based names
  expect(dir, {"quality", "--draw", "l.svg", "--metric", "Linf", "--one-based", "p&<.txt", "1", "2", "3"}, 0);
  const std::string l = dir.read("l.svg");
  CHECK(xml_problem(dir, "l.svg").empty());
  CHECK(tags(l, "<circle class=\"point\"[^>]*>").size() == 3 * 27);
  CHECK(tags(l, "<circle class=\"ball\"[^>]*>").size() == 3);
  CHECK(contains(l, "metric eps_Linf"));
  CHECK(contains(l, "closest facet (red): 0+w_2l+0, w_1l+w_2r+0, w_1l+w_2l+0 on the plane (-1, 2, -1).w = 1"));
  // not FC: no ball, no facet, and the legend says eps = 0
  expect(dir, {"quality", "--draw", "n.svg", "p&<.txt", "0", "2"}, 0);
  const std::string n = dir.read("n.svg");
  CHECK(xml_problem(dir, "n.svg").empty());
  CHECK(tags(n, "<circle class=\"ball\"[^>]*>").empty());
  CHECK(tags(n, "<polygon class=\"facet\"[^>]*>").empty());
  CHECK(contains(n, "not force closure: the origin is not strictly inside the hull, eps = 0"));
  // bad paths: exit 2, nothing on stdout, no file
  for (const auto& bad : std::vector<std::vector<std::string>>{
           {"quality", "--draw", "no/such/dir/q.svg", "p&<.txt", "0", "1"}, {"quality", "--draw", "", "p&<.txt", "0", "1"}}) {
    const Result r = run_in(dir, bad);
    CLI_REQUIRE_CLEAN(r);
    CHECK_MESSAGE(r.status == 2, r);
    CHECK(r.out.empty());
    CHECK(starts_with(r.err, "exactgrasp quality: "));
  }
  CHECK_FALSE(fs::exists(dir.path() / "no"));
}
