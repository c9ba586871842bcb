// The degenerate-case regression suite: every shrunk case in tests/regression/ (docs/fuzzing.md
// "Corpus") run through the library's brute-force oracle, exact engine and fast engine.
//  * brute and exact must reproduce NAME.triples and NAME.pairs byte for byte (canonical lists
//    written by the tool when the case was found);
//  * the fast engine's differences from the exact answer must be exactly the ones recorded in
//    NAME.note ("fast missing i j k", "fast extra i j k", "fast missing-pair j k", …), so any
//    change in floating-point behaviour shows — a fix as well as a new mistake.
// The corpus holds at least one case per generator family (one per case condition).
#include <doctest/doctest.h>

#include <algorithm>
#include <fstream>
#include <set>
#include <sstream>

#include "exactgrasp/exact/exact_engine.hpp"
#include "exactgrasp/exact/oracle.hpp"
#include "exactgrasp/exact/reader.hpp"
#include "exactgrasp/fast/fast_engine.hpp"
#include "exactgrasp/fuzz/corpus.hpp"
#include "exactgrasp/fuzz/generators.hpp"

using namespace exactgrasp;

namespace {

const std::string kDir = std::string(EXACTGRASP_SOURCE_DIR) + "/tests/regression";

std::string slurp(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  REQUIRE_MESSAGE(in.good(), "cannot read " << path);
  std::stringstream b;
  b << in.rdbuf();
  return b.str();
}

std::string triples_text(const std::vector<std::array<std::uint32_t, 3>>& t) {
  std::string s;
  for (const auto& [i, j, k] : t) s += std::to_string(i) + " " + std::to_string(j) + " " + std::to_string(k) + "\n";
  return s;
}
std::string pairs_text(const std::vector<std::array<std::uint32_t, 2>>& p) {
  std::string s;
  for (const auto& [i, j] : p) s += std::to_string(i) + " " + std::to_string(j) + "\n";
  return s;
}

template <class T>
std::vector<std::string> diff_lines(const char* tag, std::vector<T> ref, std::vector<T> got) {
  std::sort(ref.begin(), ref.end());
  std::sort(got.begin(), got.end());
  std::vector<T> missing, extra;
  std::set_difference(ref.begin(), ref.end(), got.begin(), got.end(), std::back_inserter(missing));
  std::set_difference(got.begin(), got.end(), ref.begin(), ref.end(), std::back_inserter(extra));
  std::vector<std::string> out;
  auto line = [&](const char* what, const T& g) {
    std::string s = std::string("fast ") + what + tag;
    for (auto x : g) s += " " + std::to_string(x);
    out.push_back(s);
  };
  for (const auto& g : missing) line("missing", g);
  for (const auto& g : extra) line("extra", g);
  return out;
}

}  // namespace

TEST_CASE("regression corpus: brute, exact and fast engines reproduce the recorded answers") {
  const auto cases = fuzz::corpus_cases(kDir);
  REQUIRE(cases.size() >= fuzz::families().size());
  std::size_t fast_differs = 0;
  std::set<std::string> covered;
  for (const auto& name : cases) {
    CAPTURE(name);
    const std::string base = kDir + "/" + name;
    const ContactSet set = read_contact_file(base + ".json");
    const std::string want_t = slurp(base + ".triples"), want_p = slurp(base + ".pairs");
    const WrenchTable table(set);

    std::vector<std::array<std::uint32_t, 3>> brute, exact;
    for_each_fc_triple(table, [&](auto i, auto j, auto k) { brute.push_back({i, j, k}); });
    exact_fc_triples(table, [&](auto i, auto j, auto k) { exact.push_back({i, j, k}); });
    CHECK(triples_text(brute) == want_t);
    CHECK(triples_text(exact) == want_t);
    const auto exact_pairs = exact_fc_pairs(table);
    CHECK(pairs_text(fc_pairs(table)) == want_p);
    CHECK(pairs_text(exact_pairs) == want_p);

    // The fast engine at the recorded tolerance: exactly the recorded differences.
    std::istringstream note(slurp(base + ".note"));
    std::string line, family;
    double tol = 0;
    std::vector<std::string> recorded;
    bool has_fast = false;
    while (std::getline(note, line)) {
      if (line.rfind("family ", 0) == 0) family = line.substr(7);
      if (line.rfind("fast-engine fast", 0) == 0) {
        has_fast = true;
        const auto p = line.find("tolerance=");
        if (p != std::string::npos) tol = parse_rational(line.substr(p + 10, line.find(' ', p) - p - 10), Where{}).get_d();
      }
      if (line.rfind("fast missing", 0) == 0 || line.rfind("fast extra", 0) == 0) recorded.push_back(line);
    }
    CHECK(has_fast);
    std::vector<std::array<std::uint32_t, 3>> fast;
    fast::fast_fc_triples(set, tol, [&](auto i, auto j, auto k) { fast.push_back({i, j, k}); });
    std::vector<std::string> now = diff_lines("", exact, fast);
    for (auto& l : diff_lines("-pair", exact_pairs, fast::fast_fc_pairs(set, tol))) now.push_back(l);
    CHECK(now == recorded);
    fast_differs += !recorded.empty();
    covered.insert(family);
    CHECK(name.rfind(family + "-", 0) == 0);
  }
  // One case (at least) per family, hence per case condition.
  for (const auto& f : fuzz::families()) {
    CAPTURE(f.name);
    CHECK(covered.count(f.name) == 1);
  }
  // The corpus is mostly cases where the float engine is wrong (that is why they were kept).
  CHECK(fast_differs * 2 >= cases.size());
}
