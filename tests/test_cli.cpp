// Golden tests of the exactgrasp command (docs/formats.md "Command line"): every command, every
// exit status, exact stdout. Each run happens in a fresh temporary directory, with a timeout.
//
// The goldens live in tests/data/golden/. They were produced once by the tool and then checked:
//  * box5 (tests/data/cli/box5.txt, a 4 x 2 box; contacts c0 (1,0) n=(0,1), c1 (3,0) n=(0,1),
//    c2 (2,2) n=(0,-1), c3 (0,1) n=(1,0), c4 (4,1) n=(-1,0), all mu = 1/2) BY HAND:
//    Pairs. c3-c4 is FC: the segment joining them lies along both normals (strictly inside both
//    cones); its four wrenches (1,1/2,-1), (1,-1/2,-1), (-1,1/2,3), (-1,-1/2,-1) have rank 3 and
//    sum to 0. c0-c2 and c1-c2 are not: the segment has slope 2 = 1/mu, i.e. it lies exactly on a
//    cone edge of both (the boundary, not FC; v = (0,1,-1) separates c0-c2). Every other pair has
//    both cones in one open half-plane of force directions, or the segment outside a cone.
//    So the FC pairs are exactly {3 4}.
//    Triples. Every triple containing {3,4} is FC: 034, 134, 234. Write a = (1/2,1,1) (c0's right
//    edge), b = (-1/2,1,3) (c1's left edge); c2's edges give exactly -b and -a. For 012 the wrenches
//    are e0 = (-1/2,1,1), a, b, e1 = (1/2,1,3), -b, -a; the plane of a, b has normal a x b =
//    (2,-2,1) with e0 below (-2) and e1 above (+2), so they positively span R^3: FC (indeed
//    e0 + a + b + e1 + 2(-b) + 2(-a) = 0, the certificate's lambda 1 1 1 1 2 2). Not FC: 013 and
//    014 (all forces in the open half-plane v = (1,1) resp. (-1,1)), 023 (v = (0,1,-1): 0 on a,
//    -a, e0, > 0 on the rest), 123 (v = (2,-2,1): 0 on b, -b, -a and c3's left edge, 2 on the
//    others), and by the mirror x -> 4 - x (which swaps c0/c1 and c3/c4) 124 and 024.
//    So the FC triples are exactly 012 034 134 234.
//  * frictionless4: with mu = 0 everywhere three contacts have three wrenches, which cannot
//    positively span R^3 (that needs at least four), and a pair has two: nothing is FC.
//  * demo, edges6, and box5 again: by the independent exact test in cli_support.hpp
//    (a separating plane through two wrenches, written from the definition), in-process below.
//  * verify for box5: the goldens keep the lines the spec fixes (summary, differences,
//    duplicates); of the explanations the tests check the facts above: the separating normals
//    (2,-2,1) of 1 2 3 and (0,1,-1) of the pair 0 2, and the wrenches lying on those planes.
//  * check on box5.tampered.jsonl: lambda 2 of 012 changed to 3 leaves the sum 1*(-a) =
//    (-1/2,-1,-1); 013's normal negated to (-2,1,0) gives w[4] = c3's left edge (1,1/2,-1) the
//    product -3/2 < 0, and w[0..3] products 2, 0, 2, 0 >= 0: so w[4] is the first it cuts.
#include <doctest/doctest.h>

#include <sstream>

#include <nlohmann/json.hpp>


#include "cli_support.hpp"
#include "exactgrasp/engine/stats.hpp"
#include "exactgrasp/exact/reader.hpp"
#include "exactgrasp/fuzz/corpus.hpp"
#include "exactgrasp/fuzz/generators.hpp"

using namespace cli_test;

namespace {

// The commands formats.md and the README name; the build may have more (see all_commands).
const std::vector<std::string> kCommands = {"enumerate", "verify", "certify", "check", "demo"};

// Every command the top-level help lists ("  name   summary" lines).
std::vector<std::string> all_commands() {
  TempDir dir;
  const Result r = run_in(dir, {"--help"});
  std::vector<std::string> out;
  for (const auto& line : lines_of(r.out)) {
    if (line.size() < 3 || line[0] != ' ' || line[1] != ' ' || line[2] == ' ') continue;
    const auto end = line.find(' ', 2);
    if (end == std::string::npos) continue;
    out.push_back(line.substr(2, end - 2));
  }
  return out;
}

std::string golden(const std::string& name) { return slurp(data("golden/" + name)); }

exactgrasp::ContactSet load(const std::string& fixture) {
  return exactgrasp::read_contact_file(data(fixture));
}

std::size_t count_lines(const std::string& s) {
  return static_cast<std::size_t>(std::count(s.begin(), s.end(), '\n'));
}

// verify's report reduced to the lines the spec fixes: the summary line, one line per difference
// ("missing i j k" / "extra i j k") and the duplicates, in order; explanations dropped.
std::string skeleton(const std::string& report) {
  std::string out;
  for (const auto& line : lines_of(report))
    if (starts_with(line, "missing") || starts_with(line, "extra") || starts_with(line, "duplicate"))
      out += line + "\n";
  return out;
}

// The indented explanation lines that follow the line `header` in a verify report.
std::string explanation(const std::string& report, const std::string& header) {
  const auto lines = lines_of(report);
  std::string out;
  for (std::size_t k = 0; k < lines.size(); ++k) {
    if (lines[k] != header) continue;
    for (std::size_t j = k + 1; j < lines.size() && starts_with(lines[j], "  "); ++j) out += lines[j] + "\n";
    break;
  }
  return out;
}

// The decimal number that starts right after the first `prefix` in `text` (npos if none).
std::size_t number_after(const std::string& text, const std::string& prefix) {
  const auto at = text.find(prefix);
  if (at == std::string::npos) return std::string::npos;
  const auto from = at + prefix.size();
  const auto to = text.find_first_not_of("0123456789", from);
  if (to == from) return std::string::npos;
  return std::stoul(text.substr(from, to - from));
}

// The decimal number that ends right before the first `suffix` in `text` (npos if none).
std::size_t number_before(const std::string& text, const std::string& suffix) {
  const auto at = text.find(suffix);
  if (at == std::string::npos || at == 0) return std::string::npos;
  auto from = at;
  while (from > 0 && text[from - 1] >= '0' && text[from - 1] <= '9') --from;
  if (from == at) return std::string::npos;
  return std::stoul(text.substr(from, at - from));
}

// The rest of the line after the first `prefix` in `text` ("" if none).
std::string rest_of_line_after(const std::string& text, const std::string& prefix) {
  const auto at = text.find(prefix);
  if (at == std::string::npos) return "";
  const auto from = at + prefix.size();
  return text.substr(from, text.find('\n', from) - from);
}

// Runs and requires a clean exit with `status`; returns the result.
Result expect(const TempDir& dir, const std::vector<std::string>& args, int status) {
  Result r = run_in(dir, args);
  CLI_REQUIRE_CLEAN(r);
  REQUIRE_MESSAGE(r.status == status, r);
  return r;
}

}  // namespace

// ---- the runner itself -----------------------------------------------------------------------

TEST_CASE("the runner sees exit status, both streams, and honours its timeout") {
  TempDir dir;
  const Result ok = run_in(dir, {"--version"});
  CHECK(ok.exited());
  CHECK(ok.status == 0);
  CHECK(starts_with(ok.out, "exactgrasp "));
  CHECK(ok.err.empty());
  const Result bad = run_in(dir, {});
  CHECK(bad.status == 2);
  CHECK(bad.out.empty());
  CHECK(starts_with(bad.err, "usage:"));
  CHECK(dir.entries().empty());  // runs happen in the directory and left nothing there
  // A child that does not finish in time is killed and reported, not waited for: enumerate on
  // 600 contacts (36 million triples) runs for many seconds; it is stopped after a quarter.
  std::string big;
  std::uint32_t x = 12345;
  for (int k = 0; k < 600; ++k) {
    x = x * 1103515245u + 12345u;
    const auto px = static_cast<int>((x >> 8) % 1000);
    x = x * 1103515245u + 12345u;
    const auto py = static_cast<int>((x >> 8) % 1000);
    big += std::to_string(px) + " " + std::to_string(py) + " " + std::to_string(500 - px) + " " +
           std::to_string(500 - py + (px == 500 && py == 500)) + " 1/3\n";
  }
  dir.write("big.txt", big);
  const Result slow = run_in(dir, {"enumerate", "big.txt"}, 0.25);
  CHECK(slow.timed_out);
  CHECK_FALSE(clean(slow));
  CHECK(slow.seconds < 0.25 + 2.0);
  const Result never = run_in(dir, {"demo"}, 0.0);
  CHECK(never.timed_out);
}

// ---- usage, help, exit status 2 for bad usage ----------------------------------------------

TEST_CASE("top-level help and usage") {
  TempDir dir;
  for (const std::string h : {"--help", "-h", "help"}) {
    CAPTURE(h);
    const Result r = expect(dir, {h}, 0);
    CHECK(starts_with(r.out, "usage: exactgrasp <command>"));
    CHECK(r.err.empty());
    for (const auto& c : kCommands) CHECK_MESSAGE(contains(r.out, "\n  " + c + " "), c);
    CHECK(contains(r.out, "Exit status: 0 success, 1"));
  }
  {  // no command at all: usage on stderr, exit 2
    const Result r = expect(dir, {}, 2);
    CHECK(r.out.empty());
    CHECK(starts_with(r.err, "usage: exactgrasp <command>"));
  }
  {  // an unknown command: exit 2, named on stderr, nothing on stdout
    const Result r = expect(dir, {"enumerat", "x.txt"}, 2);
    CHECK(r.out.empty());
    CHECK(contains(r.err, "unknown command 'enumerat'"));
    CHECK(contains(r.err, "usage:"));
  }
  {  // an option where the command should be
    const Result r = expect(dir, {"--pairs"}, 2);
    CHECK(r.out.empty());
    CHECK(contains(r.err, "'--pairs'"));
  }
}

TEST_CASE("every command's --help: exit 0, stdout starts with its usage line") {
  TempDir dir;
  const auto commands = all_commands();
  for (const auto& c : kCommands) CHECK_MESSAGE(std::find(commands.begin(), commands.end(), c) != commands.end(), c);
  for (const auto& c : commands) {
    CAPTURE(c);
    for (const std::string h : {"--help", "-h"}) {
      const Result r = expect(dir, {c, h}, 0);
      CHECK(starts_with(r.out, "usage: exactgrasp " + c));
      CHECK(r.err.empty());
    }
    // --help wins wherever it stands, even after other (possibly bad) arguments.
    const Result r = expect(dir, {c, "no-such-file.txt", "--help"}, 0);
    CHECK(starts_with(r.out, "usage: exactgrasp " + c));
  }
  // The help texts name the exit statuses the spec fixes.
  CHECK(contains(expect(dir, {"verify", "--help"}, 0).out, "0 iff M = E = 0; 1 if there are differences; 2"));
  CHECK(contains(expect(dir, {"check", "--help"}, 0).out, "1 otherwise, or no certificate at all; 2 bad input"));
}

TEST_CASE("bad usage of every command: exit 2, a message on stderr, nothing on stdout") {
  TempDir dir;
  dir.copy("cli/box5.txt", "box5.txt");
  dir.copy("golden/box5.triples", "box5.triples");
  dir.copy("golden/box5.certs.jsonl", "certs.jsonl");
  struct Case {
    std::vector<std::string> args;
    std::string message;
  };
  const std::vector<Case> cases = {
      {{"enumerate", "--frobnicate", "box5.txt"}, "unknown option '--frobnicate'"},
      {{"enumerate", "-x", "box5.txt"}, "unknown option '-x'"},
      {{"enumerate"}, "expected CONTACTS, got 0 argument(s)"},
      {{"enumerate", "box5.txt", "box5.txt"}, "expected CONTACTS, got 2 argument(s)"},
      {{"enumerate", "box5.txt", "-o"}, "-o needs a value"},
      {{"enumerate", "--pairs=yes", "box5.txt"}, "--pairs takes no value"},
      {{"enumerate", "--engine", "quantum", "box5.txt"}, "unknown engine 'quantum'"},
      {{"enumerate", "--engine=quantum", "box5.txt"}, "unknown engine 'quantum'"},
      {{"verify", "box5.txt"}, "expected CONTACTS GRASPS, got 1 argument(s)"},
      {{"verify", "box5.txt", "box5.triples", "box5.triples"}, "expected CONTACTS GRASPS"},
      {{"verify", "-o", "out.txt", "box5.txt", "box5.triples"}, "unknown option '-o'"},
      {{"verify", "--engine", "brute", "box5.txt", "box5.triples"}, "unknown option '--engine'"},
      {{"certify"}, "expected CONTACTS [GRASPS], got 0 argument(s)"},
      {{"certify", "box5.txt", "box5.triples", "box5.triples"}, "expected CONTACTS [GRASPS]"},
      {{"certify", "--frobnicate", "box5.txt"}, "unknown option '--frobnicate'"},
      {{"check", "box5.txt"}, "expected CONTACTS CERTIFICATES [GRASPS], got 1 argument(s)"},
      {{"check", "--frobnicate", "box5.txt", "certs.jsonl"}, "unknown option '--frobnicate'"},
      {{"check", "box5.txt", "certs.jsonl", "box5.triples"}, "add --complete"},
      {{"certify", "--complete", "box5.txt", "box5.triples"}, "give no GRASPS"},
      {{"demo", "box5.txt"}, "got 1 argument(s)"},
      {{"demo", "--frobnicate"}, "unknown option '--frobnicate'"},
  };
  for (const auto& c : cases) {
    const Result r = run_in(dir, c.args);
    CLI_REQUIRE_CLEAN(r);
    CHECK_MESSAGE(r.status == 2, r);
    CHECK_MESSAGE(r.out.empty(), r);
    CHECK_MESSAGE(contains(r.err, c.message), r);
    CHECK_MESSAGE(starts_with(r.err, "exactgrasp " + c.args[0] + ": "), r);
  }
  CHECK(dir.entries() == std::vector<std::string>{"box5.triples", "box5.txt", "certs.jsonl"});
}

// ---- enumerate -------------------------------------------------------------------------------

TEST_CASE("the goldens are what an independent exact test says") {
  // The in-process half of the goldens' review (see the top of this file): the reader turns the
  // fixture into contacts, cli_support.hpp's independent test decides each grasp.
  struct Fixture {
    const char* contacts;
    const char* triples;
    const char* pairs;
  };
  for (const Fixture f : {Fixture{"cli/box5.txt", "box5.triples", "box5.pairs"},
                          Fixture{"cli/box5.json", "box5.triples", "box5.pairs"},
                          Fixture{"cli/demo.txt", "demo.triples", "demo.pairs"},
                          Fixture{"cli/edges6.txt", "edges6.triples", "edges6.pairs"}}) {
    CAPTURE(f.contacts);
    const auto set = load(f.contacts);
    CHECK(independent::canonical_list(set, false) == golden(f.triples));
    CHECK(independent::canonical_list(set, true) == golden(f.pairs));
  }
  const auto none = load("cli/frictionless4.csv");
  CHECK(none.size() == 4);
  CHECK(independent::canonical_list(none, false).empty());
  CHECK(independent::canonical_list(none, true).empty());
  // The hand-derived answer for box5 (top of this file), spelled out rather than read.
  CHECK(golden("box5.triples") == "0 1 2\n0 3 4\n1 3 4\n2 3 4\n");
  CHECK(golden("box5.pairs") == "3 4\n");
  // Non-trivial goldens: some grasps FC, some not.
  CHECK(count_lines(golden("demo.triples")) == 93);
  CHECK(count_lines(golden("demo.pairs")) == 9);
  CHECK(count_lines(golden("edges6.triples")) == 10);
  CHECK(golden("edges6.pairs") == "0 5\n3 5\n");
}

TEST_CASE("enumerate: exact canonical stdout, every engine spelling, text and JSON alike") {
  TempDir dir;
  for (const auto& [fixture, name] : std::vector<std::pair<std::string, std::string>>{
           {"cli/box5.txt", "box5.txt"},
           {"cli/box5.json", "box5.json"},
           {"cli/demo.txt", "demo.txt"},
           {"cli/edges6.txt", "edges6.txt"}}) {
    dir.copy(fixture, name);
    const std::string stem = name.substr(0, name.find('.'));
    CAPTURE(name);
    const std::string triples = golden(stem + ".triples"), pairs = golden(stem + ".pairs");
    // The default (exact) engine and the brute force give the same bytes, however spelled (on
    // box5 only: the runs are not free).
    std::vector<std::vector<std::string>> engines = {{}};
    if (stem == "box5" && name.back() == 't') engines = {{}, {"--engine", "brute"}, {"--engine=brute"}};
    for (const auto& engine : engines) {
      std::vector<std::string> args{"enumerate"};
      args.insert(args.end(), engine.begin(), engine.end());
      args.push_back(name);
      Result r = expect(dir, args, 0);
      CHECK(r.out == triples);
      CHECK(r.err.empty());
      args.insert(args.begin() + 1, "--pairs");
      r = expect(dir, args, 0);
      CHECK(r.out == pairs);
      CHECK(r.err.empty());
    }
  }
  // Options after the positional work too; "--" ends the options.
  CHECK(expect(dir, {"enumerate", "demo.txt", "--pairs"}, 0).out == golden("demo.pairs"));
  CHECK(expect(dir, {"enumerate", "--", "edges6.txt"}, 0).out == golden("edges6.triples"));
  {  // frictionless contacts: no FC triple, no FC pair, empty output, success
    dir.copy("cli/frictionless4.csv", "f.csv");
    Result r = expect(dir, {"enumerate", "f.csv"}, 0);
    CHECK(r.out.empty());
    CHECK(r.err.empty());
    r = expect(dir, {"enumerate", "--pairs", "f.csv"}, 0);
    CHECK(r.out.empty());
  }
}

TEST_CASE("enumerate --stats: stdout unchanged, stderr only stats lines that add up") {
  TempDir dir;
  dir.copy("cli/box5.txt", "box5.txt");
  const std::string triples = golden("box5.triples");
  const auto lines = [](const std::string& t) {
    std::vector<std::string> v;
    for (std::size_t p = 0; p < t.size();) {
      const std::size_t e = t.find('\n', p);
      v.push_back(t.substr(p, e - p));
      p = e == std::string::npos ? t.size() : e + 1;
    }
    return v;
  };
  const Result r = expect(dir, {"enumerate", "--stats", "box5.txt"}, 0);
  CHECK(r.out == triples);
  const auto err = lines(r.err);
  REQUIRE(!err.empty());
  for (const auto& l : err) CHECK(l.rfind("stats: ", 0) == 0);
  const std::size_t k = lines(triples).size();
  CHECK(contains(r.err, "stats: FC triples " + std::to_string(k) + ","));
  CHECK(contains(r.err, "triples by phase: (b) and angular order"));
  // Per source: "found" summed with "only it" of the pair row accounts for every triple.
  std::uint64_t pair_found = 0, others_only = 0;
  for (const auto& l : err)
    if (l.find("FC pair + any third") != std::string::npos) {
      std::istringstream in(l.substr(l.find("third") + 5));
      std::uint64_t proposed = 0, only = 0;
      in >> proposed >> pair_found >> only;
      CHECK(only == pair_found);
    } else if (l.find("(a) fan crossing ") != std::string::npos || l.find("(b) wrench on") != std::string::npos ||
               l.find("(b) anchor edge") != std::string::npos || l.find("(c) -w_il inside") != std::string::npos) {
      std::istringstream in(l.substr(l.find_first_of("0123456789", 10)));  // no digit in a source's name
      std::uint64_t proposed = 0, found = 0, only = 0;
      in >> proposed >> found >> only;
      CHECK(only <= found);
      others_only += only;
    }
  CHECK(pair_found > 0);
  CHECK(pair_found + others_only <= k);
  CHECK(contains(r.err, "later contacts inside an anchor's cone left out 0\n"));
  // Three copies of one contact: each anchor leaves out its later copies (2 + 1), and says so.
  dir.write("copies.txt", "0 0 1 0 1/2\n0 0 1 0 1/2\n0 0 1 0 1/2\n1 0 -1 0 1/2\n0 1 0 -1 1/2\n");
  CHECK(contains(expect(dir, {"enumerate", "--stats", "copies.txt"}, 0).err,
                 "later contacts inside an anchor's cone left out 3\n"));
  const Result b = expect(dir, {"enumerate", "--engine", "brute", "--stats", "box5.txt"}, 0);
  CHECK(b.out == triples);
  CHECK(contains(b.err, "stats: engine brute"));
}

TEST_CASE("enumerate --stats-json: the numbers of --stats, every source and counter, on every family") {
  // The JSON is generated from engine/stats.hpp's lists, as the text is: both must say the same
  // numbers, on sets that exercise every source (the fuzz families) and with 2 threads.
  TempDir dir;
  exactgrasp::fuzz::Rng rng(2027);
  std::size_t sets = 0, sources_seen = 0;
  const std::size_t step = sanitized() ? 4 : 1;
  std::size_t index = 0;
  for (const auto& f : exactgrasp::fuzz::families()) {
    const auto gen = exactgrasp::fuzz::generate(f, rng, {5, 9});
    if (index++ % step != 0) continue;
    CAPTURE(f.name);
    dir.write("s.txt", exactgrasp::fuzz::canonical_text(gen.set));
    for (const char* threads : {"1", "2"}) {
      const Result r = expect(dir, {"enumerate", "--threads", threads, "--stats", "--stats-json", "s.json", "s.txt"}, 0);
      const auto j = nlohmann::json::parse(dir.read("s.json"));
      CHECK(j["engine"] == "exact");
      const auto& es = j["engine_stats"];
      REQUIRE(es.is_object());
      // The totals line: FC triples, FC pairs, candidates, tested, rejected.
      const auto& c = es["counters"];
      CHECK(contains(r.err, "stats: FC triples " + std::to_string(c["triples"].get<std::uint64_t>()) + ", FC pairs " +
                                std::to_string(c["pairs"].get<std::uint64_t>()) + ", candidate triples " +
                                std::to_string(c["candidates"].get<std::uint64_t>()) + " (tested exactly " +
                                std::to_string(c["tested"].get<std::uint64_t>()) + ", rejected " +
                                std::to_string(c["rejected"].get<std::uint64_t>()) + ")"));
      CHECK(std::to_string(c["triples"].get<std::uint64_t>()) == std::to_string(lines_of(r.out).size()));
      // Every source's row of the table: its name, then proposed, found, only it.
      REQUIRE(es["sources"].size() == exactgrasp::EngineStats::kSources);
      for (const auto& src : es["sources"]) {
        char row[200];
        std::snprintf(row, sizeof row, "stats: %-46s %12llu %12llu %12llu\n", src["name"].get<std::string>().c_str(),
                      static_cast<unsigned long long>(src["proposed"].get<std::uint64_t>()),
                      static_cast<unsigned long long>(src["found"].get<std::uint64_t>()),
                      static_cast<unsigned long long>(src["only"].get<std::uint64_t>()));
        CHECK_MESSAGE(contains(r.err, row), row);
        sources_seen += src["found"].get<std::uint64_t>() > 0;
      }
      // The (b) row evaluations by condition: each nonzero one as the text prints it.
      std::uint64_t evaluations = 0;
      for (const auto& [name, v] : es["b_evaluations"].items()) {
        evaluations += v.get<std::uint64_t>();
        if (v.get<std::uint64_t>()) CHECK(contains(r.err, " " + name + " " + std::to_string(v.get<std::uint64_t>()) + ";"));
      }
      CHECK(evaluations == c["b_row_evaluations"].get<std::uint64_t>());
      CHECK(j["filter"]["exact"].is_number_unsigned());
      ++sets;
    }
  }
  CHECK(sets > 10);
  CHECK(sources_seen > 20);  // sources with triples, summed over the sets
  // The engines without engine counters: null; a bad path: exit 2 naming it, no file.
  dir.copy("cli/box5.txt", "box5.txt");
  expect(dir, {"enumerate", "--engine", "brute", "--stats-json", "b.json", "box5.txt"}, 0);
  const auto b = nlohmann::json::parse(dir.read("b.json"));
  CHECK(b["engine"] == "brute");
  CHECK(b["engine_stats"].is_null());
  const Result bad = expect(dir, {"enumerate", "--stats-json", "no/such/dir/s.json", "box5.txt"}, 2);
  CHECK(contains(bad.err, "no/such/dir/s.json"));
  CHECK(expect(dir, {"enumerate", "box5.txt", "--stats-json"}, 2).err.find("--stats-json") != std::string::npos);
}

TEST_CASE("enumerate --case-b: rows and wholesale give the same bytes; --stats counts per condition") {
  TempDir dir;
  dir.copy("cli/box5.txt", "box5.txt");
  const std::string triples = golden("box5.triples");
  for (const char* engine : {"exact", "fast"}) {
    const Result rows = expect(dir, {"enumerate", "--engine", engine, "--case-b", "rows", "--stats", "box5.txt"}, 0);
    const Result whole = expect(dir, {"enumerate", "--engine", engine, "--case-b", "wholesale", "box5.txt"}, 0);
    CHECK(rows.out == whole.out);
    if (std::string(engine) == "exact") CHECK(rows.out == triples);
    for (const char* cond : {"(b) b1-i: A.1 and A.2", "(b) b1-ii:", "(b) b2-ii: A.3", "(b) b2-iii: A.4", "stats: (b): source ",
                             "(b) a on F_l's boundary: projections along a", "stats: (b) row evaluations by condition: A.1 "})
      CHECK(contains(rows.err, cond));
  }
  const Result bad = expect(dir, {"enumerate", "--case-b", "some", "box5.txt"}, 2);
  CHECK(contains(bad.err, "--case-b"));
  expect(dir, {"enumerate", "--engine", "brute", "--case-b", "rows", "box5.txt"}, 2);
}

// The (c) structure's line of --stats: anchors that built it, arcs it answered.
std::pair<std::uint64_t, std::uint64_t> c_tree_stats(const std::string& err) {
  const std::string key = "stats: (c) by halfplane range reporting: anchors ";
  const auto at = err.find(key);
  REQUIRE(at != std::string::npos);
  std::uint64_t anchors = 0, arcs = 0;
  std::string word;
  std::istringstream in(err.substr(at + key.size()));
  in >> anchors;
  in.ignore(1) >> word >> arcs;  // ", arcs Q"
  return {anchors, arcs};
}

TEST_CASE("enumerate --c-sweep scan|tree|adaptive: the same bytes; --stats shows which built the (c) structure") {
  TempDir dir;
  dir.copy("cli/box5.txt", "box5.txt");
  exactgrasp::fuzz::Rng rng(21);
  // A polygon with many FC triples, and 'below' (every normal up: no FC triple, long (c) arcs,
  // so that the adaptive mode builds the structure; docs/engine.md "Adaptive").
  const std::string poly = dir.write("poly.txt", exactgrasp::fuzz::canonical_text(
                                                     exactgrasp::fuzz::random_polygon(rng, 120, 16, exactgrasp::Q(1))));
  exactgrasp::ContactSet below;
  for (int c = 0; c < 300; ++c) {
    const exactgrasp::Vec2 p{exactgrasp::Q(rng.between(-1000000, 1000000), 1000),
                             exactgrasp::Q(rng.between(-1000000, 1000000), 1000)};
    const exactgrasp::Vec2 nrm{exactgrasp::Q(rng.between(-1, 1)), exactgrasp::Q(rng.between(5, 9))};
    below.contacts.push_back(exactgrasp::contact_from_normal(p, nrm, exactgrasp::Q(1, 2)));
  }
  const std::string low = dir.write("below.txt", exactgrasp::fuzz::canonical_text(below));
  for (const std::string& set : {std::string("box5.txt"), poly, low}) {
    CAPTURE(set);
    const Result scan = expect(dir, {"enumerate", "--c-sweep", "scan", "--stats", set}, 0);
    const Result tree = expect(dir, {"enumerate", "--c-sweep", "tree", "--stats", set}, 0);
    const Result adaptive = expect(dir, {"enumerate", "--c-sweep", "adaptive", "--stats", set}, 0);
    const Result plain = expect(dir, {"enumerate", "--stats", set}, 0);
    CHECK(tree.out == scan.out);
    CHECK(adaptive.out == scan.out);
    CHECK(plain.out == scan.out);
    CHECK(expect(dir, {"enumerate", "--engine", "brute", set}, 0).out == scan.out);
    CHECK(c_tree_stats(scan.err) == std::pair<std::uint64_t, std::uint64_t>{0, 0});
    CHECK(c_tree_stats(tree.err).first > 0);  // the structure on every anchor with later contacts
    CHECK(c_tree_stats(plain.err) == c_tree_stats(adaptive.err));  // adaptive is the default
    if (set == low) {
      CHECK(scan.out.empty());
      CHECK(c_tree_stats(adaptive.err).first > 0);  // built by the adaptive mode too
      CHECK(c_tree_stats(adaptive.err).second > 1000);
    } else {
      CHECK(!scan.out.empty());
    }
  }
  CHECK(golden("box5.triples") == expect(dir, {"enumerate", "--c-sweep", "tree", "box5.txt"}, 0).out);
  const Result bad = expect(dir, {"enumerate", "--c-sweep", "trees", "box5.txt"}, 2);
  CHECK(contains(bad.err, "unknown --c-sweep 'trees' (expected scan, tree or adaptive)"));
  for (const char* engine : {"fast", "brute", "double-brute"})
    CHECK(contains(expect(dir, {"enumerate", "--engine", engine, "--c-sweep", "scan", "box5.txt"}, 2).err,
                   "--c-sweep applies to the engine exact"));
  CHECK(contains(expect(dir, {"enumerate", "--help"}, 0).out, "--c-sweep M"));
}

TEST_CASE("enumerate --engine fast --case-b: a row that disagrees with the split is counted and tested (issue 21); --shadow in both modes") {
  // Contact 0 has μ = 10⁻⁹; contact 1 lies on the line of its left edge with −w_0l inside F_1.
  // The double kernel's A.1 row fails there (ill-conditioned anchor frame): the engine before the
  // split printed nothing for --case-b rows.
  TempDir dir;
  const std::string set = dir.write("tiny.json", R"({"contacts": [
 {"p": ["-7/3", "2/3"], "edges": [["3", "3/1000000000"], ["3", "-3/1000000000"]]},
 {"p": ["-22/3", "399999997/600000000"], "edges": [["-26249999991/250000000", "-7200000021/200000000"],
                                                  ["-20250000027/250000000", "107999999919/1000000000"]]},
 {"p": ["4/3", "-7/3"], "edges": [["-2", "2"], ["2", "2"]]}]})");
  for (const char* engine : {"exact", "fast"}) {
    CAPTURE(engine);
    const Result rows = expect(dir, {"enumerate", "--engine", engine, "--case-b", "rows", "--stats", set}, 0);
    const Result whole = expect(dir, {"enumerate", "--engine", engine, "--case-b", "wholesale", set}, 0);
    CHECK(rows.out == "0 1 2\n");
    CHECK(whole.out == rows.out);
    const bool fast = std::string(engine) == "fast";
    CHECK(contains(rows.err, std::string("contacts whose A.1 row disagrees with the split ") + (fast ? "1" : "0")));
  }
  // The shadow runs either mode; the rows' run names the sign the doubles got wrong (exit 1).
  const Result sr = expect(dir, {"enumerate", "--engine", "fast", "--shadow", "--case-b", "rows", set}, 1);
  CHECK(contains(sr.out, "[(b) classes (dual sign, on A/B)] sign det[w_1l, w_0l, w_0r]: 0 / 1"));
  CHECK(contains(sr.out, "grasps: missing 0 extra 0 agree 1"));
  const Result sw = expect(dir, {"enumerate", "--engine", "fast", "--shadow", "--case-b", "wholesale", set}, 0);
  CHECK(contains(sw.out, "shadow: decisions "));
  CHECK(contains(sw.out, "grasps: missing 0 extra 0 agree 1"));
}

TEST_CASE("enumerate: the same contacts spelled differently give the same bytes") {
  TempDir dir;
  const std::string triples = golden("box5.triples"), pairs = golden("box5.pairs");
  const std::string bom = "\xEF\xBB\xBF";
  const std::vector<std::pair<std::string, std::string>> spellings = {
      // CRLF endings, a byte-order mark, tabs, commas, fractions and decimals for the same values.
      {"crlf.txt", bom + "1 0 0 1 0.5\r\n3,0,0,1,1/2\r\n\t2\t2\t0\t-1\t5e-1\r\n0 1 2 0 2/4\r\n"
                   "4 1 -1 0 0.50 # a comment\r\n"},
      // The same cones as explicit edges (left, right), and a scaled normal.
      {"edges.csv", "1,0, -1/2,1, 1/2,1\n3,0, -1,2, 1,2\n2,2, 1/2,-1, -1/2,-1\n0,1, 1,1/2, 1,-1/2\n"
                    "4,1, -1,-1/2, -1,1/2\n"},
      // Left and right given the other way round on three lines: the same cones (exact/reader.hpp
      // "Edge labels": relabelled when right -> left counter-clockwise would exceed pi).
      {"swapped.txt", "1 0  1/2 1  -1/2 1\n3 0 -1 2 1 2\n2 2  -1/2 -1  1/2 -1\n0 1 1 1/2 1 -1/2\n"
                      "4 1 -1 1/2 -1 -1/2\n"},
      // JSON numbers and strings, mixed; keys in any order; an id.
      {"mixed.json", R"({"contacts": [{"mu": 0.5, "n": [0, 1], "p": [1, 0]},
        {"p": ["3", 0], "n": [0, 7], "mu": "1/2", "id": "c1"},
        {"p": [2.0, 2e0], "edges": [["1/2", -1], [-0.5, "-1"]]},
        {"p": [0, 1], "n": [1, 0], "mu": 0.5},
        {"p": [4, 1], "n": [-1, 0], "mu": 5E-1}]})"},
      // The file name's case does not hide JSON.
      {"upper.JSON", slurp(data("cli/box5.json"))},
  };
  for (const auto& [name, text] : spellings) {
    CAPTURE(name);
    dir.write(name, text);
    CHECK(expect(dir, {"enumerate", name}, 0).out == triples);
    CHECK(expect(dir, {"enumerate", "--pairs", name}, 0).out == pairs);
  }
}

TEST_CASE("enumerate -o FILE: the file gets exactly stdout's bytes, stdout stays empty") {
  TempDir dir;
  dir.copy("cli/demo.txt", "demo.txt");
  Result r = expect(dir, {"enumerate", "-o", "out.txt", "demo.txt"}, 0);
  CHECK(r.out.empty());
  CHECK(r.err.empty());
  CHECK(dir.read("out.txt") == golden("demo.triples"));
  r = expect(dir, {"enumerate", "demo.txt", "--pairs", "-o=pairs.txt"}, 2);  // "-o=" is not a spelling
  CHECK(r.out.empty());
  r = expect(dir, {"enumerate", "demo.txt", "--pairs", "-o", "pairs.txt"}, 0);
  CHECK(dir.read("pairs.txt") == golden("demo.pairs"));
  {  // an existing file is replaced, not appended to
    dir.write("old.txt", std::string(100000, 'x'));
    expect(dir, {"enumerate", "demo.txt", "-o", "old.txt"}, 0);
    CHECK(dir.read("old.txt") == golden("demo.triples"));
  }
  {  // an empty result is an empty file
    dir.copy("cli/frictionless4.csv", "f.csv");
    expect(dir, {"enumerate", "f.csv", "-o", "empty.txt"}, 0);
    CHECK(dir.exists("empty.txt"));
    CHECK(dir.read("empty.txt").empty());
  }
  // Whatever happened, no temporary file is left beside the output.
  for (const auto& e : dir.entries()) CHECK_MESSAGE(!contains(e, ".tmp"), e);
}

TEST_CASE("-o into a place that cannot be written: exit 2, the path named, nothing left") {
  TempDir dir;
  dir.copy("cli/box5.txt", "box5.txt");
  fs::create_directory(dir.path() / "sub");
  for (const std::string target : {"no-such-dir/out.txt", "sub"}) {
    for (const std::string cmd : {"enumerate", "certify"}) {
      CAPTURE(target);
      CAPTURE(cmd);
      const Result r = expect(dir, {cmd, "box5.txt", "-o", target}, 2);
      CHECK(r.out.empty());
      CHECK(contains(r.err, "'" + target + "'"));
    }
  }
  CHECK(dir.entries() == std::vector<std::string>{"box5.txt", "sub"});
  CHECK(fs::is_empty(dir.path() / "sub"));
}

TEST_CASE("enumerate: a coordinate of 1e100000 (the documented largest exponent) works, quickly") {
  // reader.hpp: kMaxExponent = 100000, "1e100000 is fine". A far-away contact pushing left.
  TempDir dir;
  const std::string text = slurp(data("cli/box5.txt")) + "1e100000 1 -1 0 1/2\n";
  dir.write("huge.txt", text);
  const auto set = exactgrasp::read_contacts(text, "huge.txt");
  const std::string truth = independent::canonical_list(set, false);
  CHECK(count_lines(truth) > 4);  // the new contact takes part in FC triples
  const Result r = expect(dir, {"enumerate", "huge.txt"}, 0);
  CHECK(r.out == truth);
  CHECK(expect(dir, {"enumerate", "--pairs", "huge.txt"}, 0).out ==
        independent::canonical_list(set, true));
  // And one past the limit is a clean error naming the place.
  dir.write("huger.txt", slurp(data("cli/box5.txt")) + "1e100001 1 -1 0 1/2\n");
  const Result e = expect(dir, {"enumerate", "huger.txt"}, 2);
  CHECK(e.out.empty());
  CHECK(contains(e.err, "huger.txt:8:1: field 1 (x): "));
}

// ---- verify ----------------------------------------------------------------------------------

TEST_CASE("verify: an agreeing list, in any order and spelling, exits 0 with the summary only") {
  TempDir dir;
  dir.copy("cli/box5.txt", "box5.txt");
  dir.copy("cli/box5.json", "box5.json");
  dir.copy("cli/box5.grasps", "theirs.txt");  // scrambled, commas, CRLF, comments, blank line
  for (const std::string contacts : {"box5.txt", "box5.json"}) {
    const Result r = expect(dir, {"verify", contacts, "theirs.txt"}, 0);
    CHECK(r.out == "missing 0 extra 0 agree 4\n");
    CHECK(r.err.empty());
  }
  dir.copy("golden/box5.pairs", "pairs.txt");
  CHECK(expect(dir, {"verify", "--pairs", "box5.txt", "pairs.txt"}, 0).out == "missing 0 extra 0 agree 1\n");
  {  // enumerate's own output verifies, on the demo set too
    dir.copy("cli/demo.txt", "demo.txt");
    expect(dir, {"enumerate", "demo.txt", "-o", "mine.txt"}, 0);
    CHECK(expect(dir, {"verify", "demo.txt", "mine.txt"}, 0).out == "missing 0 extra 0 agree 93\n");
    expect(dir, {"enumerate", "--pairs", "demo.txt", "-o", "mine2.txt"}, 0);
    CHECK(expect(dir, {"verify", "--pairs", "demo.txt", "mine2.txt"}, 0).out == "missing 0 extra 0 agree 9\n");
  }
}

TEST_CASE("verify: one FC triple left out, one non-FC added, one listed twice -> exit 1, golden") {
  // The golden holds the lines the spec fixes; the explanations' wording is the verifier's to
  // design, so of them this checks the facts derived by hand (top of this file).
  TempDir dir;
  dir.copy("cli/box5.txt", "box5.txt");
  dir.copy("cli/box5.theirs", "theirs.txt");  // drops 1 3 4, adds 1 2 3 (twice: lines 5 and 7)
  const Result r = expect(dir, {"verify", "box5.txt", "theirs.txt"}, 1);
  CHECK(skeleton(r.out) == golden("box5.verify-theirs.skeleton"));
  CHECK(golden("box5.verify-theirs.skeleton") ==
        "missing 1 extra 1 agree 3\nextra 1 2 3\nmissing 1 3 4\nduplicate 1 2 3\n");
  CHECK(r.err.empty());
  CHECK(first_line(r.out) == "missing 1 extra 1 agree 3");
  // Each difference line is followed by at least one indented explanation line.
  const auto lines = lines_of(r.out);
  std::size_t diffs = 0;
  for (std::size_t k = 1; k < lines.size(); ++k) {
    if (starts_with(lines[k], "missing ") || starts_with(lines[k], "extra ")) {
      ++diffs;
      REQUIRE(k + 1 < lines.size());
      CHECK(starts_with(lines[k + 1], "  "));
      CHECK(lines[k + 1].find_first_not_of(' ') != std::string::npos);
    }
  }
  CHECK(diffs == 2);
  // 1 2 3 is not FC: the separating normal (2,-2,1) found by hand, exactly on the boundary.
  const std::string extra = explanation(r.out, "extra 1 2 3");
  CHECK_MESSAGE(contains(extra, "(2, -2, 1)"), extra);
  CHECK_MESSAGE(contains(extra, "degenerate"), extra);
  CHECK_MESSAGE(contains(extra, "w_1l, w_2l, w_2r, w_3l"), extra);  // the wrenches on that plane
  const std::string missing = explanation(r.out, "missing 1 3 4");
  CHECK_MESSAGE(contains(missing, "force closure"), missing);
  CHECK_MESSAGE(!contains(missing, "not force closure"), missing);
  const std::string dup = explanation(r.out, "duplicate 1 2 3");
  CHECK_MESSAGE(contains(dup, "5, 7"), dup);
}

TEST_CASE("verify --pairs: a non-FC pair listed twice -> exit 1, golden") {
  TempDir dir;
  dir.copy("cli/box5.json", "box5.json");
  dir.copy("cli/box5.pairs-theirs", "theirs.txt");
  const Result r = expect(dir, {"verify", "--pairs", "box5.json", "theirs.txt"}, 1);
  CHECK(skeleton(r.out) == golden("box5.verify-pairs-theirs.skeleton"));
  CHECK(golden("box5.verify-pairs-theirs.skeleton") == "missing 0 extra 1 agree 1\nextra 0 2\nduplicate 0 2\n");
  // 0 2 touch along a cone edge: v = (0,1,-1), 0 on c0's two wrenches and c2's right one.
  const std::string extra = explanation(r.out, "extra 0 2");
  CHECK_MESSAGE(contains(extra, "(0, 1, -1)"), extra);
  CHECK_MESSAGE(contains(extra, "w_0l, w_0r, w_2r"), extra);
  CHECK_MESSAGE(contains(explanation(r.out, "duplicate 0 2"), "3, 4"), r);
  // A pair list is not a triple list: read as triples it is bad input (line 2 has two indices).
  const Result e = expect(dir, {"verify", "box5.json", "theirs.txt"}, 2);
  CHECK(e.out.empty());
  CHECK(contains(e.err, "theirs.txt:2:4: index 3: "));
}

TEST_CASE("verify: an empty list misses everything; an exact FC set twice over is all duplicates") {
  TempDir dir;
  dir.copy("cli/box5.txt", "box5.txt");
  dir.write("empty.txt", "# nothing found\n\n");
  Result r = expect(dir, {"verify", "box5.txt", "empty.txt"}, 1);
  auto lines = lines_of(r.out);
  REQUIRE(!lines.empty());
  CHECK(lines[0] == "missing 4 extra 0 agree 0");
  CHECK(skeleton(r.out) == "missing 4 extra 0 agree 0\nmissing 0 1 2\nmissing 0 3 4\nmissing 1 3 4\nmissing 2 3 4\n");
  for (const std::string g : {"0 1 2", "0 3 4", "1 3 4", "2 3 4"}) CHECK(!explanation(r.out, "missing " + g).empty());
  // Duplicates alone are reported but are not differences: exit 0.
  dir.write("twice.txt", golden("box5.triples") + golden("box5.triples"));
  r = expect(dir, {"verify", "box5.txt", "twice.txt"}, 0);
  CHECK(skeleton(r.out) == "missing 0 extra 0 agree 4\nduplicate 0 1 2\nduplicate 0 3 4\nduplicate 1 3 4\n"
                           "duplicate 2 3 4\n");
  CHECK(contains(explanation(r.out, "duplicate 0 1 2"), "1, 5"));
  CHECK(contains(explanation(r.out, "duplicate 2 3 4"), "4, 8"));
}

// ---- certify and check -----------------------------------------------------------------------

TEST_CASE("certify then check: a round trip, to stdout and with -o") {
  TempDir dir;
  dir.copy("cli/box5.txt", "box5.txt");
  Result r = expect(dir, {"certify", "box5.txt"}, 0);
  CHECK(r.out == golden("box5.certs.jsonl"));
  CHECK(r.err.empty());
  CHECK(count_lines(r.out) == 10);  // every triple of 5 contacts
  // The hand-checked certificate of 012 (top of this file).
  CHECK(contains(r.out, R"({"basis":[0,1,2],"fc":true,"grasp":[0,1,2],"lambda":["1","1","1","1","2","2"]})"));
  r = expect(dir, {"certify", "-o", "certs.jsonl", "box5.txt"}, 0);
  CHECK(r.out.empty());
  CHECK(dir.read("certs.jsonl") == golden("box5.certs.jsonl"));
  r = expect(dir, {"check", "box5.txt", "certs.jsonl"}, 0);
  CHECK(no_about(r.out) == "certificates 10 hold 10 fail 0\n");
  CHECK(r.err.empty());
  // The certificates' verdicts are enumerate's: the FC ones are exactly the golden triples.
  std::string fc;
  for (const auto& line : lines_of(dir.read("certs.jsonl"))) {
    const auto at = line.find("\"grasp\":[");
    REQUIRE(at != std::string::npos);
    const auto from = at + 9, to = line.find(']', from);
    REQUIRE(to != std::string::npos);
    std::string g = line.substr(from, to - from);
    std::replace(g.begin(), g.end(), ',', ' ');
    if (contains(line, "\"fc\":true")) fc += g + "\n";
  }
  CHECK(fc == golden("box5.triples"));

  {  // pairs
    r = expect(dir, {"certify", "--pairs", "box5.txt", "-o", "pairs.jsonl"}, 0);
    CHECK(dir.read("pairs.jsonl") == golden("box5.pair-certs.jsonl"));
    CHECK(no_about(expect(dir, {"check", "--pairs", "box5.txt", "pairs.jsonl"}, 0).out) == "certificates 10 hold 10 fail 0\n");
  }
  {  // the demo set: every one of its 220 triples
    dir.copy("cli/demo.txt", "demo.txt");
    expect(dir, {"certify", "demo.txt", "-o", "demo.jsonl"}, 0);
    CHECK(count_lines(dir.read("demo.jsonl")) == 220);
    CHECK(no_about(expect(dir, {"check", "demo.txt", "demo.jsonl"}, 0).out) == "certificates 220 hold 220 fail 0\n");
  }
  {  // the grasps of a list, in its order, duplicates kept
    dir.copy("cli/box5.theirs", "theirs.txt");
    r = expect(dir, {"certify", "box5.txt", "theirs.txt"}, 0);
    const auto lines = lines_of(r.out);
    REQUIRE(lines.size() == 5);
    CHECK(contains(lines[0], "\"grasp\":[2,3,4]"));
    CHECK(contains(lines[1], "\"grasp\":[0,1,2]"));
    CHECK(contains(lines[2], "\"fc\":false,\"grasp\":[1,2,3]"));
    CHECK(lines[4] == lines[2]);
    dir.write("some.jsonl", r.out);
    CHECK(no_about(expect(dir, {"check", "box5.txt", "some.jsonl"}, 0).out) ==
          "certificates 5 hold 5 fail 0\nrepeated 1 2 3: lines 3, 5\n");
  }
  {  // certificates of one set do not prove anything about another
    // box5 with c2 moved up from (2,2) to (2,3). 012's certificate still holds (its lambdas are
    // equal on c2's two edges, a net force along c2's normal line, which the move keeps), but
    // 234's lambdas on c2 are 8 (left edge, f = (1/2,-1)) and 4 (right, f = (-1/2,-1)); moving a
    // force f by (0,1) adds -f_x to its torque, so the sum gains 8*(-1/2) + 4*(1/2) = -2 in
    // torque. The separating planes through c2's old wrenches cut its new ones.
    dir.write("moved.txt", "1 0 0 1 1/2\n3 0 0 1 1/2\n2 3 0 -1 1/2\n0 1 1 0 1/2\n4 1 -1 0 1/2\n");
    r = expect(dir, {"check", "moved.txt", "certs.jsonl"}, 1);
    CHECK(first_line(r.out) == "certificates 10 hold 5 fail 5");
    CHECK_FALSE(contains(r.out, "\nfails 0 1 2: "));
    CHECK(contains(r.out, "\nfails 2 3 4: sum of lambda*w is not 0\n"));
  }
}

TEST_CASE("check: tampered certificates fail, exit 1, golden report") {
  TempDir dir;
  dir.copy("cli/box5.txt", "box5.txt");
  dir.copy("cli/box5.tampered.jsonl", "t.jsonl");
  Result r = expect(dir, {"check", "box5.txt", "t.jsonl"}, 1);
  CHECK(no_about(r.out) == golden("box5.check-tampered.out"));
  CHECK(first_line(r.out) == "certificates 10 hold 8 fail 2");
  CHECK(r.err.empty());
  // Claims about the wrong verdict fail too: "not FC" for the FC triple 012 with its
  // neighbour's normal, "FC" for the non-FC 013 with 012's lambdas.
  dir.write("lies.jsonl",
            "{\"fc\":false,\"grasp\":[0,1,2],\"normal\":[\"0\",\"1\",\"-1\"]}\n"
            "{\"basis\":[0,1,2],\"fc\":true,\"grasp\":[0,1,3],\"lambda\":[\"1\",\"1\",\"1\",\"1\",\"2\",\"2\"]}\n"
            "{\"fc\":false,\"grasp\":[0,2,3],\"normal\":[\"0\",\"2\",\"-2\"]}\n");
  r = expect(dir, {"check", "box5.txt", "lies.jsonl"}, 1);
  const auto lines = lines_of(no_about(r.out));
  REQUIRE(lines.size() == 3);
  CHECK(lines[0] == "certificates 3 hold 1 fail 2");  // the third is 023's normal, doubled: it holds
  CHECK(starts_with(lines[1], "fails 0 1 2: "));
  CHECK(starts_with(lines[2], "fails 0 1 3: "));
  // An empty certificate file proves nothing: exit 1, and it says so (it used to "hold", exit 0).
  dir.write("none.jsonl", "");
  CHECK(no_about(expect(dir, {"check", "box5.txt", "none.jsonl"}, 1).out) ==
        "certificates 0 hold 0 fail 0\nno certificates: nothing is proved\n");
}

// ---- demo ------------------------------------------------------------------------------------

TEST_CASE("demo: exit 0, and its numbers are what the other commands say about its example") {
  TempDir dir;
  const Result ex = expect(dir, {"demo", "--print-example"}, 0);
  CHECK(ex.out == slurp(data("cli/demo.txt")));
  dir.write("demo.txt", ex.out);
  const Result d = expect(dir, {"demo"}, 0);
  CHECK(d.err.empty());

  const auto set = exactgrasp::read_contacts(ex.out, "demo.txt");
  const std::size_t n = set.size();
  const std::size_t all = n * (n - 1) * (n - 2) / 6;
  const std::size_t triples = count_lines(expect(dir, {"enumerate", "demo.txt"}, 0).out);
  const std::size_t pairs = count_lines(expect(dir, {"enumerate", "--pairs", "demo.txt"}, 0).out);
  CHECK(triples == 93);

  CHECK(number_after(d.out, "exactgrasp demo: ") == n);
  CHECK(number_before(d.out, " force-closure triples and ") == triples);
  CHECK(number_before(d.out, " FC pairs of ") == pairs);
  CHECK(number_before(d.out, " triples, in ") == all);
  CHECK(number_before(d.out, " certificates (FC") == all);
  CHECK(number_after(d.out, "independent checker: ") == all);
  expect(dir, {"certify", "demo.txt", "-o", "certs.jsonl"}, 0);
  CHECK(no_about(expect(dir, {"check", "demo.txt", "certs.jsonl"}, 0).out) ==
        "certificates " + std::to_string(all) + " hold " + std::to_string(all) + " fail 0\n");

  // The floating-point peer it diffs: the same numbers through the commands it names.
  const std::string claim0 = rest_of_line_after(d.out, "|det| <= 0 counted as zero:  ");
  CHECK(starts_with(claim0, "missing "));
  expect(dir, {"enumerate", "--engine", "double-brute", "demo.txt", "-o", "theirs.txt"}, 0);
  const Result v = run_in(dir, {"verify", "demo.txt", "theirs.txt"});
  CLI_REQUIRE_CLEAN(v);
  CHECK(first_line(v.out) == claim0);
  CHECK(v.status == (first_line(v.out) == "missing 0 extra 0 agree " + std::to_string(triples) ? 0 : 1));
  // The point of the demo: doubles get this degenerate set wrong.
  CHECK(v.status == 1);
  const std::string claim9 = rest_of_line_after(d.out, "|det| <= 1e-09 counted as zero:  ");
  CHECK(starts_with(claim9, "missing "));
  expect(dir, {"enumerate", "--engine", "double-brute", "--tolerance", "1e-9", "demo.txt", "-o", "t9.txt"}, 0);
  const Result v9 = run_in(dir, {"verify", "demo.txt", "t9.txt"});
  CLI_REQUIRE_CLEAN(v9);
  CHECK(first_line(v9.out) == claim9);
  // Each difference the demo shows ("     missing i j k" / "     extra i j k") is one verify
  // reports.
  std::size_t shown = 0;
  for (const auto& line : lines_of(d.out)) {
    if (!starts_with(line, "     missing ") && !starts_with(line, "     extra ")) continue;
    const std::string diff = line.substr(5);
    ++shown;
    CHECK_MESSAGE(contains(v.out + v9.out, "\n" + diff + "\n"), diff);
  }
  CHECK(shown > 0);
}

// ---- the spec's own example -------------------------------------------------------------------

TEST_CASE("the contact set printed in docs/formats.md is accepted") {
  // Its "thumb" lists the edges [-1,1], [-1,-1]: the cone between them is the quarter-plane
  // around -x; the two contacts touch along c1's cone edge (the segment from (1,0) to (0,1/2) has
  // slope -1/2, and c0's cone is +-atan(1/2) around +x): exactly on the boundary, not FC.
  TempDir dir;
  dir.write("spec.json", R"({
  "contacts": [
    { "p": ["0", "1/2"], "n": ["1", "0"], "mu": "1/2" },
    { "p": ["1", "0"], "edges": [["-1", "1"], ["-1", "-1"]], "id": "thumb" }
  ]
}
)");
  Result r = expect(dir, {"enumerate", "--pairs", "spec.json"}, 0);
  CHECK(r.out.empty());
  CHECK(r.err.empty());
  r = expect(dir, {"enumerate", "spec.json"}, 0);
  CHECK(r.out.empty());  // two contacts: no triple
  r = expect(dir, {"certify", "--pairs", "spec.json", "-o", "c.jsonl"}, 0);
  CHECK(contains(dir.read("c.jsonl"), "\"fc\":false,\"grasp\":[0,1]"));
  CHECK(no_about(expect(dir, {"check", "--pairs", "spec.json", "c.jsonl"}, 0).out) == "certificates 1 hold 1 fail 0\n");
}

// ---- once known bugs, now fixed: kept as regression tests ------------------------------------

TEST_CASE("verify: a failed write to stdout is an error, not success") {
  TempDir dir;
  dir.copy("cli/demo.txt", "demo.txt");
  dir.copy("golden/demo.triples", "mine.txt");
  const Result r = run_in(dir.path(), {"verify", "demo.txt", "mine.txt"}, default_timeout(), "/dev/full");
  CLI_REQUIRE_CLEAN(r);
  CHECK_MESSAGE(r.status == 2, r);
  CHECK_MESSAGE(contains(r.err, "cannot write standard output: No space left on device"), r);
}

TEST_CASE("a failed write to stdout is an error, not success") {
  // With stdout on a full device the output is lost: that is an error (status 2, a message),
  // never a silent success. (Was a bug in enumerate, certify, check and demo.)
  TempDir dir;
  dir.copy("cli/box5.txt", "box5.txt");
  dir.copy("golden/box5.certs.jsonl", "certs.jsonl");
  for (const std::vector<std::string>& args : {std::vector<std::string>{"enumerate", "box5.txt"},
                                              {"certify", "box5.txt"},
                                              {"check", "box5.txt", "certs.jsonl"},
                                              {"demo"}}) {
    const Result r = run_in(dir.path(), args, default_timeout(), "/dev/full");
    CLI_REQUIRE_CLEAN(r);
    CHECK_MESSAGE(r.status != 0, r);
    CHECK_MESSAGE(!r.err.empty(), r);
  }
}

// ---- Everything the command line says about one grasp agrees (issue 26.0) --------------------

TEST_CASE("CLI: margin > 0 iff enumerate lists it iff explain says FC iff its certificate, every family") {
  TempDir dir;
  exactgrasp::fuzz::Rng rng(2626);
  std::size_t grasps = 0, explained = 0;
  // Under the sanitizers every third family (each costs about 300 ms of process starts there);
  // the Release run takes them all. The case of each family stays the one it was.
  const std::size_t step = sanitized() ? 3 : 1;
  std::size_t index = 0;
  for (const auto& f : exactgrasp::fuzz::families()) {
    if (f.near && f.name != "near-line-of-action" && f.name != "near-mu0") continue;
    CAPTURE(f.name);
    const auto gen = exactgrasp::fuzz::generate(f, rng, {3, 6});
    if (index++ % step != 0) continue;
    dir.write("s.txt", exactgrasp::fuzz::canonical_text(gen.set));
    const std::size_t n = gen.set.size();
    for (const bool pairs : {false, true}) {
      std::vector<std::string> p = {"--pairs"};
      if (!pairs) p.clear();
      const auto with = [&](std::vector<std::string> a) {
        a.insert(a.begin() + 1, p.begin(), p.end());
        return a;
      };
      const std::string fc = expect(dir, with({"enumerate", "s.txt"}), 0).out;
      std::string all;
      std::vector<std::string> list;
      for (std::size_t i = 0; i < n; ++i)
        for (std::size_t j = i + 1; j < n; ++j)
          for (std::size_t k = pairs ? n : j + 1; k < (pairs ? n + 1 : n); ++k) {
            std::string g = std::to_string(i) + " " + std::to_string(j) + (pairs ? "" : " " + std::to_string(k));
            all += g + "\n";
            list.push_back(g);
          }
      dir.write("all.txt", all);
      // margin, for every grasp: positive exactly on enumerate's lines.
      const auto margins = lines_of(expect(dir, with({"margin", "--grasps", "all.txt", "s.txt"}), 0).out);
      REQUIRE(margins.size() == list.size() + 1);  // and the ranking line
      std::string positive;
      for (std::size_t x = 0; x < list.size(); ++x) {
        REQUIRE(starts_with(margins[x], "listed " + list[x] + "  margin "));
        const std::string m = margins[x].substr(("listed " + list[x] + "  margin ").size());
        if (m[0] != '0' && m[0] != '-') positive += list[x] + "\n";
      }
      CHECK(positive == fc);
      // certify every grasp, check: every certificate holds, the FC ones are enumerate's.
      expect(dir, with({"certify", "s.txt", "-o", "c.jsonl"}), 0);
      CHECK(expect(dir, with({"check", "s.txt", "c.jsonl"}), 0).status == 0);
      std::string certified;
      for (const auto& line : lines_of(dir.read("c.jsonl"))) {
        if (!contains(line, "\"fc\":true")) continue;
        const auto at = line.find("\"grasp\":[") + 9;
        std::string g = line.substr(at, line.find(']', at) - at);
        std::replace(g.begin(), g.end(), ',', ' ');
        certified += g + "\n";
      }
      CHECK(certified == fc);
      // explain (triples), on the first FC grasp and the first other one: its verdict, and a case
      // condition naming it force closure exactly when it is.
      bool seen_fc = pairs, seen_not = pairs;
      for (const auto& g : list) {
        const bool is_fc = contains("\n" + fc, "\n" + g + "\n");
        if ((is_fc && seen_fc) || (!is_fc && seen_not)) continue;
        (is_fc ? seen_fc : seen_not) = true;
        std::vector<std::string> a = {"explain", "s.txt"};
        std::istringstream in(g);
        for (std::string x; in >> x;) a.push_back(x);
        const std::string out = expect(dir, a, 0).out;
        CAPTURE(out);
        CHECK(contains(first_line(out), is_fc ? ": force closure" : ": not force closure"));
        CHECK(contains(out, "is force closure") == is_fc);
        ++explained;
      }
      grasps += list.size();
    }
  }
  CHECK(grasps > 300 / step);
  CHECK(explained > 30 / step);
}
