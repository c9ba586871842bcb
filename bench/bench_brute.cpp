// Benchmark: the filtered exact brute-force oracle against the same code in plain doubles.
//   build/bench/bench_brute [n ...]     (default: 100 200 400)
// For each n, on a generic set (random polygon, mu = 1/5) and a grid-sampled rectangle
// (mu = 1/2): time of both, their ratio, the share of signs that needed the exact path, and
// whether the double answer differed (it may, on the grid: that is the point of exactgrasp).
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "exactgrasp/engine/brute_force.hpp"
#include "exactgrasp/exact/oracle.hpp"
#include "exactgrasp/fast/double_brute.hpp"
#include "bench_util.hpp"
#include "exactgrasp/fuzz/generators.hpp"

using namespace exactgrasp;
using bench::seconds;

namespace {

void run(const char* family, const ContactSet& set) {
  std::size_t exact_count = 0, double_count = 0;
  std::uint64_t semi = 0, parallel = 0, exact_path = 0;
  std::vector<std::array<std::uint32_t, 3>> a, b;
  const double te = seconds([&] {
    const WrenchTable t(set);
    brute_fc_triples(t, [&](std::uint32_t i, std::uint32_t j, std::uint32_t k) {
      ++exact_count;
      a.push_back({i, j, k});
    });
    semi = t.stats.semi_static;
    parallel = t.stats.parallel_forces;
    exact_path = t.stats.exact;
  });
  const double td = seconds([&] {
    const fast::DoubleSigns d(set, 0.0);
    brute_fc_triples(d, [&](std::uint32_t i, std::uint32_t j, std::uint32_t k) {
      ++double_count;
      b.push_back({i, j, k});
    });
  });
  std::printf("%-8s n=%-5zu FC triples=%-10zu exact %8.3f s  double %8.3f s  ratio %5.2f  "
              "semi-static %-9llu parallel-forces %-9llu exact-path %-9llu  double %s\n",
              family, set.size(), exact_count, te, td, te / td, static_cast<unsigned long long>(semi),
              static_cast<unsigned long long>(parallel), static_cast<unsigned long long>(exact_path),
              a == b ? "agrees" : "DIFFERS");
}

}  // namespace

int main(int argc, char** argv) {
  std::vector<std::size_t> ns;
  for (int k = 1; k < argc; ++k) ns.push_back(std::strtoul(argv[k], nullptr, 10));
  if (ns.empty()) ns = {100, 200, 400};
  for (auto n : ns) {
    fuzz::Rng rng(n);
    run("generic", fuzz::random_polygon(rng, n, 12, Q(1, 5)));
    // A rectangle of side ratio 3:2 sampled on a grid, about n contacts.
    const int per_unit = static_cast<int>((n + 4) / 10);
    run("grid", fuzz::grid_rectangle(3, 2, per_unit < 1 ? 1 : per_unit, Q(1, 2)));
  }
}
