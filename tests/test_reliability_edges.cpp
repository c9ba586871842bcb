// Issue 26's edges (docs/reliability.md): user input that made exit 3, messages that echoed user
// text whole, pictures that were not well-formed XML, draw's quadratic label placement, -o onto a
// file the user may not write, and explanation text running past the picture's right edge (the
// browser half of that is in test_html_report.cpp).
#include <doctest/doctest.h>

#include <nlohmann/json.hpp>
#include <regex>
#include <string>

#include "cli_support.hpp"
#include "exactgrasp/exact/reader.hpp"
#include "exactgrasp/verify/checker.hpp"
#include "exactgrasp/verify/draw.hpp"

using namespace cli_test;

namespace {

// U+FFFD, the replacement character, in UTF-8.
const std::string kFFFD = "\xEF\xBF\xBD";

std::string repeat(const std::string& s, std::size_t times) {
  std::string out;
  for (std::size_t k = 0; k < times; ++k) out += s;
  return out;
}

}  // namespace

TEST_SUITE("exit 2, not 3, on user input") {
  TEST_CASE("valid_utf8: each ill-formed sequence is one U+FFFD per maximal subpart; well-formed text is kept") {
    using exactgrasp::valid_utf8;
    // Well-formed, on the edges of Unicode's Table 3-7.
    for (const std::string ok : {"", "plain", "\x7F", "\xC2\x80", "\xDF\xBF", "\xE0\xA0\x80", "\xED\x9F\xBF",
                                 "\xEE\x80\x80", "\xEF\xBF\xBF", "\xF0\x90\x80\x80", "\xF4\x8F\xBF\xBF", "b\xC3\xBCx"})
      CHECK_MESSAGE(valid_utf8(ok) == ok, ok);
    // Just off them: overlong forms, surrogates, beyond U+10FFFF, stray and truncated bytes.
    CHECK(valid_utf8("b\xFFx") == "b" + kFFFD + "x");
    CHECK(valid_utf8("\x80") == kFFFD);
    CHECK(valid_utf8("\xC1\xBF") == kFFFD + kFFFD);               // C1: never a lead byte
    CHECK(valid_utf8("\xE0\x9F\xBF") == kFFFD + kFFFD + kFFFD);   // overlong
    CHECK(valid_utf8("\xED\xA0\x80") == kFFFD + kFFFD + kFFFD);   // a surrogate
    CHECK(valid_utf8("\xF0\x8F\xBF\xBF") == repeat(kFFFD, 4));    // overlong
    CHECK(valid_utf8("\xF4\x90\x80\x80") == repeat(kFFFD, 4));    // beyond U+10FFFF
    CHECK(valid_utf8("\xF5\x80") == kFFFD + kFFFD);
    CHECK(valid_utf8("\xF0\x9F\x98") == kFFFD);                   // truncated: one maximal subpart
    CHECK(valid_utf8("\xF0\x9F\x98x") == kFFFD + "x");
    CHECK(valid_utf8("\xE2\x82") == kFFFD);
  }

  TEST_CASE("verify --json, --html, --draw with a contact file name that is not UTF-8: U+FFFD, exit 1") {
    TempDir d;
    const std::string name = "b\xFFx.txt";  // a legal Linux file name, not UTF-8
    d.copy("cli/box5.txt", name);
    d.copy("cli/box5.theirs", "theirs.txt");
    const Result js = run_in(d, {"verify", "--json", name, "theirs.txt"});
    CLI_CHECK_STATUS(js, 1);  // differences found, as with any other name (was 3: type_error.316)
    const nlohmann::json report = nlohmann::json::parse(js.out);  // strict UTF-8
    CHECK(report["contacts"] == "b" + kFFFD + "x.txt");
    const Result html = run_in(d, {"verify", "--html", "r.html", "--draw", "pics", name, "theirs.txt"});
    CLI_CHECK_STATUS(html, 1);
    const std::string page = d.read("r.html");
    CHECK(exactgrasp::valid_utf8(page) == page);
    CHECK(contains(page, "<title>exactgrasp verify: b" + kFFFD + "x.txt vs theirs.txt</title>"));
    CHECK(contains(page, "\"contacts\": \"b" + kFFFD + "x.txt\""));
    std::size_t svgs = 0;
    for (const auto& e : fs::directory_iterator(d.path() / "pics")) {
      const std::string svg = slurp(e.path());
      CHECK(exactgrasp::valid_utf8(svg) == svg);
      CHECK(contains(svg, "(b" + kFFFD + "x.txt)"));
      ++svgs;
    }
    CHECK(svgs >= 2);
    // A name that is UTF-8 is written as it is.
    d.copy("cli/box5.txt", "b\xC3\xBCx.txt");
    const Result ok = run_in(d, {"verify", "--json", "b\xC3\xBCx.txt", "theirs.txt"});
    CLI_CHECK_STATUS(ok, 1);
    CHECK(nlohmann::json::parse(ok.out)["contacts"] == "b\xC3\xBCx.txt");
  }

  TEST_CASE("check --complete on 200,000 contacts: refused at once at the first contact its table cannot hold") {
    TempDir d;
    std::string big;
    for (int k = 0; k < 200000; ++k) big += std::to_string(k) + " 0 0 1 0 1\n";
    d.write("big.txt", big);
    d.write("proof.jsonl", "");
    const Result r = run_in(d, {"check", "--complete", "big.txt", "proof.jsonl"});
    CLI_CHECK_STATUS(r, 2);  // was 3: "too many contacts or out of memory"
    CHECK_MESSAGE(std::regex_search(r.err, std::regex("^exactgrasp check: big\\.txt:[0-9]+:1: more than [0-9]+ contacts: "
                                                      "[0-9]+ contacts would need [0-9]+ bytes for check --complete's table "
                                                      ".*more than the physical memory of [0-9]+ bytes")),
                  r.err);
    CHECK(!contains(r.err, "--help"));
    // The bound sits exactly on C(n, 3) + 1 bytes: box5's 5 contacts need 11.
    CHECK(exactgrasp::complete_check_bytes(5, 3) == 11);
    CHECK(exactgrasp::complete_check_bytes(5, 2) == 11);
    CHECK(exactgrasp::complete_check_bytes(2, 3) == 1);
    CHECK(exactgrasp::complete_check_bytes(200000, 3) == 1333313333400001ULL);
    d.copy("cli/box5.txt", "box5.txt");
    CLI_CHECK_STATUS(run_in(d, {"certify", "--complete", "box5.txt", "-o", "p.jsonl"}), 0);
    CLI_CHECK_STATUS(run_in(d, {"certify", "--complete", "--pairs", "box5.txt", "-o", "pp.jsonl"}), 0);
    CLI_CHECK_STATUS(run_in(d, {"check", "--complete", "--max-memory", "11", "box5.txt", "p.jsonl"}), 0);
    CLI_CHECK_STATUS(run_in(d, {"check", "--complete", "--max-memory", "12", "box5.txt", "p.jsonl"}), 0);
    const Result tight = run_in(d, {"check", "--complete", "--max-memory", "10", "box5.txt", "p.jsonl"});
    CLI_CHECK_STATUS(tight, 2);
    CHECK_MESSAGE(contains(tight.err, "box5.txt:7:1: more than 4 contacts: 5 contacts would need 11 bytes for check "
                                      "--complete's table (a byte per triple, C(n, 3), plus 1), more than the "
                                      "--max-memory of 10 bytes"),
                  tight.err);
    CLI_CHECK_STATUS(run_in(d, {"check", "--complete", "--pairs", "--max-memory", "11", "box5.txt", "pp.jsonl"}), 0);
    CLI_CHECK_STATUS(run_in(d, {"check", "--complete", "--pairs", "--max-memory", "10", "box5.txt", "pp.jsonl"}), 2);
    const Result without = run_in(d, {"check", "--max-memory", "10", "box5.txt", "p.jsonl"});
    CLI_CHECK_STATUS(without, 2);
    CHECK(contains(without.err, "add --complete"));
  }
}

TEST_SUITE("bounded messages") {
  TEST_CASE("a certificate file: a 1,000,000-character key, unknown, repeated or cut short, is quoted briefly") {
    TempDir d;
    d.copy("cli/box5.txt", "box5.txt");
    const std::string key(1000000, 'k');
    const std::string cert = "{\"grasp\": [0, 1, 2], \"fc\": false, \"normal\": [\"1\", \"0\", \"0\"]";
    d.write("unknown.jsonl", cert + ", \"" + key + "\": 1}\n");
    d.write("twice.jsonl", cert + ", \"" + key + "\": 1, \"" + key + "\": 2}\n");
    d.write("cut.jsonl", cert + ", \"" + key + "\n");
    d.write("value.jsonl", "{\"grasp\": [0, 1, 2], \"fc\": false, \"normal\": [\"" + key + "\", \"0\", \"0\"]}\n");
    for (const char* file : {"unknown.jsonl", "twice.jsonl", "cut.jsonl", "value.jsonl"})
      for (const bool complete : {false, true}) {
        std::vector<std::string> args{"check", "box5.txt", file};
        if (complete) args.insert(args.begin() + 1, "--complete");
        const Result r = run_in(d, args);
        CLI_CHECK_STATUS(r, 2);
        CHECK_MESSAGE(r.err.size() < 400, file << ": " << r.err.size() << " bytes: " << r.err.substr(0, 300));
        CHECK(contains(r.err, std::string(file) + ":1:"));
      }
    CHECK(contains(run_in(d, {"check", "box5.txt", "unknown.jsonl"}).err, "kkk...: unknown key"));
    CHECK(contains(run_in(d, {"check", "box5.txt", "twice.jsonl"}).err, "duplicate key 'kkk"));
  }

  TEST_CASE("a grasp-list header of 4,000 columns: the message names 8 of them and the count") {
    TempDir d;
    d.copy("cli/box5.txt", "box5.txt");
    std::string header;
    for (int k = 0; k < 4000; ++k) header += (k ? "," : "") + std::string("a_rather_long_column_name_") + std::to_string(k);
    d.write("wide.csv", header + "\n0,1,2\n");
    const Result r = run_in(d, {"verify", "--columns", "i,j,k", "box5.txt", "wide.csv"});
    CLI_CHECK_STATUS(r, 2);
    CHECK_MESSAGE(r.err.size() < 600, r.err.size() << " bytes");
    CHECK(contains(r.err, "wide.csv:1:1: header: no column named 'i' in the header (its columns: a_rather_long_column_name_0, "));
    CHECK(contains(r.err, "a_rather_long_column_name_7, ... (4000 columns))"));
    CHECK(!contains(r.err, "a_rather_long_column_name_8"));
    // Exactly 8 columns are all named, 9 are cut after the eighth.
    d.write("eight.csv", "c1,c2,c3,c4,c5,c6,c7,c8\n");
    CHECK(contains(run_in(d, {"verify", "--columns", "i,j,k", "box5.txt", "eight.csv"}).err, "c7, c8)"));
    d.write("nine.csv", "c1,c2,c3,c4,c5,c6,c7,c8,c9\n");
    CHECK(contains(run_in(d, {"verify", "--columns", "i,j,k", "box5.txt", "nine.csv"}).err, "c8, ... (9 columns))"));
    // A 100,000-character column name given to --columns and found in the header: later messages
    // name the column briefly.
    const std::string name(100000, 'n');
    d.write("long.csv", "i,j," + name + "\n0,1,x\n");
    const Result l = run_in(d, {"verify", "--columns", "i,j," + name, "box5.txt", "long.csv"});
    CLI_CHECK_STATUS(l, 2);
    CHECK_MESSAGE(l.err.size() < 400, l.err.size() << " bytes");
    CHECK(contains(l.err, "long.csv:2:5: column 3 (nnnn"));
    const Result big = run_in(d, {"verify", "--columns", "1,2," + std::string(100000, '7'), "box5.txt", "long.csv"});
    CLI_CHECK_STATUS(big, 2);
    CHECK_MESSAGE(big.err.size() < 400, big.err.size() << " bytes");
  }
}

namespace {

// Whether every file given parses as XML (Debian's python3, whose expat refuses ill-formed UTF-8
// and characters XML does not allow, such as U+FFFF); "" if so, else the parser's complaints.
std::string xml_problems(const TempDir& d, const std::vector<std::string>& files) {
  std::string script = "import sys, xml.etree.ElementTree as ET\nfor f in sys.argv[1:]:\n"
                       "    try:\n        ET.parse(f)\n    except Exception as e:\n        print(f, e)\n";
  d.write("parse.py", script);
  std::vector<std::string> args{"parse.py"};
  args.insert(args.end(), files.begin(), files.end());
  const Result r = run_in(d.path(), args, 60, std::string(), "/usr/bin/python3");
  REQUIRE_MESSAGE((r.exited() && r.status == 0), r);
  return r.out;
}

}  // namespace

TEST_SUITE("well-formed pictures") {
  TEST_CASE("ids with byte 0xFF, U+FFFE, U+FFFF, controls and markup, and a file name not UTF-8: every SVG is XML") {
    TempDir d;
    const std::string name = "odd\xFF.txt";
    d.write(name, "x y nx ny mu id\n"
                  "1 0 0 1 1/2 a\xFF" "b\n"
                  "3 0 0 1 1/2 c\xEF\xBF\xBF" "d\n"
                  "2 2 0 -1 1/2 e\x01<&>\"'f\n"
                  "0 1 1 0 1/2 g\xEF\xBF\xBE" "h\n"
                  "4 1 -1 0 1/2 \xC3\xBC\xF0\x9F\x98\x80\n");
    d.write("theirs.txt", "0 1 2\n0 1 3\n");
    CLI_CHECK_STATUS(run_in(d, {"draw", name, "-o", "all.svg"}), 0);
    CLI_CHECK_STATUS(run_in(d, {"draw", "--grasp", "0,1,2", name, "-o", "grasp.svg"}), 0);
    const Result v = run_in(d, {"verify", "--draw", "pics", "--html", "r.html", name, "theirs.txt"});
    CLI_REQUIRE_CLEAN(v);
    std::vector<std::string> files{"all.svg", "grasp.svg"};
    for (const auto& e : fs::directory_iterator(d.path() / "pics")) files.push_back("pics/" + e.path().filename().string());
    REQUIRE(files.size() >= 3);
    // The page's inline pictures, each as a document of its own.
    const std::string page = d.read("r.html");
    // A plain search, not std::regex: libstdc++'s regex executor recurses once per character
    // and overflows the stack on a page this size under AddressSanitizer.
    std::size_t k = 0;
    for (std::size_t at = page.find("<svg"); at != std::string::npos; at = page.find("<svg", at), ++k) {
      const std::size_t end = page.find("</svg>", at);
      REQUIRE(end != std::string::npos);
      files.push_back(d.write("inline-" + std::to_string(k) + ".svg", page.substr(at, end + 6 - at)));
      at = end + 6;
    }
    CHECK(k >= 1);
    CHECK_MESSAGE(xml_problems(d, files) == "", xml_problems(d, files));
    const std::string all = d.read("all.svg");
    CHECK(contains(all, "0 (a" + kFFFD + "b)"));
    CHECK(contains(all, "1 (c" + kFFFD + "d)"));
    CHECK(contains(all, "3 (g" + kFFFD + "h)"));
    CHECK(contains(all, "2 (e &lt;&amp;&gt;&quot;'f)"));
    CHECK(contains(all, "4 (\xC3\xBC\xF0\x9F\x98\x80)"));  // well-formed text is kept
    CHECK(contains(all, "odd" + kFFFD + ".txt: 5 contacts"));
    // xml_escape itself, on either side of the XML characters' edges.
    CHECK(exactgrasp::xml_escape("\xEF\xBF\xBD\xEF\xBF\xBE\xEF\xBF\xBF\xF0\x90\x80\x80") ==
          kFFFD + kFFFD + kFFFD + "\xF0\x90\x80\x80");
    CHECK(exactgrasp::xml_escape("\xED\x9F\xBF\xEE\x80\x80\x1F\x20") == "\xED\x9F\xBF\xEE\x80\x80  ");
  }

  TEST_CASE("draw with 32,000 co-located contacts is near-linear (was 15 s, quadratic in the labels)") {
    TempDir d;
    std::string same, cluster = "0 0 0 1 1/2\n10 0 0 1 1/2\n10 10 0 1 1/2\n";
    for (int k = 0; k < 32000; ++k) {
      same += "1 2 0 1 1/2\n";
      char b[40];
      std::snprintf(b, sizeof b, "1.%09d 2 0 1 1/2\n", k);  // distinct, all in one pixel
      cluster += b;
    }
    d.write("same.txt", same);
    d.write("cluster.txt", cluster);
    const double limit = sanitized() ? 120 : 8;  // about 0.5 s here; the quadratic placement took 15 s
    for (const char* f : {"same.txt", "cluster.txt"}) {
      const Result r = run_in(d, {"draw", f, "-o", "out.svg"}, limit);
      CLI_CHECK_STATUS(r, 0);
      CHECK_MESSAGE(r.seconds < limit, f << ": " << r.seconds << " s");
      const std::string svg = d.read("out.svg");
      std::size_t labels = 0;
      for (std::size_t p = svg.find("class=\"label\""); p != std::string::npos; p = svg.find("class=\"label\"", p + 1)) ++labels;
      CHECK(labels >= 3);       // some labels fit around the cluster ...
      CHECK(labels < 200);      // ... the rest are left to the tooltips
    }
  }
}

namespace {

const char* const kSetpriv = "/usr/bin/setpriv";  // util-linux: run as user nobody (65534)

// exactgrasp run as user nobody in `d` (made writable by all, like /tmp).
Result run_as_nobody(const TempDir& d, const std::vector<std::string>& args) {
  fs::permissions(d.path(), fs::perms::all);
  std::vector<std::string> a{"--reuid=65534", "--regid=65534", "--clear-groups", binary()};
  a.insert(a.end(), args.begin(), args.end());
  return run_in(d.path(), a, default_timeout(), std::string(), kSetpriv);
}

}  // namespace

TEST_SUITE("-o and permissions") {
  TEST_CASE("-o onto a root-owned mode-444 file: 'Permission denied' as the shell's > says, the file untouched") {
    if (::access(kSetpriv, X_OK) != 0 || ::geteuid() != 0) {
      MESSAGE("SKIP: needs root and " << kSetpriv << " to run as user nobody");
      return;
    }
    TempDir d;
    d.copy("cli/box5.txt", "box5.txt");
    d.write("ro", "old\n");
    fs::permissions(d.path() / "ro", fs::perms::owner_read | fs::perms::group_read | fs::perms::others_read);
    // The premise: nobody may write in the directory but not the file, and the shell refuses.
    const Result shell = run_in(d.path(), {"--reuid=65534", "--regid=65534", "--clear-groups", "/bin/sh", "-c", "echo x > ro"},
                                default_timeout(), std::string(), kSetpriv);
    CHECK(shell.status != 0);
    CHECK(contains(shell.err, "Permission denied"));
    for (const char* cmd : {"enumerate", "certify"}) {
      const Result r = run_as_nobody(d, {cmd, "box5.txt", "-o", "ro"});
      CLI_CHECK_STATUS(r, 2);  // was 0: replaced, and owned by nobody
      CHECK_MESSAGE(contains(r.err, std::string("exactgrasp ") + cmd + ": cannot write 'ro': Permission denied"), r.err);
      CHECK(!contains(r.err, "--help"));
      CHECK(d.read("ro") == "old\n");
      struct stat st {};
      REQUIRE(::stat((d.path() / "ro").c_str(), &st) == 0);
      CHECK(st.st_uid == 0);
      CHECK((st.st_mode & 07777) == 0444);
    }
    for (const auto& e : fs::directory_iterator(d.path())) CHECK(!contains(e.path().filename().string(), ".tmp-"));
    // Just off it: a file nobody may write is replaced (mode kept); root may write the 444 file.
    d.write("rw", "old\n");
    fs::permissions(d.path() / "rw", fs::perms::all);
    const std::string triples = run_in(d, {"enumerate", "box5.txt"}).out;
    REQUIRE(!triples.empty());
    CLI_CHECK_STATUS(run_as_nobody(d, {"enumerate", "box5.txt", "-o", "rw"}), 0);
    CHECK(d.read("rw") == triples);
    CLI_CHECK_STATUS(run_in(d, {"enumerate", "box5.txt", "-o", "ro"}), 0);
    CHECK(d.read("ro") == triples);
  }

  TEST_CASE("verify --draw DIR that cannot be created: a write error naming DIR and the reason, exit 2") {
    TempDir d;
    d.copy("cli/box5.txt", "box5.txt");
    d.copy("cli/box5.theirs", "theirs.txt");
    d.write("afile", "x\n");
    const Result r = run_in(d, {"verify", "--draw", "afile/pics", "box5.txt", "theirs.txt"});
    CLI_CHECK_STATUS(r, 2);
    CHECK_MESSAGE(contains(r.err, "exactgrasp verify: cannot create directory 'afile/pics': Not a directory"), r.err);
    CHECK(!contains(r.err, "--help"));  // not a usage error
    CHECK(r.out.empty());
    // An existing non-directory stays a usage error (docs/formats.md), and a creatable one works.
    CHECK(contains(run_in(d, {"verify", "--draw", "afile", "box5.txt", "theirs.txt"}).err, "--help"));
    CLI_CHECK_STATUS(run_in(d, {"verify", "--draw", "new/pics", "box5.txt", "theirs.txt"}), 1);
    CHECK(fs::is_directory(d.path() / "new" / "pics"));
    if (::access(kSetpriv, X_OK) == 0 && ::geteuid() == 0) {
      fs::create_directory(d.path() / "locked");
      fs::permissions(d.path() / "locked", fs::perms::owner_all | fs::perms::group_read | fs::perms::group_exec |
                                               fs::perms::others_read | fs::perms::others_exec);
      const Result p = run_as_nobody(d, {"verify", "--draw", "locked/pics", "box5.txt", "theirs.txt"});
      CLI_CHECK_STATUS(p, 2);
      CHECK_MESSAGE(contains(p.err, "cannot create directory 'locked/pics': Permission denied"), p.err);
    }
  }
}
