// The verify and draw commands end to end: users' CSV lists, reports, certificates, pictures,
// bad input (exit 2, nothing written), and a peer's errors through the command line.
#include <doctest/doctest.h>

#include <nlohmann/json.hpp>
#include <regex>
#include <set>
#include <sstream>

#include "cli_support.hpp"
#include "exactgrasp/exact/oracle.hpp"
#include "exactgrasp/exact/reader.hpp"
#include "exactgrasp/fuzz/generators.hpp"
#include "peers/peers.hpp"

using namespace cli_test;

namespace {

Result expect(const TempDir& dir, const std::vector<std::string>& args, int status) {
  Result r = run_in(dir, args);
  CLI_REQUIRE_CLEAN(r);
  REQUIRE_MESSAGE(r.status == status, r);
  return r;
}

std::size_t count_lines_of(const std::string& s) { return static_cast<std::size_t>(std::count(s.begin(), s.end(), '\n')); }

std::string box5_contacts() { return slurp(data("cli/box5.txt")); }

// The difference lines of a text report, as external scripts read them.
std::set<std::string> difference_lines(const std::string& out) {
  std::set<std::string> s;
  const std::regex re(R"((missing|extra) \d+ \d+ \d+)");
  for (const auto& l : lines_of(out))
    if (std::regex_match(l, re)) s.insert(l);
  return s;
}

// The same lines with every contact number one larger: what a --one-based run prints.
std::set<std::string> one_based(const std::set<std::string>& lines) {
  std::set<std::string> out;
  for (const auto& l : lines) {
    std::istringstream in(l);
    std::string kind, s;
    in >> kind;
    s = kind;
    for (std::uint64_t x; in >> x;) s += " " + std::to_string(x + 1);
    out.insert(s);
  }
  return out;
}

}  // namespace

TEST_CASE("verify reads users' CSV: header, columns by number or name, 1-based, ids") {
  TempDir dir;
  dir.write("box5.txt", box5_contacts());
  dir.copy("cli/box5.json", "box5.json");  // contact 0 has the id "bottom-left"
  // The FC triples 012 034 134 234 minus 134, plus 123 (box5's known answer, tests/test_cli.cpp).
  dir.write("plain.txt", "0 1 2\n0 3 4\n2 3 4\n1 2 3\n");
  const std::string want = expect(dir, {"verify", "box5.txt", "plain.txt"}, 1).out;
  CHECK(first_line(want) == "missing 1 extra 1 agree 3");
  dir.write("theirs.csv", "rank,quality,i,j,k\n1,0.9,1,2,3\n2,0.8,1,4,5\n3,0.5,3,4,5\n4,0.1,2,3,4\n");
  Result r = expect(dir, {"verify", "--header", "--columns", "3,4,5", "--one-based", "box5.txt", "theirs.csv"}, 1);
  CHECK(difference_lines(r.out) == one_based(difference_lines(want)));  // 1-based in, 1-based out
  CHECK(first_line(r.out) == first_line(want));
  CHECK(contains(r.out, "  listed on line 5\n"));  // the extra 1 2 3 (2 3 4 1-based) is on line 5
  r = expect(dir, {"verify", "--columns=k,i,j", "--one-based", "box5.txt", "theirs.csv"}, 1);
  CHECK(difference_lines(r.out) == one_based(difference_lines(want)));
  dir.write("ids.txt", "bottom-left 1 2\n");
  const Result e = expect(dir, {"verify", "--ids", "box5.json", "ids.txt"}, 2);
  CHECK(contains(e.err, "ids.txt:1:13: index 2: no contact has the id '1'"));
  CHECK(e.out.empty());
  CHECK(contains(expect(dir, {"verify", "--ids", "box5.txt", "ids.txt"}, 2).err, "no contact of the contact set has an id"));
}

TEST_CASE("verify: bad input exits 2 before anything is written") {
  TempDir dir;
  dir.write("box5.txt", box5_contacts());
  dir.write("bad.csv", "i,j,k\n0,1,2\n0,1,x\n");
  const Result r = expect(dir, {"verify", "--header", "--certificates", "c.jsonl", "--draw", "pics", "box5.txt", "bad.csv"}, 2);
  CHECK(r.out.empty());
  CHECK(contains(r.err, "bad.csv:3:5: index 3: expected a contact index"));
  CHECK_FALSE(fs::exists(dir.path() / "c.jsonl"));
  CHECK_FALSE(fs::exists(dir.path() / "pics"));
  for (const auto& entry : fs::directory_iterator(dir.path()))
    CHECK_MESSAGE(entry.path().filename().string().find(".tmp") == std::string::npos, entry.path());
  CHECK(contains(expect(dir, {"verify", "--max-explained", "-3", "box5.txt", "bad.csv"}, 2).err, "--max-explained"));
  CHECK(contains(expect(dir, {"verify", "--columns", "1,,2", "box5.txt", "bad.csv"}, 2).err, "--columns"));
  dir.write("pics", "a file");
  CHECK(contains(expect(dir, {"verify", "--draw", "pics", "box5.txt", "bad.csv"}, 2).err, "not a directory"));
  CHECK(contains(expect(dir, {"verify", "box5.txt", "nonexistent.txt"}, 2).err, "nonexistent.txt"));
}

TEST_CASE("verify --json, --certificates (checked), --draw, --max-explained") {
  TempDir dir;
  dir.write("box5.txt", box5_contacts());
  dir.write("theirs.txt", "0 1 2\n0 3 4\n2 3 4\n1 2 3\n0 1 3\n0 1 3\n");
  Result r = expect(dir, {"verify", "--json", "--certificates", "certs.jsonl", "--draw", "pics", "box5.txt", "theirs.txt"}, 1);
  const auto j = nlohmann::json::parse(r.out);
  CHECK(j["missing"] == 1);
  CHECK(j["extra"] == 2);
  CHECK(j["agree"] == 3);
  CHECK(j["duplicate_lines"] == 1);
  REQUIRE(j["duplicates"].size() == 1);
  CHECK(j["duplicates"][0]["lines"] == nlohmann::json::array({5, 6}));
  REQUIRE(j["differences"].size() == 3);
  CHECK(j["differences"][0]["grasp"] == nlohmann::json::array({0, 1, 3}));
  CHECK(j["differences"][0]["line"] == 5);
  CHECK(j["differences"][1]["reason"] == "on-boundary");
  CHECK(j["differences"][1]["margin"] == "0");
  CHECK(j["differences"][2]["kind"] == "missing");
  // Certificates: one per grasp of truth ∪ reported (4 FC + 2 extras), all hold.
  CHECK(count_lines_of(dir.read("certs.jsonl")) == 6);
  CHECK(no_about(expect(dir, {"check", "box5.txt", "certs.jsonl"}, 0).out) == "certificates 6 hold 6 fail 0\n");
  // One picture per difference.
  for (const std::string f : {"extra-0-1-3.svg", "extra-1-2-3.svg", "missing-1-3-4.svg"}) {
    REQUIRE(fs::exists(dir.path() / "pics" / f));
    CHECK(contains(slurp(dir.path() / "pics" / f), "</svg>"));
  }
  // --max-explained bounds explanations and pictures, not the listing or the counts.
  r = expect(dir, {"verify", "--max-explained", "1", "--draw", "pics2", "box5.txt", "theirs.txt"}, 1);
  CHECK(difference_lines(r.out) == std::set<std::string>{"extra 0 1 3", "extra 1 2 3", "missing 1 3 4"});
  CHECK(contains(r.out, "\n  unexplained 2: beyond --max-explained 1\n"));
  std::size_t pics = 0;
  for ([[maybe_unused]] const auto& e : fs::directory_iterator(dir.path() / "pics2")) ++pics;
  CHECK(pics == 1);
  // An agreeing list: the counts line alone.
  dir.write("right.txt", "0 1 2\n0 3 4\n1 3 4\n2 3 4\n");
  CHECK(expect(dir, {"verify", "box5.txt", "right.txt"}, 0).out == "missing 0 extra 0 agree 4\n");
}

TEST_CASE("verify on a peer's list through the command line: exactly its errors") {
  TempDir dir;
  const exactgrasp::ContactSet set = exactgrasp::fuzz::grid_rectangle(1, 1, 10, exactgrasp::Q(1, 2));
  std::string contacts;
  for (const auto& c : set.contacts)
    contacts += c.p.x.get_str() + " " + c.p.y.get_str() + " " + c.left.x.get_str() + " " + c.left.y.get_str() + " " +
                c.right.x.get_str() + " " + c.right.y.get_str() + "\n";
  dir.write("grid.txt", contacts);
  const auto list = peers::fc_triples(set, peers::Kind::naive_hull, 0.0);
  std::string csv = "i,j,k,quality\n";
  for (const auto& t : list) csv += std::to_string(t[0] + 1) + "," + std::to_string(t[1] + 1) + "," + std::to_string(t[2] + 1) + ",1\n";
  dir.write("peer.csv", csv);
  std::set<std::string> want;
  const std::set<std::array<std::uint32_t, 3>> reported(list.begin(), list.end());
  const auto n = static_cast<std::uint32_t>(set.size());
  for (std::uint32_t i = 0; i < n; ++i)
    for (std::uint32_t j = i + 1; j < n; ++j)
      for (std::uint32_t k = j + 1; k < n; ++k) {
        const bool fc = exactgrasp::positively_spans(exactgrasp::grasp_wrenches(set, {i, j, k}));
        const bool rep = reported.count({i, j, k}) > 0;
        if (fc != rep)
          want.insert(std::string(fc ? "missing " : "extra ") + std::to_string(i) + " " + std::to_string(j) + " " +
                      std::to_string(k));
      }
  const Result r = run_in(dir, {"verify", "--columns", "i,j,k", "--one-based", "grid.txt", "peer.csv"});
  CLI_REQUIRE_CLEAN(r);
  CHECK(r.status == (want.empty() ? 0 : 1));
  CHECK(difference_lines(r.out) == one_based(want));
  CHECK(!want.empty());  // the naive hull peer errs on this grid (tests/test_verify_peers.cpp)
}

TEST_CASE("draw: a contact set, a grasp with its witness; bad grasps exit 2") {
  TempDir dir;
  dir.write("box5.txt", box5_contacts());
  expect(dir, {"draw", "box5.txt", "--grasp", "1,2,3", "-o", "g.svg"}, 0);
  const std::string svg = dir.read("g.svg");
  CHECK(contains(svg, "not force closure"));
  CHECK(contains(svg, "pivot ("));
  const Result plain = expect(dir, {"draw", "box5.txt"}, 0);
  CHECK(starts_with(plain.out, "<?xml"));
  CHECK(contains(expect(dir, {"draw", "box5.txt", "--grasp", "1,2,9", "-o", "bad.svg"}, 2).err, "--grasp:1:5: index 3"));
  CHECK_FALSE(fs::exists(dir.path() / "bad.svg"));
  CHECK(contains(expect(dir, {"draw", "box5.txt", "--grasp", "1", "-o", "bad.svg"}, 2).err, "2 or 3 contacts"));
  CHECK(contains(expect(dir, {"draw", "--help"}, 0).out, "usage: exactgrasp draw"));
}
