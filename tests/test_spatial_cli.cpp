// Spatial contact sets through the command (docs/formats.md "Spatial contacts and grasps"): the
// reader's dimension rule and errors, enumerate, verify, certify, check, and exactgrasp-check in
// R^6 with tampered proofs (every accepted tampering must still be a true proof).
#include <doctest/doctest.h>

#include <sstream>

#include "cli_support.hpp"
#include "exactgrasp/spatial/certificate.hpp"
#include "exactgrasp/spatial/enumerate.hpp"
#include "exactgrasp/spatial/reader.hpp"

using namespace exactgrasp;
using cli_test::contains;
using cli_test::TempDir;

namespace {

cli_test::Result run(const TempDir& dir, const std::vector<std::string>& args) { return cli_test::run_in(dir, args); }
cli_test::Result check(const TempDir& dir, const std::vector<std::string>& args) {
  return cli_test::run_in(dir.path(), args, cli_test::default_timeout(), std::string(), EXACTGRASP_CHECK_BINARY);
}

std::vector<std::string> split(const std::string& line) {
  std::vector<std::string> f;
  std::istringstream is(line);
  for (std::string x; is >> x;) f.push_back(x);
  return f;
}

std::string join(const std::vector<std::string>& f) {
  std::string s;
  for (const auto& x : f) s += (s.empty() ? "" : " ") + x;
  return s;
}

// The judge: whether every line of a canonical spatial proof of `arity` is a true certificate about
// the set (the library's own check, sharing nothing with proofcheck/).
bool every_line_true(const spatial::SpatialSet& set, const std::string& proof, std::size_t arity) {
  const auto prepared = spatial::prepare(set);
  const auto lines = cli_test::lines_of(proof);
  for (std::size_t l = 1; l < lines.size(); ++l) {
    const auto f = split(lines[l]);
    spatial::Decision<6> d;
    std::vector<std::uint32_t> g;
    std::size_t k = 1;
    if (f[0] == "f") {
      d.fc = true;
      for (std::size_t a = 0; a < arity; ++a) g.push_back(static_cast<std::uint32_t>(std::stoul(f[k++])));
      for (std::size_t b = 0; b < 6; ++b) d.basis[b] = static_cast<std::uint32_t>(std::stoul(f[k++]));
      for (; k < f.size(); ++k) d.lambda.emplace_back(f[k]);
    } else {
      for (std::size_t b = 0; b < 6; ++b) d.normal[b] = mpz_class(f[k++]);
      for (; k < f.size(); ++k) g.push_back(static_cast<std::uint32_t>(std::stoul(f[k])));
    }
    if (spatial::check_decision<6>(d, spatial::grasp_primitive_wrenches(prepared, g))) return false;
  }
  return true;
}

// A set from its canonical text (x y z nx ny nz gamma m edges...), read here on its own.
spatial::SpatialSet canonical_set(const std::string& text) {
  spatial::SpatialSet set;
  for (const auto& line : cli_test::lines_of(text)) {
    const auto f = split(line);
    spatial::SpatialContact c;
    for (std::size_t k = 0; k < 3; ++k) c.p[k] = Q(f[k]), c.normal[k] = Q(f[3 + k]);
    c.gamma = Q(f[6]);
    for (std::size_t e = 0; e < std::stoul(f[7]); ++e)
      c.edges.push_back({Q(f[8 + 3 * e]), Q(f[9 + 3 * e]), Q(f[10 + 3 * e])});
    for (auto& x : c.p) x.canonicalize();
    set.contacts.push_back(c);
  }
  return set;
}

}  // namespace

TEST_CASE("the dimension rule: 7 fields or a header naming z is spatial; mixing is an error at its line") {
  CHECK(spatial::contact_set_dimension("0 0 0 0 0 1 1\n", "a.txt") == 3);
  CHECK(spatial::contact_set_dimension("x,y,z,nx,ny,nz,mu\n0,0,0,0,0,1,1\n", "a.csv") == 3);
  CHECK(spatial::contact_set_dimension("0 0 0 1 1\n", "a.txt") == 2);
  CHECK(spatial::contact_set_dimension("0 0 1 0 0 1\n", "a.txt") == 2);  // 6 fields: planar edges
  CHECK(spatial::contact_set_dimension("{\"contacts\": [{\"p\": [0, 0, 0], \"n\": [0, 0, 1], \"mu\": 1}]}", "a.json") == 3);
  CHECK(spatial::contact_set_dimension("{\"contacts\": [{\"n\": [0, 1], \"mu\": 1, \"p\": [0, 0]}]}", "a.json") == 2);
  CHECK(spatial::contact_set_dimension("{\"contacts\": []}", "a.json") == 2);
  CHECK(spatial::contact_set_dimension("{\"contacts\": [{\"p\": [0, 0, 0", "a.json") == 2);  // malformed: planar reports it
  const auto err = [](const std::string& text, const std::string& name) -> std::string {
    try {
      spatial::read_spatial_contacts(text, name);
    } catch (const InputError& e) {
      return e.what();
    }
    return "";
  };
  CHECK(err("0 0 0 0 0 1 1\n0 0 1 1 1\n", "m.txt") ==
        "m.txt:2:10: field 6: missing field: a spatial contact line has 7 fields (x y z nx ny nz mu) (the first "
        "contact line has 7 fields: the set is spatial), this one has 5 fields");
  CHECK(contains(err("0 0 0 0 0 0 1\n", "z.txt"), "z.txt:1:7: field 4 (nx): the normal (nx, ny, nz) is the zero vector"));
  CHECK(contains(err("0 0 0 0 0 1 -1/2\n", "m.txt"), "m.txt:1:13: field 7 (mu): the friction coefficient mu must be >= 0, got -1/2"));
  CHECK(contains(err("0 0 0 0 0 1 1e99999999999\n", "h.txt"), "h.txt:1:13: field 7 (mu):"));
  CHECK(contains(err("x y z nx ny nz mu edges_count\n0 0 0 0 0 1 1 2\n", "e.txt"),
                 "e.txt:2:15: field 8 (edges_count): the pyramid's edge count must be an integer from 3 to 64, got 2"));
  // the edge count's range, on and just off both ends
  CHECK(err("x y z nx ny nz mu edges_count\n0 0 0 0 0 1 1 3\n0 0 0 0 0 1 1 64\n", "e.txt").empty());
  CHECK(contains(err("x y z nx ny nz mu edges_count\n0 0 0 0 0 1 1 65\n", "e.txt"), "from 3 to 64, got 65"));
  CHECK(contains(err("x y z nx ny nz mu edges_count\n0 0 0 0 0 1 1 7/2\n", "e.txt"), "from 3 to 64, got 7/2"));
  CHECK(err("0 0 0 0 0 1 0\n", "m0.txt").empty());  // mu = 0: frictionless
  CHECK(contains(err("0 0 0 0 0 1 -1/1000000000000000000000\n", "m1.txt"), "must be >= 0"));
  CHECK(contains(err("{\"contacts\": [{\"p\": [0, 0, 0], \"n\": [0, 0, 1], \"mu\": 1}, {\"p\": [0, 0], \"n\": [0, 1], \"mu\": 1}]}", "j.json"),
                 "j.json:1:64: contacts[1].p: expected a position [x, y, z]: an array of 3 numbers"));
  CHECK(contains(err("{\"contacts\": [{\"p\": [0, 0, 0], \"edges\": [[1, 0, 0], [-1, 0, 0]]}]}", "l.json"),
                 "l.json:1:41: contacts[0].edges: the edges span a cone that contains a line"));
  CHECK(contains(err("{\"contacts\": [{\"p\": [0, 0, 0], \"n\": [0, 0, 1], \"mu\": 1, \"gamma\": -1}]}", "g.json"),
                 "contacts[0].gamma: the torsional friction coefficient gamma must be >= 0, got -1"));
  CHECK(contains(err("{\"contacts\": [{\"p\": [0, 0, 0], \"n\": [0, 0, 1], \"mu\": 1, \"mu2\": 1}]}", "u.json"),
                 "contacts[0].mu2: unknown key"));
  CHECK(contains(err("{\"contacts\": [{\"p\": [0, 0, 0], \"edges\": [[0, 0, 1]], \"gamma\": 1}]}", "s.json"),
                 "needs the normal \"n\""));
  CHECK(err("{\"contacts\": [{\"p\": [0, 0, 0], \"n\": [0, 0, 1], \"frictionless\": true, \"gamma\": \"1/10\"}]}", "f.json").empty());
  // A float is its written decimal (0.1 is 1/10), as in the planar reader.
  const auto s = spatial::read_spatial_contacts("0.1 0 0 0 0 1 0.5\n", "d.txt");
  CHECK(s.contacts[0].p[0] == Q(1, 10));
  CHECK(s.contacts[0].edges.size() == 4);
}

TEST_CASE("spatial enumerate, verify, certify and check through the command") {
  TempDir dir;
  dir.copy("spatial/cube6.txt", "cube6.txt");
  // The 8 triples with one contact from each pair of opposite faces are the only not-FC ones.
  std::string expected;
  for (std::uint32_t i = 0; i < 6; ++i)
    for (std::uint32_t j = i + 1; j < 6; ++j)
      for (std::uint32_t k = j + 1; k < 6; ++k)
        if (!(i / 2 != j / 2 && j / 2 != k / 2 && i / 2 != k / 2))
          expected += std::to_string(i) + " " + std::to_string(j) + " " + std::to_string(k) + "\n";
  auto r = run(dir, {"enumerate", "cube6.txt"});
  CLI_CHECK_STATUS(r, 0);
  CHECK(r.out == expected);
  r = run(dir, {"enumerate", "--threads", "2", "cube6.txt"});
  CHECK(r.out == expected);
  r = run(dir, {"enumerate", "--pairs", "cube6.txt"});  // hard pairs never resist torque about their line
  CLI_CHECK_STATUS(r, 0);
  CHECK(r.out.empty());
  r = run(dir, {"enumerate", "--fingers", "4", "--count", "cube6.txt"});
  CHECK(r.out == "15\n");
  // verify: a planner that lists the corner triple 0 2 4 and forgets 0 1 2
  dir.write("theirs.csv", "i,j,k,score\n1,3,5,0.9\n1,2,3,0.5\n");
  r = run(dir, {"verify", "--header", "--columns", "i,j,k", "--one-based", "cube6.txt", "theirs.csv"});
  CLI_CHECK_STATUS(r, 1);
  CHECK(cli_test::first_line(r.out) == "missing 11 extra 1 agree 1");
  CHECK(contains(r.out, "extra 1 3 5\n  not FC: v = ("));
  dir.write("ours.txt", expected);
  r = run(dir, {"verify", "cube6.txt", "ours.txt"});
  CLI_CHECK_STATUS(r, 0);
  CHECK(r.out == "missing 0 extra 0 agree 12\n");
  // certify + check (the standalone checker's core)
  r = run(dir, {"certify", "cube6.txt", "-o", "certs.jsonl"});
  CLI_CHECK_STATUS(r, 0);
  r = run(dir, {"check", "cube6.txt", "certs.jsonl"});
  CLI_CHECK_STATUS(r, 0);
  CHECK(cli_test::first_line(r.out) == "certificates 20 hold 20 fail 0");
  r = run(dir, {"check", "--pairs", "cube6.txt", "certs.jsonl"});
  CLI_CHECK_STATUS(r, 2);
  CHECK(contains(r.err, "certs.jsonl:1:1: grasp: expected 2 contact indices (pairs are claimed)"));
  // a lambda changed by one fails
  std::string certs = dir.read("certs.jsonl");
  const auto at = certs.find("\"lambda\": [\"1\"");
  REQUIRE(at != std::string::npos);
  certs.replace(at + 12, 1, "2");
  dir.write("bad.jsonl", certs);
  r = run(dir, {"check", "cube6.txt", "bad.jsonl"});
  CLI_CHECK_STATUS(r, 1);
  CHECK(contains(r.out, "fails 0 1 2: the sum of lambda w is not 0"));
  // planar-only options are refused on a spatial set, spatial ones on a planar set
  r = run(dir, {"enumerate", "--engine", "fast", "cube6.txt"});
  CLI_CHECK_STATUS(r, 2);
  CHECK(contains(r.err, "--engine is not available for spatial contact sets"));
  dir.copy("cli/box5.txt", "box5.txt");
  r = run(dir, {"enumerate", "--fingers", "3", "box5.txt"});
  CLI_CHECK_STATUS(r, 2);
  CHECK(contains(r.err, "--fingers is for spatial contact sets; 'box5.txt' is planar"));
  r = run(dir, {"enumerate", "box5.txt"});  // the planar contract is unchanged
  CLI_CHECK_STATUS(r, 0);
  CHECK(r.out == "0 1 2\n0 3 4\n1 3 4\n2 3 4\n");
}

TEST_CASE("exactgrasp-check in R^6: complete proofs accepted; every tampering refused or still true") {
  TempDir dir;
  for (const auto& [file, fingers] : std::vector<std::pair<std::string, std::string>>{{"spatial/cube6.txt", "3"},
                                                                                     {"spatial/soft2.json", "2"}}) {
    const std::string name = file.substr(file.find('/') + 1);
    dir.copy(file, name);
    auto r = run(dir, {"certify", "--fingers", fingers, "--complete", "--canonical", "--contacts-out", "set.txt", name, "-o", "p.txt"});
    CLI_CHECK_STATUS(r, 0);
    r = run(dir, {"enumerate", "--fingers", fingers, name, "-o", "fc.txt"});
    CLI_CHECK_STATUS(r, 0);
    const std::vector<std::string> claim = {"--fingers", fingers, "--complete", "set.txt", "p.txt", "fc.txt"};
    r = check(dir, claim);
    CLI_CHECK_STATUS(r, 0);
    CHECK(contains(r.out, "complete: the grasp list is exactly the FC set"));
    const auto set = spatial::read_spatial_contacts(dir.read(name), name);
    const std::string proof = dir.read("p.txt");
    const auto lines = cli_test::lines_of(proof);
    const std::size_t arity = std::stoul(fingers);
    const auto try_proof = [&](const std::string& text) {
      dir.write("t.txt", text);
      auto c = check(dir, {"--fingers", fingers, "--complete", "set.txt", "t.txt", "fc.txt"});
      CLI_REQUIRE_CLEAN(c);
      return c;
    };
    const auto lines_text = [&](const std::vector<std::string>& ls) {
      std::string s;
      for (const auto& l : ls) s += l + "\n";
      return s;
    };
    // ±1 on every number of every line (the header's too)
    std::size_t tampered = 0, accepted = 0;
    const std::size_t step = cli_test::sanitized() ? 7 : 1;
    for (std::size_t l = 0; l < lines.size(); ++l) {
      const auto f = split(lines[l]);
      for (std::size_t k = 1; k < f.size(); ++k)
        for (int d : {-1, 1}) {
          if (++tampered % step) continue;
          auto g = f;
          g[k] = mpz_class(mpz_class(f[k]) + d).get_str();
          auto ls = lines;
          ls[l] = join(g);
          const auto c = try_proof(lines_text(ls));
          if (c.status == 0) {
            ++accepted;  // only a tampered normal can still be a true proof
            CHECK(f[0] == "n");
            CHECK(k <= 6);
            CHECK(every_line_true(set, lines_text(ls), arity));
          } else {
            CHECK_MESSAGE((c.status == 1 || c.status == 2), c);
          }
        }
    }
    MESSAGE(name, ": tampered numbers ", tampered, ", accepted (still true) ", accepted);
    for (std::size_t l = 1; l < lines.size(); ++l) {
      auto dropped = lines, twice = lines;
      dropped.erase(dropped.begin() + static_cast<std::ptrdiff_t>(l));
      twice.insert(twice.begin() + static_cast<std::ptrdiff_t>(l), lines[l]);
      CHECK(try_proof(lines_text(dropped)).status == 1);
      CHECK(try_proof(lines_text(twice)).status == 1);
      if (l + 1 < lines.size()) {
        auto swapped = lines;
        std::swap(swapped[l], swapped[l + 1]);
        CHECK(try_proof(lines_text(swapped)).status == 1);
      }
    }
    // the wrong arity, claimed by the user
    r = check(dir, {"--fingers", arity == 2 ? "3" : "2", "--complete", "set.txt", "p.txt"});
    CLI_CHECK_STATUS(r, 1);
    CHECK(contains(r.out, "refused: the proof is about"));
    // a planar proof header on a spatial set
    r = check(dir, {"--fingers", fingers, "set.txt", "p.txt"});
    CLI_CHECK_STATUS(r, 0);
    auto planar = lines;
    planar[0] = "p " + planar[0].substr(3);
    dir.write("planar.txt", lines_text(planar));
    r = check(dir, {"--fingers", fingers, "set.txt", "planar.txt"});
    CLI_CHECK_STATUS(r, 1);
    CHECK(contains(r.out, "refused: the proof is about planar grasps"));
    // the wrong set: each contact moved by one along x; accepted only if the proof is true of it
    const auto contacts = cli_test::lines_of(dir.read("set.txt"));
    for (std::size_t c = 0; c < contacts.size(); ++c) {
      auto moved = contacts;
      auto f = split(moved[c]);
      f[0] = mpq_class(mpq_class(f[0]) + 1).get_str();
      moved[c] = join(f);
      dir.write("moved.txt", lines_text(moved));
      auto m = check(dir, {"--fingers", fingers, "--complete", "moved.txt", "p.txt", "fc.txt"});
      CLI_REQUIRE_CLEAN(m);
      if (m.status == 0) CHECK(every_line_true(canonical_set(lines_text(moved)), proof, arity));  // still true of it
      else CHECK(m.status == 1);
    }
  }
}

TEST_CASE("mutated spatial contact files: exit 0 or 2 with file:line:column, never a crash or exit 3") {
  TempDir dir;
  const std::vector<std::string> bases = {cli_test::slurp(cli_test::data("spatial/soft2.json")),
                                          cli_test::slurp(cli_test::data("spatial/cube6.txt"))};
  const std::string alphabet = "0123456789-+./eE,[]{}\": \nxyzn#";
  std::uint64_t state = 25;
  const auto next = [&](std::uint64_t m) {
    state = state * 6364136223846793005ULL + 1442695040888963407ULL;
    return (state >> 33) % m;
  };
  const int runs = cli_test::sanitized() ? 40 : 200;
  int ok = 0, bad = 0;
  for (int t = 0; t < runs; ++t) {
    const bool json = t % 2 == 0;
    std::string text = bases[json ? 0 : 1];
    for (std::uint64_t k = 0, edits = 1 + next(3); k < edits; ++k) {
      const auto at = next(text.size());
      switch (next(3)) {
        case 0: text[at] = alphabet[next(alphabet.size())]; break;
        case 1: text.erase(at, 1 + next(3)); break;
        default: text.insert(at, 1, alphabet[next(alphabet.size())]); break;
      }
    }
    const std::string name = json ? "m.json" : "m.txt";
    dir.write(name, text);
    const auto r = run(dir, {"enumerate", "--pairs", name});  // --pairs: a mutation may make the set planar
    CLI_REQUIRE_CLEAN(r);
    CHECK_MESSAGE((r.status == 0 || r.status == 2), r);
    if (r.status == 2) {
      CHECK_MESSAGE(cli_test::starts_with(r.err, "exactgrasp enumerate: " + name + ":"), r);
      ++bad;
    } else {
      ++ok;
    }
  }
  MESSAGE("mutated files: read ", ok, ", refused ", bad);
}

TEST_CASE("fuzz --spatial --against: a float 3-D checker's planted bug is found and shrunk; the exact tool is clean") {
  if (std::system("/usr/bin/python3 -c 'import numpy, scipy' 2>/dev/null") != 0) {
    MESSAGE("skipped: Debian's python3-numpy and python3-scipy are needed for the float checker");
    return;
  }
  TempDir dir;
  const std::string checker = "/usr/bin/python3 " + cli_test::data("spatial/float_fc.py");
  // One family: the campaign ends at its first finding (deterministic for the seed), well before
  // the budget, which only bounds a slow machine.
  const double budget = 60;
  auto r = cli_test::run_in(dir.path(), {"fuzz", "--spatial", "--fingers", "2", "--family", "axis-mu1", "--seconds",
                                         std::to_string(budget), "--out", "found", "--against",
                                         checker + " --bug --fingers 2 {contacts}"},
                            budget + 60, std::string());
  CLI_CHECK_STATUS(r, 1);
  CHECK(contains(r.err, "contacts shrunk to 2; extra 0 1"));
  std::string note, json;
  for (const auto& e : std::filesystem::directory_iterator(dir.path() / "found")) {
    if (e.path().extension() == ".note" && note.empty()) note = cli_test::slurp(e.path());
    if (e.path().extension() == ".json" && json.empty()) json = e.path().filename().string();
  }
  CHECK(contains(note, "contacts: 2 (shrunk from"));
  CHECK(contains(note, "extra 0 1\n"));
  // The shrunk case: the exact truth has no FC pair, the buggy checker lists one.
  REQUIRE_FALSE(json.empty());
  const auto truth = run(dir, {"enumerate", "--pairs", "found/" + json});
  CLI_CHECK_STATUS(truth, 0);
  CHECK(truth.out.empty());
  // The exact tool itself never differs.
  r = cli_test::run_in(dir.path(), {"fuzz", "--spatial", "--fingers", "2", "--seconds", "2", "--against",
                                    cli_test::binary() + " enumerate --fingers 2 {contacts}"},
                       60, std::string());
  CLI_CHECK_STATUS(r, 0);
  CHECK(contains(r.out, "findings 0"));
}
