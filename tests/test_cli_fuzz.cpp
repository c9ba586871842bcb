// A small, deterministic mutation fuzz of the exactgrasp command: the valid fixture files with
// bytes flipped, inserted, deleted, lines duplicated, dropped or swapped, run through enumerate,
// verify and check. Whatever the bytes, the command must end by itself within the timeout with
// status 0, 1 or 2 (never a signal, a sanitizer report, or 3), name the file on status 2, and
// print nothing on stdout then. When a mutated contact set still parses, its answer must be the
// independent exact one (cli_support.hpp).
//
// Bounded: 300 mutants (64 in a sanitizer build, or with EXACTGRASP_SANITIZED set), fixed seed;
// EXACTGRASP_FUZZ_MUTANTS=N overrides the count, EXACTGRASP_FUZZ_SEED=S the seed.
#include <doctest/doctest.h>

#include "cli_support.hpp"
#include "exactgrasp/exact/reader.hpp"

using namespace cli_test;

namespace {

// splitmix64: small, fast, and the same everywhere.
struct Rng {
  std::uint64_t s;
  std::uint64_t next() {
    std::uint64_t z = (s += 0x9E3779B97F4A7C15ull);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    return z ^ (z >> 31);
  }
  std::size_t below(std::size_t n) { return n ? static_cast<std::size_t>(next() % n) : 0; }
};

std::size_t env_number(const char* name, std::size_t fallback) {
  const char* v = std::getenv(name);
  if (!v || !*v) return fallback;
  return static_cast<std::size_t>(std::strtoull(v, nullptr, 10));
}

// Bytes a mutation likes to insert: the formats' own punctuation, digits, and troublemakers.
const std::string kInteresting = std::string("0123456789-+./eE,# \t\r\n{}[]\":nxpmu") +
                                 std::string(1, '\0') + "\x7f\xc3\xa9\xff";

std::vector<std::string> split_lines(const std::string& s) {
  std::vector<std::string> out;
  std::size_t pos = 0;
  while (pos < s.size()) {
    std::size_t eol = s.find('\n', pos);
    if (eol == std::string::npos) eol = s.size() - 1;
    out.push_back(s.substr(pos, eol + 1 - pos));
    pos = eol + 1;
  }
  return out;
}

std::string join(const std::vector<std::string>& v) {
  std::string s;
  for (const auto& x : v) s += x;
  return s;
}

// One to three random edits of `s`.
std::string mutate(std::string s, Rng& rng) {
  const std::size_t edits = 1 + rng.below(3);
  for (std::size_t e = 0; e < edits; ++e) {
    const std::size_t op = rng.below(9);
    const std::size_t at = rng.below(s.size() + 1);
    const char c = kInteresting[rng.below(kInteresting.size())];
    switch (op) {
      case 0:  // flip one bit
        if (!s.empty()) s[rng.below(s.size())] ^= static_cast<char>(1u << rng.below(8));
        break;
      case 1:  // replace a byte
        if (!s.empty()) s[rng.below(s.size())] = c;
        break;
      case 2:  // insert a byte
        s.insert(at, 1, c);
        break;
      case 3:  // delete a byte
        if (!s.empty()) s.erase(rng.below(s.size()), 1);
        break;
      case 4:  // delete a run of bytes
        if (!s.empty()) s.erase(rng.below(s.size()), 1 + rng.below(8));
        break;
      case 5: {  // duplicate a line
        auto lines = split_lines(s);
        if (!lines.empty()) {
          const std::size_t k = rng.below(lines.size());
          lines.insert(lines.begin() + static_cast<std::ptrdiff_t>(k), lines[k]);
        }
        s = join(lines);
        break;
      }
      case 6: {  // drop a line
        auto lines = split_lines(s);
        if (!lines.empty()) lines.erase(lines.begin() + static_cast<std::ptrdiff_t>(rng.below(lines.size())));
        s = join(lines);
        break;
      }
      case 7: {  // swap two lines
        auto lines = split_lines(s);
        if (lines.size() > 1) std::swap(lines[rng.below(lines.size())], lines[rng.below(lines.size())]);
        s = join(lines);
        break;
      }
      default: {  // repeat a short run of digits or bytes (long numbers, big exponents)
        if (s.empty()) break;
        const std::size_t from = rng.below(s.size());
        const std::string run = s.substr(from, 1 + rng.below(4));
        std::string rep;
        for (std::size_t k = 0, n = 1 + rng.below(40); k < n; ++k) rep += run;
        s.insert(from, rep);
        break;
      }
    }
  }
  return s;
}

struct Seed {
  std::string fixture;  // tests/data/...
  std::string name;     // the mutant's file name (its extension picks the format)
  enum { Contacts, Triples, Pairs, Certificates } kind;
};

// Checks the contract common to every run; returns false if the run was not clean.
bool sane(const Result& r, const std::string& file) {
  if (!clean(r)) {
    FAIL_CHECK("not a clean run: " << r);
    return false;
  }
  CHECK_MESSAGE((r.status == 0 || r.status == 1 || r.status == 2), r);
  if (r.status == 2) {
    CHECK_MESSAGE(contains(r.err, file), r);
    CHECK_MESSAGE(r.out.empty(), r);
    CHECK_MESSAGE(r.err.size() < 4096, r);
  }
  return true;
}

}  // namespace

TEST_CASE("mutation fuzz: enumerate, verify, check never crash, hang or answer wrongly") {
  const std::size_t mutants = env_number("EXACTGRASP_FUZZ_MUTANTS", sanitized() ? 64 : 300);
  Rng rng{env_number("EXACTGRASP_FUZZ_SEED", 20240601)};
  const std::vector<Seed> seeds = {
      {"cli/box5.txt", "m.txt", Seed::Contacts},
      {"cli/box5.json", "m.json", Seed::Contacts},
      {"cli/edges6.txt", "m.txt", Seed::Contacts},
      {"cli/frictionless4.csv", "m.csv", Seed::Contacts},
      {"cli/box5.theirs", "m.grasps", Seed::Triples},
      {"cli/box5.grasps", "m.grasps", Seed::Triples},
      {"cli/box5.pairs-theirs", "m.grasps", Seed::Pairs},
      {"golden/box5.certs.jsonl", "m.jsonl", Seed::Certificates},
  };
  std::vector<std::string> originals;
  for (const auto& s : seeds) originals.push_back(slurp(data(s.fixture)));
  const std::string box5 = slurp(data("cli/box5.txt"));

  std::size_t status[3] = {0, 0, 0};
  std::size_t parsed_sets = 0;
  TempDir dir;
  dir.write("box5.txt", box5);
  dir.write("good.grasps", "0 1 2\n");
  for (std::size_t k = 0; k < mutants; ++k) {
    const std::size_t which = k % seeds.size();
    const Seed& seed = seeds[which];
    const std::string text = mutate(originals[which], rng);
    const std::string file = dir.write(seed.name, text);
    CAPTURE(k);
    CAPTURE(seed.fixture);
    CAPTURE(text);
    switch (seed.kind) {
      case Seed::Contacts: {
        // In process: does it parse? (Anything but InputError escaping is a reader bug.)
        bool parses = false;
        exactgrasp::ContactSet set;
        try {
          set = exactgrasp::read_contacts(text, file);
          parses = true;
        } catch (const exactgrasp::InputError&) {
        }
        const Result r = run_in(dir, {"enumerate", file});
        if (!sane(r, file)) break;
        if (r.status >= 0 && r.status < 3) ++status[r.status];
        CHECK_MESSAGE(r.status != 1, r);  // enumerate has no negative answer
        CHECK_MESSAGE(r.status == (parses ? 0 : 2), r);
        if (parses && r.status == 0 && set.size() <= 12) {
          ++parsed_sets;
          CHECK_MESSAGE(r.out == cli_test::independent::canonical_list(set, false), r);
          const Result p = run_in(dir, {"enumerate", "--pairs", file});
          if (sane(p, file)) CHECK_MESSAGE(p.out == cli_test::independent::canonical_list(set, true), p);
        }
        // verify reads the contacts first: the same verdict on them.
        const Result v = run_in(dir, {"verify", file, "good.grasps"});
        if (sane(v, file) && r.exited()) CHECK_MESSAGE((v.status == 2) == (r.status == 2 || set.size() < 3), v);
        break;
      }
      case Seed::Triples:
      case Seed::Pairs: {
        std::vector<std::string> args{"verify"};
        if (seed.kind == Seed::Pairs) args.push_back("--pairs");
        args.push_back("box5.txt");
        args.push_back(file);
        const Result r = run_in(dir, args);
        if (!sane(r, file)) break;
        if (r.status >= 0 && r.status < 3) ++status[r.status];
        if (r.status != 2) {
          CHECK_MESSAGE(starts_with(r.out, "missing "), r);
          CHECK_MESSAGE(r.status == (starts_with(r.out, "missing 0 extra 0 ") ? 0 : 1), r);
        }
        break;
      }
      case Seed::Certificates: {
        const Result r = run_in(dir, {"check", "box5.txt", file});
        if (!sane(r, file)) break;
        if (r.status >= 0 && r.status < 3) ++status[r.status];
        if (r.status != 2) {
          CHECK_MESSAGE(starts_with(r.out, "certificates "), r);
          CHECK_MESSAGE(r.status == (contains(first_line(r.out), " fail 0") ? 0 : 1), r);
        }
        break;
      }
    }
  }
  // The fuzz exercised both sides: some mutants are still valid, many are not.
  MESSAGE("mutants " << mutants << ": status 0: " << status[0] << ", 1: " << status[1] << ", 2: "
                     << status[2] << "; parsed contact sets checked: " << parsed_sets);
  if (mutants >= 64) {
    CHECK(status[0] > 0);
    CHECK(status[2] > 0);
    CHECK(parsed_sets > 0);
  }
}
