// `verify --html` in a real browser: Debian's chromium, headless, loads the page from a file URL,
// takes a screenshot (checked: a PNG of the window's size) and dumps the DOM after the page's
// script ran; the DOM is queried for the counts (one table row per difference, the summary equal
// to `verify --json`'s, a picture and the `verify --certificates` certificate per explained
// difference) and for the filter and the sort driven by the URL fragment or query.
//
// Skips (exit 77, ctest SKIP_RETURN_CODE) only when no chromium is installed; scripts/setup.sh
// installs it, so CI runs it. EXACTGRASP_CHROMIUM names another browser binary.
#include <doctest/doctest.h>

#include <algorithm>
#include <cctype>
#include <cstdio>
#include <cstdlib>
#include <map>
#include <nlohmann/json.hpp>
#include <regex>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "cli_support.hpp"
#include "exactgrasp/exact/reader.hpp"
#include "picture_fixtures.hpp"

using namespace cli_test;
using exactgrasp::Q;

namespace {

constexpr int kSkip = 77;

std::string find_chromium() {
  if (const char* e = std::getenv("EXACTGRASP_CHROMIUM"); e && *e) return e;
  const char* path = std::getenv("PATH");
  std::string dirs = path ? path : "/usr/bin:/bin";
  std::size_t start = 0;
  while (start <= dirs.size()) {
    std::size_t end = dirs.find(':', start);
    if (end == std::string::npos) end = dirs.size();
    const std::string dir = dirs.substr(start, end - start);
    for (const char* name : {"chromium", "chromium-browser"}) {
      const fs::path p = fs::path(dir.empty() ? "." : dir) / name;
      if (::access(p.c_str(), X_OK) == 0) return p.string();
    }
    start = end + 1;
  }
  return "";
}

// Decided before doctest runs: no browser, nothing to test here.
const std::string kChromium = [] {
  std::string c = find_chromium();
  if (c.empty()) {
    std::printf("SKIP: no chromium on PATH (scripts/setup.sh installs it); set EXACTGRASP_CHROMIUM\n");
    std::fflush(stdout);
    std::exit(kSkip);
  }
  return c;
}();

std::string quoted(const std::string& s) {
  std::string o = "'";
  for (char c : s) o += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return o + "'";
}

// Runs headless chromium on `url` with extra flags; stdout to `out`. Its own profile and HOME in
// the test's directory; a minute at most.
void chromium(const TempDir& dir, const std::string& flags, const std::string& url, const std::string& out) {
  const std::string cmd = "HOME=" + quoted(dir / "home") + " timeout 60 " + quoted(kChromium) +
                          " --headless --no-sandbox --disable-gpu --no-first-run --hide-scrollbars"
                          " --user-data-dir=" + quoted(dir / "profile") + " " + flags + " " + quoted(url) + " > " +
                          quoted(dir / out) + " 2> " + quoted(dir / (out + ".err"));
  const int rc = std::system(cmd.c_str());
  REQUIRE_MESSAGE(rc == 0, "chromium failed (" << rc << "): " << cmd << "\n" << slurp(dir / (out + ".err")));
}

std::string dump_dom(const TempDir& dir, const std::string& fragment, const std::string& out) {
  chromium(dir, "--dump-dom", "file://" + (dir / "report.html") + fragment, out);
  const std::string dom = dir.read(out);
  REQUIRE_MESSAGE(contains(dom, "data-ready=\"yes\""), "the page's script did not finish:\n" << dom.substr(0, 2000));
  return dom;
}

struct Row {
  std::string kind, reason, grasp, margin;
  bool hidden = false;
};

// The difference rows in document order (the page sorts by reordering them).
std::vector<Row> rows_of(const std::string& dom) {
  std::vector<Row> out;
  const std::regex tr("<tr class=\"diff\"([^>]*)>");
  const auto get = [](const std::string& attrs, const std::string& name) {
    std::smatch m;
    return std::regex_search(attrs, m, std::regex(" " + name + "=\"([^\"]*)\"")) ? std::string(m[1]) : std::string();
  };
  for (auto it = std::sregex_iterator(dom.begin(), dom.end(), tr); it != std::sregex_iterator(); ++it) {
    const std::string a = (*it)[1];
    out.push_back({get(a, "data-kind"), get(a, "data-reason"), get(a, "data-grasp"), get(a, "data-margin"),
                   std::regex_search(a, std::regex(" hidden(=|\\s|$)"))});
  }
  return out;
}

std::vector<Row> shown(const std::vector<Row>& rows) {
  std::vector<Row> out;
  for (const Row& r : rows)
    if (!r.hidden) out.push_back(r);
  return out;
}

// Run after a page has rendered: where text ends. Every element outside the pictures is checked
// against the window's width (and the page's scroll width against it), every SVG <text> against
// its picture's width (the viewBox's, in the picture's own pixels); the result, "width W scroll S"
// and one line per offender, goes into <pre id="eg-measure"> for --dump-dom.
const char* const kMeasure = R"JS(<script>
(function () {
  var W = document.documentElement.clientWidth, out = [];
  document.querySelectorAll('body *').forEach(function (e) {
    if (e.closest('svg') || e.id === 'eg-measure') return;
    var r = e.getBoundingClientRect();
    if (r.width > 0 && r.right > W) out.push('page: ' + e.tagName + ' ends at ' + r.right + ': ' + e.textContent.slice(0, 80));
  });
  document.querySelectorAll('svg').forEach(function (s) {
    var w = s.viewBox.baseVal.width;
    s.querySelectorAll('text').forEach(function (t) {
      var b = t.getBBox();
      if (b.width > 0 && b.x + b.width > w) out.push('picture: text ends at ' + (b.x + b.width) + ' of ' + w + ': ' + t.textContent.slice(0, 80));
    });
  });
  var pre = document.createElement('pre');
  pre.id = 'eg-measure';
  pre.textContent = 'width ' + W + ' scroll ' + document.documentElement.scrollWidth + '\n' + out.join('\n');
  document.body.append(pre);
})();
</script>)JS";

// `page` (an HTML file in dir) with kMeasure appended, rendered at a window `width` pixels wide:
// the offenders, "" if none (and the page needs no horizontal scrolling).
std::string text_past_edge(const TempDir& dir, const std::string& page, int width) {
  std::string html = dir.read(page);
  const std::size_t body = html.rfind("</body>");
  html = body == std::string::npos ? html + kMeasure : html.substr(0, body) + kMeasure + html.substr(body);
  dir.write("measured.html", html);
  const std::string out = "measure-" + std::to_string(width) + ".html";
  chromium(dir, "--dump-dom --window-size=" + std::to_string(width) + ",900", "file://" + (dir / "measured.html"), out);
  std::smatch m;
  const std::string dom = dir.read(out);
  REQUIRE_MESSAGE(std::regex_search(dom, m, std::regex("<pre id=\"eg-measure\">width ([0-9]+) scroll ([0-9]+)\n?([^<]*)</pre>")),
                  dom.substr(0, 2000));
  const int w = std::stoi(m[1]), scroll = std::stoi(m[2]);
  CHECK(w > width - 40);  // the window's width, less a scroll bar at most
  return (scroll > w ? "the page scrolls sideways: " + std::string(m[2]) + " > " + std::string(m[1]) + "\n" : "") +
         std::string(m[3]);
}

}  // namespace

TEST_CASE("draw's caption and legend and the report's 'why' column end inside the picture and the window at 1000 and 1400 px") {
  TempDir dir;
  // Explanations with long exact numbers: 7-digit decimals (the weakest direction's rationals
  // filled the caption to its edge), and 150-digit ones (words wider than a line).
  dir.write("mid.txt", "0.1234567 0.1234567 0 1 0.5123457\n0.9876543 0.0123457 0 1 0.5123457\n"
                       "0.5123457 0.7777777 0.0123457 -1 0.3333337\n");
  dir.write("huge.txt", "1." + std::string(150, '1') + " 0 0 1 1/2\n3 0." + std::string(150, '7') + " 0 1 1/2\n2 2 0 -1 1/2\n");
  dir.write("box.txt", picture_fixtures::grid_box_text());
  const std::vector<std::pair<std::string, std::string>> pictures = {
      {"mid.txt", "0,1,2"}, {"huge.txt", "0,1,2"}, {"box.txt", "1,8,13"}, {"box.txt", "0,9,18"}};
  for (const auto& [set, grasp] : pictures) {
    const Result r = run_in(dir, {"draw", "--grasp", grasp, set, "-o", "p.svg"}, 60);
    CLI_CHECK_STATUS(r, 0);
    std::string svg = dir.read("p.svg");
    REQUIRE(svg.find("<svg") != std::string::npos);
    dir.write("picture.html", "<!DOCTYPE html>\n<html><head><meta charset=\"utf-8\"></head><body>" +
                                  svg.substr(svg.find("<svg")) + "</body></html>\n");
    for (const int width : {1000, 1400}) {
      const std::string past = text_past_edge(dir, "picture.html", width);
      CHECK_MESSAGE(past.empty(), set << " --grasp " << grasp << " at " << width << " px:\n" << past);
    }
  }
  // The report of the browser test below: its 'why' column at the right of the table.
  const exactgrasp::ContactSet set = exactgrasp::read_contacts(picture_fixtures::grid_box_text(), "box.txt");
  const std::vector<std::string> truth = lines_of(independent::canonical_list(set, false));
  std::string theirs;
  for (std::size_t k = 0; k < truth.size(); ++k)
    if (k < 200 || k >= 205) theirs += truth[k] + "\n";
  theirs += "0 9 18\n14 16 19\n8 15 27\n";
  dir.write("theirs.txt", theirs);
  CLI_CHECK_STATUS(run_in(dir, {"verify", "--html", "report.html", "box.txt", "theirs.txt"}, 60), 1);
  for (const int width : {1000, 1400}) {
    const std::string past = text_past_edge(dir, "report.html", width);
    CHECK_MESSAGE(past.empty(), "the report at " << width << " px:\n" << past);
  }
}

TEST_CASE("verify --html: a self-contained page, checked in headless chromium") {
  TempDir dir;
  const std::string text = picture_fixtures::grid_box_text();
  dir.write("box.txt", text);
  // Their list: the truth (written here from the definition) with five FC triples dropped, three
  // triples that are not FC added, one FC triple listed twice.
  const exactgrasp::ContactSet set = exactgrasp::read_contacts(text, "box.txt");
  const std::vector<std::string> truth = lines_of(independent::canonical_list(set, false));
  REQUIRE(truth.size() > 300);
  std::string theirs;
  for (std::size_t k = 0; k < truth.size(); ++k)
    if (k < 200 || k >= 205) theirs += truth[k] + "\n";
  theirs += "0 9 18\n14 16 19\n8 15 27\n" + truth[0] + "\n";
  dir.write("theirs.txt", theirs);

  const Result js = run_in(dir, {"verify", "--json", "--certificates", "certs.jsonl", "box.txt", "theirs.txt"}, 60);
  CLI_CHECK_STATUS(js, 1);
  const nlohmann::json report = nlohmann::json::parse(js.out);
  REQUIRE(report["missing"] == 5);
  REQUIRE(report["extra"] == 3);
  const Result plain = run_in(dir, {"verify", "box.txt", "theirs.txt"}, 60);
  const Result html = run_in(dir, {"verify", "--html", "report.html", "box.txt", "theirs.txt"}, 60);
  CLI_CHECK_STATUS(html, 1);
  CHECK(html.out == plain.out);  // --html adds a file, the report on stdout is unchanged

  // Self-contained: no network, no external resource (the SVG namespace is a name, not a fetch).
  const std::string page = dir.read("report.html");
  CHECK(starts_with(page, "<!DOCTYPE html>"));
  CHECK_FALSE(std::regex_search(page, std::regex("<link|<img|<iframe|\\ssrc=|@import|url\\((?!#)", std::regex::icase)));
  std::string without_ns = std::regex_replace(page, std::regex("xmlns=\"http://www.w3.org/2000/svg\""), "");
  CHECK_FALSE(contains(without_ns, "http:"));
  CHECK_FALSE(contains(without_ns, "https:"));
  CHECK_FALSE(fs::exists(dir.path() / "report.html.tmp"));

  // A screenshot: a PNG of the window's size.
  chromium(dir, "--window-size=1280,1600 --screenshot=" + quoted(dir / "shot.png"), "file://" + (dir / "report.html"),
           "shot.out");
  const std::string png = dir.read("shot.png");
  REQUIRE(png.size() > 24);
  CHECK(png.compare(0, 8, "\x89PNG\r\n\x1a\n") == 0);
  const auto be32 = [&](std::size_t at) {
    return (static_cast<unsigned>(static_cast<unsigned char>(png[at])) << 24) |
           (static_cast<unsigned>(static_cast<unsigned char>(png[at + 1])) << 16) |
           (static_cast<unsigned>(static_cast<unsigned char>(png[at + 2])) << 8) |
           static_cast<unsigned>(static_cast<unsigned char>(png[at + 3]));
  };
  CHECK(be32(16) == 1280);
  CHECK(be32(20) == 1600);
  CHECK(png.size() > 50000);  // a page with text, tables and pictures, not a blank window

  // The whole table: one row per difference, in the JSON's order, with its picture and certificate.
  const std::string dom = dump_dom(dir, "", "all.html");
  const std::vector<Row> rows = rows_of(dom);
  const auto& diffs = report["differences"];
  REQUIRE(rows.size() == diffs.size());
  for (std::size_t k = 0; k < rows.size(); ++k) {
    CHECK_FALSE(rows[k].hidden);
    CHECK(rows[k].kind == diffs[k]["kind"].get<std::string>());
    CHECK(rows[k].reason == diffs[k]["reason"].get<std::string>());
    CHECK(rows[k].margin == diffs[k]["margin"].get<std::string>());
    std::string g;
    for (const auto& i : diffs[k]["grasp"]) g += (g.empty() ? "" : " ") + std::to_string(i.get<int>());
    CHECK(rows[k].grasp == g);
  }
  std::size_t pictures = 0;
  for (std::size_t p = dom.find("<td class=\"pic\"><div class=\"picture\""); p != std::string::npos;
       p = dom.find("<td class=\"pic\"><div class=\"picture\"", p + 1))
    ++pictures;
  CHECK(pictures == diffs.size());
  for (const std::string& line : lines_of(dir.read("certs.jsonl"))) {
    const nlohmann::json c = nlohmann::json::parse(line);
    const bool differs = std::any_of(diffs.begin(), diffs.end(), [&](const auto& d) { return d["grasp"] == c["grasp"]; });
    CHECK_MESSAGE(contains(dom, "<code>" + line + "</code>") == differs, line);
  }
  // The summary: exactly the JSON report's (group, reason, count) triples.
  std::multiset<std::string> dom_summary, json_summary;
  const std::regex srow("<tr class=\"summary-row\" data-group=\"([^\"]*)\" data-reason=\"([^\"]*)\" data-count=\"([^\"]*)\"");
  for (auto it = std::sregex_iterator(dom.begin(), dom.end(), srow); it != std::sregex_iterator(); ++it)
    dom_summary.insert((*it)[1].str() + " " + (*it)[2].str() + " " + (*it)[3].str());
  for (const char* group : {"missing", "extra"})
    for (const auto& e : report["summary"][group])
      json_summary.insert(std::string(group) + " " + e["reason"].get<std::string>() + " " +
                          std::to_string(e["count"].get<int>()));
  CHECK(dom_summary == json_summary);
  CHECK(dom_summary.size() >= 3);
  for (const char* key : {"missing", "extra", "agree", "reported"})
    CHECK(contains(dom, "data-key=\"" + std::string(key) + "\" data-value=\"" + std::to_string(report[key].get<int>()) + "\""));

  // Filter by reason through the fragment, sorted by exact margin descending.
  {
    const auto& missing = report["summary"]["missing"];
    const auto it = std::find_if(missing.begin(), missing.end(), [](const auto& e) { return e["reason"] == "fc-zero"; });
    REQUIRE(it != missing.end());
    const std::vector<Row> all = rows_of(dump_dom(dir, "#reason=fc-zero&sort=margin&dir=desc", "reason.html"));
    REQUIRE(all.size() == diffs.size());
    const std::vector<Row> s = shown(all);
    REQUIRE(s.size() == (*it)["count"].get<std::size_t>());
    REQUIRE(s.size() >= 2);
    for (std::size_t k = 0; k < s.size(); ++k) {
      CHECK(s[k].reason == "fc-zero");
      if (k) CHECK(Q(s[k - 1].margin) >= Q(s[k].margin));
    }
    CHECK(Q(s.front().margin) > Q(s.back().margin));
    for (const Row& r : all)
      if (r.hidden) CHECK(r.reason != "fc-zero");
  }
  // Kind and search text through the query string, sorted by margin ascending: exactly the
  // extras whose grasp, reason or explanation contains the text.
  {
    std::vector<std::string> expected;
    for (const auto& d : diffs) {
      std::string hay = d["kind"].get<std::string>() + " " + d["reason"].get<std::string>() + " " + d["text"].get<std::string>();
      for (const auto& l : d["details"]) hay += " " + l.get<std::string>();
      for (char& c : hay) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
      if (d["kind"] == "extra" && contains(hay, "exact zero")) expected.push_back(d["margin"].get<std::string>());
    }
    REQUIRE(expected.size() >= 2);
    REQUIRE(expected.size() < 3);  // the search takes some extras, not all
    std::sort(expected.begin(), expected.end(), [](const std::string& x, const std::string& y) { return Q(x) < Q(y); });
    // The page of the same list given one-based, with what a later version of the JSON report
    // might carry: a new kind, a new summary group and reason, a new field. The page shows them
    // without knowing them, and finds every difference's picture whichever base its grasps use.
    std::string theirs1;
    for (const std::string& line : lines_of(theirs)) {
      std::istringstream in(line);
      int a, b, c;
      in >> a >> b >> c;
      theirs1 += std::to_string(a + 1) + " " + std::to_string(b + 1) + " " + std::to_string(c + 1) + "\n";
    }
    dir.write("theirs1.txt", theirs1);
    CLI_CHECK_STATUS(run_in(dir, {"verify", "--one-based", "--html", "report1.html", "box.txt", "theirs1.txt"}, 60), 1);
    const std::string page1 = dir.read("report1.html");
    CHECK(contains(page1, "data-base=\"1\""));
    const std::string open_tag = "<script type=\"application/json\" id=\"eg-report\"";
    REQUIRE(page1.find(open_tag) != std::string::npos);
    const std::size_t at = page1.find('>', page1.find(open_tag)) + 1, end = page1.find("</script>", at);
    nlohmann::json future = nlohmann::json::parse(page1.substr(at, end - at));
    future["tolerated"] = 1;
    future["differences"].push_back({{"kind", "tolerated"}, {"grasp", {1, 2, 3}}, {"reason", "tolerated"},
                                     {"text", "inside the tolerance band"}, {"margin", "1/1000000000000"},
                                     {"band", "1e-9"}, {"explained", true}});
    future["summary"]["tolerated"] = {{{"reason", "tolerated"}, {"count", 1}, {"text", "inside the band"}}};
    std::string embedded = future.dump();
    embedded = std::regex_replace(embedded, std::regex("<"), "\\u003c");
    dir.write("report.html", page1.substr(0, at) + embedded + page1.substr(end));
    const std::string fdom = dump_dom(dir, "?kind=extra&q=exact%20ZERO&sort=margin&dir=asc", "q.html");
    const std::vector<Row> all = rows_of(fdom);
    REQUIRE(all.size() == diffs.size() + 1);
    const std::vector<Row> s = shown(all);
    REQUIRE(s.size() == expected.size());
    for (std::size_t k = 0; k < s.size(); ++k) {
      CHECK(s[k].kind == "extra");
      CHECK(s[k].margin == expected[k]);
    }
    CHECK(std::any_of(all.begin(), all.end(), [](const Row& r) { return r.kind == "tolerated" && r.hidden; }));
    CHECK(contains(fdom, "<tr class=\"summary-row\" data-group=\"tolerated\" data-reason=\"tolerated\" data-count=\"1\""));
    CHECK(contains(fdom, "data-key=\"tolerated\" data-value=\"1\""));
    CHECK(contains(fdom, "<li>band: 1e-9</li>"));
    CHECK(contains(fdom, "<option value=\"tolerated\">tolerated</option>"));
    std::size_t pictures1 = 0;
    for (std::size_t p = fdom.find("<td class=\"pic\"><div class=\"picture\""); p != std::string::npos;
         p = fdom.find("<td class=\"pic\"><div class=\"picture\"", p + 1))
      ++pictures1;
    CHECK(pictures1 == diffs.size());
  }
}

namespace {

struct QualityRow {
  std::string grasp, line, reported, rank, off, klass;
  std::vector<std::string> cells;
};

// The quality table's rows (verify --quality-column) in document order, with their cells' text.
std::vector<QualityRow> quality_rows_of(const std::string& dom) {
  std::vector<QualityRow> out;
  const std::regex tr("<tr class=\"(qrow[^\"]*)\"([^>]*)>(.*?)</tr>");
  const std::regex td("<td[^>]*>(.*?)</td>");
  const auto get = [](const std::string& attrs, const std::string& name) {
    std::smatch m;
    return std::regex_search(attrs, m, std::regex(" " + name + "=\"([^\"]*)\"")) ? std::string(m[1]) : std::string();
  };
  for (auto it = std::sregex_iterator(dom.begin(), dom.end(), tr); it != std::sregex_iterator(); ++it) {
    const std::string a = (*it)[2], body = (*it)[3];
    QualityRow r{get(a, "data-grasp"), get(a, "data-line"), get(a, "data-reported"), get(a, "data-rank"),
                 get(a, "data-off"), (*it)[1], {}};
    for (auto c = std::sregex_iterator(body.begin(), body.end(), td); c != std::sregex_iterator(); ++c)
      r.cells.push_back((*c)[1]);
    out.push_back(r);
  }
  return out;
}

}  // namespace

TEST_CASE("verify --html --quality-column: the quality table renders the JSON's rows and sorts exactly") {
  TempDir dir;
  dir.copy("cli/box5.txt", "box5.txt");
  // about (2, 1): eps{0,1,2} = 1/2, the others sqrt(1/6); {0,1,2} reported lowest (inversions), a
  // reported value written two ways (41/100 = 0.41), a grasp that is not FC (eps = 0)
  dir.write("theirs.csv", "i,j,k,quality\n0,3,4,0.4082\n0,1,2,0.3\n1,3,4,0.41\n2,3,4,41/100\n0,1,3,0.2\n");
  const std::vector<std::string> args = {"verify", "--columns", "i,j,k", "--quality-column", "quality", "--center", "2", "1",
                                         "--digits", "6", "--tolerate-quality", "0.001", "box5.txt", "theirs.csv"};
  std::vector<std::string> jargs = args, hargs = args;
  jargs.insert(jargs.begin() + 1, "--json");
  hargs.insert(hargs.begin() + 1, {"--html", "report.html"});
  const Result js = run_in(dir, jargs, 60);
  CLI_CHECK_STATUS(js, 1);
  const nlohmann::json q = nlohmann::json::parse(js.out)["quality"];
  REQUIRE(q["grasps"].size() == 5);
  CLI_CHECK_STATUS(run_in(dir, hargs, 60), 1);

  // In list order: every row and cell as the JSON says; the off ones marked.
  const std::vector<QualityRow> rows = quality_rows_of(dump_dom(dir, "", "q.html"));
  REQUIRE(rows.size() == 5);
  std::size_t marked = 0;
  for (std::size_t k = 0; k < rows.size(); ++k) {
    const auto& j = q["grasps"][k];
    CAPTURE(k);
    std::string g;
    for (const auto& i : j["grasp"]) g += (g.empty() ? "" : " ") + std::to_string(i.get<int>());
    CHECK(rows[k].grasp == g);
    CHECK(rows[k].line == std::to_string(j["line"].get<int>()));
    CHECK(rows[k].reported == j["reported"].get<std::string>());
    CHECK(rows[k].rank == std::to_string(j["rank"].get<int>()));
    CHECK(rows[k].off == (j["off"].get<bool>() ? "yes" : "no"));
    CHECK((rows[k].klass == "qrow off") == j["off"].get<bool>());
    REQUIRE(rows[k].cells.size() == 7);
    CHECK(rows[k].cells[1] == g);
    CHECK(rows[k].cells[3] == j["reported"].get<std::string>());
    CHECK(rows[k].cells[4] == j["exact"].get<std::string>());
    CHECK(rows[k].cells[5] == j["eps_decimal"].get<std::string>());
    CHECK(rows[k].cells[6] == (j["off"].get<bool>() ? "off" : "within"));
    marked += rows[k].klass == "qrow off";
  }
  CHECK(marked == q["off"].get<std::size_t>());
  CHECK(marked >= 2);

  // Sorted by the exact eps, best first: ranks never increase, ties in list order.
  const std::vector<QualityRow> by_exact = quality_rows_of(dump_dom(dir, "#qsort=exact&qdir=desc", "qe.html"));
  REQUIRE(by_exact.size() == 5);
  CHECK(by_exact[0].grasp == "0 1 2");
  CHECK(by_exact[4].grasp == "0 1 3");  // not FC: eps = 0
  for (std::size_t k = 1; k < by_exact.size(); ++k) CHECK(std::stoi(by_exact[k - 1].rank) >= std::stoi(by_exact[k].rank));
  CHECK(by_exact[1].grasp == "0 3 4");  // three exact ties, in list order
  CHECK(by_exact[2].grasp == "1 3 4");
  CHECK(by_exact[3].grasp == "2 3 4");
  // Sorted by the reported value as an exact rational: 41/100 and 0.41 are one value (list order).
  const std::vector<QualityRow> by_reported = quality_rows_of(dump_dom(dir, "#qsort=reported&qdir=asc", "qr.html"));
  REQUIRE(by_reported.size() == 5);
  for (std::size_t k = 1; k < by_reported.size(); ++k)
    CHECK(Q(by_reported[k - 1].reported) <= Q(by_reported[k].reported));
  CHECK(by_reported[3].grasp == "1 3 4");
  CHECK(by_reported[4].grasp == "2 3 4");
  // The off ones first.
  const std::vector<QualityRow> by_off = quality_rows_of(dump_dom(dir, "#qsort=off&qdir=desc", "qo.html"));
  REQUIRE(by_off.size() == 5);
  for (std::size_t k = 0; k < by_off.size(); ++k) CHECK((by_off[k].off == "yes") == (k < marked));
}
