// Benchmark: the fast engine against the exact engine in the same run, and the cost of --shadow.
//   build/bench/bench_fast [n ...]     (default: 500 1000 2000)
// Generic sets: contacts at random rational positions with random normals and mu in (0, 3].
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <vector>

#include "exactgrasp/exact/exact_engine.hpp"
#include "exactgrasp/fast/fast_engine.hpp"
#include "exactgrasp/fast/shadow.hpp"
#include "bench_util.hpp"
#include "exactgrasp/fuzz/generators.hpp"

using namespace exactgrasp;
using bench::seconds;

int main(int argc, char** argv) {
  std::vector<std::size_t> ns;
  for (int k = 1; k < argc; ++k) ns.push_back(std::strtoul(argv[k], nullptr, 10));
  if (ns.empty()) ns = {500, 1000, 2000};
  for (auto n : ns) {
    fuzz::Rng rng(n);
    ContactSet s;
    for (std::size_t k = 0; k < n; ++k)
      s.contacts.push_back(contact_from_normal({Q(rng.between(-99999, 99999), 99991), Q(rng.between(-99999, 99999), 99989)},
                                               {Q(rng.between(-999, 999), 7), Q(2 * rng.between(-499, 499) + 1, 5)},
                                               Q(rng.between(1, 30), 10)));
    std::uint64_t ke = 0, kf = 0;
    const double te = seconds([&] { exact_fc_triples(WrenchTable(s), [&](auto, auto, auto) { ++ke; }); });
    const double tf = seconds([&] { fast::fast_fc_triples(s, fast::kDefaultTolerance, [&](auto, auto, auto) { ++kf; }); });
    fast::ShadowReport r;
    const double ts = n <= 600 ? seconds([&] { r = fast::run_shadow(s, fast::kDefaultTolerance, false); }) : -1;
    std::printf("generic n=%-5zu K=%-11llu exact %8.3f s  fast %8.3f s  exact/fast %5.2f  %s  shadow %s s%s\n", n,
                static_cast<unsigned long long>(ke), te, tf, te / tf, ke == kf ? "same K" : "DIFFERENT K",
                ts < 0 ? "-" : std::to_string(ts).substr(0, 7).c_str(),
                ts < 0 ? "" : (" (disagreements " + std::to_string(r.disagreements) + ")").c_str());
    std::fflush(stdout);
  }
}
