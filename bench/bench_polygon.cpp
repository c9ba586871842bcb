// The benchmark polygon of bench_engine as a file, and the exact engine alone on a contact file:
// the C++ side of bench/bench_python.py (the Python module against the engine; docs/benchmarks.md).
//   build/bench/bench_polygon --write N FILE   the n = N polygon (V = 16, mu = 1/10, seed N) as text
//   build/bench/bench_polygon --time FILE      WrenchTable + exact_fc_triples with a counting
//                                              callback: prints "engine SECONDS K"
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>

#include "bench_util.hpp"
#include "exactgrasp/exact/exact_engine.hpp"
#include "exactgrasp/exact/reader.hpp"
#include "exactgrasp/fuzz/corpus.hpp"
#include "exactgrasp/fuzz/generators.hpp"

using namespace exactgrasp;

int main(int argc, char** argv) {
  if (argc == 4 && std::strcmp(argv[1], "--write") == 0) {
    const auto n = static_cast<std::size_t>(std::strtoull(argv[2], nullptr, 10));
    fuzz::Rng rng(n);  // as bench_engine
    std::ofstream(argv[3]) << fuzz::canonical_text(fuzz::random_polygon(rng, n, 16, Q(1, 10)));
    return 0;
  }
  if (argc == 3 && std::strcmp(argv[1], "--time") == 0) {
    const ContactSet set = read_contact_file(argv[2]);
    std::uint64_t k = 0;
    const double t = bench::seconds([&] {
      const WrenchTable table(set);
      exact_fc_triples(table, [&](std::uint32_t, std::uint32_t, std::uint32_t) { ++k; });
    });
    std::printf("engine %.3f %llu\n", t, static_cast<unsigned long long>(k));
    return 0;
  }
  std::fprintf(stderr, "usage: bench_polygon --write N FILE | --time FILE\n");
  return 2;
}
