// `exactgrasp suite` (docs/suite.md): the frozen v1 is what its digest says and what the
// generators make; it refuses a tampered file; `suite run` scores the exact engine 100 %,
// double-brute exactly where verify says it is wrong, and counts a peer that aborts, crashes or
// hangs; its JUnit XML validates against tests/suite/junit.xsd and reads in Python.
#include <doctest/doctest.h>

#include <map>
#include <set>

#include <nlohmann/json.hpp>

#include "cli_support.hpp"
#include "exactgrasp/exact/reader.hpp"
#include "exactgrasp/fast/double_range.hpp"
#include "exactgrasp/fast/engines.hpp"
#include "exactgrasp/verify/grasp_list.hpp"
#include "exactgrasp/verify/verify.hpp"

using namespace cli_test;

namespace {

const std::string kDigest = "07c050ffaf3bc84d221253b04a5c5808dfec7926492fc86754f8c17c95a19e29";

std::string v1() { return source_dir() + "/suite/v1"; }

// The case names of the committed manifest, in order.
std::vector<std::string> case_names() {
  std::vector<std::string> out;
  const auto lines = lines_of(slurp(v1() + "/manifest"));
  for (std::size_t k = 1; k < lines.size(); ++k) out.push_back(lines[k].substr(0, lines[k].find(' ')));
  return out;
}

// The cases `suite run` scores in a test: all of them, or under the sanitizers every 7th (about
// 140, every family among them), passed as --case; the Release run scores all.
std::vector<std::string> scored_cases() {
  const auto all = case_names();
  if (!sanitized()) return all;
  std::vector<std::string> out;
  for (std::size_t k = 0; k < all.size(); k += 7) out.push_back(all[k]);
  return out;
}
// The --case option for scored_cases() (nothing when it is every case).
std::vector<std::string> case_option() {
  if (!sanitized()) return {};
  std::string list;
  for (const auto& n : scored_cases()) list += (list.empty() ? "" : ",") + n;
  return {"--case", list};
}

// A copy of the committed v1 under DIR/v1, for tampering.
void copy_v1(const TempDir& d) { fs::copy(v1(), d.path() / "v1", fs::copy_options::recursive); }

Result run_tool(const TempDir& d, const std::string& program, const std::vector<std::string>& args, double timeout = 60) {
  return run_in(d.path(), args, timeout, std::string(), program);
}

}  // namespace

TEST_CASE("suite v1: the pinned digest is sha256sum of SHA256SUMS, and sha256sum -c holds for every file") {
  TempDir d;
  const Result list = run_in(d, {"suite", "list"}, 30);
  CLI_CHECK_STATUS(list, 0);
  CHECK(contains(list.err, "suite v1 sha256 " + kDigest));
  CHECK(lines_of(list.out).size() == case_names().size());
  CHECK(case_names().size() >= 990);
  const Result sum = run_tool(d, "/usr/bin/sha256sum", {v1() + "/SHA256SUMS"});
  CLI_CHECK_STATUS(sum, 0);
  CHECK(starts_with(sum.out, kDigest + "  "));
  // Every file listed, checked by coreutils (cwd must be the version directory).
  const Result all = run_in(v1(), {"-c", "--quiet", "SHA256SUMS"}, 60, std::string(), "/usr/bin/sha256sum");
  CLI_CHECK_STATUS(all, 0);
  // 5 files a case and the manifest.
  CHECK(lines_of(slurp(v1() + "/SHA256SUMS")).size() == 5 * case_names().size() + 1);
}

TEST_CASE("suite v1: every list equals the exact engine's and the brute force's (suite check)") {
  TempDir d;
  // Every case; under the sanitizers the 48 of family:rectangle (explaining every FC triple of
  // every case costs minutes there), with the counts that depend on all of them left to Release.
  std::vector<std::string> args{"suite", "check"};
  std::size_t selected = case_names().size();
  if (sanitized()) {
    args.insert(args.end(), {"--tags", "family:rectangle"});
    selected = 0;
    for (const auto& line : lines_of(slurp(v1() + "/manifest"))) selected += contains(line, "family:rectangle");
    CHECK(selected == 48);
  }
  const Result r = run_in(d, args, sanitized() ? 900 : 120);
  CLI_CHECK_STATUS(r, 0);
  CHECK(contains(r.out, std::to_string(selected) + " cases, every list equals the exact engine's and the brute force's"));
  // The decides: tags on every FC triple (issue 23): v1's manifest is frozen with those of the
  // first 32 FC triples, so they may only lack some, never hold one the complete set does not.
  // Cases of at most 32 triples (31, 32: the boundary) never differ; 38 of the larger ones do.
  if (!sanitized())
    CHECK(contains(r.out, "decides: tags on every FC triple: 38 of " + std::to_string(case_names().size()) +
                              " cases have more than v1's manifest, computed on the first 32 FC triples"));
  CHECK(contains(r.out, "decides rectangle-ac39ef1eed5d12b2: decides:a,decides:b1-ii,decides:c on every FC triple "
                        "(manifest: decides:a,decides:c)"));
  std::map<std::string, std::size_t> triples;  // case -> its number of FC triples (the manifest)
  for (const auto& line : lines_of(slurp(v1() + "/manifest"))) {
    const auto t = line.find(" triples=");
    if (t != std::string::npos) triples[line.substr(0, line.find(' '))] = std::stoul(line.substr(t + 9));
  }
  std::size_t listed = 0;
  for (const auto& line : lines_of(r.out)) {
    if (!starts_with(line, "decides ")) continue;
    ++listed;
    const std::string name = line.substr(8, line.find(':') - 8);
    INFO(line);
    CHECK(triples.at(name) > 32);
  }
  if (sanitized()) {
    CHECK(listed > 0);
    CHECK(contains(r.out, "decides: tags on every FC triple: " + std::to_string(listed) + " of " +
                              std::to_string(selected) + " cases have more than v1's manifest"));
  } else {
    CHECK(listed == 38);
    for (const char* small : {"a1-47181df544cea78c", "origin-4a57e42155802d08"})  // 31 and 32 FC triples
      CHECK_MESSAGE(!contains(r.out, std::string("decides ") + small + ":"), small);
  }
  const Result show = run_in(d, {"suite", "show", "rectangle-ac39ef1eed5d12b2"}, 60);
  CLI_CHECK_STATUS(show, 0);
  CHECK(contains(show.out, "\ndecides on every FC triple: decides:a,decides:b1-ii,decides:c\n"));
  CHECK(!contains(lines_of(show.out).at(0), "decides:b1-ii"));  // the frozen manifest line
}

TEST_CASE("suite build: a sample rebuilt from the generators is byte-identical to the committed v1") {
  TempDir d;
  const Result r = run_in(d, {"suite", "build", "out", "--sample", "37", "--jobs", "2"}, sanitized() ? 900 : 120);
  CLI_CHECK_STATUS(r, 0);
  const auto committed = lines_of(slurp(v1() + "/manifest"));
  const std::set<std::string> manifest(committed.begin(), committed.end());
  const auto built = lines_of(slurp(d.path() / "out" / "manifest"));
  REQUIRE(built.size() >= 20);
  CHECK(built[0] == "exactgrasp suite v1");
  std::size_t files = 0;
  for (std::size_t k = 1; k < built.size(); ++k) {
    INFO(built[k]);
    CHECK(manifest.count(built[k]) == 1);  // the same name (content hash) and tags
    const std::string name = built[k].substr(0, built[k].find(' '));
    for (const char* ext : {".txt", ".triples", ".pairs", ".triples.proof", ".pairs.proof"}) {
      CHECK(slurp(d.path() / "out" / "cases" / (name + ext)) == slurp(v1() + "/cases/" + name + ext));
      ++files;
    }
  }
  CHECK(files == 5 * (built.size() - 1));
  // The sample covers the sources: generator families, near offsets, magnitudes, regression.
  std::string all;
  for (const auto& l : built) all += l + "\n";
  for (const char* tag : {"source:generator", "source:regression", "offset:1e-", "magnitude:1e"})
    CHECK_MESSAGE(contains(all, tag), tag);
}

TEST_CASE("suite: a tampered, re-summed or unlisted file is refused, naming it (exit 2)") {
  const std::string name = case_names().at(10);
  {  // control: an untouched copy loads
    TempDir d;
    copy_v1(d);
    CLI_CHECK_STATUS(run_in(d, {"suite", "list", "--suite-dir", d.path().string()}, 30), 0);
  }
  {  // one byte of one case changed
    TempDir d;
    copy_v1(d);
    const fs::path f = d.path() / "v1" / "cases" / (name + ".triples");
    spit(f, slurp(f) + "0 1 2\n");
    for (const char* action : {"list", "run", "check"}) {
      std::vector<std::string> args{"suite", action, "--suite-dir", d.path().string()};
      if (std::string(action) == "run") args.insert(args.end(), {"--engine", "exact"});
      const Result r = run_in(d, args, 30);
      CLI_CHECK_STATUS(r, 2);
      CHECK(contains(r.err, "cases/" + name + ".triples"));
      CHECK(contains(r.err, "the file was changed (suite v1 is frozen)"));
      CHECK(r.out.empty());
    }
  }
  {  // the case changed and its line of SHA256SUMS updated to match: the digest refuses it
    TempDir d;
    copy_v1(d);
    const fs::path f = d.path() / "v1" / "cases" / (name + ".txt");
    spit(f, slurp(f) + "0 0 1 0 0 1\n");
    const Result sum = run_tool(d, "/usr/bin/sha256sum", {f.string()});
    const fs::path sums = d.path() / "v1" / "SHA256SUMS";
    std::string text = slurp(sums);
    const std::string rel = "  cases/" + name + ".txt\n";
    const auto at = text.find(rel);
    REQUIRE(at != std::string::npos);
    text.replace(at - 64, 64, sum.out.substr(0, 64));
    spit(sums, text);
    const Result r = run_in(d, {"suite", "list", "--suite-dir", d.path().string()}, 30);
    CLI_CHECK_STATUS(r, 2);
    CHECK(contains(r.err, "v1/SHA256SUMS"));
    CHECK(contains(r.err, "not the digest of suite v1 (" + kDigest + ")"));
  }
  {  // a file added that SHA256SUMS does not list
    TempDir d;
    copy_v1(d);
    spit(d.path() / "v1" / "cases" / "extra-0000000000000000.txt", "0 0 1 0 0 1\n");
    const Result r = run_in(d, {"suite", "list", "--suite-dir", d.path().string()}, 30);
    CLI_CHECK_STATUS(r, 2);
    CHECK(contains(r.err, "cases/extra-0000000000000000.txt"));
    CHECK(contains(r.err, "a file SHA256SUMS does not list"));
  }
}

TEST_CASE("suite run --engine exact passes 100 %, triples and pairs, on 1 and 2 jobs") {
  TempDir d;
  const std::string n = std::to_string(scored_cases().size());
  for (const auto& extra : std::vector<std::vector<std::string>>{{}, {"--pairs", "--jobs", "2"}}) {
    std::vector<std::string> args{"suite", "run", "--engine", "exact"};
    args.insert(args.end(), extra.begin(), extra.end());
    for (const auto& a : case_option()) args.push_back(a);
    const Result r = run_in(d, args, sanitized() ? 900 : 120);
    CLI_CHECK_STATUS(r, 0);
    CHECK(contains(r.out, "RESULT: pass " + n + " fail 0 tolerated 0 timeout 0 crash 0 of " + n + " in "));
  }
}

TEST_CASE("suite run --engine double-brute fails exactly the cases verify says it gets wrong") {
  TempDir d;
  for (const bool pairs : {false, true}) {
    std::vector<std::string> args{"suite", "run", "--engine", "double-brute", "--json", "score.json"};
    if (pairs) args.push_back("--pairs");
    for (const auto& a : case_option()) args.push_back(a);
    const Result r = run_in(d, args, sanitized() ? 900 : 120);
    CLI_CHECK_STATUS(r, 1);
    const auto j = nlohmann::json::parse(slurp(d.path() / "score.json"));
    const std::size_t scored = scored_cases().size();
    REQUIRE(j["cases"].size() == scored);
    std::size_t fails = 0, refused = 0;
    const exactgrasp::EngineEntry& e = exactgrasp::engine_entry(exactgrasp::EngineKind::double_brute);
    for (const auto& c : j["cases"]) {
      const std::string name = c["name"];
      INFO(name);
      const exactgrasp::ContactSet set = exactgrasp::read_contact_file(v1() + "/cases/" + name + ".txt");
      // Out of the double range (the 10^+-300 cases): refused, as `enumerate --engine
      // double-brute` refuses it (exit 2), and counted as a crash.
      if (const auto problem = exactgrasp::fast::double_range_problem(set)) {
        CHECK(c["outcome"] == "crash");
        CHECK(contains(c["message"].get<std::string>(), "refused (as enumerate refuses it, exit 2): "));
        ++refused;
        continue;
      }
      // The peer's own answer, through verify's library (not the suite's comparison).
      exactgrasp::EngineInput in(set, e.default_tolerance);
      std::vector<exactgrasp::ReportedGrasp> reported;
      if (pairs) {
        for (const auto& p : e.fc_pairs(in, nullptr)) reported.push_back({{p[0], p[1]}, reported.size() + 1});
      } else {
        e.triples(in, [&](std::uint32_t a, std::uint32_t b, std::uint32_t k) { reported.push_back({{a, b, k}, reported.size() + 1}); },
                  nullptr);
      }
      const exactgrasp::VerifyReport v = exactgrasp::verify_grasps(set, reported, pairs ? 2 : 3, 0);
      const bool wrong = v.missing + v.extra > 0;
      CHECK(c["outcome"] == (wrong ? "fail" : "pass"));
      CHECK(c["missing"] == v.missing);
      CHECK(c["extra"] == v.extra);
      fails += wrong;
    }
    CHECK(fails > (sanitized() ? 1 : 10));  // double-brute is wrong on a good part of the degenerate cases
    if (!sanitized()) CHECK(refused == 40);  // 20 families at 10^300 and at 10^-300
    CHECK(refused > 0);
    CHECK(j["totals"]["fail"] == fails);
    CHECK(contains(r.out, "RESULT: pass " + std::to_string(scored - fails - refused) + " fail " +
                              std::to_string(fails) + " tolerated 0 timeout 0 crash " + std::to_string(refused) +
                              " of "));
  }
}

TEST_CASE("suite run --tolerate-zero: a difference exactly on the boundary is tolerated, exit 0") {
  // a1-c5810efbc7b86d61: double-brute lists 4 9 10, on the FC boundary (margin exactly 0).
  TempDir d;
  const std::vector<std::string> base{"suite", "run", "--engine", "double-brute", "--case", "a1-c5810efbc7b86d61"};
  const Result fail = run_in(d, base, 30);
  CLI_CHECK_STATUS(fail, 1);
  CHECK(contains(fail.out, "fail      a1-c5810efbc7b86d61 "));
  CHECK(contains(fail.out, "  extra 4 9 10: reason on-boundary: "));
  CHECK(contains(fail.out, "margin 0 (~0)"));
  auto with = base;
  with.push_back("--tolerate-zero");
  const Result tol = run_in(d, with, 30);
  CLI_CHECK_STATUS(tol, 0);
  CHECK(contains(tol.out, "tolerated a1-c5810efbc7b86d61 "));
  CHECK(contains(tol.out, "RESULT: pass 0 fail 0 tolerated 1 timeout 0 crash 0 of 1 in "));
  // A positive band alone does not cover margin 0 (verify's rule).
  auto band = base;
  band.insert(band.end(), {"--tolerate-margin", "1"});
  CLI_CHECK_STATUS(run_in(d, band, 30), 1);
}

TEST_CASE("suite run --against: a peer that aborts, segfaults, hangs or prints garbage is counted, case by case") {
  TempDir d;
  // The n-th invocation (one job: the cases in manifest order) aborts, segfaults, hangs, prints
  // garbage, then answers right.
  spit(d.path() / "peer.sh",
       "n=$(cat count 2>/dev/null || echo 0); n=$((n + 1)); echo $n > count\n"
       "case $n in\n"
       "  1) kill -ABRT $$ ;;\n"
       "  2) kill -SEGV $$ ;;\n"
       "  3) sleep 60 ;;\n"
       "  4) echo hello ;;\n"
       "  *) exec " + binary() + " enumerate \"$1\" ;;\n"
       "esac\n");
  const Result r = run_in(d, {"suite", "run", "--against", "sh peer.sh {contacts}", "--tags", "family:errata",
                              "--timeout", "1", "--junit", "score.xml", "--tap", "score.tap", "--json", "score.json"},
                          60);
  CLI_CHECK_STATUS(r, 1);
  CHECK(r.seconds < 20);  // the hang cost its timeout, not 60 s
  std::vector<std::string> errata;
  for (const auto& n : case_names())
    if (starts_with(n, "errata-")) errata.push_back(n);
  REQUIRE(errata.size() == 6);
  CHECK(contains(r.out, "crash     " + errata[0] + " "));
  CHECK(contains(r.out, "exit status 134 (signal 6: Aborted)"));
  CHECK(contains(r.out, "crash     " + errata[1] + " "));
  CHECK(contains(r.out, "exit status 139 (signal 11: Segmentation fault)"));
  CHECK(contains(r.out, "timeout   " + errata[2] + " "));
  CHECK(contains(r.out, "no answer within 1 s (--timeout)"));
  CHECK(contains(r.out, "fail      " + errata[3] + " "));
  CHECK(contains(r.out, "unreadable output: "));
  CHECK(contains(r.out, "pass      " + errata[4] + " "));
  CHECK(contains(r.out, "pass      " + errata[5] + " "));
  CHECK(contains(r.out, "tag family:errata pass 2 fail 1 tolerated 0 timeout 1 crash 2"));
  CHECK(contains(r.out, "RESULT: pass 2 fail 1 tolerated 0 timeout 1 crash 2 of 6 in "));
  // TAP 13
  const auto tap = lines_of(slurp(d.path() / "score.tap"));
  REQUIRE(tap.size() >= 8);
  CHECK(tap[0] == "TAP version 13");
  CHECK(tap[1] == "1..6");
  CHECK(starts_with(tap[2], "not ok 1 - " + errata[0] + " # crash: exit status 134"));
  CHECK(starts_with(tap[4], "not ok 3 - " + errata[2] + " # timeout: "));
  CHECK(tap.back() == "ok 6 - " + errata[5]);
  // JUnit XML: valid against the schema (Debian's xmllint), and read by a Python consumer.
  // (libxml2-utils and python3-junitparser come from scripts/setup.sh: never skipped.)
  {
    const Result x = run_tool(d, "/usr/bin/xmllint",
                              {"--noout", "--schema", source_dir() + "/tests/suite/junit.xsd", "score.xml"});
    CHECK_MESSAGE(x.status == 0, x);
    CHECK(contains(x.err, "score.xml validates"));
  }
  // A real consumer: Debian's junitparser (what CI result plugins are built on) reads the same
  // counts and outcomes.
  spit(d.path() / "junit.py",
       "from junitparser import JUnitXml\n"
       "for s in JUnitXml.fromfile('score.xml'):\n"
       "    print(s.name, s.tests, s.failures, s.errors)\n"
       "    for c in s:\n"
       "        print(c.name, ' '.join(type(r).__name__ + ':' + str(r.type) for r in c.result) or 'pass')\n");
  const Result jp = run_tool(d, "/usr/bin/python3", {"junit.py"});
  CLI_CHECK_STATUS(jp, 0);
  const auto jl = lines_of(jp.out);
  REQUIRE(jl.size() == 7);
  CHECK(starts_with(jl[0], "suite-v1"));
  CHECK(contains(jl[0], " 6 1 3"));
  CHECK(jl[1] == errata[0] + " Error:crash");
  CHECK(jl[2] == errata[1] + " Error:crash");
  CHECK(jl[3] == errata[2] + " Error:timeout");
  CHECK(starts_with(jl[4], errata[3] + " Failure:"));
  CHECK(jl[5] == errata[4] + " pass");
  CHECK(jl[6] == errata[5] + " pass");
  spit(d.path() / "read.py",
       "import sys, xml.etree.ElementTree as ET\n"
       "root = ET.parse('score.xml').getroot()\n"
       "cases = root.findall('./testsuite/testcase')\n"
       "out = {c.get('name'): ('failure' if c.find('failure') is not None else c.find('error').get('type')"
       " if c.find('error') is not None else 'pass') for c in cases}\n"
       "print(root.get('tests'), root.get('failures'), root.get('errors'))\n"
       "for name in sorted(out): print(name, out[name])\n");
  const Result py = run_tool(d, "/usr/bin/python3", {"read.py"});
  CLI_CHECK_STATUS(py, 0);
  const auto lines = lines_of(py.out);
  REQUIRE(lines.size() == 7);
  CHECK(lines[0] == "6 1 3");
  CHECK(lines[1] == errata[0] + " crash");
  CHECK(lines[2] == errata[1] + " crash");
  CHECK(lines[3] == errata[2] + " timeout");
  CHECK(lines[4] == errata[3] + " failure");
  CHECK(lines[5] == errata[4] + " pass");
}

TEST_CASE("suite run on a wrong peer: fail with verify's reasons, one-based if asked, JUnit valid") {
  TempDir d;
  // Every errata case has 3 contacts; '1 2 3' (one-based) claims the one triple FC.
  const Result r = run_in(d, {"suite", "run", "--against", "echo 1 2 3", "--one-based", "--tags", "family:errata",
                              "--junit", "score.xml"}, 30);
  CLI_CHECK_STATUS(r, 1);
  std::size_t fc = 0;
  for (const auto& n : case_names()) {
    if (!starts_with(n, "errata-")) continue;
    const bool is_fc = !slurp(v1() + "/cases/" + n + ".triples").empty();
    fc += is_fc;
    CHECK_MESSAGE(contains(r.out, std::string(is_fc ? "pass      " : "fail      ") + n + " "), n);
  }
  CHECK(fc == 3);  // docs/seed-errata.md: three "missed" (FC) and three "unsound" (not FC)
  CHECK(contains(r.out, "  extra 1 2 3: reason "));
  CHECK(contains(r.out, "RESULT: pass 3 fail 3 tolerated 0 timeout 0 crash 0 of 6 in "));
  CLI_CHECK_STATUS(run_tool(d, "/usr/bin/xmllint",
                              {"--noout", "--schema", source_dir() + "/tests/suite/junit.xsd", "score.xml"}),
                     0);
}

TEST_CASE("suite export json|text|csv, suite show, and usage errors") {
  TempDir d;
  for (const char* format : {"json", "text", "csv"}) {
    const Result r = run_in(d, {"suite", "export", std::string("out-") + format, "--format", format, "--tags",
                                "family:errata"}, 30);
    CLI_CHECK_STATUS(r, 0);
    CHECK(contains(r.out, "exported 6 cases of suite v1"));
    CHECK(starts_with(slurp(d.path() / (std::string("out-") + format) / "index.txt"),
                      "exactgrasp suite v1 sha256 " + kDigest + "\n"));
  }
  for (const auto& n : case_names()) {
    if (!starts_with(n, "errata-")) continue;
    const auto j = nlohmann::json::parse(slurp(d.path() / "out-json" / (n + ".expected.json")));
    std::string triples;
    for (const auto& t : j["triples"]) triples += std::to_string(int(t[0])) + " " + std::to_string(int(t[1])) + " " +
                                                  std::to_string(int(t[2])) + "\n";
    CHECK(triples == slurp(v1() + "/cases/" + n + ".triples"));
    CHECK(nlohmann::json::parse(slurp(d.path() / "out-json" / (n + ".json")))["contacts"].size() == 3);
    CHECK(j["name"] == n);
    CHECK(slurp(d.path() / "out-text" / (n + ".triples.proof")) == slurp(v1() + "/cases/" + n + ".triples.proof"));
    CHECK(starts_with(slurp(d.path() / "out-csv" / (n + ".contacts.csv")), "x,y,lx,ly,rx,ry\n"));
    // The exported JSON is a contact file the tool reads: the same lists.
    const Result e = run_in(d, {"enumerate", (d.path() / "out-json" / (n + ".json")).string()});
    CLI_CHECK_STATUS(e, 0);
    CHECK(e.out == triples);
  }
  const std::string name = case_names().at(0);
  const Result show = run_in(d, {"suite", "show", name});
  CLI_CHECK_STATUS(show, 0);
  CHECK(starts_with(show.out, name + " n="));
  CHECK(contains(show.out, "/suite/v1/cases/" + name + ".triples.proof\n"));
  struct Bad {
    std::vector<std::string> args;
    const char* message;
  };
  for (const Bad& b : std::vector<Bad>{
           {{"suite"}, "give an action"},
           {{"suite", "frobnicate"}, "unknown action 'frobnicate'"},
           {{"suite", "run"}, "give the tool to score"},
           {{"suite", "run", "--engine", "exact", "--against", "x"}, "give the tool to score"},
           {{"suite", "run", "--engine", "nope"}, "unknown engine 'nope'"},
           {{"suite", "run", "--engine", "exact", "--tags", "no-such-tag"}, "no case of suite v1 has every tag"},
           {{"suite", "run", "--engine", "exact", "--jobs", "0"}, "--jobs must be at least 1"},
           {{"suite", "run", "--engine", "fast", "--tolerance", "-1/1000"}, "--tolerance must be >= 0"},
           {{"suite", "run", "--engine", "exact", "--timeout", "0"}, "--timeout must lie between 0.001 and 1e9"},
           {{"suite", "run", "--engine", "exact", "--header"}, "--header and --columns describe the output of --against"},
           {{"suite", "list", "--version", "v0"}, "unknown suite version 'v0'"},
           {{"suite", "show", "nope"}, "has no case 'nope'"},
           {{"suite", "export", "x", "--format", "xml"}, "--format expects json, text or csv"},
       }) {
    const Result r = run_in(d, b.args);
    INFO(r);
    CHECK(r.status == 2);
    CHECK(contains(r.err, b.message));
  }
}

TEST_CASE("suite: found installed beside bin/ (share/exactgrasp/suite), or at $EXACTGRASP_SUITE_DIR") {
  TempDir d;
  const fs::path prefix = d.path() / "prefix";
  fs::create_directories(prefix / "bin");
  fs::create_directories(prefix / "share" / "exactgrasp" / "suite");
  fs::copy_file(binary(), prefix / "bin" / "exactgrasp");
  fs::copy(v1(), prefix / "share" / "exactgrasp" / "suite" / "v1", fs::copy_options::recursive);
  const std::string installed = (prefix / "share" / "exactgrasp" / "suite" / "v1").string();
  const Result r = run_tool(d, (prefix / "bin" / "exactgrasp").string(), {"suite", "list", "--tags", "family:errata"});
  CLI_CHECK_STATUS(r, 0);
  CHECK(contains(r.err, "(" + installed + ")"));
  CHECK(lines_of(r.out).size() == 6);
  // Without share/ beside bin/: the source tree the binary was built from.
  const Result src = run_in(d, {"suite", "list", "--tags", "family:errata"});
  CLI_CHECK_STATUS(src, 0);
  CHECK(contains(src.err, "(" + v1() + ")"));
  // $EXACTGRASP_SUITE_DIR wins over both; --suite-dir over it.
  const std::string root = (prefix / "share" / "exactgrasp" / "suite").string();
  const Result env = run_tool(d, "/usr/bin/env", {"EXACTGRASP_SUITE_DIR=" + root, binary(), "suite", "list"});
  CLI_CHECK_STATUS(env, 0);
  CHECK(contains(env.err, "(" + installed + ")"));
  const Result opt = run_tool(d, "/usr/bin/env", {"EXACTGRASP_SUITE_DIR=/nonexistent", binary(), "suite", "list",
                                                  "--suite-dir", root});
  CLI_CHECK_STATUS(opt, 0);
  const Result missing = run_tool(d, "/usr/bin/env", {"EXACTGRASP_SUITE_DIR=/nonexistent", binary(), "suite", "list"});
  CLI_CHECK_STATUS(missing, 2);
  CHECK(contains(missing.err, "/nonexistent/v1/SHA256SUMS"));
}

TEST_CASE("suite run --html: one page with the totals, the tags and every case that did not pass") {
  TempDir d;
  const Result r = run_in(d, {"suite", "run", "--engine", "double-brute", "--tags", "family:a1", "--html", "page.html"}, 30);
  CLI_CHECK_STATUS(r, 1);
  const std::string page = slurp(d.path() / "page.html");
  CHECK(starts_with(page, "<!DOCTYPE html>"));
  CHECK(contains(page, "exactgrasp suite v1"));
  CHECK(contains(page, kDigest));
  CHECK(contains(page, "<td>a1-c5810efbc7b86d61</td><td>fail</td>"));
  CHECK(contains(page, "<td>family:a1</td>"));
  CHECK_FALSE(contains(page, "<td>a1-03a1f2db91ccbccc</td>"));  // passed: not listed
}

TEST_CASE("tests/suite/check_proofs.sh: accepts the committed proofs and refuses a proof with a line appended") {
  TempDir d;
  const std::string name = "errata-E3-missed-41472311689639ee";
  fs::create_directories(d.path() / "v1" / "cases");
  spit(d.path() / "v1" / "manifest", "exactgrasp suite v1\n" + name + " n=3\n");
  for (const char* ext : {".txt", ".triples", ".pairs", ".triples.proof", ".pairs.proof"})
    fs::copy_file(v1() + "/cases/" + name + ext, d.path() / "v1" / "cases" / (name + ext));
  const std::string script = source_dir() + "/tests/suite/check_proofs.sh";
  const fs::path checker = fs::path(binary()).parent_path() / "exactgrasp-check";
  const Result ok = run_tool(d, "/bin/sh", {script, checker.string(), (d.path() / "v1").string()});
  CLI_CHECK_STATUS(ok, 0);
  CHECK(contains(ok.out, "1 cases: every triple and pair proof accepted by exactgrasp-check"));
  const fs::path proof = d.path() / "v1" / "cases" / (name + ".triples.proof");
  spit(proof, slurp(proof) + "s 1 0 0 3 0 1 2\n");
  const Result bad = run_tool(d, "/bin/sh", {script, checker.string(), (d.path() / "v1").string()});
  CLI_CHECK_STATUS(bad, 1);
  CHECK(contains(bad.out, "refused: " + name + " (triples): "));
}
