// Benchmark: the output-sensitive exact engine against the filtered exact brute force.
//   build/bench/bench_engine [--brute-max N] [--family polygon|grid] [--vertices V] [--mu P/Q] [n ...]
//   (default n: 250 500 1000 2000 4000; default: both families; the polygon's V = 16, mu = 1/10)
// Families: contacts sampled on a convex polygon with rational vertices, mu = 1/10 (few grasps),
// and a grid-sampled 3 x 2 rectangle, mu = 1/2 (many grasps, degenerate everywhere). For each:
// engine time, brute time (n <= --brute-max, default 2000), their ratio, K, and
// time / (n^2 lg^2 n + K) to show the growth rate. Peak memory: run under /usr/bin/time -v.
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <vector>

#include "exactgrasp/exact/exact_engine.hpp"
#include "exactgrasp/exact/oracle.hpp"
#include "bench_util.hpp"
#include "exactgrasp/fuzz/generators.hpp"

using namespace exactgrasp;
using bench::seconds;

namespace {

void run(const char* family, const ContactSet& set, std::size_t brute_max) {
  std::uint64_t k_engine = 0, k_brute = 0, hash_e = 0, hash_b = 0;
  EngineStats st;
  FilterStats fe, fb;
  const double te = seconds([&] {
    const WrenchTable t(set);
    exact_fc_triples(t, [&](std::uint32_t i, std::uint32_t j, std::uint32_t k) {
      ++k_engine;
      hash_e = hash_e * 1000003 + ((std::uint64_t{i} << 42) ^ (std::uint64_t{j} << 21) ^ k);
    }, &st);
    fe = t.stats;
  });
  double tb = -1;
  if (set.size() <= brute_max)
    tb = seconds([&] {
      const WrenchTable t(set);
      for_each_fc_triple(t, [&](std::uint32_t i, std::uint32_t j, std::uint32_t k) {
        ++k_brute;
        hash_b = hash_b * 1000003 + ((std::uint64_t{i} << 42) ^ (std::uint64_t{j} << 21) ^ k);
      });
      fb = t.stats;
    });
  const double n = static_cast<double>(set.size());
  const double lg = std::log2(n);
  const double model = n * n * lg * lg + static_cast<double>(k_engine);
  std::printf("%-8s n=%-5zu K=%-11llu engine %8.3f s  brute %9s  speedup %7s  engine/(n^2 lg^2 n + K) %.3g ns"
              "  candidates %llu tested %llu rejected %llu wedge-scan %llu  %s\n",
              family, set.size(), static_cast<unsigned long long>(k_engine), te,
              tb < 0 ? "-" : (std::to_string(tb).substr(0, 8) + " s").c_str(),
              tb < 0 ? "-" : std::to_string(tb / te).substr(0, 6).c_str(), 1e9 * te / model,
              static_cast<unsigned long long>(st.candidates), static_cast<unsigned long long>(st.tested),
              static_cast<unsigned long long>(st.rejected),
              static_cast<unsigned long long>(st.wedge_scanned),
              tb < 0 ? "" : (k_engine == k_brute && hash_e == hash_b ? "same triples" : "DIFFERENT TRIPLES"));
  std::printf("         proposed:");
  for (unsigned src = 0; src < EngineStats::kSources; ++src)
    std::printf(" [%s] %llu", EngineStats::kSourceNames[src], static_cast<unsigned long long>(st.proposed[src]));
  std::printf("\n         time: pairs %.3f s, triples %.3f s = order %.3f + (a) %.3f + (c) %.3f + rows %.3f\n",
              st.seconds_pairs, st.seconds_triples, st.seconds_order, st.seconds_crossings, st.seconds_cones,
              st.seconds_rows);
  auto filter = [](const char* who, const FilterStats& f) {
    std::printf("         %s signs past the static filter: per-determinant %llu, parallel forces %llu, exact GMP %llu\n",
                who, static_cast<unsigned long long>(f.semi_static), static_cast<unsigned long long>(f.parallel_forces),
                static_cast<unsigned long long>(f.exact));
  };
  filter("engine", fe);
  if (tb >= 0) filter("brute ", fb);
  std::fflush(stdout);
}

}  // namespace

int main(int argc, char** argv) {
  std::size_t brute_max = 2000;
  std::string family;  // empty: both
  std::size_t vertices = 16;
  Q mu(1, 10);
  std::vector<std::size_t> ns;
  for (int k = 1; k < argc; ++k) {
    if (!std::strcmp(argv[k], "--brute-max") && k + 1 < argc) {
      brute_max = std::strtoul(argv[++k], nullptr, 10);
      continue;
    }
    if (!std::strcmp(argv[k], "--family") && k + 1 < argc) {
      family = argv[++k];
      if (family != "polygon" && family != "grid") {
        std::fprintf(stderr, "bench_engine: --family: expected polygon or grid, got '%s'\n", family.c_str());
        return 2;
      }
      continue;
    }
    if (!std::strcmp(argv[k], "--vertices") && k + 1 < argc) {
      vertices = std::strtoul(argv[++k], nullptr, 10);
      continue;
    }
    if (!std::strcmp(argv[k], "--mu") && k + 1 < argc) {
      if (mu.set_str(argv[++k], 10) != 0 || (mu.canonicalize(), sgn(mu) < 0)) {
        std::fprintf(stderr, "bench_engine: --mu: expected a nonnegative fraction P/Q, got '%s'\n", argv[k]);
        return 2;
      }
      continue;
    }
    ns.push_back(std::strtoul(argv[k], nullptr, 10));
  }
  if (ns.empty()) ns = {250, 500, 1000, 2000, 4000};
  for (auto n : ns) {
    fuzz::Rng rng(n);
    if (family != "grid") run("polygon", fuzz::random_polygon(rng, n, vertices, mu), brute_max);
    const int per_unit = static_cast<int>((n + 4) / 10);
    if (family != "polygon") run("grid", fuzz::grid_rectangle(3, 2, per_unit < 1 ? 1 : per_unit, Q(1, 2)), brute_max);
  }
}
