// The public API (exactgrasp/exactgrasp.hpp): numbers, contacts built in code, the calls against
// the internals they wrap, boundaries exactly and 2^-60 off, and the errors.
#include <doctest/doctest.h>

#include <cstdlib>
#include <set>

#include "exactgrasp/fuzz/engines.hpp"

#include <algorithm>
#include <functional>
#include <limits>

#include "exactgrasp/engine/engine.hpp"
#include "exactgrasp/exactgrasp.hpp"
#include "exactgrasp/fast/double_range.hpp"

using namespace exactgrasp;

namespace {

const Q kTiny(mpz_class(1), mpz_class(1) << 60);  // 2^-60

// Two opposed contacts with μ = 1/2: FC iff |dy| < 1/2 (the segment strictly inside both cones).
ContactSet antipodal(const Q& dy) {
  return contact_set({contact(0, 0, 1, 0, "1/2"), contact(Vec2{1, Q(1, 2) + dy}, Vec2{-1, 0}, Q(1, 2), Where{"<t>", 0, 0, "c1"})});
}

std::string error_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

VerifyOptions explaining(std::size_t max_explained) {
  VerifyOptions o;
  o.max_explained = max_explained;
  return o;
}

}  // namespace

TEST_CASE("Number: ints, text, mpq and doubles at their exact binary value") {
  CHECK(Number(3).value() == 3);
  CHECK(Number(-7LL).value() == -7);
  CHECK(Number(18446744073709551615ULL).value() == Q(mpz_class("18446744073709551615")));
  CHECK(Number("0.1").value() == Q(1, 10));
  CHECK(Number("7/3").value() == Q(7, 3));
  CHECK(Number(Q(2, 6)).value() == Q(1, 3));
  CHECK(Number(0.5).value() == Q(1, 2));
  // 0.1 as a double is 3602879701896397 / 2^55, not 1/10.
  CHECK(Number(0.1).value() == Q(mpz_class(3602879701896397), mpz_class(1) << 55));
  CHECK(Number(0.1).value() != Q(1, 10));
  CHECK(error_of([] { Number("1/0"); }).find("denominator is zero") != std::string::npos);
  CHECK(error_of([] { Number(std::numeric_limits<double>::quiet_NaN()); }).find("not finite") != std::string::npos);
  CHECK(error_of([] { Number(std::numeric_limits<double>::infinity()); }).find("not finite") != std::string::npos);
}

TEST_CASE("contact: the readers' checks and the readers' contact") {
  const ContactSet read = read_contacts("0 0 1 0 1/2\n1 1 1 1 -1 1\n", "<t>");
  const Contact a = contact(0, 0, 1, 0, "0.5");
  CHECK(a.left == read.contacts[0].left);
  CHECK(a.right == read.contacts[0].right);
  // Edges given clockwise-first are relabelled, as the reader does.
  const Contact b = contact_edges(1, 1, -1, 1, 1, 1);
  CHECK(b.left == read.contacts[1].left);
  CHECK(b.right == read.contacts[1].right);
  CHECK(error_of([] { contact(0, 0, 0, 0, 1); }) == "<code>: n: the normal (nx, ny) is the zero vector");
  CHECK(error_of([] { contact(0, 0, 1, 0, "-1/2"); }) ==
        "<code>: mu: the friction coefficient mu must be >= 0, got -1/2");
  CHECK(error_of([] { contact(0, 0, 1, 0, Q(-1, mpz_class(1) << 60)); }).find("mu must be >= 0") != std::string::npos);
  CHECK(error_of([] { contact(0, 0, 1, 0, 0); }).empty());  // μ = 0 exactly is allowed
  CHECK(error_of([] { contact_edges(0, 0, 1, 0, -1, 0); }).find("edges") != std::string::npos);
  CHECK(error_of([] { contact_edges(0, 0, 0, 0, 1, 0); }).find("the left edge (lx, ly) is the zero vector") !=
        std::string::npos);
  CHECK(error_of([] { contact(Vec2{0, 0}, Vec2{0, 0}, Q(1), Where{"f.txt", 3, 5, "contacts[2]"}); }) ==
        "f.txt:3:5: contacts[2].n: the normal (nx, ny) is the zero vector");
}

TEST_CASE("a pair exactly on the friction-cone boundary and 2^-60 to either side") {
  for (int side : {-1, 0, 1}) {
    CAPTURE(side);
    const ContactSet s = antipodal(side * kTiny);
    const bool fc = side < 0;
    CHECK(is_force_closure(s, {0, 1}) == fc);
    CHECK(sgn(margin(s, {0, 1}).value) == -side);
    CHECK(fc_pairs(s) == (fc ? std::vector<Pair>{{0, 1}} : std::vector<Pair>{}));
    CHECK(fc_pairs(s, EnumerateOptions{EngineKind::brute}) == fc_pairs(s));
    const Certificate c = certificate(s, {1, 0});
    CHECK(c.fc == fc);
    CHECK(check(s, c).empty());
  }
}

TEST_CASE("fc_triples: every engine through one call, vector and callback alike") {
  for (std::uint64_t seed = 1; seed <= 30; ++seed) {
    const fuzz::Generated g = generate(seed % 2 ? "a1" : "edge-line", seed);
    const std::vector<Triple> exact = fc_triples(g.set);
    std::vector<Triple> brute;
    for_each_fc_triple(WrenchTable(g.set), [&](std::uint32_t i, std::uint32_t j, std::uint32_t k) { brute.push_back({i, j, k}); });
    CHECK(exact == brute);
    std::vector<Triple> via_callback;
    EngineStats st;
    fc_triples(g.set, [&](std::uint32_t i, std::uint32_t j, std::uint32_t k) { via_callback.push_back({i, j, k}); },
               EnumerateOptions{EngineKind::exact, -1, &st});
    CHECK(via_callback == exact);
    CHECK(st.triples == exact.size());
    CHECK(fc_triples(g.set, EnumerateOptions{engine_from_name("brute")}) == exact);
    std::vector<Pair> pairs;
    fc_pairs(g.set, [&](std::uint32_t j, std::uint32_t k) { pairs.push_back({j, k}); });
    CHECK(pairs == fc_pairs(WrenchTable(g.set)));
    for (const auto& [i, j, k] : exact) CHECK(is_force_closure(g.set, {k, i, j}));
  }
  CHECK(error_of([] { engine_from_name("exakt"); }).find("unknown engine 'exakt'") != std::string::npos);
}

TEST_CASE("the double engines refuse what a double cannot hold, in every call, as enumerate does") {
  // A frictionless contact at (x, 0) with normal (0, 1): its wrench is (0, 1, x), so x is the torque
  // component exactly (the fixture of test_reliability's double_range_problem test).
  const auto at_x = [](const Q& x) {
    return contact_set({contact(0, 0, 1, 0, 1), contact(x, 0, 0, 1, 0), contact(0, 1, 0, -1, 1)});
  };
  const Q edge(mpz_class(1) << 340);
  for (int side : {-1, 0, 1}) {
    CAPTURE(side);
    const ContactSet s = at_x(edge + side * kTiny);  // 2^340 exactly and 2^-60 to either side
    const auto problem = fast::double_range_problem(s);
    REQUIRE(problem.has_value() == (side > 0));
    for (EngineKind e : {EngineKind::fast, EngineKind::double_brute}) {
      const EnumerateOptions o{e};
      const std::vector<std::function<void()>> calls = {
          [&] { fc_triples(s, o); },
          [&] { fc_triples(s, [](std::uint32_t, std::uint32_t, std::uint32_t) {}, o); },
          [&] { fc_pairs(s, o); },
          [&] { fc_pairs(s, [](std::uint32_t, std::uint32_t) {}, o); },
          [&] { check_enumeration(s, o); }};
      for (const auto& call : calls) CHECK(error_of(call) == (problem ? InputError(problem->where, problem->message).what() : ""));
    }
    // The exact engines have no such limit.
    CHECK(fc_triples(s) == fc_triples(s, EnumerateOptions{EngineKind::brute}));
    CHECK(error_of([&] { fc_pairs(s); }).empty());
  }
  const ContactSet huge = at_x(Q(mpz_class("1" + std::string(400, '0'))));  // 1e400
  CHECK(error_of([&] { fc_pairs(huge, EnumerateOptions{EngineKind::double_brute}); }).find("too large for the double engines") !=
        std::string::npos);
  // A NaN tolerance is an error, not the default; a negative one is the default (documented).
  const ContactSet s = at_x(Q(1));
  for (EngineKind e : {EngineKind::fast, EngineKind::double_brute, EngineKind::exact}) {
    CHECK(error_of([&] { fc_triples(s, EnumerateOptions{e, std::numeric_limits<double>::quiet_NaN()}); }) ==
          "<code>: tolerance: the tolerance is NaN (give a number >= 0, or < 0 for the default)");
    CHECK(error_of([&] { fc_pairs(s, EnumerateOptions{e, std::numeric_limits<double>::quiet_NaN()}); }).find("NaN") !=
          std::string::npos);
  }
  CHECK(fc_triples(s, EnumerateOptions{EngineKind::fast, -1}) == fc_triples(s, EnumerateOptions{EngineKind::fast}));
}

TEST_CASE("contact_set: two contacts with one id are the reader's error") {
  const auto two = [](const std::string& a, const std::string& b) {
    return contact_set({contact(0, 0, 1, 0, 1, a), contact(1, 0, -1, 0, 1, b)});
  };
  CHECK(error_of([&] { two("a", "a"); }) ==
        "<code>: id: the id 'a' is already the id of contact 0: ids name contacts and must be unique");
  CHECK(error_of([&] { two("a", "b"); }).empty());
  CHECK(error_of([&] { two("", ""); }).empty());  // no id is not an id
  // The same message as the reader's for the same contacts in a file.
  CHECK(error_of([] { read_contacts("x y nx ny mu id\n0 0 1 0 1 a\n1 0 -1 0 1 a\n", "f.txt"); }).find(
            "the id 'a' is already the id of contact 0: ids name contacts and must be unique") != std::string::npos);
}

TEST_CASE("generate: deterministic, and unknown families named") {
  CHECK(to_text(generate("a3", 5).set) == to_text(generate("a3", 5).set));
  CHECK(to_text(generate("a3", 5).set) != to_text(generate("a3", 6).set));
  const auto names = family_names();
  CHECK(names.size() == fuzz::families().size());
  CHECK(error_of([] { generate("nope", 1); }).find("unknown family 'nope' (known: a1") != std::string::npos);
  // to_text reads back to the same exact set.
  const ContactSet s = generate("near-a1", 3).set;
  CHECK(to_text(read_contacts(to_text(s), "<t>")) == to_text(s));
}

TEST_CASE("verify: counts, explained differences with certificates, duplicates, errors") {
  const ContactSet s = contact_set({contact("0.5", 0, 0, 1, "1/2"), contact("1.5", 0, 0, 1, "1/2"),
                                    contact(1, 1, 0, -1, "1/2"), contact(0, 0.5, 1, 0, Q(1, 2)),
                                    contact(2, 0.5, -1, 0, 0.5)});
  const std::vector<Triple> truth = fc_triples(s);
  REQUIRE(truth.size() >= 2);
  std::vector<Grasp> theirs;
  for (std::size_t t = 1; t < truth.size(); ++t) theirs.push_back({truth[t][2], truth[t][0], truth[t][1]});
  theirs.push_back({truth[1][0], truth[1][1], truth[1][2]});  // listed twice
  theirs.push_back({0, 2, 3});                                // on the boundary, not FC
  const VerifyResult r = verify(s, theirs);
  CHECK_FALSE(r.ok());
  CHECK(r.counts.missing == 1);
  CHECK(r.counts.extra == 1);
  CHECK(r.counts.agree == truth.size() - 1);
  CHECK(r.counts.reported == theirs.size());
  CHECK(r.counts.duplicate_lines == 1);
  REQUIRE(r.duplicates.size() == 1);
  CHECK(r.duplicates[0].lines == std::vector<std::uint64_t>{1, theirs.size() - 1});
  REQUIRE(r.differences.size() == 2);
  for (const auto& d : r.differences) {
    CHECK(d.explained);
    CHECK(d.certificate.fc == d.missing);
    CHECK(check(s, d.certificate).empty());
    CHECK((sgn(d.explanation.margin) > 0) == d.missing);
  }
  const auto& extra = r.differences[0].missing ? r.differences[1] : r.differences[0];
  CHECK(extra.grasp == Grasp{0, 2, 3});
  CHECK(extra.line == theirs.size());
  CHECK(extra.explanation.key == "on-boundary");
  CHECK(sgn(extra.explanation.margin) == 0);
  // max_explained bounds the explanations, not the differences.
  const VerifyResult r0 = verify(s, theirs, explaining(0));
  CHECK(r0.differences.size() == 2);
  CHECK_FALSE(r0.differences[0].explained);
  CHECK(verify(s, {}, explaining(10)).counts.missing == truth.size());
  CHECK(error_of([&] { verify(s, {{0, 1, 5}}); }) ==
        "<reported>:1: index 3: contact index 5 is out of range (the set has 5 contacts, indices 0..4)");
  CHECK(error_of([&] { verify(s, {{0, 1, 2}, {0, 1}}); }).find("<reported>:2: a grasp of 2 indices") == 0);
  CHECK(error_of([&] { verify(s, {{0, 1, 1}}); }) == "<reported>:1: index 3: contact index 1 is repeated");
  CHECK(error_of([&] { is_force_closure(s, {}); }).find("at least one contact") != std::string::npos);
}

TEST_CASE("verify: the planner options (tolerance band, subset, margins, one-based) and list text") {
  const ContactSet s = contact_set({contact("0.5", 0, 0, 1, "1/2"), contact("1.5", 0, 0, 1, "1/2"),
                                    contact(1, 1, 0, -1, "1/2"), contact(0, 0.5, 1, 0, Q(1, 2)),
                                    contact(2, 0.5, -1, 0, 0.5)});
  const std::vector<Triple> truth = fc_triples(s);
  REQUIRE(truth.size() == 4);
  // {0,1,2} (margin 2/15) left out, {0,2,3} (margin 0, on the boundary) added.
  std::vector<Grasp> theirs;
  for (std::size_t t = 1; t < truth.size(); ++t) theirs.push_back({truth[t][0], truth[t][1], truth[t][2]});
  theirs.push_back({3, 2, 0});
  const Q missing_margin = margin(s, {0, 1, 2}).value;
  REQUIRE(missing_margin == Q(2, 15));

  VerifyOptions o;
  const VerifyResult plain = verify(s, theirs, o);
  CHECK(plain.counts.missing == 1);
  CHECK(plain.counts.extra == 1);
  CHECK(plain.summary.missing.at("fc-zero").count == 1);
  CHECK(plain.summary.extra.at("on-boundary").count == 1);
  CHECK(plain.margins.empty());

  // The band: |m| <= EPS tolerated, exactly on EPS included, just below not; 0 only with `zero`.
  const Q tiny(mpz_class(1), mpz_class(1) << 60);
  for (const auto& [band, tolerated] : std::vector<std::pair<Q, bool>>{
           {missing_margin, true}, {missing_margin - tiny, false}, {missing_margin + tiny, true}}) {
    o.tolerance.band = band;
    const VerifyResult r = verify(s, theirs, o);
    CHECK(r.counts.tolerated_missing == (tolerated ? 1u : 0u));
    CHECK(r.counts.missing == (tolerated ? 0u : 1u));
    CHECK(r.counts.extra == 1);  // margin 0: not in any band
    CHECK_FALSE(r.ok());
    // The report's order: real differences first, then the tolerated ones.
    REQUIRE(r.differences.size() == 2);
    CHECK(r.differences.back().tolerated == tolerated);
    if (tolerated) CHECK(r.summary.tolerated_missing.at("fc-zero").count == 1);
  }
  o.tolerance.zero = true;
  const VerifyResult both = verify(s, theirs, o);
  CHECK(both.counts.tolerated_extra == 1);
  CHECK(both.counts.extra == 0);
  CHECK(both.ok());
  o.tolerance = {};
  o.tolerance.band = Q(-1);
  CHECK(error_of([&] { verify(s, theirs, o); }).find("needs EPS >= 0") != std::string::npos);
  o.tolerance = {};

  // Subset: the FC grasp not listed is unlisted, not missing.
  o.subset = true;
  const VerifyResult sub = verify(s, theirs, o);
  CHECK(sub.counts.missing == 0);
  CHECK(sub.counts.unlisted == 1);
  CHECK(sub.counts.extra == 1);
  REQUIRE(sub.differences.size() == 1);
  CHECK_FALSE(sub.differences[0].missing);
  o.subset = false;

  // Margins: every listed grasp, in list order, with its exact margin, and the ranking.
  o.margins = true;
  const VerifyResult mg = verify(s, theirs, o);
  REQUIRE(mg.margins.size() == theirs.size());
  for (std::size_t k = 0; k < theirs.size(); ++k) {
    CHECK(mg.margins[k].line == k + 1);
    CHECK(mg.margins[k].margin == margin(s, theirs[k]).value);
  }
  CHECK(mg.margins.back().grasp == Grasp{0, 2, 3});
  CHECK(mg.ranked == (mg.ranking.rfind("descending", 0) == 0));
  std::vector<Grasp> best = theirs;
  std::sort(best.begin(), best.end(), [&](const Grasp& a, const Grasp& b) { return margin(s, a).value > margin(s, b).value; });
  CHECK(verify(s, best, o).ranked);
  o.margins = false;

  // One-based: the list, the result's grasps and the texts count from 1; certificates do not.
  o.index_base = 1;
  std::vector<Grasp> one = theirs;
  for (auto& g : one)
    for (auto& c : g) ++c;
  const VerifyResult ob = verify(s, one, o);
  CHECK(ob.counts.missing == 1);
  CHECK(ob.counts.extra == 1);
  CHECK(ob.index_base == 1);
  CHECK(ob.differences[0].grasp == Grasp{1, 2, 3});
  CHECK(ob.differences[0].certificate.grasp == Grasp{0, 1, 2});
  CHECK(ob.differences[1].grasp == Grasp{1, 3, 4});
  CHECK(error_of([&] { verify(s, {{0, 1, 2}}, o); }).find("<reported>:1: index 1: contact index 0 is out of range") == 0);
  CHECK(error_of([&] { verify(s, {{1, 6, 2}}, o); }).find("<reported>:1: index 2: contact index 6 is out of range") == 0);

  // The same list as text, through the command line's reader and its errors.
  std::string text;
  for (const auto& g : one) text += std::to_string(g[0]) + " " + std::to_string(g[1]) + " " + std::to_string(g[2]) + "\n";
  const VerifyResult fromtext = verify_text(s, text, "<list>", o);
  CHECK(fromtext.counts.missing == ob.counts.missing);
  CHECK(fromtext.counts.extra == ob.counts.extra);
  CHECK(fromtext.differences[1].line == ob.differences[1].line);
  CHECK(error_of([&] { verify_text(s, "0 1 2\n", "<list>", o); }) ==
        "<list>:1:1: index 1: contact index 0 is out of range: indices are 1-based (--one-based), from 1 to 5");
  ReportFormat csv;
  csv.header = true;
  csv.columns = {"i", "j", "k"};
  const VerifyResult fromcsv = verify_text(s, "score,i,j,k\n0.9," + std::string("2,4,5\n"), "<csv>", o, csv);
  CHECK(fromcsv.counts.reported == 1);
  CHECK(fromcsv.counts.agree == 1);
  o.index_base = 2;
  CHECK(error_of([&] { verify(s, theirs, o); }).find("from 0 or from 1") != std::string::npos);
}

// ---- Everything said about one grasp agrees (issue 26.0) -------------------------------------

TEST_CASE("agree: margin > 0 iff explain iff the certificate iff the checker iff the engines, every family") {
  fuzz::Engines engines = fuzz::all_engines();
  fuzz::Rng rng(26);
  std::size_t cases = 0;
  const bool sanitized = std::getenv("EXACTGRASP_SANITIZED") != nullptr;
  for (const auto& f : fuzz::families())
    for (int k = 0; k < (sanitized ? 1 : 3); ++k) {
      const fuzz::Generated gen = fuzz::generate(f, rng, {3, 6});
      fuzz::CaseContext c(gen.set);
      CAPTURE(f.name);
      const fuzz::Difference d = fuzz::compare(fuzz::PairSpec{"agree", "brute"}, engines, c);
      CHECK(c.answers.at("agree").status == fuzz::Answer::Status::ok);
      CHECK(c.answers.at("agree").message == "");
      CHECK_FALSE(d.any());
      // The library's calls (api) say the same for every triple and pair.
      const fuzz::Answer& a = c.answers.at("agree");
      std::set<std::vector<std::uint32_t>> fc;
      for (const auto& t : a.triples) fc.insert({t[0], t[1], t[2]});
      for (const auto& p : a.pairs) fc.insert({p[0], p[1]});
      const auto n = static_cast<std::uint32_t>(gen.set.size());
      for (std::uint32_t i = 0; i < n; ++i)
        for (std::uint32_t j = i + 1; j < n; ++j)
          for (std::uint32_t l = j; l < n; ++l) {
            const Grasp g = l == j ? Grasp{i, j} : Grasp{i, j, l};
            const bool want = fc.count(g) > 0;
            CHECK(is_force_closure(gen.set, g) == want);
            CHECK((sgn(margin(gen.set, g).value) > 0) == want);
            const Certificate cert = certificate(gen.set, g);
            CHECK(cert.fc == want);
            CHECK(check(gen.set, cert) == "");
          }
      ++cases;
    }
  CHECK(cases >= fuzz::families().size());
}

TEST_CASE("the line-of-action family: rank-deficient grasps on the boundary, margin exactly 0") {
  fuzz::Rng rng(5);
  const fuzz::Family* f = fuzz::find_family("line-of-action");
  REQUIRE(f != nullptr);
  REQUIRE(fuzz::find_family("near-line-of-action") != nullptr);
  std::size_t zero = 0;
  for (int k = 0; k < 20; ++k) {
    const fuzz::Generated gen = fuzz::generate(*f, rng, {3, 5});
    REQUIRE(gen.roles.size() >= 2);
    for (std::size_t a = 0; a + 1 < gen.roles.size(); ++a) {
      const std::uint32_t i = gen.roles[a] / 2, j = gen.roles[a + 1] / 2;
      // Two frictionless contacts (two wrenches) are never FC; with mu = 2^-40 facing ones are.
      if (!(gen.set.contacts[i].left == gen.set.contacts[i].right) || !(gen.set.contacts[j].left == gen.set.contacts[j].right))
        continue;
      const Grasp g = {std::min(i, j), std::max(i, j)};
      const Margin m = margin(gen.set, g);
      CHECK(sgn(m.value) <= 0);
      zero += sgn(m.value) == 0;
    }
  }
  CHECK(zero > 0);
}
