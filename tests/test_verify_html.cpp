// `verify --html FILE` without a browser: the page is written atomically, only after the input
// was read completely, holds one inline picture and one certificate per explained difference, and
// leaves the report on stdout unchanged. (tests/test_html_report.cpp opens it in chromium.)
#include <doctest/doctest.h>

#include <nlohmann/json.hpp>
#include <regex>
#include <set>

#include <sstream>

#include "cli_support.hpp"
#include "exactgrasp/exact/reader.hpp"
#include "exactgrasp/verify/html_report.hpp"

using namespace cli_test;

namespace {

std::size_t occurrences(const std::string& hay, const std::string& needle) {
  std::size_t n = 0;
  for (std::size_t p = hay.find(needle); p != std::string::npos; p = hay.find(needle, p + 1)) ++n;
  return n;
}

}  // namespace

TEST_CASE("verify --html: atomic, complete, one picture and certificate per explained difference") {
  TempDir dir;
  dir.copy("cli/box5.txt", "box5.txt");
  dir.write("theirs.txt", "0 1 2\n0 3 4\n2 3 4\n1 2 3\n0 1 3\n0 1 3\n");
  const Result json = run_in(dir, {"verify", "--json", "box5.txt", "theirs.txt"});
  CLI_CHECK_STATUS(json, 1);
  const auto j = nlohmann::json::parse(json.out);
  REQUIRE(j["differences"].size() == 3);
  const Result text = run_in(dir, {"verify", "box5.txt", "theirs.txt"});
  const Result html = run_in(dir, {"verify", "--html", "r.html", "box5.txt", "theirs.txt"});
  CLI_CHECK_STATUS(html, 1);
  CHECK(html.out == text.out);
  const std::string page = dir.read("r.html");
  CHECK(starts_with(page, "<!DOCTYPE html>"));
  CHECK(contains(page, "</html>\n"));
  CHECK(occurrences(page, "<div class=\"picture\" id=\"eg-pic-") == 3);
  CHECK(occurrences(page, "<svg xmlns=") == 3);
  CHECK(occurrences(page, "\"certificate\": {") == 3);
  // Each picture's internal ids are its own (one page holds them all).
  CHECK(occurrences(page, "id=\"eg-pic-0-view\"") == 1);
  CHECK(occurrences(page, "id=\"eg-pic-2-view\"") == 1);
  // The embedded JSON report is verify --json's, with '<' written as \u003c.
  const std::string open_tag = "<script type=\"application/json\" id=\"eg-report\"";
  const std::size_t at = page.find('>', page.find(open_tag)) + 1;
  CHECK(nlohmann::json::parse(page.substr(at, page.find("</script>", at) - at)) == j);
  // --max-explained bounds the pictures too.
  CLI_CHECK_STATUS(run_in(dir, {"verify", "--max-explained", "1", "--html", "one.html", "box5.txt", "theirs.txt"}), 1);
  CHECK(occurrences(dir.read("one.html"), "<svg xmlns=") == 1);
  // Agreement: a page with no differences, exit 0.
  const Result enumerate = run_in(dir, {"enumerate", "box5.txt"});
  dir.write("right.txt", enumerate.out);
  CLI_CHECK_STATUS(run_in(dir, {"verify", "--html", "ok.html", "box5.txt", "right.txt"}), 0);
  CHECK(occurrences(dir.read("ok.html"), "<svg xmlns=") == 0);

  // Bad input: exit 2 and no page, no temporary file left.
  dir.write("bad.txt", "0 1 2\n0 1 x\n");
  const Result bad = run_in(dir, {"verify", "--html", "bad.html", "box5.txt", "bad.txt"});
  CLI_CHECK_STATUS(bad, 2);
  CHECK(contains(bad.err, "bad.txt:2"));
  CHECK_FALSE(dir.exists("bad.html"));
  const Result nowhere = run_in(dir, {"verify", "--html", "no/such/dir/r.html", "box5.txt", "theirs.txt"});
  CLI_CHECK_STATUS(nowhere, 2);
  CHECK(contains(nowhere.err, "no/such/dir/r.html"));
  for (const std::string& e : dir.entries()) CHECK_MESSAGE(e.find(".tmp") == std::string::npos, e);
}

TEST_CASE("draw --one-based: the picture counts contacts from 1, like the grasp given") {
  TempDir dir;
  dir.copy("cli/box5.txt", "box5.txt");
  CLI_CHECK_STATUS(run_in(dir, {"draw", "box5.txt", "--grasp", "1,2,3", "-o", "zero.svg"}), 0);
  CLI_CHECK_STATUS(run_in(dir, {"draw", "box5.txt", "--grasp", "2,3,4", "--one-based", "-o", "one.svg"}), 0);
  const auto numbers = [](const std::string& svg, int shift) {
    std::multiset<int> out;
    const std::regex label("<text class=\"label\"[^>]*>([0-9]+)</text>");
    for (auto it = std::sregex_iterator(svg.begin(), svg.end(), label); it != std::sregex_iterator(); ++it)
      out.insert(std::stoi((*it)[1]) + shift);
    return out;
  };
  const std::string zero = dir.read("zero.svg"), one = dir.read("one.svg");
  CHECK(numbers(zero, 0).size() >= 3);
  CHECK(numbers(one, 0) == numbers(zero, 1));
  CHECK(contains(one, "grasp 2 3 4"));
  CHECK(contains(zero, "grasp 1 2 3"));
}

TEST_CASE("write_html_report: pictures for the first max_pictures explained differences, certificates for all") {
  const exactgrasp::ContactSet set = exactgrasp::read_contact_file(data("cli/box5.txt"));
  exactgrasp::Verification v(set, 3);
  const std::uint32_t fc[3] = {0, 1, 2}, extra[3] = {1, 2, 3};
  v.add(fc, 1);
  v.add(extra, 2);
  v.finish();
  REQUIRE(v.counts().missing + v.counts().extra >= 3);
  exactgrasp::HtmlOptions h;
  h.max_pictures = 1;
  std::ostringstream os;
  exactgrasp::write_html_report(os, v, exactgrasp::ReportOptions{}, h);
  const std::string page = os.str();
  CHECK(occurrences(page, "<svg xmlns=") == 1);
  CHECK(occurrences(page, "\"certificate\": {") == v.counts().missing + v.counts().extra);
  CHECK(contains(page, "data-pictures=\"1\""));
}
