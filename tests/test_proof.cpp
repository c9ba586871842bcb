// Fast certificates, complete proofs and the standalone checker (docs/formats.md "Proofs",
// docs/verify.md "Verify without trusting exactgrasp").
//
// Independent references: cli_support.hpp's fc() (a separating plane through two wrenches, from
// the definition) for every verdict, and the old per-certificate checker (verify/checker.cpp) for
// every JSON certificate. Tampering: every number of every line of a complete proof, on every
// fuzz family, changed by ±1, and every line dropped or duplicated, and two contacts swapped,
// must make the complete check fail.
#include <doctest/doctest.h>

#include <algorithm>
#include <sstream>

#include "cli_support.hpp"
#include "exactgrasp/exact/explain.hpp"
#include "exactgrasp/exact/oracle.hpp"
#include "exactgrasp/exact/reader.hpp"
#include "exactgrasp/fuzz/corpus.hpp"
#include "exactgrasp/fuzz/generators.hpp"
#include "exactgrasp/verify/certificate_io.hpp"
#include "exactgrasp/verify/checker.hpp"
#include "exactgrasp/verify/prover.hpp"
#include "sha256.h"

using namespace exactgrasp;
using cli_test::contains;
using namespace std::string_literals;

namespace {

std::vector<Certificate> complete_proof(const ContactSet& s, std::size_t arity) {
  Prover p(s);
  std::string text;
  p.prove_complete(arity, [&](const ProofLine& l) { text += p.json_line(l) + "\n"; });
  return read_certificates(text, "proof.jsonl", s.size());
}

bool holds(const ContactSet& s, const std::vector<Certificate>& certs, std::size_t arity) {
  const CompleteCheck r = check_complete(s, certs, arity, nullptr);
  return r.fails == 0 && r.incomplete.empty();
}

std::vector<fuzz::Generated> cases_of_every_family() {
  std::vector<fuzz::Generated> out;
  fuzz::Rng rng(15);
  fuzz::GenOptions o;
  o.min_n = 5, o.max_n = 7;
  for (const auto& f : fuzz::families())
    for (int k = 0; k < 2; ++k) out.push_back(fuzz::generate(f, rng, o));
  return out;
}

// Every single-number change (±1) of one certificate, as new certificate values.
std::vector<Certificate> tampered(const Certificate& c) {
  std::vector<Certificate> out;
  for (const int d : {1, -1}) {
    for (std::size_t k = 0; k < c.grasp.size(); ++k) {
      Certificate t = c;
      if (d < 0 && t.grasp[k] == 0) continue;
      t.grasp[k] = static_cast<std::uint32_t>(t.grasp[k] + d);
      out.push_back(t);
    }
    if (c.fc) {
      for (std::size_t k = 0; k < 3; ++k) {
        Certificate t = c;
        if (d < 0 && t.basis[k] == 0) continue;
        t.basis[k] = static_cast<std::uint32_t>(t.basis[k] + d);
        out.push_back(t);
      }
      for (std::size_t k = 0; k < c.lambda.size(); ++k) {
        Certificate t = c;
        t.lambda[k] += d;
        out.push_back(t);
      }
    } else {
      for (Q Wrench::*m : {&Wrench::x, &Wrench::y, &Wrench::t}) {
        Certificate t = c;
        t.normal.*m += d;
        out.push_back(t);
      }
    }
  }
  return out;
}

// Whether a cover is right, from the definition (independent of the core): v ≠ 0, v·w ≥ 0 on both
// wrenches of exactly the listed contacts, and v on the planes of two independent wrenches.
bool right_cover(const ContactSet& s, const Certificate& c) {
  using cli_test::independent::W3;
  const Wrench& v = c.normal;
  if (sgn(v.x) == 0 && sgn(v.y) == 0 && sgn(v.t) == 0) return false;
  std::vector<W3> zeros;
  bool independent = false;
  for (std::uint32_t k = 0; k < s.size(); ++k) {
    bool all = true;
    for (const Vec2* e : {&s.contacts[k].left, &s.contacts[k].right}) {
      const W3 w = cli_test::independent::wrench(*e, s.contacts[k].p);
      const Q d = v.x * w.x + v.y * w.y + v.t * w.t;
      all &= sgn(d) >= 0;
      if (sgn(d) != 0) continue;
      for (const auto& z : zeros)
        independent |= sgn(z.y * w.t - z.t * w.y) != 0 || sgn(z.t * w.x - z.x * w.t) != 0 || sgn(z.x * w.y - z.y * w.x) != 0;
      zeros.push_back(w);
    }
    if (all != std::binary_search(c.grasp.begin(), c.grasp.end(), k)) return false;
  }
  return independent;
}

}  // namespace

TEST_CASE("prover: every certificate holds and every verdict is the definition's, on every family") {
  for (const auto& g : cases_of_every_family()) {
    CAPTURE(g.family);
    const ContactSet& s = g.set;
    for (const std::size_t arity : {std::size_t{2}, std::size_t{3}}) {
      Prover p(s);
      std::size_t lines = 0;
      p.prove_all(arity, [&](const ProofLine& l) {
        ++lines;
        const auto back = read_certificates(p.json_line(l), "c.jsonl", s.size());
        REQUIRE(back.size() == 1);
        CHECK(check_certificate(s, back[0]) == "");
        CHECK((l.kind == ProofLine::fc) == cli_test::independent::fc(s, l.contacts));
        if (l.kind == ProofLine::fc) {  // λ reduced: no common factor
          mpz_class gcd = 0;
          for (const auto& z : l.lambda) mpz_gcd(gcd.get_mpz_t(), gcd.get_mpz_t(), z.get_mpz_t());
          CHECK(gcd == 1);
        }
      });
      CHECK(lines == (arity == 2 ? s.size() * (s.size() - 1) / 2 : s.size() * (s.size() - 1) * (s.size() - 2) / 6));
    }
  }
}

TEST_CASE("one certificate a grasp: certify's JSON line is the library's certify, explain's, on every family") {
  // exactgrasp certify (the Prover), the library's certify (explain, verify's reports, the C++ API
  // and Python print it) and explain: the same bytes for every grasp. They used to be two
  // constructions: on the default example box5, `certify` gave λ = 21 5 2 45 24 15 for {0, 3, 4}
  // and `explain` λ = 206 42 42 455 249 166 (both valid), and on most FC grasps of a polygon.
  std::size_t fc = 0;
  for (const auto& g : cases_of_every_family()) {
    CAPTURE(g.family);
    const ContactSet& s = g.set;
    Prover p(s);
    for (const std::size_t arity : {std::size_t{2}, std::size_t{3}})
      p.prove_all(arity, [&](const ProofLine& l) {
        const Grasp grasp(l.contacts.begin(), l.contacts.end());
        const Certificate c = certify(s, grasp);
        CHECK(certificate_json_line(c) == p.json_line(l));
        if (arity == 3)
          CHECK(certificate_json_line(explain_triple(s, grasp[0], grasp[1], grasp[2]).certificate) == p.json_line(l));
        fc += c.fc;
      });
  }
  CHECK(fc > 100);
  // Grasps of more contacts than the prover takes (1 to 4) still get the exact construction's.
  const ContactSet box = read_contact_file(cli_test::source_dir() + "/tests/data/cli/box5.txt");
  const Certificate five = certify(box, {0, 1, 2, 3, 4});
  CHECK(five.fc);
  CHECK(check_certificate(box, five) == "");
}

TEST_CASE("complete proofs hold, and every single tampering, drop, duplicate or swap fails") {
  std::size_t tamperings = 0, swaps = 0, still_valid = 0;
  // Both cases of every family; one of each under the sanitizers.
  const std::size_t step = cli_test::sanitized() ? 2 : 1;
  std::size_t index = 0;
  for (const auto& g : cases_of_every_family()) {
    if (index++ % step != 0) continue;
    CAPTURE(g.family);
    const ContactSet& s = g.set;
    for (const std::size_t arity : {std::size_t{2}, std::size_t{3}}) {
      CAPTURE(arity);
      const auto proof = complete_proof(s, arity);
      REQUIRE(holds(s, proof, arity));
      for (std::size_t k = 0; k < proof.size(); ++k) {
        CAPTURE(certificate_json_line(proof[k]));
        for (const auto& t : tampered(proof[k])) {
          auto p = proof;
          p[k] = t;
          bool fails = false;
          try {  // an index pushed out of range is the reader's error (exit 2)
            fails = !holds(s, p, arity);
          } catch (const std::exception&) {
            fails = true;
          }
          // A changed normal may be another vertex of the same cell: then the line is still a
          // right proof of the same grasps, and accepting it is right (counted, and only there).
          const bool still_right = t.cover && !fails && right_cover(s, t);
          CHECK_MESSAGE((fails || still_right), certificate_json_line(t));
          ++tamperings, still_valid += still_right;
        }
        auto dropped = proof;
        dropped.erase(dropped.begin() + static_cast<std::ptrdiff_t>(k));
        CHECK_FALSE(holds(s, dropped, arity));
        auto twice = proof;
        twice.insert(twice.begin() + static_cast<std::ptrdiff_t>(k), proof[k]);
        CHECK_FALSE(holds(s, twice, arity));
      }
      // Two contacts swapped in the set: whenever that changes which grasps (by index) are FC, the
      // proof must fail (a proof that also proves the swapped set is a right proof of it).
      for (std::size_t i = 0; i + 1 < s.size(); ++i) {
        ContactSet t = s;
        std::swap(t.contacts[i], t.contacts[i + 1]);
        if (cli_test::independent::canonical_list(t, arity == 2) == cli_test::independent::canonical_list(s, arity == 2))
          continue;
        CHECK_FALSE(holds(t, proof, arity));
        ++swaps;
      }
    }
  }
  CHECK(tamperings > 1000 / step);
  CHECK(still_valid * 20 < tamperings);
  MESSAGE("tamperings " << tamperings << ", still a right proof " << still_valid << ", swaps " << swaps);
  CHECK(swaps > 50 / step);
}

TEST_CASE("complete proofs: a grasp list must be exactly the proved-FC set") {
  const auto s = read_contact_file(cli_test::data("cli/box5.txt"));
  const auto proof = complete_proof(s, 3);
  std::vector<std::pair<Grasp, std::size_t>> list = {{{0, 1, 2}, 1}, {{0, 3, 4}, 2}, {{1, 3, 4}, 3}, {{2, 3, 4}, 4}};
  CHECK(check_complete(s, proof, 3, &list).incomplete == "");
  auto less = list;
  less.pop_back();
  CHECK(check_complete(s, proof, 3, &less).incomplete == "grasp 2 3 4 is FC but not in the grasp list");
  auto more = list;
  more.push_back({{0, 1, 3}, 5});
  CHECK(check_complete(s, proof, 3, &more).incomplete == "grasp 0 1 3 is in the grasp list but proved not FC");
  auto twice = list;
  twice.push_back({{2, 4, 3}, 5});
  CHECK(check_complete(s, proof, 3, &twice).incomplete == "grasp list line 5: the grasp is listed twice");
}

TEST_CASE("covers are compact on generic sets") {
  fuzz::Rng rng(7);
  const ContactSet s = fuzz::random_polygon(rng, 40, 7, Q(1, 3));
  Prover p(s);
  std::size_t covers = 0;
  p.prove_complete(3, [&](const ProofLine& l) { covers += l.kind != ProofLine::fc; });
  CHECK(p.stats.grasps == 9880);
  CHECK(p.stats.not_fc > 2000);
  CHECK(covers * 20 < p.stats.not_fc);  // at least 20 times fewer lines than not-FC triples
}

TEST_CASE("sharded complete proofs (certify --shard, --merge): the merged parts are one complete proof") {
  // Parts cut by enumerate's shards; each part's covers are chosen for its own grasps, so they
  // overlap other parts' (concatenated, such covers prove nothing new and the check fails): the
  // merge keeps every FC line and re-prunes the covers over all parts.
  std::vector<ContactSet> sets;
  fuzz::Rng rng(31);
  fuzz::GenOptions o;
  o.min_n = 9, o.max_n = 14;
  for (const auto& f : fuzz::families()) sets.push_back(fuzz::generate(f, rng, o).set);
  sets.push_back(fuzz::random_polygon(rng, 40, 7, Q(1, 3)));
  std::size_t redundant_when_concatenated = 0, cases = 0;  // cases where plain concatenation is no proof
  for (const ContactSet& s : sets)
    for (const std::size_t arity : {std::size_t{2}, std::size_t{3}})
      for (const std::uint32_t N : {2u, 3u, 5u}) {
        CAPTURE(s.size());
        CAPTURE(arity);
        CAPTURE(N);
        Prover whole(s);
        std::string fc_whole;
        whole.prove_complete(arity, [&](const ProofLine& l) {
          if (l.kind == ProofLine::fc) fc_whole += whole.json_line(l) + "\n";
        });
        std::vector<ProofPartLine> lines;
        std::string concatenated;
        for (std::uint32_t k = 0; k < N; ++k) {
          Prover p(s);
          p.prove_complete(arity, [&](const ProofLine& l) {
            lines.push_back({l.kind, l.contacts, p.json_line(l)});
            concatenated += lines.back().text + "\n";
          }, shard_anchors(static_cast<std::uint32_t>(s.size()), k, N));
        }
        std::string merged, fc_merged;
        for (const ProofPartLine* l : merge_complete_parts(static_cast<std::uint32_t>(s.size()), arity, lines)) {
          merged += l->text + "\n";
          if (l->kind == ProofLine::fc) fc_merged += l->text + "\n";
        }
        CHECK(holds(s, read_certificates(merged, "merged.jsonl", s.size()), arity));
        CHECK(fc_merged == fc_whole);  // the FC lines of the parts, in order, are the whole proof's
        const CompleteCheck cat = check_complete(s, read_certificates(concatenated, "cat.jsonl", s.size()), arity, nullptr);
        redundant_when_concatenated += cat.fails > 0;  // overlapping covers: later ones fail
        ++cases;
      }
  CHECK(cases == 6 * sets.size());
  CHECK(redundant_when_concatenated > 0);  // the merge is needed
}

// ---- the command line: exactgrasp check hardening, exactgrasp-check --------------------------

namespace {

cli_test::Result run_checker(const cli_test::TempDir& dir, const std::vector<std::string>& args) {
  return cli_test::run_in(dir.path(), args, cli_test::default_timeout(), std::string(), EXACTGRASP_CHECK_BINARY);
}

}  // namespace

TEST_CASE("exactgrasp check: wrong arity, repeats, out of range and empty files are never a proof") {
  cli_test::TempDir dir;
  dir.copy("cli/box5.txt", "box5.txt");
  const std::string c012 = R"({"basis":[0,1,2],"fc":true,"grasp":[0,1,2],"lambda":["1","1","1","1","2","2"]})";
  auto run = [&](const std::string& text, std::vector<std::string> extra = {}) {
    dir.write("c.jsonl", text);
    std::vector<std::string> a = {"check"};
    a.insert(a.end(), extra.begin(), extra.end());
    a.push_back("box5.txt");
    a.push_back("c.jsonl");
    return cli_test::run_in(dir, a);
  };
  auto r = run("");
  CHECK(r.status == 1);
  CHECK(cli_test::no_about(r.out) == "certificates 0 hold 0 fail 0\nno certificates: nothing is proved\n");
  r = run("\n\n");
  CHECK(r.status == 1);
  r = run(R"({"fc":false,"grasp":[1],"normal":["0","1","0"]})" "\n");
  CHECK(r.status == 2);
  CHECK(contains(r.err, "c.jsonl:1"));
  CHECK(contains(r.err, "a grasp of 1 contact(s); expected 3 (triples, the default; --pairs for pairs)"));
  r = run(c012 + "\n" + R"({"fc":false,"grasp":[0,1,2,3],"normal":["0","1","0"]})" "\n");
  CHECK(r.status == 2);
  CHECK(contains(r.err, "c.jsonl:2"));
  CHECK(contains(r.err, "a grasp of 4 contact(s); expected 3"));
  r = run(c012 + "\n", {"--pairs"});
  CHECK(r.status == 2);
  CHECK(contains(r.err, "expected 2 (--pairs)"));
  r = run(R"({"fc":false,"grasp":[0,1,7],"normal":["0","1","0"]})" "\n");
  CHECK(r.status == 2);
  CHECK(contains(r.err, "7 is out of range"));
  r = run(c012 + "\n" + c012 + "\n");
  CHECK(r.status == 0);
  CHECK(cli_test::no_about(r.out) == "certificates 2 hold 2 fail 0\nrepeated 0 1 2: lines 1, 2\n");
  // --complete: the same file is not a proof of box5's ten triples.
  r = run(c012 + "\n", {"--complete"});
  CHECK(r.status == 1);
  CHECK(contains(r.out, "incomplete: grasp 0 1 3 is not proved (no line proves it FC or not FC) (about triples of 5 contacts, sha256 "));
  r = run(c012 + "\n" + c012 + "\n", {"--complete"});
  CHECK(r.status == 1);
  CHECK(contains(r.out, "fails line 2: the grasp is proved FC twice\n"));
  r = run("", {"--complete"});
  CHECK(r.status == 1);
  CHECK(contains(r.out, "incomplete: grasp 0 1 2 is not proved"));
}

TEST_CASE("certify --complete, check --complete and exactgrasp-check on the same proof") {
  cli_test::TempDir dir;
  dir.copy("cli/box5.txt", "box5.txt");
  dir.copy("golden/box5.triples", "fc.txt");
  auto r = cli_test::run_in(dir, {"certify", "--complete", "box5.txt", "-o", "p.jsonl"});
  REQUIRE(r.status == 0);
  r = cli_test::run_in(dir, {"check", "--complete", "box5.txt", "p.jsonl", "fc.txt"});
  CHECK(r.status == 0);
  CHECK(cli_test::no_about(r.out) == "certificates 10 hold 10 fail 0\ngrasps 10 proved fc 4 not-fc 6\n"
                 "complete: the grasp list is exactly the FC set\n");
  r = cli_test::run_in(dir, {"certify", "--complete", "--canonical", "--contacts-out", "box5.can", "box5.txt", "-o", "p.txt"});
  REQUIRE(r.status == 0);
  CHECK(dir.read("box5.can") == "1 0 -1/2 1 1/2 1\n3 0 -1/2 1 1/2 1\n2 2 1/2 -1 -1/2 -1\n0 1 1 1/2 1 -1/2\n4 1 -1 -1/2 -1 1/2\n");
  const std::string proof = dir.read("p.txt");
  CHECK(cli_test::first_line(proof) == "p 3 5");
  CHECK(contains(proof, "\nf 0 1 2 0 1 2 1 1 1 1 2 2\n"));  // the hand-derived certificate of 012
  r = run_checker(dir, {"--complete", "box5.can", "p.txt", "fc.txt"});
  CHECK(r.status == 0);
  CHECK(cli_test::no_about(r.out) == "certificates 10 hold 10 fail 0\ngrasps 10 proved fc 4 not-fc 6\n"
                 "complete: the grasp list is exactly the FC set\n");
  // A grasp listed twice: incomplete, exit 1, and the verdict says what it is about (as check's).
  dir.write("twice.txt", dir.read("fc.txt") + "2 4 3\n");
  r = run_checker(dir, {"--complete", "box5.can", "p.txt", "twice.txt"});
  CHECK(r.status == 1);
  CHECK(contains(r.out, "incomplete: grasp list line 5: the grasp is listed twice (about triples of 5 contacts, sha256 "));
  r = cli_test::run_in(dir, {"check", "--complete", "box5.txt", "p.jsonl", "twice.txt"});
  CHECK(r.status == 1);
  CHECK(contains(r.out, "incomplete: grasp list line 5: the grasp is listed twice (about triples of 5 contacts, sha256 "));
  // --echo prints what was parsed: the contacts, their primitive wrenches, every line.
  r = run_checker(dir, {"--echo", "box5.can", "p.txt"});
  CHECK(r.status == 0);
  CHECK(contains(r.out, "contact 2: p 2 2 left 1/2 -1 right -1/2 -1 w_2l 1 -2 -6 w_2r -1 -2 -2\n"));
  for (const auto& line : cli_test::lines_of(proof)) CHECK(contains(r.out, line + "\n"));
  // The exactgrasp-check text form is also an exactgrasp contact file.
  CHECK(cli_test::run_in(dir, {"enumerate", "box5.can"}).out == dir.read("fc.txt"));

  // Every number of every line changed, every line dropped or duplicated: exit 1 or 2.
  const auto lines = cli_test::lines_of(proof);
  for (std::size_t k = 0; k < lines.size(); ++k) {
    std::vector<std::string> f;
    std::istringstream in(lines[k]);
    for (std::string w; in >> w;) f.push_back(w);
    for (std::size_t j = 1; j < f.size(); ++j) {
      auto g = f;
      g[j] = std::to_string(std::stoll(g[j]) + 1);
      std::string text;
      for (std::size_t m = 0; m < lines.size(); ++m) {
        if (m != k) {
          text += lines[m] + "\n";
          continue;
        }
        for (std::size_t q = 0; q < g.size(); ++q) text += (q ? " " : "") + g[q];
        text += "\n";
      }
      dir.write("t.txt", text);
      r = run_checker(dir, {"--complete", "box5.can", "t.txt"});
      const std::string what = lines[k] + " field " + std::to_string(j);
      CHECK_MESSAGE((r.status == 1 || r.status == 2), what);
    }
    std::string dropped, twice;
    for (std::size_t m = 0; m < lines.size(); ++m) {
      if (m != k) dropped += lines[m] + "\n";
      twice += lines[m] + "\n" + (m == k && k > 0 ? lines[m] + "\n" : "");
    }
    dir.write("t.txt", dropped);
    CHECK(run_checker(dir, {"--complete", "box5.can", "t.txt"}).status != 0);
    dir.write("t.txt", twice);
    if (k > 0) CHECK(run_checker(dir, {"--complete", "box5.can", "t.txt"}).status == 1);
  }
}

TEST_CASE("exactgrasp-check: a strict reader, clear errors, never a vacuous success") {
  cli_test::TempDir dir;
  dir.write("c.txt", "1 0 -1/2 1 1/2 1\n3 0 -1/2 1 1/2 1\n2 2 1/2 -1 -1/2 -1\n");
  struct Case {
    std::string contacts, proof;
    int status;
    std::string message;  // in stderr (status 2) or stdout
  };
  const std::vector<Case> cases = {
      {"", "p 3 3\n", 1, "no certificates: nothing is proved"},
      {"", "", 2, "p.txt:1: expected 'p ARITY N'"},
      {"", "p 4 3\n", 2, "expected arity 2 or 3"},
      {"", "p 3 4\n", 2, "c.txt:4: fewer contacts than the proof's header says"},
      {"", "p 3 2\n", 2, "c.txt:3: more contacts"},
      {"", "p 3 3\nf 0 1 2 0 1 2 1 1 1 1 2 2\n", 0, "certificates 1 hold 1 fail 0"},
      {"", "p 3 3\nf 0 1 2 0 1 2 1 1 1 1 2 3\n", 1, "fails line 2: sum of lambda*w is not 0"},
      {"", "p 3 3\nf 0 1 2 0 1 2 1 1 1 1 2 2", 2, "p.txt:2: the last line has no newline"},
      {"", "p 3 3\nf 0 1 2 0 1 2 1 1 1 1 2 2 \n", 2, "empty field"},
      {"", "p 3 3\nf 0 1 2 0 1 2 1 1 1 1 2  2\n", 2, "empty field"},
      {"", "p 3 3\nf 0 1 2 0 1 2 1 1 1 1 2 2 7\n", 2, "more fields"},
      {"", "p 3 3\nf 0 1 2 0 1 2 1 1 1 1 2\n", 2, "expected a lambda per wrench"},
      {"", "p 3 3\nf 0 1 3 0 1 2 1 1 1 1 2 2\n", 2, "p.txt:2: contact index out of range"},
      {"", "p 3 3\nf 0 2 1 0 1 2 1 1 1 1 2 2\n", 2, "strictly ascending"},
      {"", "p 3 3\nf 0 1 2 0 1 2 1 1 1 1 02 2\n", 2, "expected an integer"},
      {"", "p 3 3\nf 0 1 2 0 1 2 1 1 1 1 -0 2\n", 2, "expected an integer"},
      {"", "p 3 3\nf 0 1 2 0 1 2 0 1 1 1 2 2\n", 1, "lambda[0] is not > 0"},
      {"", "p 3 3\nf 0 1 2 0 0 2 1 1 1 1 2 2\n", 1, "the basis is not three ascending positions"},
      {"", "p 3 3\nn 0 0 0 0 1 2\n", 1, "the normal is the zero vector"},
      {"", "p 3 3\nn 2 -2 1 0 1 2\n", 1, "the plane cuts that wrench"},
      {"", "p 3 3\nx 1\n", 2, "expected a line of kind f, n or s"},
      {"", "p 3 3\n\n", 2, "p.txt:2: empty line"},
      {"1 0 -1/2 1 1/2 1\n3 0 -2/4 1 1/2 1\n2 2 1/2 -1 -1/2 -1\n", "p 3 3\n", 2, "c.txt:2: the fraction is not in lowest terms"},
      {"1 0 -1/2 1 1/2 1\n3 0 -1/2 1 1/2 1\n2 2 1/2 -1 -1/2 1\n", "p 3 3\n", 2, "c.txt:3: contact 2: the edges are opposite"},
      {"1 0 0 0 1/2 1\n", "p 3 1\n", 2, "contact 0: the left edge is zero"},
      {"1 0 -1/2 1 1/2 1\n3 0 -1/2 1 1/2 1\n2 2 1/2 -1 -1/2 \0-1\n"s, "p 3 3\n", 2, "c.txt:3: NUL byte"},
  };
  for (const auto& c : cases) {
    CAPTURE(c.proof);
    CAPTURE(c.contacts);
    if (!c.contacts.empty()) dir.write("c2.txt", c.contacts);
    dir.write("p.txt", c.proof);
    const auto r = run_checker(dir, {c.contacts.empty() ? "c.txt" : "c2.txt", "p.txt"});
    CHECK(r.status == c.status);
    if (c.status == 2) CHECK(contains(r.err, c.message.substr(0, 6) == "c.txt:" && !c.contacts.empty() ? "c2.txt:" + c.message.substr(6) : c.message));
    else CHECK(contains(r.out, c.message));
  }
  // usage
  CHECK(run_checker(dir, {"c.txt"}).status == 2);
  CHECK(run_checker(dir, {"--frobnicate", "c.txt", "p.txt"}).status == 2);
  CHECK(run_checker(dir, {"c.txt", "p.txt", "g.txt"}).status == 2);  // a grasp list needs --complete
  // --complete names the first grasp no line proves.
  dir.write("p.txt", "p 3 3\n");
  auto r = run_checker(dir, {"--complete", "c.txt", "p.txt"});
  CHECK(r.status == 1);
  CHECK(contains(r.out, "incomplete: grasp 0 1 2 is not proved"));
  dir.write("p.txt", "p 3 3\nf 0 1 2 0 1 2 1 1 1 1 2 2\n");
  r = run_checker(dir, {"--complete", "c.txt", "p.txt"});
  CHECK(r.status == 0);
  CHECK(contains(r.out, "grasps 1 proved fc 1 not-fc 0\ncomplete (about triples of 3 contacts, sha256 "));
}

// ---- What is claimed comes from the user (issue 26.1–26.3) ------------------------------------

TEST_CASE("sha256: the FIPS 180-4 examples and sha256sum of a canonical contact file") {
  const auto hex = [](const std::string& text, std::size_t repeat = 1) {
    eg_sha256 s;
    eg_sha256_init(&s);
    for (std::size_t k = 0; k < repeat; ++k) eg_sha256_add(&s, text.data(), text.size());
    char out[65];
    eg_sha256_hex(&s, out);
    return std::string(out);
  };
  CHECK(hex("") == "e3b0c44298fc1c149afbf4c8996fb92427ae41e4649b934ca495991b7852b855");
  CHECK(hex("abc") == "ba7816bf8f01cfea414140de5dae2223b00361a396177a9cb410ff61f20015ad");
  CHECK(hex("abcdbcdecdefdefgefghfghighijhijkijkljklmklmnlmnomnopnopq") ==
        "248d6a61d20638b8e5c026930c3e6039a33ce45964ff2167f6ecedd419db06c1");
  CHECK(hex("a", 1000000) == "cdc76e5c9914fb9281a1c7e284d73e67f1809a48a497200e046d39ccc7112cd0");
  // Block boundaries: 55, 56, 63, 64 and 65 bytes (the padding's three cases).
  CHECK(hex(std::string(55, 'x')) != hex(std::string(56, 'x')));
  cli_test::TempDir dir;
  const auto sha256sum = [&](const std::string& name) {  // coreutils' digest of a file in dir
    const std::string cmd = "sha256sum '" + (dir.path() / name).string() + "'";
    FILE* f = ::popen(cmd.c_str(), "r");
    REQUIRE(f != nullptr);
    char buf[65] = {0};
    const std::size_t got = std::fread(buf, 1, 64, f);
    ::pclose(f);
    return std::string(buf, got);
  };
  dir.copy("cli/box5.txt", "box5.txt");
  const ContactSet set = read_contact_file((dir.path() / "box5.txt").string());
  dir.write("box5.can", Prover::canonical_contacts(set));
  CHECK(sha256sum("box5.can") == contacts_sha256(set));
  for (std::size_t n : {55u, 56u, 63u, 64u, 65u, 119u, 120u}) {
    dir.write("x.bin", std::string(n, 'q'));
    CHECK(sha256sum("x.bin") == hex(std::string(n, 'q')));
  }
}

TEST_CASE("both checkers: the arity is the user's claim; a proof about pairs does not prove triples") {
  // Three contacts whose only FC grasp is the triple {0, 1, 2}; no pair is FC.
  cli_test::TempDir dir;
  dir.write("t.txt", "0 0 1 0 1/2\n1 0 -1 0 1/2\n0 1 0 -1 1/2\n");
  REQUIRE(cli_test::run_in(dir, {"enumerate", "t.txt"}).out == "0 1 2\n");
  REQUIRE(cli_test::run_in(dir, {"enumerate", "--pairs", "t.txt"}).out == "0 1\n");
  dir.write("t3.txt", "0 0 1 0 1/2\n1 0 -1 0 1/2\n0 1 0 -1 1/2\n3 3 1 1 0\n");  // a 4th, frictionless, off to the side
  REQUIRE(cli_test::run_in(dir, {"certify", "--pairs", "--complete", "--canonical", "--contacts-out", "c.txt",
                                 "t3.txt", "-o", "pairs.txt"}).status == 0);
  REQUIRE(cli_test::run_in(dir, {"certify", "--pairs", "--complete", "t3.txt", "-o", "pairs.jsonl"}).status == 0);
  REQUIRE(cli_test::run_in(dir, {"enumerate", "t3.txt", "-o", "fc3.txt"}).status == 0);
  dir.write("none.txt", "");
  // The forgery: a complete proof about pairs plus an empty triple list. Refused, exit 1.
  auto r = run_checker(dir, {"--complete", "c.txt", "pairs.txt", "none.txt"});
  CHECK(r.status == 1);
  CHECK(cli_test::starts_with(r.out, "refused: the proof is about pairs (header 'p 2 4'), but triples are claimed"));
  CHECK_FALSE(contains(r.out, "complete"));
  // The refusal, like every verdict, ends with what it is about: the user's claim and the contacts read.
  const std::string digest = contacts_sha256(read_contact_file((dir.path() / "c.txt").string()));
  const std::string last = "\nabout triples of 4 contacts, sha256 " + digest + "\n";
  CHECK((r.out.size() > last.size() && r.out.compare(r.out.size() - last.size(), last.size(), last) == 0));
  r = run_checker(dir, {"--complete", "--triples", "c.txt", "pairs.txt"});
  CHECK(r.status == 1);
  CHECK(contains(r.out, "refused: "));
  // Claimed as pairs it is a proof about pairs, and the verdict says so: arity, n, digest.
  r = run_checker(dir, {"--complete", "--pairs", "c.txt", "pairs.txt"});
  CHECK(r.status == 0);
  CHECK(contains(r.out, "\ncomplete (about pairs of 4 contacts, sha256 " + digest + ")\n"));
  // exactgrasp check --complete: the same claim from the user; the JSON proof's pairs are refused.
  r = cli_test::run_in(dir, {"check", "--complete", "t3.txt", "pairs.jsonl", "none.txt"});
  CHECK(r.status == 2);
  CHECK(contains(r.err, "a grasp of 2 contact(s); expected 3 (triples, the default; --pairs for pairs)"));
  r = cli_test::run_in(dir, {"check", "--complete", "--pairs", "t3.txt", "pairs.jsonl"});
  CHECK(r.status == 0);
  CHECK(contains(r.out, "\ncomplete (about pairs of 4 contacts, sha256 " + digest + ")\n"));
  // Without --complete too, and the last line says what the verdict is about.
  r = cli_test::run_in(dir, {"check", "t3.txt", "pairs.jsonl"});
  CHECK(r.status == 2);
  r = cli_test::run_in(dir, {"check", "--pairs", "t3.txt", "pairs.jsonl"});
  CHECK(r.status == 0);
  CHECK(cli_test::lines_of(r.out).back() == "about pairs of 4 contacts, sha256 " + digest);
  CHECK(cli_test::run_in(dir, {"check", "--pairs", "--triples", "t3.txt", "pairs.jsonl"}).status == 2);
  // The true claim about triples checks, and names its arity.
  REQUIRE(cli_test::run_in(dir, {"certify", "--complete", "--canonical", "t3.txt", "-o", "triples.txt"}).status == 0);
  r = run_checker(dir, {"--complete", "c.txt", "triples.txt", "fc3.txt"});
  CHECK(r.status == 0);
  CHECK(contains(r.out, "complete: the grasp list is exactly the FC set (about triples of 4 contacts, sha256 " + digest + ")\n"));
  r = run_checker(dir, {"c.txt", "triples.txt"});
  CHECK(r.status == 0);
  CHECK(cli_test::lines_of(r.out).back() == "about triples of 4 contacts, sha256 " + digest);
  // The contact count is the contact file's: a header naming another count is refused (exit 2).
  std::string p = dir.read("triples.txt");
  dir.write("h5.txt", "p 3 5" + p.substr(p.find('\n')));
  dir.write("h3.txt", "p 3 3" + p.substr(p.find('\n')));
  CHECK(contains(run_checker(dir, {"--complete", "c.txt", "h5.txt"}).err, "fewer contacts than the proof's header says"));
  CHECK(run_checker(dir, {"--complete", "c.txt", "h3.txt"}).status == 2);
  // Another contact set (contact 3 moved): the digest differs, and the proof does not check.
  dir.write("c2.txt", cli_test::lines_of(dir.read("c.txt"))[0] + "\n" + cli_test::lines_of(dir.read("c.txt"))[1] + "\n" +
                          cli_test::lines_of(dir.read("c.txt"))[2] + "\n4 3 1 1 1 1\n");
  r = run_checker(dir, {"--complete", "c2.txt", "triples.txt", "fc3.txt"});
  CHECK_FALSE(contains(r.out, digest));
}

TEST_CASE("covers: vacuous ones prove nothing, repeated ones are refused on sight, overlap is bounded") {
  cli_test::TempDir dir;
  dir.copy("cli/box5.txt", "box5.txt");
  const ContactSet box = read_contact_file((dir.path() / "box5.txt").string());
  dir.write("c.txt", Prover::canonical_contacts(box));
  // A cover of 0, 1 or 2 contacts proves no triple: it fails (both checkers, both modes).
  for (const std::string line : {"s 0 0 1 0", "s 0 0 1 1 3", "s 0 0 1 2 0 1"}) {
    dir.write("p.txt", "p 3 5\n" + line + "\n");
    auto r = run_checker(dir, {"c.txt", "p.txt"});
    CHECK(r.status == 1);
    CHECK(contains(r.out, "proves nothing"));
    CHECK(contains(r.out, "certificates 1 hold 0 fail 1"));
  }
  dir.write("v.jsonl", R"({"contacts":[0,1],"fc":false,"normal":["0","1","0"]})" "\n");
  auto r = cli_test::run_in(dir, {"check", "box5.txt", "v.jsonl"});
  CHECK(r.status == 1);
  CHECK(contains(r.out, "fails cover 0 1: the cover has fewer contacts than a grasp: it proves nothing"));
  Certificate vac;
  vac.cover = true, vac.grasp = {0, 1}, vac.normal = Wrench{Q(0), Q(1), Q(0)};
  CHECK(check_certificates(box, {vac}, 3)[0] == "the cover has fewer contacts than a grasp: it proves nothing");
  CHECK(check_certificates(box, {vac}, 2)[0].empty() == check_certificate(box, vac).empty());
  // A set where every contact pushes up (normals (0, 4), mu 1/4: integer edges) at x = 0 .. 39: no grasp is FC,
  // and many planes through two wrenches support all 80: distinct covers of all 40 contacts.
  ContactSet up;
  for (int x = 0; x < 40; ++x) up.contacts.push_back(contact_from_normal({Q(x), Q(x * x % 7)}, {Q(0), Q(4)}, Q(1, 4)));
  const auto w = boundary_wrenches(up);
  std::vector<Certificate> covers;
  for (std::size_t a = 0; a < w.size() && covers.size() < 6; ++a)
    for (std::size_t b = a + 1; b < w.size() && covers.size() < 6; ++b) {
      Wrench v = cross(w[a], w[b]);
      if (is_zero(v)) continue;
      bool pos = true, neg = true;
      for (const auto& x : w) pos &= sgn(dot(v, x)) >= 0, neg &= sgn(dot(v, x)) <= 0;
      if (!pos && !neg) continue;
      if (!pos) v = Q(-1) * v;
      Certificate c;
      c.cover = true, c.normal = v;
      for (std::uint32_t k = 0; k < up.size(); ++k) c.grasp.push_back(k);
      bool fresh = check_certificates(up, {c}, 3)[0].empty();
      for (const auto& o : covers) fresh &= sgn(cross(o.normal, v).x) != 0 || sgn(cross(o.normal, v).y) != 0 ||
                                            sgn(cross(o.normal, v).t) != 0;  // another plane
      if (fresh) covers.push_back(c);
    }
  REQUIRE(covers.size() >= 4);
  // One cover proves all C(40, 3) = 9880 triples; the same cover again is refused on sight (its
  // normal was seen), before any marking.
  std::vector<Certificate> repeated(30, covers[0]);
  CompleteCheck cc = check_complete(up, repeated, 3, nullptr);
  CHECK(cc.incomplete.empty());
  CHECK(cc.fails == 29);
  CHECK(cc.covered_fresh == 9880);
  CHECK(cc.covered_again == 0);
  REQUIRE_FALSE(cc.failures.empty());
  CHECK(contains(cc.failures[0], "the same cover (normal) as an earlier line: a repeated line"));
  // Distinct covers (other normals) of the same contacts: refused on sight as repeated lists.
  cc = check_complete(up, covers, 3, nullptr);
  CHECK(cc.fails == covers.size() - 1);
  CHECK(cc.covered_again == 0);
  CHECK(contains(cc.failures.back(), "the same contacts as an earlier cover: a repeated line"));
  // A cover that is not maximal fails on its own (no marking); the repeated lists after it too.
  Certificate sub = covers[0];
  sub.grasp.pop_back();
  cc = check_complete(up, {covers[1], sub, covers[2], covers[3]}, 3, nullptr);
  CHECK(cc.fails == 3);
  CHECK(cc.covered_fresh == 9880);
  CHECK(cc.covered_again == 0);
  CHECK(contains(cc.failures[0], "not listed"));
  // 300 copies (the issue's attack): one cover's work, the rest refused on sight.
  std::vector<Certificate> copies(300, covers[0]);
  cc = check_complete(up, copies, 3, nullptr);
  CHECK(cc.fails == 299);
  CHECK(cc.covered_fresh + cc.covered_again == 9880);
  std::string proof = "p 3 40\n";
  for (const auto& c : covers) {  // the normals are integer (cross products of integer wrenches)
    ProofLine l;
    l.kind = ProofLine::cover;
    l.contacts = c.grasp;
    mpz_class g = 0;
    for (const Q* q : {&c.normal.x, &c.normal.y, &c.normal.t}) {
      REQUIRE(q->get_den() == 1);
      mpz_gcd(g.get_mpz_t(), g.get_mpz_t(), q->get_num_mpz_t());
    }
    l.normal = {c.normal.x.get_num() / g, c.normal.y.get_num() / g, c.normal.t.get_num() / g};
    proof += Prover::canonical_line(l) + "\n";
  }
  dir.write("up.txt", Prover::canonical_contacts(up));
  dir.write("up.proof", proof);
  r = run_checker(dir, {"--complete", "up.txt", "up.proof"});
  CHECK(r.status == 1);
  CHECK(contains(r.out, "the same contacts as an earlier cover: a repeated line"));
  std::string rep = "p 3 40\n";
  for (int k = 0; k < 300; ++k) rep += cli_test::lines_of(proof)[1] + "\n";
  dir.write("rep.proof", rep);
  r = run_checker(dir, {"--complete", "up.txt", "rep.proof"});
  CHECK(r.status == 1);
  CHECK(contains(r.out, "certificates 300 hold 1 fail 299"));
  CHECK(contains(r.out, "a repeated line"));
  // Every grasp is proved by the line that holds, but failing lines make it no proof: the verdict
  // says so (it said "complete", exit 1), in both checkers.
  CHECK(contains(r.out, "\nnot a proof: 299 of its lines fail (about triples of 40 contacts, sha256 "));
  CHECK_FALSE(contains(r.out, "\ncomplete"));
  // A cover proving nothing new (each of its triples already proved by an `n` line with the same
  // normal) fails, and every cover after it is refused unmarked, valid or not.
  REQUIRE(cli_test::run_in(dir, {"certify", "--complete", "--canonical", "box5.txt", "-o", "b.proof"}).status == 0);
  std::vector<std::string> fl, sl;
  for (const auto& l : cli_test::lines_of(dir.read("b.proof"))) (l[0] == 's' ? sl : fl).push_back(l);
  REQUIRE(sl.size() >= 2);
  std::istringstream in(sl[0]);
  std::string kind, v0, v1, v2;
  std::size_t m = 0;
  in >> kind >> v0 >> v1 >> v2 >> m;
  std::vector<std::string> ct(m);
  for (auto& x : ct) in >> x;
  REQUIRE(m >= 3);
  std::string tampered;
  for (const auto& l : fl) tampered += l + "\n";
  for (std::size_t a = 0; a < m; ++a)
    for (std::size_t b = a + 1; b < m; ++b)
      for (std::size_t d = b + 1; d < m; ++d)
        tampered += "n " + v0 + " " + v1 + " " + v2 + " " + ct[a] + " " + ct[b] + " " + ct[d] + "\n";
  for (const auto& l : sl) tampered += l + "\n";
  dir.write("t.proof", tampered);
  r = run_checker(dir, {"--complete", "c.txt", "t.proof"});
  CHECK(r.status == 1);
  CHECK(contains(r.out, "every grasp of the cover is already proved not FC (a redundant line)"));
  CHECK(contains(r.out, "refused on sight: an earlier cover failed"));
}

TEST_CASE("certify --complete --shard K/N, certify --merge: parts as array jobs write them, one proof both checkers accept") {
  cli_test::TempDir dir;
  fuzz::Rng rng(5);
  dir.write("c.txt", fuzz::canonical_text(fuzz::random_polygon(rng, 24, 5, Q(1, 2))));
  REQUIRE(cli_test::run_in(dir, {"enumerate", "c.txt", "-o", "fc.txt"}).status == 0);
  REQUIRE(cli_test::run_in(dir, {"certify", "--complete", "--canonical", "--contacts-out", "can.txt", "c.txt", "-o", "whole.txt"}).status == 0);
  std::vector<std::string> json{"certify", "--merge", "c.txt"}, text{"certify", "--merge", "c.txt"};
  for (int k = 0; k < 4; ++k) {
    const std::string K = std::to_string(k);
    REQUIRE(cli_test::run_in(dir, {"certify", "--complete", "--shard", K + "/4", "c.txt", "-o", "p" + K + ".jsonl"}).status == 0);
    REQUIRE(cli_test::run_in(dir, {"certify", "--complete", "--canonical", "--shard", K + "/4", "c.txt", "-o", "p" + K + ".txt"}).status == 0);
    CHECK(cli_test::first_line(dir.read("p" + K + ".txt")) == "p 3 24");  // every part: a header
    json.push_back("p" + K + ".jsonl");
    text.push_back("p" + K + ".txt");
  }
  json.insert(json.end(), {"-o", "merged.jsonl"});
  text.insert(text.end(), {"-o", "merged.txt"});
  REQUIRE(cli_test::run_in(dir, json).status == 0);
  REQUIRE(cli_test::run_in(dir, text).status == 0);
  auto r = cli_test::run_in(dir, {"check", "--complete", "c.txt", "merged.jsonl", "fc.txt"});
  CHECK(r.status == 0);
  CHECK(contains(r.out, "\ncomplete: the grasp list is exactly the FC set (about triples of 24 contacts"));
  r = run_checker(dir, {"--complete", "can.txt", "merged.txt", "fc.txt"});
  CHECK(r.status == 0);
  CHECK(contains(r.out, "\ncomplete: the grasp list is exactly the FC set (about triples of 24 contacts"));
  // Pairs too.
  for (int k = 0; k < 2; ++k)
    REQUIRE(cli_test::run_in(dir, {"certify", "--pairs", "--complete", "--shard", std::to_string(k) + "/2", "c.txt", "-o",
                                   "q" + std::to_string(k) + ".jsonl"}).status == 0);
  REQUIRE(cli_test::run_in(dir, {"certify", "--merge", "--pairs", "c.txt", "q0.jsonl", "q1.jsonl", "-o", "pairs.jsonl"}).status == 0);
  CHECK(cli_test::run_in(dir, {"check", "--complete", "--pairs", "c.txt", "pairs.jsonl"}).status == 0);
  // Errors: exit 2, the file, the line; nothing written.
  r = cli_test::run_in(dir, {"certify", "--merge", "c.txt", "p0.txt", "p1.jsonl", "-o", "bad.txt"});
  CHECK(r.status == 2);
  CHECK(contains(r.err, "p1.jsonl:1:1: this part is JSON lines, the first part is not"));
  CHECK_FALSE(dir.exists("bad.txt"));
  r = cli_test::run_in(dir, {"certify", "--merge", "--pairs", "c.txt", "p0.txt"});
  CHECK(r.status == 2);
  CHECK(contains(r.err, "p0.txt:1:1: the header is 'p 3 24', expected 'p 2 24'"));
  dir.write("oob.txt", "p 3 24\ns 1 0 0 3 0 5 24\n");
  r = cli_test::run_in(dir, {"certify", "--merge", "c.txt", "oob.txt"});
  CHECK(r.status == 2);
  CHECK(contains(r.err, "oob.txt:2:1: field 8: expected a contact index below 24"));
  dir.write("blank.txt", "p 3 24\n\ns 1 0 0 3 0 5 7\n");  // an empty line: an error, never a crash
  r = cli_test::run_in(dir, {"certify", "--merge", "c.txt", "blank.txt"});
  CHECK(r.status == 2);
  CHECK(contains(r.err, "blank.txt:2:1: field 1: empty line"));
  dir.write("desc.txt", "p 3 24\ns 1 0 0 3 5 2 7\n");
  r = cli_test::run_in(dir, {"certify", "--merge", "c.txt", "desc.txt"});
  CHECK(r.status == 2);
  CHECK(contains(r.err, "desc.txt:2:1: contact indices must be distinct and ascending"));
  r = cli_test::run_in(dir, {"certify", "--merge", "c.txt", "p0.jsonl", "p1.jsonl", "--pairs"});
  CHECK(r.status == 2);
  CHECK(contains(r.err, "p0.jsonl:1:1: grasp: a grasp of 3 contact(s); expected 2 (--pairs)"));
  CHECK(cli_test::run_in(dir, {"certify", "--shard", "0/2", "c.txt"}).status == 2);
  CHECK(cli_test::run_in(dir, {"certify", "--complete", "--shard", "2/2", "c.txt"}).status == 2);
  CHECK(cli_test::run_in(dir, {"certify", "--merge", "--complete", "c.txt", "p0.jsonl"}).status == 2);
  CHECK(cli_test::run_in(dir, {"certify", "--merge", "c.txt"}).status == 2);
}

TEST_CASE("exactgrasp-check --max-input: an endless or oversized input is refused at the limit") {
  cli_test::TempDir dir;
  dir.write("c.txt", "0 0 1 1 1 -1\n1 0 -1 1 -1 -1\n0 1 1 -1 -1 -1\n");
  dir.write("p.txt", "p 3 3\nf 0 1 2 0 1 2 1 1 1 1 2 2\n");
  std::string comments;
  for (int k = 0; k < 40000; ++k) comments += "# a comment line of a grasp list\n";  // ~1.3 MB
  dir.write("g.txt", comments);
  auto r = run_checker(dir, {"--complete", "--max-input", "1M", "c.txt", "p.txt", "g.txt"});
  CHECK(r.status == 2);
  CHECK(contains(r.err, "g.txt:"));
  CHECK(contains(r.err, "larger than --max-input"));
  r = run_checker(dir, {"--complete", "--max-input", "2M", "c.txt", "p.txt", "g.txt"});
  CHECK(r.status != 2);
  CHECK(run_checker(dir, {"--max-input", "12X", "c.txt", "p.txt"}).status == 2);
  CHECK(run_checker(dir, {"--max-input", "20", "c.txt", "p.txt"}).status == 2);  // the contacts alone are longer
}
