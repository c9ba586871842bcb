// The engine registry (fast/engines.hpp): every row, checked against the command line (enumerate
// --engine NAME, --pairs, --threads/--case-b, --tolerance, --shadow, --help), the API
// (engine_from_name, fc_triples, fc_pairs) and the fuzzer's engines — so that adding an engine is
// adding a row, and a row the front ends do not all honour fails here.
#include <doctest/doctest.h>

#include <array>
#include <set>
#include <sstream>
#include <string>

#include "cli_support.hpp"
#include "exactgrasp/exactgrasp.hpp"
#include "exactgrasp/fast/engines.hpp"
#include "exactgrasp/fast/fast_engine.hpp"
#include "exactgrasp/fast/shadow.hpp"
#include "exactgrasp/fuzz/engines.hpp"

using namespace cli_test;
using namespace exactgrasp;

namespace {

Result run_ok(const TempDir& dir, const std::vector<std::string>& args) {
  Result r = run_in(dir, args, default_timeout() * 4);
  CLI_REQUIRE_CLEAN(r);
  return r;
}

// The canonical text lines of a list of index arrays.
template <class List>
std::string lines(const List& list) {
  std::string s;
  for (const auto& g : list) {
    for (std::size_t c = 0; c < g.size(); ++c) s += (c ? " " : "") + std::to_string(g[c]);
    s += "\n";
  }
  return s;
}

}  // namespace

TEST_CASE("every registry row is found by its name and its kind, once") {
  REQUIRE(engines().size() >= 4);
  CHECK(std::string(engines()[0].name) == "exact");  // the default comes first
  std::set<std::string> names;
  std::set<EngineKind> kinds;
  for (const EngineEntry& e : engines()) {
    CAPTURE(e.name);
    CHECK(names.insert(e.name).second);
    CHECK(kinds.insert(e.kind).second);
    CHECK(find_engine(e.name) == &e);
    CHECK(&engine_entry(e.kind) == &e);
    CHECK(engine_from_name(e.name) == e.kind);
    CHECK(std::string(e.help).size() > 0);
    CHECK((e.enumerate != nullptr) == e.threads);
    CHECK(static_cast<bool>(e.triples));
    CHECK((e.fc_pairs != nullptr) == e.pairs);
    if (e.exact) CHECK(e.default_tolerance == 0.0);
  }
  for (EngineKind k : {EngineKind::exact, EngineKind::brute, EngineKind::fast, EngineKind::double_brute})
    CHECK(kinds.count(k) == 1);
  CHECK(find_engine("exactly") == nullptr);
  CHECK(find_engine("") == nullptr);
  CHECK(engine_names(nullptr, " or ") == "exact, fast, brute or double-brute");
  CHECK(engine_names(is_exact_engine, " and ") == "exact and brute");
}

TEST_CASE("the API and the command line answer every registry engine, the exact ones the truth") {
  TempDir dir;
  const std::string contacts = dir.copy("cli/box5.txt", "box5.txt");
  const ContactSet set = read_contact_file(dir / contacts);
  const std::string truth_triples = "0 1 2\n0 3 4\n1 3 4\n2 3 4\n";
  const std::string truth_pairs = lines(fc_pairs(set, EnumerateOptions{EngineKind::brute}));
  for (const EngineEntry& e : engines()) {
    CAPTURE(e.name);
    const EnumerateOptions o{e.kind};
    const std::string api = lines(fc_triples(set, o));
    const Result t = run_ok(dir, {"enumerate", "--engine", e.name, contacts});
    CHECK(t.status == 0);
    CHECK(t.out == api);
    if (e.exact) CHECK(api == truth_triples);
    // --threads 2 and a shard: the same list (the driver's threads, or one thread for the others).
    CHECK(run_ok(dir, {"enumerate", "--engine", e.name, "--threads", "2", contacts}).out == api);
    if (e.pairs) {
      const Result p = run_ok(dir, {"enumerate", "--engine", e.name, "--pairs", contacts});
      CHECK(p.status == 0);
      CHECK(p.out == lines(fc_pairs(set, o)));
      if (e.exact) CHECK(p.out == truth_pairs);
    }
    const Result cb = run_ok(dir, {"enumerate", "--engine", e.name, "--case-b", "wholesale", contacts});
    CHECK(cb.status == (e.threads ? 0 : 2));
    if (e.threads) CHECK(cb.out == api);
    else CHECK(contains(cb.err, "--case-b applies to the engines " +
                                    engine_names([](const EngineEntry& x) { return x.threads; }, " and ")));
    const Result tol = run_ok(dir, {"enumerate", "--engine", e.name, "--tolerance", "0", contacts});
    CHECK(tol.status == (e.exact ? 2 : 0));
    if (e.exact) CHECK(contains(tol.err, "(" + engine_names(is_tolerant_engine, ", ") + ")"));
    const Result sh = run_ok(dir, {"enumerate", "--engine", e.name, "--shadow", contacts});
    if (e.shadow) CHECK((sh.status == 0 || sh.status == 1));
    else CHECK(sh.status == 2);
  }
}

TEST_CASE("--help and the unknown-engine messages list every registry engine") {
  TempDir dir;
  const std::string help = run_ok(dir, {"enumerate", "--help"}).out;
  std::string usage = "[--engine ";
  for (const EngineEntry& e : engines()) {
    CAPTURE(e.name);
    usage += std::string(usage.back() == ' ' ? "" : "|") + e.name;
    const std::string help_first = std::string(e.help).substr(0, std::string(e.help).find('\n'));
    CHECK(contains(help, "  --engine " + std::string(e.name) + " "));
    CHECK(contains(help, help_first + "\n"));
    CHECK(contains(run_ok(dir, {"fuzz", "--help"}).out, std::string(e.name)));
  }
  CHECK(contains(help, usage + "]"));
  const Result bad = run_ok(dir, {"enumerate", "--engine", "exactly", dir.copy("cli/box5.txt", "box5.txt")});
  CHECK(bad.status == 2);
  CHECK(contains(bad.err, "unknown engine 'exactly' (expected " + engine_names(nullptr, " or ") + ")"));
  const std::string expected = "(expected " + engine_names(nullptr, " or ") + ")";
  CHECK_THROWS_WITH_AS(engine_from_name("exactly"), doctest::Contains(expected.c_str()), InputError);
  CHECK_THROWS_AS(engine_from_name(""), InputError);
}

TEST_CASE("the fuzzer runs every registry engine under its name, the exact ones strict") {
  const fuzz::Engines all = fuzz::all_engines();
  ContactSet set = read_contacts("0 0 1 0 1\n1 0 -1 0 1\n0 1 0 -1 1\n", "<three>");
  for (const EngineEntry& e : engines()) {
    CAPTURE(e.name);
    const fuzz::EngineDef* d = all.find(e.name);
    REQUIRE(d != nullptr);
    CHECK(d->exact == e.exact);
    fuzz::CaseContext c(set);
    const fuzz::Answer& a = all.run(e.name, c);
    CHECK(a.status == fuzz::Answer::Status::ok);
    CHECK(a.has_pairs);
    CHECK(lines(a.triples) == lines(fc_triples(set, EnumerateOptions{e.kind})));
    CHECK(lines(a.pairs) == lines(fc_pairs(set, EnumerateOptions{e.kind})));
  }
}

TEST_CASE("every tolerant registry engine refuses a set out of the double range, wherever it is called") {
  // A torque component of 2^-341 (one bit below the range, docs/fast.md) and one of exactly 2^-340
  // (in it). Through the registry the fuzzer's notes, the API and the command line all refuse the
  // first: the fast engine used to run on it from a campaign's --keep note and crash (SIGSEGV on a
  // filter-limits case of 1000 contacts), and to answer garbage where it did not.
  auto set_with_torque = [](int bits) {
    mpz_class den;
    mpz_ui_pow_ui(den.get_mpz_t(), 2, static_cast<unsigned long>(bits));
    const Q y(mpz_class(1), den);  // position (0, 2^-bits), normal (1, 0), μ = 0: torque −2^-bits
    ContactSet s = read_contacts("1 1 -1 0 1\n-1 0 1 0 1\n0 -1 0 1 1\n", "<three>");
    Contact c;
    c.p = {Q(0), y};
    c.left = c.right = {Q(1), Q(0)};
    s.contacts.push_back(c);
    return s;
  };
  const ContactSet out = set_with_torque(341), in = set_with_torque(340);
  const fuzz::Engines all = fuzz::all_engines();
  for (const EngineEntry& e : engines()) {
    CAPTURE(e.name);
    fuzz::CaseContext c_out(out), c_in(in);
    const fuzz::Answer& a_out = all.run(e.name, c_out);
    const fuzz::Answer& a_in = all.run(e.name, c_in);
    CHECK(a_in.status == fuzz::Answer::Status::ok);
    if (e.exact) {
      CHECK(a_out.status == fuzz::Answer::Status::ok);
      continue;
    }
    CHECK(a_out.status == fuzz::Answer::Status::failed);
    CHECK(a_out.message.find("too small for the double engines") != std::string::npos);
    EngineInput input(out, e.default_tolerance);
    CHECK_THROWS_AS(e.triples(input, [](std::uint32_t, std::uint32_t, std::uint32_t) {}, nullptr), InputError);
    CHECK_THROWS_AS(e.fc_pairs(input, nullptr), InputError);
    CHECK_THROWS_AS(fc_triples(out, EnumerateOptions{e.kind}), InputError);
  }
  CHECK_THROWS_AS(fast::run_shadow(out, fast::kDefaultTolerance, false), InputError);
}

TEST_CASE("the double engine never crashes where its signs are not a consistent order") {
  // A near-circle set (60 contacts, 2^-30..2^-60 offsets): with --tolerance 0 the doubles' signs
  // are not transitive there, and std::sort's unguarded loops ran off the angular order
  // (heap corruption, abort; SIGSEGV at 200 contacts). The tolerant kernels sort with
  // kernel_sort (engine/sign_kernel.hpp): any answer, never a crash.
  const std::string file = source_dir() + "/tests/data/cli/fast-sort-near-circle60.txt";
  for (const char* tol : {"0", "1e-12"}) {
    CAPTURE(tol);
    TempDir dir;
    const Result r = run_ok(dir, {"enumerate", file, "--engine", "fast", "--tolerance", tol});
    CHECK(r.status == 0);
    std::istringstream in(r.out);
    std::uint32_t i, j, k, pi = 0, pj = 0, pk = 0;
    bool first = true;
    std::size_t lines = 0;
    while (in >> i >> j >> k) {  // a grasp list: ascending triples, lexicographic, each once
      CHECK((i < j && j < k && k < 60));
      if (!first) CHECK(std::array{pi, pj, pk} < std::array{i, j, k});
      first = false, pi = i, pj = j, pk = k, ++lines;
    }
    CHECK(lines > 0);
  }
  const ContactSet set = read_contact_file(file);
  for (const double t : {0.0, 1e-12}) {
    std::size_t count = 0;
    fast::fast_fc_triples(set, t, [&](std::uint32_t, std::uint32_t, std::uint32_t) { ++count; }, nullptr);
    CHECK(count > 0);
  }
}
