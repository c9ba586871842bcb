// The `exactgrasp fuzz` command: families, exit status (1 only for a must-never-differ pair),
// usage errors (2), corpus output, sharding and resumption through the state file.
#include <doctest/doctest.h>

#include "cli_support.hpp"

using namespace cli_test;

TEST_CASE("fuzz --family list names every family") {
  TempDir d;
  const Result r = run_in(d, {"fuzz", "--family", "list"});
  CLI_CHECK_STATUS(r, 0);
  for (const char* f : {"a1", "b1ii", "a3", "a4", "edge-line", "anchor-plane", "anchor-infinity", "origin",
                        "equal-alpha", "equal-beta", "parallel", "duplicates", "mu0", "rectangle", "lshape", "polygon",
                        "circle", "small-int", "generic", "near-NAME"})
    CHECK_MESSAGE(contains(r.out, std::string("\n") + f + " "), f);
}

TEST_CASE("fuzz: exact:brute campaign passes; fast:exact differences are counted, not failures") {
  TempDir d;
  const Result a = run_in(d, {"fuzz", "--runs", sanitized() ? "100" : "600", "--jobs", "2", "--quiet"}, 60);
  CLI_CHECK_STATUS(a, 0);
  CHECK(contains(a.out, "pair exact:brute (must never differ): differ 0 of"));
  const Result b = run_in(d, {"fuzz", "--engines", "fast:exact", "--family", "a1,near-a1,a3", "--runs", "300",
                              "--out", "corpus", "--record", "1", "--quiet"}, 60);
  CLI_CHECK_STATUS(b, 0);
  CHECK(contains(b.out, "pair fast:exact (differences expected): differ "));
  CHECK_FALSE(contains(b.out, "differ 0 of"));  // the float engine is wrong somewhere here
  CHECK(contains(b.out, "corpus corpus: "));
  // Rerun: the campaign is complete (state file), nothing new.
  const Result c = run_in(d, {"fuzz", "--engines", "fast:exact", "--family", "a1,near-a1,a3", "--runs", "300",
                              "--out", "corpus", "--record", "1", "--quiet"}, 60);
  CLI_CHECK_STATUS(c, 0);
  CHECK(contains(c.out, "this run 0 in"));
  CHECK(contains(c.out, "cases 300 "));
}

TEST_CASE("fuzz --against a wrong command exits 1 and writes the shrunk case") {
  TempDir d;
  const Result r = run_in(d, {"fuzz", "--against", "echo 0 1 2", "--family", "a4", "--runs", "2", "--out", "found",
                              "--shrink-budget", "20", "--quiet"}, 60);
  CLI_CHECK_STATUS(r, 1);
  CHECK(contains(r.err, "DIFFERENCE cmd:exact (must never differ)"));
  CHECK(contains(r.out, "RESULT: a must-never-differ pair differed"));
  CHECK(contains(r.out, "corpus found: "));
}

TEST_CASE("fuzz usage errors exit 2") {
  TempDir d;
  for (const std::vector<std::string>& args :
       std::vector<std::vector<std::string>>{{"fuzz", "--family", "nope"},
                                             {"fuzz", "--engines", "exact:nope"},
                                             {"fuzz", "--engines", "exact"},
                                             {"fuzz", "--shard", "3/3"},
                                             {"fuzz", "--shard", "x"},
                                             {"fuzz", "--runs", "10", "--seconds", "1"},
                                             {"fuzz", "--runs", "-1"},
                                             {"fuzz", "--min-n", "9", "--max-n", "4"},
                                             {"fuzz", "--keep", "1"},
                                             {"fuzz", "positional"}}) {
    const Result r = run_in(d, args);
    CLI_CHECK_STATUS(r, 2);
    CHECK(r.out.empty());
    CHECK(!r.err.empty());
  }
}
