// Tests of verify/verify and report_writer/draw: the truth set, the streaming diff, explanations
// and margins, the text and JSON reports, certificates, pictures.
#include <doctest/doctest.h>

#include <nlohmann/json.hpp>
#include <regex>
#include <set>
#include <sstream>

#include "exactgrasp/exact/oracle.hpp"
#include "exactgrasp/exact/reader.hpp"
#include "exactgrasp/fuzz/generators.hpp"
#include "exactgrasp/verify/certificate_io.hpp"
#include "exactgrasp/verify/checker.hpp"
#include "exactgrasp/verify/draw.hpp"
#include "exactgrasp/verify/grasp_list.hpp"
#include "exactgrasp/verify/report_writer.hpp"
#include "exactgrasp/verify/verify.hpp"

using namespace exactgrasp;

namespace {

ContactSet box5() { return read_contact_file(std::string(EXACTGRASP_SOURCE_DIR) + "/tests/data/cli/box5.txt"); }

std::vector<Grasp> all_triples(std::size_t n) {
  std::vector<Grasp> out;
  for (std::uint32_t i = 0; i < n; ++i)
    for (std::uint32_t j = i + 1; j < n; ++j)
      for (std::uint32_t k = j + 1; k < n; ++k) out.push_back({i, j, k});
  return out;
}

Q l1(const Wrench& w) { return abs(w.x) + abs(w.y) + abs(w.t); }

}  // namespace

TEST_CASE("truth set: ranks, dense and sparse storage, lookups, order") {
  for (std::size_t arity : {2u, 3u}) {
    TruthSet t(9, arity);
    std::uint64_t r = 0;
    std::uint32_t g[3], h[3];
    // Lexicographic ranks are 0, 1, 2, ... in lexicographic order and unrank inverts them.
    for (std::uint32_t i = 0; i < 9; ++i)
      for (std::uint32_t j = i + 1; j < 9; ++j)
        for (std::uint32_t k = arity == 2 ? 9 : j + 1; k < 9 || (arity == 2 && k == 9); ++k) {
          g[0] = i, g[1] = j, g[2] = k;
          CHECK(t.rank(g) == r);
          t.unrank(r, h);
          CHECK(h[0] == i);
          CHECK(h[1] == j);
          if (arity == 3) CHECK(h[2] == k);
          ++r;
          if (arity == 2) break;
        }
    CHECK(r == (arity == 2 ? 36u : 84u));
  }
  // Sparse (C(400,3) > 2^23) and dense, with the same members.
  for (std::size_t n : {30u, 400u}) {
    TruthSet t(n, 3);
    CHECK(t.dense() == (n == 30));
    const std::vector<std::array<std::uint32_t, 3>> members = {{0, 1, 2}, {0, 1, 29}, {3, 7, 8}, {27, 28, 29}};
    for (const auto& m : members) t.push(m.data());
    t.finish();
    CHECK(t.size() == 4);
    std::vector<std::array<std::uint32_t, 3>> seen;
    t.for_each([&](const std::uint32_t* g, std::uint64_t slot) {
      seen.push_back({g[0], g[1], g[2]});
      CHECK(t.find(g) == slot);
    });
    CHECK(seen == members);
    const std::uint32_t no[3] = {0, 1, 3}, no2[3] = {3, 7, 9};
    CHECK(t.find(no) == TruthSet::npos);
    CHECK(t.find(no2) == TruthSet::npos);
  }
  CHECK_THROWS_AS(TruthSet(std::size_t{1} << 21, 3), std::length_error);
}

TEST_CASE("compute_truth equals the definition, triples and pairs") {
  const ContactSet set = fuzz::grid_rectangle(1, 1, 4, Q(1, 2));
  const TruthSet t = compute_truth(set, 3);
  std::uint64_t count = 0;
  for (const auto& g : all_triples(set.size())) {
    const bool fc = positively_spans(grasp_wrenches(set, g));
    CHECK((t.find(g.data()) != TruthSet::npos) == fc);
    count += fc;
  }
  CHECK(t.size() == count);
  CHECK(count > 0);
  const TruthSet p = compute_truth(set, 2);
  CHECK(p.size() == fc_pairs(WrenchTable(set)).size());
}

TEST_CASE("verification: counts, duplicates (FC and not), lines, differences in order") {
  const ContactSet set = box5();  // FC triples: 012 034 134 234 (tests/test_cli.cpp derives them)
  Verification v(set, 3);
  const std::vector<std::pair<Grasp, std::uint64_t>> lines = {
      {{0, 1, 2}, 1}, {{1, 2, 3}, 2}, {{0, 3, 4}, 3}, {{0, 1, 2}, 4}, {{1, 2, 3}, 5}, {{0, 1, 2}, 9}, {{0, 1, 3}, 10}};
  for (const auto& [g, l] : lines) v.add(g.data(), l);
  v.finish();
  CHECK(v.counts().reported == 7);
  CHECK(v.counts().agree == 2);
  CHECK(v.counts().missing == 2);
  CHECK(v.counts().extra == 2);
  CHECK(v.counts().duplicate_lines == 3);
  CHECK(v.counts().duplicate_grasps == 2);
  REQUIRE(v.wants_second_pass());
  for (const auto& [g, l] : lines) v.note_line(g.data(), l);
  const auto dups = v.duplicates();
  REQUIRE(dups.size() == 2);
  CHECK(dups[0].grasp == Grasp{0, 1, 2});
  CHECK(dups[0].times == 3);
  CHECK(dups[0].lines == std::vector<std::uint64_t>{1, 4, 9});
  CHECK(dups[1].grasp == Grasp{1, 2, 3});
  CHECK(dups[1].lines == std::vector<std::uint64_t>{2, 5});
  std::vector<std::string> diffs;
  v.for_each_difference([&](const std::uint32_t* g, bool missing, std::uint64_t line) {
    diffs.push_back(std::string(missing ? "missing " : "extra ") + format_grasp(Grasp(g, g + 3)) + std::to_string(line));
  });
  CHECK(diffs == std::vector<std::string>{"extra 0 1 3\n10", "extra 1 2 3\n2", "missing 1 3 4\n0", "missing 2 3 4\n0"});
  std::vector<Grasp> all;
  v.for_each_grasp([&](const std::uint32_t* g) { all.emplace_back(g, g + 3); });
  CHECK(all == std::vector<Grasp>{{0, 1, 2}, {0, 1, 3}, {0, 3, 4}, {1, 2, 3}, {1, 3, 4}, {2, 3, 4}});
}

TEST_CASE("margin: positive iff FC; attained by its direction; separating for non-FC grasps") {
  std::vector<ContactSet> sets = {box5(), fuzz::grid_rectangle(1, 1, 3, Q(1))};
  fuzz::Rng rng(3);
  sets.push_back(fuzz::random_polygon(rng, 7, 5, Q(1, 3)));
  std::size_t fc = 0, zero = 0, negative = 0;
  for (const auto& set : sets)
    for (const auto& g : all_triples(set.size())) {
      Wrench v;
      const Q d = grasp_margin(set, g, &v);
      const auto w = grasp_wrenches(set, g);
      CHECK((sgn(d) > 0) == positively_spans(w));
      // |v|_max = 1 and d = max_k -v.w_k/|w_k|_1 (the minimum over v is attained by v).
      CHECK(std::max({abs(v.x), abs(v.y), abs(v.t)}) == 1);
      Q worst = -dot(v, w[0]) / l1(w[0]);
      for (const auto& x : w) worst = std::max(worst, Q(-dot(v, x) / l1(x)));
      CHECK(worst == d);
      if (sgn(d) > 0) ++fc;
      if (sgn(d) == 0) ++zero;
      if (sgn(d) < 0) ++negative;
    }
  CHECK(fc > 0);
  CHECK(zero > 0);  // the grids sit on the boundary often
  CHECK(negative > 0);
}

namespace {

// An independent exact margin: the same LP (min over the cube's faces {v_c = ±1} of
// max_k -v.w_k/|w_k|_1), solved by enumerating every vertex of each face's epigraph
// {s >= g_k(x, y), |x| <= 1, |y| <= 1} as three independent tight constraints (Cramer's rule)
// and keeping the feasible ones: no shortcut shared with verify.cpp.
Q margin_by_vertices(const std::vector<Wrench>& w) {
  struct Row { Q a, b, c, rhs; };  // a x + b y + c s = rhs
  std::optional<Q> best;
  for (int c = 0; c < 3; ++c)
    for (int sigma : {1, -1}) {
      std::vector<Row> rows;
      std::vector<std::array<Q, 3>> g;  // g_k(x, y) = g0 + gx x + gy y
      for (const auto& x : w) {
        const Q n = l1(x);
        const Q u[3] = {x.x / n, x.y / n, x.t / n};
        g.push_back({-sigma * u[c], -u[(c + 1) % 3], -u[(c + 2) % 3]});
        rows.push_back({g.back()[1], g.back()[2], Q(-1), -g.back()[0]});  // s = g_k
      }
      for (int e : {-1, 1}) rows.push_back({Q(1), Q(0), Q(0), Q(e)}), rows.push_back({Q(0), Q(1), Q(0), Q(e)});
      for (std::size_t p = 0; p < rows.size(); ++p)
        for (std::size_t q = p + 1; q < rows.size(); ++q)
          for (std::size_t r = q + 1; r < rows.size(); ++r) {
            const Row &A = rows[p], &B = rows[q], &C = rows[r];
            const auto det3 = [](const Q& a1, const Q& b1, const Q& c1, const Q& a2, const Q& b2, const Q& c2,
                                 const Q& a3, const Q& b3, const Q& c3) {
              return Q(a1 * (b2 * c3 - b3 * c2) - b1 * (a2 * c3 - a3 * c2) + c1 * (a2 * b3 - a3 * b2));
            };
            const Q D = det3(A.a, A.b, A.c, B.a, B.b, B.c, C.a, C.b, C.c);
            if (sgn(D) == 0) continue;
            const Q x = det3(A.rhs, A.b, A.c, B.rhs, B.b, B.c, C.rhs, C.b, C.c) / D;
            const Q y = det3(A.a, A.rhs, A.c, B.a, B.rhs, B.c, C.a, C.rhs, C.c) / D;
            const Q s = det3(A.a, A.b, A.rhs, B.a, B.b, B.rhs, C.a, C.b, C.rhs) / D;
            if (abs(x) > 1 || abs(y) > 1) continue;
            bool feasible = true;
            for (const auto& gk : g) feasible &= s >= gk[0] + gk[1] * x + gk[2] * y;
            if (feasible && (!best || s < *best)) best = s;
          }
    }
  return *best;
}

// Two or three frictionless contacts on one line of action (wrenches of rank 1): on the boundary,
// margin exactly 0, whichever way the normals are scaled.
ContactSet on_one_line(std::initializer_list<std::array<int, 4>> contacts) {
  ContactSet s;
  for (const auto& [x, y, nx, ny] : contacts) s.contacts.push_back(contact_from_normal({Q(x), Q(y)}, {Q(nx), Q(ny)}, Q(0)));
  return s;
}

}  // namespace

TEST_CASE("margin: rank-deficient grasps (one line of action) are on the boundary, margin 0") {
  // Found by a random search: contacts 0 and 2 face each other along (3, 1) through (-12, -6);
  // the LP's edge candidates were solved at x = e/den instead of x = e, so the minimum, attained
  // only on the square's edges, was missed: margin 1/60, "force closure".
  const ContactSet s = on_one_line({{-12, -6, -9, -3}, {-9, -5, -9, -3}, {-12, -6, 6, 2}, {-3, -3, 6, 2}});
  for (const Grasp& g : std::vector<Grasp>{{0, 2}, {0, 3}, {1, 2}, {1, 3}, {0, 1, 2}, {0, 2, 3}}) {
    CAPTURE(format_grasp(g));
    Wrench v;
    CHECK(grasp_margin(s, g, &v) == 0);
    CHECK_FALSE(positively_spans(grasp_wrenches(s, g)));
    CHECK_FALSE(explain_grasp(s, g).fc);
  }
  // Three on a line through the origin and off it, normals of several lengths.
  for (const auto& t : {on_one_line({{0, 0, 1, 0}, {1, 0, -2, 0}, {2, 0, 3, 0}}),
                        on_one_line({{0, 1, 1, 2}, {1, 3, -2, -4}, {2, 5, 3, 6}}),
                        on_one_line({{5, -7, 0, 1}, {5, 2, 0, -7}, {5, 9, 0, 3}})}) {
    CHECK(grasp_margin(t, {0, 1, 2}) == 0);
    CHECK(grasp_margin(t, {0, 1}) == 0);
    CHECK(grasp_margin(t, {1, 2}) == 0);
  }
}

TEST_CASE("margin: equal to an independent vertex enumeration on every fuzz family and on lines of action") {
  fuzz::Rng rng(11);
  std::size_t grasps = 0, zero = 0;
  std::vector<ContactSet> sets;
  for (const auto& f : fuzz::families())
    for (int k = 0; k < 2; ++k) sets.push_back(fuzz::generate(f, rng, {3, 5}).set);
  for (int k = 0; k < 30; ++k) {  // random lines of action, normals of both senses and lengths
    const int dx = static_cast<int>(rng.below(4)) + 1, dy = static_cast<int>(rng.below(7)) - 3;
    const int px = static_cast<int>(rng.below(9)) - 4, py = static_cast<int>(rng.below(9)) - 4;
    ContactSet s;
    for (int c = 0; c < 4; ++c) {
      const int t = static_cast<int>(rng.below(7)) - 3, m = (rng.below(2) ? 1 : -1) * (static_cast<int>(rng.below(3)) + 1);
      s.contacts.push_back(contact_from_normal({Q(px + t * dx), Q(py + t * dy)}, {Q(m * dx), Q(m * dy)}, Q(0)));
    }
    sets.push_back(s);
  }
  for (const auto& set : sets)
    for (std::uint32_t i = 0; i < set.size(); ++i)
      for (std::uint32_t j = i + 1; j < set.size(); ++j)
        for (std::uint32_t k = j; k < set.size(); ++k) {
          const Grasp g = k == j ? Grasp{i, j} : Grasp{i, j, k};
          const auto w = grasp_wrenches(set, g);
          const Q d = grasp_margin(set, g);
          CAPTURE(format_grasp(g));
          CHECK(d == margin_by_vertices(w));
          CHECK((sgn(d) > 0) == positively_spans(w));
          ++grasps;
          zero += sgn(d) == 0;
        }
  CHECK(grasps > 1000);
  CHECK(zero > 50);
}

TEST_CASE("explanations: the boundary, exact zeros, a cone edge through a contact") {
  const ContactSet set = box5();
  // 1 2 3 (tests/test_cli.cpp): v = (2,-2,1), zero on c1's left edge, both of c2's edges, c3's left edge.
  GraspExplanation e = explain_grasp(set, {1, 2, 3});
  CHECK_FALSE(e.fc);
  CHECK(e.key == "on-boundary");
  CHECK(e.margin == 0);
  REQUIRE(e.plane.has_value());
  CHECK(*e.plane == Wrench{Q(2), Q(-2), Q(1)});
  CHECK(e.on_plane == std::vector<std::size_t>{0, 2, 3, 4});
  const auto lines = explanation_lines(e);
  CHECK(lines[0] == "reason on-boundary: on the force-closure boundary (3+ wrenches on the separating plane)");
  CHECK(lines[1] == "margin 0 (~0)");
  // The separating plane's pivot: q = (-v_y/v_t, v_x/v_t) = (2, 2), the point c2 sits on.
  bool pivot = false;
  for (const auto& l : lines) pivot |= l.rfind("pivot (2, 2):", 0) == 0;
  CHECK(pivot);
  // 0 1 3 is not FC by a clear margin (every force in the open half-plane of (1,1)); its wrench
  // points are coplanar in fours (c0, c1 have parallel edges), which a hull-based code trips on.
  e = explain_grasp(set, {0, 1, 3});
  CHECK(e.key == "hull-degenerate");
  CHECK(sgn(e.margin) < 0);
  bool coplanar = false;
  for (const auto& d : e.details) coplanar |= d.rfind("coplanar points: ", 0) == 0;
  CHECK(coplanar);
  // 0 1 4 by symmetry; 1 3 4 is FC (via the pair 3 4).
  CHECK(sgn(explain_grasp(set, {0, 1, 4}).margin) < 0);
  CHECK(explain_grasp(set, {1, 3, 4}).fc);
  // A cone edge through another contact: c0 at (0,0), mu = 1: its right edge (1,1) passes through
  // c1 at (1/2,1/2).
  ContactSet s;
  s.contacts.push_back(contact_from_normal({Q(0), Q(0)}, {Q(0), Q(1)}, Q(1)));
  s.contacts.push_back(contact_from_normal({Q(1, 2), Q(1, 2)}, {Q(-1), Q(0)}, Q(1, 2)));
  s.contacts.push_back(contact_from_normal({Q(0), Q(1)}, {Q(0), Q(-1)}, Q(1, 2)));
  e = explain_grasp(s, {0, 1, 2});
  bool through = false;
  for (const auto& d : e.details)
    through |= d.find("the line of the right edge of contact 0 passes exactly through contact 1") != std::string::npos;
  CHECK(through);
  CHECK(!e.zero_dets.empty());
}

TEST_CASE("reports: text grammar, JSON, --max-explained, certificates that check") {
  const ContactSet set = fuzz::grid_rectangle(1, 1, 4, Q(1, 2));
  // Report every non-FC triple containing contact 0 and no FC one: many differences.
  Verification v(set, 3);
  const TruthSet truth = compute_truth(set, 3);
  std::uint64_t line = 0, want_extra = 0;
  for (const auto& g : all_triples(set.size())) {
    ++line;
    if (g[0] == 0 && truth.find(g.data()) == TruthSet::npos) {
      v.add(g.data(), line);
      ++want_extra;
    }
  }
  v.finish();
  REQUIRE(want_extra > 3);
  ReportOptions opt;
  opt.max_explained = 3;
  std::ostringstream text;
  std::size_t hooked = 0;
  const ReasonSummary sum = write_text_report(text, v, opt, [&](const GraspExplanation&, bool) { ++hooked; });
  CHECK(hooked == 3);
  CHECK(sum.unexplained == truth.size() + want_extra - 3);
  // The grammar of docs/formats.md, line by line.
  std::istringstream in(text.str());
  std::string l;
  std::getline(in, l);
  CHECK(l == "missing " + std::to_string(truth.size()) + " extra " + std::to_string(want_extra) + " agree 0");
  const std::regex diff(R"((missing|extra) \d+ \d+ \d+)"), expl(R"(  (reason [a-z-]+: .+|margin -?\d+(/\d+)? \(~.+\)|.+))"),
      sumline(R"(  (reported \d+ lines, .*|(missing|extra) [a-z-]+ \d+: .+|unexplained \d+: beyond --max-explained 3))");
  std::size_t diffs = 0, reasons = 0;
  bool in_summary = false;
  while (std::getline(in, l)) {
    if (l == "summary") {
      in_summary = true;
      continue;
    }
    if (in_summary) {
      CHECK_MESSAGE(std::regex_match(l, sumline), l);
      continue;
    }
    if (std::regex_match(l, diff)) {
      ++diffs;
      continue;
    }
    CHECK_MESSAGE(std::regex_match(l, expl), l);
    reasons += l.rfind("  reason ", 0) == 0;
  }
  CHECK(in_summary);
  CHECK(diffs == truth.size() + want_extra);
  CHECK(reasons == 3);
  // JSON: the same numbers; margins are exact rationals.
  std::ostringstream js;
  write_json_report(js, v, opt);
  const auto j = nlohmann::json::parse(js.str());
  CHECK(j["missing"] == truth.size());
  CHECK(j["extra"] == want_extra);
  CHECK(j["differences"].size() == truth.size() + want_extra);
  std::size_t explained = 0;
  for (const auto& d : j["differences"]) {
    if (!d["explained"].get<bool>()) continue;
    ++explained;
    const Q m(d["margin"].get<std::string>());
    CHECK((sgn(m) > 0) == d["fc"].get<bool>());
    CHECK(d["kind"] == (d["fc"].get<bool>() ? "missing" : "extra"));
  }
  CHECK(explained == 3);
  CHECK(j["summary"]["unexplained"] == truth.size() + want_extra - 3);
  // Certificates for truth ∪ reported, each checked by the independent checker.
  std::ostringstream certs;
  const std::uint64_t n_certs = write_certificates(certs, v);
  CHECK(n_certs == truth.size() + want_extra);
  const auto read = read_certificates(certs.str(), "c.jsonl", set.size());
  CHECK(read.size() == n_certs);
  std::size_t fc = 0;
  for (const auto& c : read) {
    CHECK(check_certificate(set, c).empty());
    fc += c.fc;
  }
  CHECK(fc == truth.size());
}

TEST_CASE("verify_grasps (the in-memory API) and explain_fc / explain_not_fc") {
  const ContactSet set = box5();
  const VerifyReport r = verify_grasps(set, {{{2, 1, 0}, 1}, {{3, 2, 1}, 2}, {{1, 2, 3}, 3}}, 3);
  CHECK(r.missing == 3);
  CHECK(r.extra == 1);
  CHECK(r.agree == 1);
  REQUIRE(r.duplicates.size() == 1);
  CHECK(r.duplicates[0].lines == std::vector<std::size_t>{2, 3});
  REQUIRE(r.differences.size() == 4);
  CHECK(r.differences[0].grasp == Grasp{0, 3, 4});
  CHECK(r.differences[0].missing);
  CHECK(r.differences[0].reasons[0].rfind("reason ", 0) == 0);
  CHECK_THROWS_AS(verify_grasps(set, {{{0, 0, 1}, 1}}, 3), std::invalid_argument);
  CHECK(explain_not_fc(set, {1, 2, 3})[0].find("on-boundary") != std::string::npos);
}

TEST_CASE("draw: an SVG with every contact, the grasp and its witness") {
  const ContactSet set = box5();
  const GraspExplanation e = explain_grasp(set, {1, 2, 3});
  DrawOptions opt;
  opt.grasp = Grasp{1, 2, 3};
  opt.explanation = &e;
  opt.title = "extra 1 2 3 <&>";
  const std::string svg = draw_svg(set, opt);
  CHECK(svg.rfind("<?xml", 0) == 0);
  CHECK(svg.find("</svg>") != std::string::npos);
  std::size_t grasp_dots = 0;
  for (std::size_t p = svg.find("<circle class=\"contact grasp\""); p != std::string::npos;
       p = svg.find("<circle class=\"contact grasp\"", p + 1))
    ++grasp_dots;
  CHECK(grasp_dots == 3);  // the grasp's contacts (the others only where they fall in the view)
  CHECK(svg.find("pivot (") != std::string::npos);
  CHECK(svg.find("w_2l: on the separating plane") != std::string::npos);
  CHECK(svg.find("extra 1 2 3 &lt;&amp;&gt;") != std::string::npos);  // escaped
  CHECK(svg.find("<&>") == std::string::npos);
  // Long caption lines are wrapped at spaces, none longer than the picture's width, no word lost,
  // no UTF-8 character split. Widths: DejaVu Sans (Debian's sans-serif) at font-size 12, 'w'
  // 0.818 em, digits 0.637, '−' 0.838, space 0.318; a line starts at x = 10 (a continuation at
  // 30) in the 800-pixel picture. (test_html_report measures every line in a browser.)
  std::string words;
  for (int k = 0; k < 60; ++k) words += (k ? " " : "") + std::string("w") + std::to_string(k) + "−";
  opt.title = words;
  const std::string wide = draw_svg(set, opt);
  std::string joined;
  std::size_t caption_lines = 0, title_lines = 0;
  for (std::size_t p = wide.find("<text class=\"caption\""); p != std::string::npos;
       p = wide.find("<text class=\"caption\"", p + 1)) {
    const std::size_t b = wide.find('>', p) + 1, end = wide.find("</text>", b);
    const std::string line = wide.substr(b, end - b);
    const double x = std::stod(wide.substr(wide.find("x=\"", p) + 3));
    ++caption_lines;
    if (joined.size() >= words.size()) continue;
    double em = 0;
    for (std::size_t k = 0; k < line.size(); ++k) {
      const char c = line[k];
      if (c == 'w') em += 0.818;
      else if (c >= '0' && c <= '9') em += 0.637;
      else if (c == ' ') em += 0.318;
      else if (line.compare(k, 3, "−") == 0) {
        em += 0.838;
        k += 2;
      } else {
        FAIL_CHECK("unexpected character in the title's line: " << line);
      }
    }
    CHECK(x + 12 * em <= 800);
    joined += (joined.empty() ? "" : " ") + line;
    ++title_lines;
  }
  CHECK(title_lines >= 3);
  CHECK(caption_lines > title_lines);
  CHECK(joined == words);  // the title took the first lines, whole
  // A number wider than a line is cut inside it, filling each line (digits 0.637 em: 102 on the
  // first line, 99 on a continuation); one of thousands of digits keeps 12 lines, saying so.
  const auto caption_of = [&](const std::string& title) {
    DrawOptions o;
    o.title = title;
    const std::string pic = draw_svg(set, o);
    std::vector<std::string> out;
    for (std::size_t p = pic.find("<text class=\"caption\""); p != std::string::npos;
         p = pic.find("<text class=\"caption\"", p + 1)) {
      const std::size_t b = pic.find('>', p) + 1;
      out.push_back(pic.substr(b, pic.find("</text>", b) - b));
    }
    return out;
  };
  const std::vector<std::string> digits = caption_of(std::string(300, '7') + " end");
  REQUIRE(digits.size() == 4);
  CHECK(digits[0] == std::string(102, '7'));
  CHECK(digits[1] == std::string(99, '7'));
  CHECK(digits[2] == std::string(99, '7'));
  CHECK(digits[3] == "end");
  const std::vector<std::string> cut = caption_of(std::string(2000, '7'));
  REQUIRE(cut.size() == 12);
  CHECK(cut[10] == std::string(99, '7'));
  const std::string note = " ... (cut: 2000 characters in all)";
  REQUIRE(cut[11].size() > note.size());
  CHECK(cut[11].substr(cut[11].size() - note.size()) == note);
  CHECK(cut[11].substr(0, cut[11].size() - note.size()) == std::string(cut[11].size() - note.size(), '7'));
  CHECK(cut[11].size() - note.size() < 99);  // shortened to make room for the note
  // Without a grasp: just the contacts and cones.
  const std::string plain = draw_svg(set, DrawOptions{});
  CHECK(plain.find("<polygon") != std::string::npos);
  CHECK(plain.find("pivot") == std::string::npos);
}

TEST_CASE("shift_contact_numbers renumbers contacts and wrenches, never numbers of rationals") {
  using exactgrasp::shift_contact_numbers;
  CHECK(shift_contact_numbers("(a) (alpha), anchor 0 with w_2l w_13r: d = 1/2, 0.5 and 3", 1) ==
        "(a) (alpha), anchor 1 with w_3l w_14r: d = 1/2, 0.5 and 3");
  CHECK(shift_contact_numbers("contacts 0, 4 and 7 on one line; contact 9/2", 1) ==
        "contacts 1, 5 and 8 on one line; contact 9/2");
  CHECK(shift_contact_numbers("anchor 3", 0) == "anchor 3");
}

TEST_CASE("MarginTolerance: the band's edge is included, 0 only with zero") {
  exactgrasp::MarginTolerance t;
  CHECK_FALSE(t.active());
  t.band = exactgrasp::Q(1, 1000000000);
  exactgrasp::Q tiny(1);
  for (int k = 0; k < 60; ++k) tiny /= 2;
  CHECK(t.tolerates(*t.band));
  CHECK(t.tolerates(-*t.band));
  CHECK(t.tolerates(*t.band - tiny));
  CHECK_FALSE(t.tolerates(*t.band + tiny));
  CHECK_FALSE(t.tolerates(-*t.band - tiny));
  CHECK_FALSE(t.tolerates(exactgrasp::Q(0)));
  t.zero = true;
  CHECK(t.tolerates(exactgrasp::Q(0)));
  exactgrasp::MarginTolerance z;
  z.zero = true;
  CHECK(z.tolerates(exactgrasp::Q(0)));
  CHECK_FALSE(z.tolerates(tiny));
}
