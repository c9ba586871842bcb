// exactgrasp quality (docs/formats.md "quality", docs/quality.md): the exact value, the certified
// enclosure, the closest facet, the JSON document, agreement with the library, and every bad input
// an exit 2 naming the option or the file and line.
#include <doctest/doctest.h>

#include <cstdlib>
#include <map>

#include <nlohmann/json.hpp>

#include "cli_support.hpp"
#include "exactgrasp/exact/quality.hpp"
#include "exactgrasp/exact/reader.hpp"
#include "exactgrasp/fuzz/corpus.hpp"
#include "exactgrasp/fuzz/generators.hpp"

using namespace cli_test;

namespace {

Result expect(const TempDir& dir, const std::vector<std::string>& args, int status) {
  Result r = run_in(dir, args, default_timeout() * 4);
  CLI_REQUIRE_CLEAN(r);
  REQUIRE_MESSAGE(r.status == status, r);
  return r;
}

// The antipodal pair of tests/test_quality.cpp and a third contact above it.
const char* kPair = "0 0 1 0 1/2\n2 0 -1 0 1/2\n1 1 0 -1 1/2\n";

// The arguments as one line, for messages.
std::string r_args(const std::vector<std::string>& args) {
  std::string s;
  for (const auto& a : args) s += (s.empty() ? "" : " ") + a;
  return s;
}

}  // namespace

TEST_CASE("quality: the exact value, its enclosure and the closest facet") {
  TempDir dir;
  dir.write("p.txt", kPair);
  const Result r = expect(dir, {"quality", "--center", "1", "0", "p.txt", "0", "1"}, 0);
  CHECK(r.out ==
        "quality L1 (~0.33333)\n"
        "eps^2 1/9\n"
        "eps 1/3\n"
        "eps in [0.33333333333333333333, 0.33333333333333333333]\n"
        "grasp 0 1: force closure\n"
        "parameters center (1, 0), torque scale 1, normalise normal\n"
        "closest facet w_1r, w_0r, w_0l on the plane (1, 2, 2).w = 1\n");
  CHECK(r.err.empty());
  // 1-based: the grasp and the facet's names follow --one-based
  const Result one = expect(dir, {"quality", "--one-based", "--center", "1", "0", "p.txt", "1", "2"}, 0);
  CHECK(contains(one.out, "grasp 1 2: force closure"));
  CHECK(contains(one.out, "closest facet w_2r, w_1r, w_1l"));
  // algebraic: unit edges, an enclosure certified by exact comparisons, no eps^2 line
  const Result a = expect(dir, {"quality", "--normalise", "edge", "--center", "1", "0", "--digits", "10", "p.txt", "0", "1"}, 0);
  CHECK(a.out ==
        "quality L1 (~0.29814)\n"
        "eps in [0.2981423969, 0.2981423970]: certified by exact algebraic comparisons (the wrenches need square roots)\n"
        "grasp 0 1: force closure\n"
        "parameters center (1, 0), torque scale 1, normalise edge\n"
        "closest facet w_1r, w_0r, w_0l\n");
  // not FC: eps = 0, no facet
  dir.write("b.txt", "0 0 1 0 1/2\n2 1 -1 0 1/2\n");
  const Result b = expect(dir, {"quality", "--metric", "Linf", "b.txt", "0", "1"}, 0);
  CHECK(contains(b.out, "eps^2 0\neps 0\neps in [0.00000000000000000000, 0.00000000000000000000]\n"));
  CHECK(contains(b.out, "grasp 0 1: not force closure (eps = 0)\n"));
  CHECK_FALSE(contains(b.out, "closest facet"));
}

TEST_CASE("quality --json equals the library on every option") {
  TempDir dir;
  dir.write("p.txt", kPair);
  const exactgrasp::ContactSet set = exactgrasp::read_contacts(kPair, "p.txt");
  struct Case {
    std::vector<std::string> opts;
    exactgrasp::QualityParams params;
  };
  std::vector<Case> cases;
  for (const char* m : {"L1", "Linf"})
    for (const char* n : {"normal", "edge", "none"}) {
      exactgrasp::QualityParams p;
      p.metric = std::string(m) == "L1" ? exactgrasp::QualityMetric::L1 : exactgrasp::QualityMetric::Linf;
      p.normalisation = std::string(n) == "normal" ? exactgrasp::ForceNormalisation::UnitNormal
                        : std::string(n) == "edge" ? exactgrasp::ForceNormalisation::UnitEdge
                                                   : exactgrasp::ForceNormalisation::None;
      p.center = {exactgrasp::Q(1, 2), exactgrasp::Q(1, 3)};
      p.torque_scale = exactgrasp::Q(3, 2);
      cases.push_back({{"--metric", m, "--normalise", n, "--center", "1/2", "1/3", "--torque-scale", "1.5"}, p});
      p.torque_scale = exactgrasp::Q(1, 4);
      cases.push_back({{"--metric", m, "--normalise", n, "--center", "0.5", "1/3", "--torque-scaling", "4"}, p});
      p.max_radius = true;
      cases.push_back({{"--metric", m, "--normalise", n, "--center", "1/2", "1/3", "--torque-scale", "max-radius"}, p});
    }
  for (const auto& c : cases) {
    std::vector<std::string> args = {"quality", "--json"};
    args.insert(args.end(), c.opts.begin(), c.opts.end());
    for (const char* x : {"p.txt", "0", "1", "2"}) args.push_back(x);
    CAPTURE(r_args(args));
    const auto j = nlohmann::json::parse(expect(dir, args, 0).out);
    const exactgrasp::Quality q = exactgrasp::grasp_quality(set, {0, 1, 2}, c.params);
    CHECK(j["format"] == "exactgrasp-quality/1");
    CHECK(j["fc"] == q.fc);
    CHECK(j["rational"] == q.rational);
    CHECK(exactgrasp::parse_rational(j["lower"].get<std::string>(), {}) == q.lower);
    CHECK(exactgrasp::parse_rational(j["upper"].get<std::string>(), {}) == q.upper);
    if (q.rational) CHECK(j["eps2"] == q.eps2.get_str());
    else CHECK(j["eps2"].is_null());
    CHECK(j["facet"].size() == (q.fc ? 3u : 0u));
  }
}

TEST_CASE("quality: bad input and usage exit 2 naming the option, file and line") {
  TempDir dir;
  dir.write("p.txt", kPair);
  dir.write("bad.txt", "0 0 1 0 1/2\n2 0 -1 0 -1\n");
  struct Case {
    std::vector<std::string> args;
    std::string message;
  };
  const std::vector<Case> cases = {
      {{"quality", "--metric", "L2", "p.txt", "0", "1"}, "--metric is L1 or Linf, got 'L2'"},
      {{"quality", "--normalise", "unit", "p.txt", "0", "1"}, "--normalise is normal, edge or none"},
      {{"quality", "--torque-scale", "0", "p.txt", "0", "1"}, "--torque-scale needs R > 0"},
      {{"quality", "--torque-scale", "-1/2", "p.txt", "0", "1"}, "--torque-scale needs R > 0"},
      {{"quality", "--torque-scaling", "0", "p.txt", "0", "1"}, "--torque-scaling needs S > 0"},
      {{"quality", "--torque-scale", "2", "--torque-scaling", "2", "p.txt", "0", "1"}, "give one"},
      {{"quality", "--torque-scale", "x", "p.txt", "0", "1"}, "--torque-scale: expected a number"},
      {{"quality", "--digits", "1001", "p.txt", "0", "1"}, "--digits needs an integer from 0 to 1000"},
      {{"quality", "--digits", "-1", "p.txt", "0", "1"}, "--digits needs an integer from 0 to 1000"},
      {{"quality", "--center", "1", "0", "p.txt", "0"}, ""},  // one contact is fine (not FC): see below
      {{"quality", "--center", "1/0", "0", "p.txt", "0", "1"}, "--center X: expected a number"},
      {{"quality", "p.txt", "0", "3"}, "<command line>:1:3: index 2: contact index 3 is out of range"},
      {{"quality", "p.txt", "0", "0"}, "<command line>"},
      {{"quality", "p.txt"}, "expected CONTACTS i [j ...] (1 to 8 contacts), got 1 argument(s)"},
      {{"quality", "bad.txt", "0", "1"}, "bad.txt:2:"},
      {{"quality", "missing.txt", "0", "1"}, "missing.txt"},
      {{"quality", "p.txt", "0", "1", "--center", "1"}, "--center needs two values"},
      {{"quality", "--center=1,0", "p.txt", "0", "1"}, "--center takes two values"},
  };
  for (const auto& c : cases) {
    CAPTURE(r_args(c.args));
    const Result r = run_in(dir, c.args);
    CLI_REQUIRE_CLEAN(r);
    if (c.message.empty()) {
      CHECK(r.status == 0);
      CHECK(contains(r.out, "not force closure (eps = 0)"));
      continue;
    }
    CHECK_MESSAGE(r.status == 2, r);
    CHECK_MESSAGE(r.out.empty(), r);
    CHECK_MESSAGE(contains(r.err, c.message), r);
    CHECK_MESSAGE(starts_with(r.err, "exactgrasp quality: "), r);
  }
  CHECK(dir.entries() == std::vector<std::string>{"bad.txt", "p.txt"});
}

TEST_CASE("enumerate --min-quality: exactly on eps = Q and 2^-60 off both sides; --top K with ties") {
  TempDir dir;
  dir.copy("cli/box5.txt", "box5.txt");
  const std::vector<std::string> c = {"enumerate", "--center", "2", "1", "--digits", "5", "box5.txt"};
  const auto with = [&](std::vector<std::string> extra) {
    std::vector<std::string> a = c;
    a.insert(a.end() - 1, extra.begin(), extra.end());
    return expect(dir, a, 0).out;
  };
  // eps of {0, 1, 2} is 1/2 exactly about (2, 1); the other FC triples have eps = sqrt(1/6)
  CHECK(with({"--quality", "L1"}) == "0 1 2 0.50000 0.50000\n0 3 4 0.40824 0.40825\n1 3 4 0.40824 0.40825\n"
                                     "2 3 4 0.40824 0.40825\n");
  CHECK(with({"--min-quality", "1/2"}) == "0 1 2 0.50000 0.50000\n");
  CHECK(with({"--min-quality", "576460752303423487/1152921504606846976"}) == "0 1 2 0.50000 0.50000\n");  // 1/2 - 2^-60
  CHECK(with({"--min-quality", "576460752303423489/1152921504606846976"}).empty());                      // 1/2 + 2^-60
  // an algebraic threshold's neighbours: sqrt(1/6) lies in (0.40824, 0.40825)
  CHECK(lines_of(with({"--min-quality", "0.40824"})).size() == 4);
  CHECK(lines_of(with({"--min-quality", "0.40825"})).size() == 1);
  // --min-quality 0: every FC triple (eps > 0 iff FC), in the canonical order
  std::string fc;
  for (const auto& l : lines_of(with({"--min-quality", "0"}))) fc += l.substr(0, 5) + "\n";
  CHECK(fc == expect(dir, {"enumerate", "box5.txt"}, 0).out);
  // --top: best first; the three equal values (exact ties) in lexicographic order
  CHECK(with({"--top", "1"}) == "0 1 2 0.50000 0.50000\n");
  CHECK(with({"--top", "3"}) == "0 1 2 0.50000 0.50000\n0 3 4 0.40824 0.40825\n1 3 4 0.40824 0.40825\n");
  CHECK(with({"--top", "99"}) == with({"--quality", "L1"}));
  // about the origin the order differs: the ranking depends on the center (docs/quality.md)
  const std::string origin = expect(dir, {"enumerate", "--top", "4", "--digits", "5", "box5.txt"}, 0).out;
  CHECK(lines_of(origin).size() == 4);
  CHECK(origin != with({"--top", "4"}));
  // usage errors
  for (const auto& bad : std::vector<std::vector<std::string>>{
           {"enumerate", "--top", "0", "box5.txt"},
           {"enumerate", "--top", "x", "box5.txt"},
           {"enumerate", "--min-quality", "-1", "box5.txt"},
           {"enumerate", "--min-quality", "abc", "box5.txt"},
           {"enumerate", "--top", "2", "--shard", "1/2", "box5.txt"},
           {"enumerate", "--top", "2", "--count", "box5.txt"},
           {"enumerate", "--top", "2", "--margins", "box5.txt"},
           {"enumerate", "--quality", "L3", "box5.txt"}}) {
    CAPTURE(r_args(bad));
    const Result r = run_in(dir, bad);
    CLI_REQUIRE_CLEAN(r);
    CHECK(r.status == 2);
    CHECK(r.out.empty());
    CHECK(starts_with(r.err, "exactgrasp enumerate: "));
  }
}

TEST_CASE("verify --quality-column: values off by more than EPS, the Kendall distance, exit statuses") {
  TempDir dir;
  dir.copy("cli/box5.txt", "box5.txt");
  // about (2, 1): eps{0,1,2} = 1/2, the other three sqrt(1/6) = 0.4082482...
  dir.write("theirs.csv", "i,j,k,quality\n0,1,2,0.5\n0,3,4,0.4082\n1,3,4,0.41\n2,3,4,0.45\n");
  const std::vector<std::string> base = {"verify", "--columns", "i,j,k", "--quality-column", "quality", "--center", "2", "1",
                                         "--digits", "6"};
  const auto run = [&](std::vector<std::string> extra, const std::string& list, int status) {
    std::vector<std::string> a = base;
    a.insert(a.end(), extra.begin(), extra.end());
    a.push_back("box5.txt");
    a.push_back(list);
    return expect(dir, a, status).out;
  };
  CHECK(run({"--tolerate-quality", "0.001"}, "theirs.csv", 1) ==
        "missing 0 extra 0 agree 4\n"
        "quality L1 listed 4 off 2 inversions 0 of 6 pairs (exact ties 3, reported ties 0)\n"
        "quality-off 1 3 4  reported 41/100  exact in [0.408248, 0.408249]  line 4\n"
        "quality-off 2 3 4  reported 9/20  exact in [0.408248, 0.408249]  line 5\n"
        "quality-tolerance |reported - eps| <= 1/1000 (--tolerate-quality), parameters center (2, 1), torque scale 1, "
        "normalise normal\n");
  // within the band everywhere: exit 0
  CHECK(contains(run({"--tolerate-quality", "0.05"}, "theirs.csv", 0), " off 0 inversions 0 of 6 pairs"));
  // an inverted ranking: {0,1,2} (the best) reported below the others
  dir.write("inv.csv", "i,j,k,quality\n0,1,2,0.1\n0,3,4,0.4\n1,3,4,0.4\n2,3,4,0.4\n");
  const std::string inv = run({"--tolerate-quality", "1"}, "inv.csv", 0);
  CHECK(contains(inv, "quality L1 listed 4 off 0 inversions 3 of 6 pairs (exact ties 3, reported ties 0)\n"));
  // the exact value on the band's edge: |1/2 - 0.5| = 0 <= 0, and 1/2 + 2^-60 is off
  dir.write("edge.csv", "i,j,k,quality\n0,1,2,1/2\n");
  CHECK(contains(run({"--subset"}, "edge.csv", 0), " off 0 "));
  dir.write("edge2.csv", "i,j,k,quality\n0,1,2,576460752303423489/1152921504606846976\n");
  CHECK(contains(run({"--subset"}, "edge2.csv", 1), "quality-off 0 1 2  reported 576460752303423489/1152921504606846976  exact 1/2  line 2\n"));
  // errors: exit 2, nothing on stdout
  dir.write("bad.csv", "i,j,k,quality\n0,1,2,0.5\n0,3,4,x\n");
  dir.write("short.csv", "i,j,k,quality\n0,1,2\n");
  struct Case {
    std::vector<std::string> args;
    std::string message;
  };
  const std::vector<Case> cases = {
      {{"verify", "--columns", "i,j,k", "--quality-column", "quality", "box5.txt", "bad.csv"}, "bad.csv:3:7: column 4 (quality): expected a number"},
      {{"verify", "--columns", "i,j,k", "--quality-column", "q", "box5.txt", "theirs.csv"}, "theirs.csv:1:1: header: no column named 'q'"},
      {{"verify", "--header", "--columns", "1,2,3", "--quality-column", "4", "box5.txt", "short.csv"}, "short.csv:2:6: column 4: missing field: the quality value is read from field 4"},
      {{"verify", "--columns", "1,2,3", "--quality-column", "3", "box5.txt", "theirs.csv"}, "also a contact column"},
      {{"verify", "--quality-column", "quality", "box5.txt", "theirs.csv"}, "--quality-column needs --columns"},
      {{"verify", "--tolerate-quality", "1", "box5.txt", "theirs.csv"}, "go with --quality-column"},
      {{"verify", "--metric", "Linf", "box5.txt", "theirs.csv"}, "go with --quality-column"},
      {{"verify", "--columns", "i,j,k", "--quality-column", "quality", "--tolerate-quality", "-1", "box5.txt", "theirs.csv"}, "--tolerate-quality needs EPS >= 0"},
  };
  for (const auto& c : cases) {
    CAPTURE(r_args(c.args));
    const Result r = run_in(dir, c.args);
    CLI_REQUIRE_CLEAN(r);
    CHECK_MESSAGE(r.status == 2, r);
    CHECK_MESSAGE(r.out.empty(), r);
    CHECK_MESSAGE(contains(r.err, c.message), r);
  }
}

TEST_CASE("the float peers (GraspIt!, Dex-Net) against the exact eps on every family") {
  // Each exact family's first case, written as JSON; the peer's values are checked
  // by verify --quality-column with EPS = 1e-9. A peer may be off on degenerate hulls (that is
  // what the verifier is for): the run must be clean (exit 0 or 1), and on the generic family
  // the peers must agree.
  TempDir dir;
  std::size_t cases = 0, off_cases = 0, listed = 0, off = 0;
  std::map<std::string, std::size_t> off_by_family;
  // Under the sanitizers every third family, and always the two checked by name below.
  const std::size_t step = sanitized() ? 3 : 1;
  std::size_t index = 0;
  for (const auto& fam : exactgrasp::fuzz::families()) {
    if (fam.near) continue;  // the exact degeneracies (their near- copies: docs/benchmarks.md)
    if (index++ % step != 0 && fam.name != "generic" && fam.name != "line-of-action") continue;
    exactgrasp::fuzz::Rng rng(5);
    exactgrasp::fuzz::GenOptions o;
    o.max_n = 6;
    const auto g = exactgrasp::fuzz::generate(fam, rng, o);
    dir.write("c.json", exactgrasp::fuzz::canonical_json(g.set));
    for (const std::string conv : {"dexnet", "graspit"}) {
      CAPTURE(fam.name);
      CAPTURE(conv);
      const std::string peer = source_dir() + "/tests/peers/float_quality.py";
      const std::string cmd = "cd '" + dir.path().string() + "' && /usr/bin/python3 '" + peer + "' --convention " + conv +
                              " c.json > q.csv";
      REQUIRE(std::system(cmd.c_str()) == 0);
      std::vector<std::string> args = {"verify", "--subset", "--columns", "i,j,k", "--quality-column", "quality",
                                       "--tolerate-quality", "1e-9"};
      if (conv == "graspit") args.insert(args.end(), {"--torque-scale", "max-radius"});
      args.insert(args.end(), {"c.json", "q.csv"});
      const Result r = run_in(dir, args, 120.0);
      CLI_REQUIRE_CLEAN(r);
      CHECK_MESSAGE((r.status == 0 || r.status == 1), r);
      const auto lines = lines_of(r.out);
      std::size_t n_off = 0, n_listed = 0;
      for (const auto& l : lines) {
        if (starts_with(l, "quality-off ")) ++n_off;
        if (starts_with(l, "quality L1 listed ")) n_listed = std::stoul(l.substr(18));
      }
      ++cases;
      listed += n_listed;
      off += n_off;
      if (n_off) ++off_cases, ++off_by_family[fam.name];
      if (fam.name == "generic") CHECK_MESSAGE(n_off == 0, r);
    }
  }
  std::string names;
  for (const auto& [k, v] : off_by_family) names += " " + k;
  MESSAGE("float peers: " << cases << " runs, " << listed << " grasps listed, " << off << " off by > 1e-9 in "
                          << off_cases << " runs:" << names);
  CHECK(listed > 0);
  // the peers' brute-force hull with a tolerance misses the facet of two frictionless contacts on
  // one line of action: an eps of ~0.88 for a grasp that is not FC, which verify must catch
  CHECK(off_by_family.count("line-of-action") == 1);
}
