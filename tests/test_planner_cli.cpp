// The planner author's options end to end through the command line (docs/planners.md): the
// tolerance band (exactly on its boundary and 2^-60 off it on both sides), subset mode, margins
// and the ranking, one indexing choice for input and every output, CSV options on certify and
// fuzz --against, streams read once, and the float planner of tests/peers/float_planner.py
// (eps = 1e-9) through verify and fuzz --against: tolerated everywhere, caught on a seeded bug.
#include <doctest/doctest.h>

#include <sys/stat.h>

#include <cstdio>
#include <nlohmann/json.hpp>
#include <regex>
#include <sstream>
#include <thread>

#include "cli_support.hpp"

using namespace cli_test;
using exactgrasp::Q;

namespace {

Result expect(const TempDir& dir, const std::vector<std::string>& args, int status, double timeout = default_timeout()) {
  Result r = run_in(dir, args, timeout);
  CLI_REQUIRE_CLEAN(r);
  REQUIRE_MESSAGE(r.status == status, r);
  return r;
}

// box5 (tests/data/cli/box5.txt): FC triples 012 034 134 234; 1 2 3 sits exactly on the boundary
// (margin 0); 1 3 4 is FC with margin 1/12 and 0 1 2 with margin 2/21.
const char* kBoxMissing134Extra123 = "0 1 2\n0 3 4\n2 3 4\n1 2 3\n";

std::string python() { return "/usr/bin/python3"; }
std::string planner() { return python() + " " + source_dir() + "/tests/peers/float_planner.py"; }

// The rational 1/12 moved by s * 2^-60.
std::string off_by(const Q& q, int s) {
  Q eps(1);
  for (int k = 0; k < 60; ++k) eps /= 2;
  return Q(q + Q(s) * eps).get_str();
}

bool has_line(const std::string& out, const std::string& line) {
  for (const auto& l : lines_of(out))
    if (l == line) return true;
  return false;
}

}  // namespace

TEST_CASE("verify --tolerate-margin: |margin| <= EPS tolerated, exactly on the boundary and 2^-60 off it") {
  TempDir dir;
  dir.copy("cli/box5.txt", "box5.txt");
  dir.write("missing.txt", "0 1 2\n0 3 4\n2 3 4\n");  // misses 1 3 4 (margin 1/12)
  const Q m(1, 12);
  // Exactly on the band's edge: tolerated.
  Result r = expect(dir, {"verify", "--tolerate-margin", "1/12", "box5.txt", "missing.txt"}, 0);
  CHECK(first_line(r.out) == "missing 0 extra 0 agree 3 tolerated 1");
  CHECK(has_line(r.out, "tolerated-missing 1 3 4"));
  CHECK(has_line(r.out, "  tolerated: 0 < |margin| <= 1/12 (--tolerate-margin)"));
  CHECK(has_line(r.out, "  margin 1/12 (~0.083333)"));
  CHECK(contains(r.out, "\n  tolerated-missing fc-zero 1: "));
  CHECK(contains(r.out, "\n  tolerated 1: 0 < |margin| <= 1/12 (--tolerate-margin); not counted as missing or extra\n"));
  // 2^-60 inside: tolerated; 2^-60 outside: a difference again.
  CHECK(first_line(expect(dir, {"verify", "--tolerate-margin", off_by(m, 1), "box5.txt", "missing.txt"}, 0).out) ==
        "missing 0 extra 0 agree 3 tolerated 1");
  r = expect(dir, {"verify", "--tolerate-margin", off_by(m, -1), "box5.txt", "missing.txt"}, 1);
  CHECK(first_line(r.out) == "missing 1 extra 0 agree 3 tolerated 0");
  CHECK(has_line(r.out, "missing 1 3 4"));
  // Decimal EPS is exact: 0.0833 < 1/12 < 0.0834.
  CHECK(expect(dir, {"verify", "--tolerate-margin", "0.0833", "box5.txt", "missing.txt"}, 1).status == 1);
  CHECK(expect(dir, {"verify", "--tolerate-margin", "0.0834", "box5.txt", "missing.txt"}, 0).status == 0);
  // Without the option the first line is the spec's, exactly.
  CHECK(first_line(expect(dir, {"verify", "box5.txt", "missing.txt"}, 1).out) == "missing 1 extra 0 agree 3");
}

TEST_CASE("verify --tolerate-zero: exact zeros only when asked") {
  TempDir dir;
  dir.copy("cli/box5.txt", "box5.txt");
  dir.write("extra.txt", "0 1 2\n0 3 4\n1 3 4\n2 3 4\n1 2 3\n");  // 1 2 3: margin exactly 0
  // A band, however wide, does not tolerate margin 0.
  Result r = expect(dir, {"verify", "--tolerate-margin", "1", "box5.txt", "extra.txt"}, 1);
  CHECK(first_line(r.out) == "missing 0 extra 1 agree 4 tolerated 0");
  CHECK(has_line(r.out, "extra 1 2 3"));
  CHECK(has_line(r.out, "  reason on-boundary: on the force-closure boundary (3+ wrenches on the separating plane)"));
  r = expect(dir, {"verify", "--tolerate-zero", "box5.txt", "extra.txt"}, 0);
  CHECK(first_line(r.out) == "missing 0 extra 0 agree 4 tolerated 1");
  CHECK(has_line(r.out, "tolerated-extra 1 2 3"));
  CHECK(has_line(r.out, "  tolerated: margin exactly 0 (--tolerate-zero)"));
  CHECK(has_line(r.out, "  listed on line 5"));
  // --tolerate-zero alone tolerates nothing else.
  dir.write("both.txt", "0 1 2\n0 3 4\n2 3 4\n1 2 3\n");
  r = expect(dir, {"verify", "--tolerate-zero", "box5.txt", "both.txt"}, 1);
  CHECK(first_line(r.out) == "missing 1 extra 0 agree 3 tolerated 1");
  // JSON: the status of every difference, the counts, the band.
  r = expect(dir, {"verify", "--json", "--tolerate-zero", "--tolerate-margin", "1/20", "box5.txt", "both.txt"}, 1);
  const auto j = nlohmann::json::parse(r.out);
  CHECK(j["missing"] == 1);
  CHECK(j["tolerated_extra"] == 1);
  CHECK(j["tolerated_missing"] == 0);
  CHECK(j["tolerance"]["margin"] == "1/20");
  CHECK(j["tolerance"]["zero"] == true);
  REQUIRE(j["differences"].size() == 2);
  CHECK(j["differences"][0]["grasp"] == nlohmann::json::array({1, 3, 4}));  // real differences first
  CHECK(j["differences"][0]["tolerated"] == false);
  CHECK(j["differences"][1]["grasp"] == nlohmann::json::array({1, 2, 3}));
  CHECK(j["differences"][1]["tolerated"] == true);
  CHECK(j["differences"][1]["margin"] == "0");
  CHECK(j["summary"]["tolerated_extra"][0]["reason"] == "on-boundary");
  // EPS must be a number >= 0.
  CHECK(contains(expect(dir, {"verify", "--tolerate-margin", "-1/2", "box5.txt", "both.txt"}, 2).err, "--tolerate-margin"));
  CHECK(contains(expect(dir, {"verify", "--tolerate-margin", "x", "box5.txt", "both.txt"}, 2).err, "--tolerate-margin"));
}

TEST_CASE("verify --subset: soundness only, with margins and the ranking") {
  TempDir dir;
  dir.copy("cli/box5.txt", "box5.txt");
  dir.write("top2.txt", "0 1 2\n1 3 4\n");  // the best two, best first (2/21 > 1/12)
  Result r = expect(dir, {"verify", "--subset", "--margins", "box5.txt", "top2.txt"}, 0);
  CHECK(first_line(r.out) == "missing 0 extra 0 agree 2 unlisted 2");
  CHECK(has_line(r.out, "listed 0 1 2  margin 2/21 (~0.095238) line 1"));
  CHECK(has_line(r.out, "listed 1 3 4  margin 1/12 (~0.083333) line 2"));
  CHECK(contains(r.out, "\nranking descending: "));
  CHECK_FALSE(contains(r.out, "\nmissing "));
  // Not ranked, and one listed grasp not FC: exit 1 with its reason; still nothing missing.
  dir.write("bad.txt", "1 3 4\n0 1 2\n0 1 3\n");
  r = expect(dir, {"verify", "--subset", "--margins", "box5.txt", "bad.txt"}, 1);
  CHECK(first_line(r.out) == "missing 0 extra 1 agree 2 unlisted 2");
  CHECK(has_line(r.out, "extra 0 1 3"));
  CHECK(contains(r.out, "\n  reason "));
  CHECK(contains(r.out, "\nranking not-descending: 1 of 2 consecutive pairs rise (first: line 1 margin ~0.083333, "
                        "then line 2 margin ~0.095238)\n"));
  CHECK(contains(r.out, "\n  unlisted 2: FC grasps not in the list (--subset: not counted)\n"));
  // Without --subset the same list misses two.
  CHECK(first_line(expect(dir, {"verify", "box5.txt", "top2.txt"}, 1).out) == "missing 2 extra 0 agree 2");
  const auto j = nlohmann::json::parse(expect(dir, {"verify", "--subset", "--margins", "--json", "box5.txt", "top2.txt"}, 0).out);
  CHECK(j["subset"] == true);
  CHECK(j["unlisted"] == 2);
  CHECK(j["missing"] == 0);
  CHECK(j["margins"][0]["margin"] == "2/21");
  CHECK(j["margins"][1]["line"] == 2);
}

TEST_CASE("--one-based holds for every output: report, JSON, duplicates, explanations, pictures") {
  TempDir dir;
  dir.copy("cli/box5.txt", "box5.txt");
  dir.write("zero.txt", kBoxMissing134Extra123);
  dir.write("one.txt", "1 2 3\n1 4 5\n3 4 5\n2 3 4\n1 2 3\n");  // the same list 1-based, 0 1 2 twice
  const Result z = expect(dir, {"verify", "box5.txt", "zero.txt"}, 1);
  const Result o = expect(dir, {"verify", "--one-based", "--draw", "pics", "box5.txt", "one.txt"}, 1);
  CHECK(has_line(z.out, "extra 1 2 3"));
  CHECK(has_line(o.out, "extra 2 3 4"));
  CHECK(has_line(o.out, "missing 2 4 5"));
  CHECK(has_line(o.out, "duplicate 1 2 3"));
  CHECK(has_line(o.out, "  listed on lines 1, 5"));
  // Wrench and contact names in the explanation move with the indices.
  CHECK(has_line(z.out, "  on the plane v.w = 0: w_1l, w_2l, w_2r, w_3l"));
  CHECK(has_line(o.out, "  on the plane v.w = 0: w_2l, w_3l, w_3r, w_4l"));
  CHECK(contains(z.out, "passes exactly through contact 2\n"));
  CHECK(contains(o.out, "passes exactly through contact 3\n"));
  CHECK_FALSE(contains(o.out, "w_0"));
  // JSON grasp arrays and the index base.
  const auto j = nlohmann::json::parse(expect(dir, {"verify", "--one-based", "--json", "box5.txt", "one.txt"}, 1).out);
  CHECK(j["index_base"] == 1);
  CHECK(j["differences"][0]["grasp"] == nlohmann::json::array({2, 3, 4}));
  CHECK(j["duplicates"][0]["grasp"] == nlohmann::json::array({1, 2, 3}));
  // Pictures: file names and labels.
  REQUIRE(dir.exists("pics/extra-2-3-4.svg"));
  REQUIRE(dir.exists("pics/missing-2-4-5.svg"));
  // The picture frames the grasp (contacts 1, 2, 3 counted from 0): their labels, shifted by one.
  const std::string svg = dir.read("pics/extra-2-3-4.svg");
  CHECK(contains(svg, ">4</text>"));
  CHECK_FALSE(contains(svg, ">0</text>"));
  const std::string drawn = expect(dir, {"draw", "--one-based", "--grasp", "2,3,4", "box5.txt"}, 0).out;
  CHECK(contains(drawn, ">4</text>"));
  CHECK_FALSE(contains(drawn, ">0</text>"));
  CHECK(contains(drawn, "w_3l"));
  // --conditions: the thesis case conditions only when asked (JSON always has them).
  CHECK_FALSE(contains(z.out, "\n  condition "));
  const Result c = expect(dir, {"verify", "--conditions", "box5.txt", "zero.txt"}, 1);
  CHECK(contains(c.out, "\n  condition "));
  const Result c1 = expect(dir, {"verify", "--conditions", "--one-based", "box5.txt", "one.txt"}, 1);
  for (const auto& l : lines_of(c1.out))
    if (starts_with(l, "  condition ")) CHECK_MESSAGE(!contains(l, "w_0"), l);
}

TEST_CASE("grasp-list hints: 1-based lists read 0-based, JSON lists") {
  TempDir dir;
  dir.copy("cli/box5.txt", "box5.txt");
  dir.write("theirs.csv", "i,j,k\n1,2,3\n3,4,5\n");
  Result r = expect(dir, {"verify", "--columns", "1,2,3", "--header", "box5.txt", "theirs.csv"}, 2);
  CHECK(contains(r.err, "theirs.csv:3:5: column 3: contact index 5 is out of range"));
  CHECK(contains(r.err, "if the list counts contacts from 1, use --one-based"));
  CHECK(first_line(expect(dir, {"verify", "--columns", "1,2,3", "--header", "--one-based", "--subset", "box5.txt",
                                "theirs.csv"}, 0).out) == "missing 0 extra 0 agree 2 unlisted 2");
  // An index far out of range gets no such hint.
  dir.write("far.txt", "0 1 9\n");
  CHECK_FALSE(contains(expect(dir, {"verify", "box5.txt", "far.txt"}, 2).err, "--one-based"));
  dir.write("list.json", "[[0, 1, 2], [0, 3, 4]]\n");
  r = expect(dir, {"verify", "box5.txt", "list.json"}, 2);
  CHECK(contains(r.err, "this looks like JSON"));
  CHECK_FALSE(contains(r.err, "use --header"));
}

TEST_CASE("verify reads a FIFO and a pipe once, keeping duplicate lines") {
  TempDir dir;
  dir.copy("cli/box5.txt", "box5.txt");
  const std::string list = "0 1 2\n0 3 4\n1 2 3\n0 1 2\n1 2 3\n0 1 2\n";
  REQUIRE(::mkfifo((dir.path() / "fifo").c_str(), 0600) == 0);
  std::thread writer([&] {
    std::FILE* f = std::fopen((dir.path() / "fifo").c_str(), "w");
    if (!f) return;
    std::fputs(list.c_str(), f);
    std::fclose(f);
  });
  const Result r = run_in(dir, {"verify", "--json", "box5.txt", "fifo"}, 10);
  writer.join();
  CLI_REQUIRE_CLEAN(r);
  REQUIRE(r.status == 1);
  const auto j = nlohmann::json::parse(r.out);
  REQUIRE(j["duplicates"].size() == 2);
  CHECK(j["duplicates"][0]["grasp"] == nlohmann::json::array({0, 1, 2}));
  CHECK(j["duplicates"][0]["lines"] == nlohmann::json::array({1, 4, 6}));
  CHECK(j["duplicates"][1]["lines"] == nlohmann::json::array({3, 5}));
  // The same through a pipe on /dev/stdin, and from the regular file (two passes): same report.
  dir.write("list.txt", list);
  std::FILE* p = ::popen(("cd '" + dir.path().string() + "' && cat list.txt | '" + binary() +
                          "' verify --json box5.txt /dev/stdin").c_str(), "r");
  REQUIRE(p);
  std::string piped;
  char buf[4096];
  for (std::size_t got; (got = std::fread(buf, 1, sizeof buf, p)) > 0;) piped.append(buf, got);
  CHECK(WEXITSTATUS(::pclose(p)) == 1);
  const auto jp = nlohmann::json::parse(piped);
  CHECK(jp["duplicates"] == j["duplicates"]);
  const auto jf = nlohmann::json::parse(expect(dir, {"verify", "--json", "box5.txt", "list.txt"}, 1).out);
  CHECK(jf["duplicates"] == j["duplicates"]);
}

TEST_CASE("margin: one grasp, a list in its order; enumerate --margins; certify reads CSV") {
  TempDir dir;
  dir.copy("cli/box5.txt", "box5.txt");
  Result r = expect(dir, {"margin", "box5.txt", "1", "3", "4"}, 0);
  CHECK(first_line(r.out) == "margin 1/12 (~0.083333)");
  CHECK(has_line(r.out, "grasp 1 3 4: force closure"));
  r = expect(dir, {"margin", "--one-based", "box5.txt", "2", "3", "4"}, 0);  // 1 2 3 0-based
  CHECK(first_line(r.out) == "margin 0 (~0)");
  CHECK(has_line(r.out, "grasp 2 3 4: not force closure (exactly on the boundary)"));
  r = expect(dir, {"margin", "--json", "box5.txt", "0", "1", "2"}, 0);
  const auto j = nlohmann::json::parse(r.out);
  CHECK(j["margins"][0]["margin"] == "2/21");
  CHECK(j["margins"][0]["fc"] == true);
  CHECK(contains(expect(dir, {"margin", "box5.txt", "0", "1", "5"}, 2).err, "out of range"));
  CHECK(contains(expect(dir, {"margin", "box5.txt", "0", "1", "1"}, 2).err, "repeated"));
  // enumerate --margins: the grasp list with each margin, readable by verify and by margin.
  r = expect(dir, {"enumerate", "--margins", "box5.txt"}, 0);
  CHECK(r.out == "0 1 2 2/21 0.095238\n0 3 4 1/12 0.083333\n1 3 4 1/12 0.083333\n2 3 4 1/12 0.083333\n");
  dir.write("ranked.txt", r.out);
  CHECK(first_line(expect(dir, {"verify", "--columns", "1,2,3", "box5.txt", "ranked.txt"}, 0).out) ==
        "missing 0 extra 0 agree 4");
  r = expect(dir, {"margin", "--columns", "1,2,3", "--grasps", "ranked.txt", "box5.txt"}, 0);
  CHECK(contains(r.out, "listed 0 3 4  margin 1/12 (~0.083333) line 2\n"));
  CHECK(contains(r.out, "ranking descending"));
  // certify reads the same CSV options; the certificates stay 0-based (check reads them).
  dir.write("plain.txt", "1 3 4\n0 1 2\n");
  dir.write("theirs.csv", "rank,i,j,k\n1,2,4,5\n2,1,2,3\n");
  const std::string plain = expect(dir, {"certify", "box5.txt", "plain.txt"}, 0).out;
  CHECK(expect(dir, {"certify", "--header", "--columns", "i,j,k", "--one-based", "box5.txt", "theirs.csv"}, 0).out ==
        plain);
  CHECK(contains(plain, "\"grasp\":[1,3,4]"));
}

TEST_CASE("fuzz --against a float planner with eps 1e-9: tolerated on every family, a seeded bug caught") {
  TempDir dir;
  const double slow = sanitized() ? 4 : 1;
  // Two cases of every family (42 of them), the planner right up to its epsilon.
  Result r = expect(dir, {"fuzz", "--against", planner() + " {contacts}", "--tolerate-margin", "1e-9", "--runs", "84",
                          "--max-n", "5", "--jobs", "2", "--quiet"}, 0, 120 * slow);
  CHECK(contains(r.out, "pair cmd:exact (must never differ): differ 0 of 84, tolerated "));
  // Some case differed within the band (else the test proves nothing about the band).
  const std::smatch m = [&] {
    std::smatch x;
    std::regex_search(r.out, x, std::regex(R"(tolerated (\d+) \(cases differing only within 0 < \|margin\| <= 1/1000000000)"));
    return x;
  }();
  REQUIRE(m.size() == 2);
  CHECK(std::stoi(m[1]) > 0);
  // The same planner printing CSV, 1-based, with a header: the same answer through the options.
  r = expect(dir, {"fuzz", "--against", planner() + " --csv --one-based {contacts}", "--header", "--columns", "i,j,k",
                   "--one-based", "--tolerate-margin", "1e-9", "--family", "rectangle,near-a1,generic", "--runs", "6",
                   "--jobs", "2", "--quiet"},
             0, 120 * slow);
  CHECK(contains(r.out, "differ 0 of 6"));
  // A real bug (the last contact never considered): exit 1, the note in the planner's terms. (Not
  // shrunk: shrinking moves the numbers to small integers, where exact zeros appear and the
  // reason becomes fc-zero.)
  r = expect(dir, {"fuzz", "--against", planner() + " --one-based --bug skip-last {contacts}", "--one-based",
                   "--tolerate-margin", "1e-9", "--family", "generic", "--runs", "1", "--min-n", "4", "--max-n", "4",
                   "--no-shrink", "--out", "corpus", "--quiet"},
             1, 120 * slow);
  CHECK(contains(r.err, "DIFFERENCE cmd:exact (must never differ)"));
  std::string note, json_name;
  for (const auto& e : fs::directory_iterator(dir.path() / "corpus"))
    if (e.path().extension() == ".note") {
      note = slurp(e.path());
      json_name = e.path().stem().string() + ".json";
    }
  REQUIRE(!note.empty());
  CHECK(contains(note, "\nindexing 1-based: "));
  CHECK(contains(note, "\nmissing 1 2 4\n"));  // 1-based: contact 4 is the last of four
  CHECK(contains(note, "\nverify missing 1 2 4: reason fc: force closure by a clear margin"));
  CHECK(contains(note, "\noutside-command command="));
  CHECK_FALSE(contains(note, "fast-engine"));
  // The corpus case as the planner's own regression test: the bug fails it with reason fc, the
  // correct planner passes it.
  fs::copy_file(dir.path() / "corpus" / json_name, dir.path() / "case.json");
  const std::string buggy = planner() + " --bug skip-last case.json > buggy.txt";
  const std::string right = planner() + " case.json > right.txt";
  REQUIRE(std::system(("cd '" + dir.path().string() + "' && " + buggy + " && " + right).c_str()) == 0);
  r = expect(dir, {"verify", "--tolerate-margin", "1e-9", "case.json", "buggy.txt"}, 1);
  CHECK(contains(r.out, "\n  reason fc: force closure by a clear margin"));
  expect(dir, {"verify", "--tolerate-margin", "1e-9", "case.json", "right.txt"}, 0);
}

TEST_CASE("fuzz --against: identical parse failures stop the campaign; duplicates; timeouts in seconds") {
  TempDir dir;
  Result r = expect(dir, {"fuzz", "--against", "echo i j k", "--runs", "200", "--shrink-budget", "20", "--quiet"}, 2, 60);
  CHECK(contains(r.err, "exactgrasp fuzz: stopped: 3 answers of cmd could not be read, each with the same error"));
  CHECK(contains(r.err, "Expected one FC triple per line, 3 contact indices, counted from 0"));
  CHECK(contains(r.out, "RESULT: stopped"));
  const std::smatch m = [&] {
    std::smatch x;
    std::regex_search(r.out, x, std::regex(R"(cases (\d+) )"));
    return x;
  }();
  REQUIRE(m.size() == 2);
  CHECK(std::stoi(m[1]) < 20);
  // A command listing every FC triple twice: duplicates, not differences (verify's vocabulary).
  const std::string twice = "'" + binary() + "' enumerate {contacts} | sed p";
  r = expect(dir, {"fuzz", "--against", twice, "--family", "generic", "--runs", "4", "--quiet"}, 0, 60);
  CHECK(contains(r.out, "differ 0 of 4"));
  CHECK(contains(r.out, ", duplicate "));
  // The timeout in the seconds the user wrote.
  r = expect(dir, {"fuzz", "--against", "sleep 5", "--timeout", "0.2", "--runs", "1", "--no-shrink", "--quiet"}, 1, 30);
  CHECK(contains(r.err, "no answer within 0.2 s (--timeout)"));
  // The planner options need --against.
  CHECK(contains(expect(dir, {"fuzz", "--tolerate-margin", "1e-9", "--runs", "1"}, 2).err, "--against"));
}

TEST_CASE("contact CSV with a header row: read by column name; duplicate ids are an error") {
  TempDir dir;
  dir.copy("cli/box5.txt", "box5.txt");
  const std::string want = expect(dir, {"enumerate", "box5.txt"}, 0).out;
  // box5 (x y nx ny mu lines) with a header in another column order, and with ids.
  std::string shuffled = "mu,ny,nx,y,x\n", with_ids = "id,x,y,nx,ny,mu\n";
  int k = 0;
  for (const auto& l : lines_of(slurp(data("cli/box5.txt")))) {
    std::istringstream in(l);
    std::vector<std::string> f;
    for (std::string x; in >> x;) f.push_back(x);
    if (f.size() != 5 || f[0][0] == '#') continue;
    shuffled += f[4] + "," + f[3] + "," + f[2] + "," + f[1] + "," + f[0] + "\n";
    with_ids += "c" + std::to_string(k++) + "," + f[0] + "," + f[1] + "," + f[2] + "," + f[3] + "," + f[4] + "\n";
  }
  REQUIRE(k == 5);
  dir.write("shuffled.csv", shuffled);
  dir.write("ids.csv", with_ids);
  CHECK(expect(dir, {"enumerate", "shuffled.csv"}, 0).out == want);
  CHECK(expect(dir, {"enumerate", "ids.csv"}, 0).out == want);
  dir.write("ids.txt", "c1 c3 c4\n");  // 1 3 4 by id
  CHECK(first_line(expect(dir, {"verify", "--ids", "--subset", "ids.csv", "ids.txt"}, 0).out) ==
        "missing 0 extra 0 agree 1 unlisted 3");
  dir.write("normals.csv", "mu,x,y,nx,ny\n1/2,0,0,1,0\n1/2,1,0,-1,0\n1/2,1/2,1,0,-1\n");
  CHECK(expect(dir, {"enumerate", "normals.csv"}, 0).out == "0 1 2\n");
  dir.write("typo.csv", "x,y,nx,ny,mu,quality\n0,0,1,0,1/2,3\n");
  CHECK(contains(expect(dir, {"enumerate", "typo.csv"}, 2).err, "typo.csv:1:14: header: unknown column 'quality'"));
  dir.write("short.csv", "x,y,nx,ny,mu\n0,0,1,0\n");
  CHECK(contains(expect(dir, {"enumerate", "short.csv"}, 2).err, "the header names 5 columns, this line has 4 fields"));
  dir.write("bad.csv", "x,y,nx,ny,mu\n0,0,1,0,-1\n");
  CHECK(contains(expect(dir, {"enumerate", "bad.csv"}, 2).err, "bad.csv:2:9: field 5 (mu): the friction coefficient"));
  dir.write("dup.csv", "x,y,nx,ny,mu,id\n0,0,1,0,1/2,a\n1,0,-1,0,1/2,a\n");
  CHECK(contains(expect(dir, {"enumerate", "dup.csv"}, 2).err, "dup.csv:3:1: id: the id 'a' is already the id of contact 0"));
  dir.write("dup.json", R"({"contacts": [{"p": [0, 0], "n": [1, 0], "mu": 0, "id": "t"},
                {"p": [1, 0], "n": [-1, 0], "mu": 0, "id": "t"}]})");
  CHECK(contains(expect(dir, {"enumerate", "dup.json"}, 2).err, "contacts[1].id: the id 't' is already the id of contact 0"));
}

TEST_CASE("enumerate --margins with --one-based, and not with a binary format") {
  TempDir dir;
  dir.copy("cli/box5.txt", "box5.txt");
  CHECK(expect(dir, {"enumerate", "--margins", "--one-based", "box5.txt"}, 0).out ==
        "1 2 3 2/21 0.095238\n1 4 5 1/12 0.083333\n2 4 5 1/12 0.083333\n3 4 5 1/12 0.083333\n");
  CHECK(contains(expect(dir, {"enumerate", "--margins", "--format", "bin", "box5.txt"}, 2).err, "--margins"));
}
