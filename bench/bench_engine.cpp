// Benchmark: the output-sensitive exact engine against the filtered exact brute force.
//   build/bench/bench_engine [--brute-max N] [--family polygon|grid] [--vertices V] [--mu P/Q]
//                            [--grid-mu P/Q] [--case-b rows|wholesale|both] [n ...]
//   (default n: 250 500 1000 2000 4000; default: both families; the polygon's V = 16, mu = 1/10;
//   the grid's mu = 1/2; Case (b) by rows. `--case-b both` runs the engine twice on each set, the
//   former wholesale (b) first, and prints the (b) phase of each and whether the triples agree.)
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

// The (b) phase of one engine run: its time, its row evaluations, and the exact tests of the
// candidates only (b) proposed, with how many the test refused.
void case_b_line(const char* mode, const EngineStats& st, double te) {
  std::printf("         (b) %-9s engine %8.3f s  (b) phase %7.3f s (source %.3f + tests %.3f)  row evaluations %10llu"
              "  (b)-only tests %9llu  rejected %9llu  triples by (b) rows %llu\n",
              mode, te, st.seconds_case_b + st.seconds_b_tests, st.seconds_case_b, st.seconds_b_tests,
              static_cast<unsigned long long>(st.b_row_evaluations),
              static_cast<unsigned long long>(st.b_tested), static_cast<unsigned long long>(st.b_rejected),
              static_cast<unsigned long long>(st.found[EngineStats::kB1i] + st.found[EngineStats::kB1ii] +
                                              st.found[EngineStats::kB2ii] + st.found[EngineStats::kB2iii] +
                                              (st.b_row_evaluations ? st.found[EngineStats::kOnPlane] : 0)));
  std::printf("             row evaluations by condition:");
  for (unsigned c = 0; c < static_cast<unsigned>(Condition::kCount); ++c)
    if (st.b_evaluations[c]) std::printf(" [%s] %llu", kConditionNames[c], static_cast<unsigned long long>(st.b_evaluations[c]));
  std::printf("\n");
  std::printf("             phases: pairs %.3f s, order %.3f (of which (b) source %.3f) + (a) %.3f + (c) %.3f + rows %.3f s;"
              " candidates %llu, tested %llu\n",
              st.seconds_pairs, st.seconds_order, st.seconds_case_b, st.seconds_crossings, st.seconds_cones, st.seconds_rows,
              static_cast<unsigned long long>(st.candidates), static_cast<unsigned long long>(st.tested));
}

void run(const char* family, const ContactSet& set, std::size_t brute_max, const std::string& case_b) {
  std::uint64_t k_engine = 0, k_brute = 0, hash_e = 0, hash_b = 0;
  EngineStats st;
  FilterStats fe, fb;
  if (case_b == "both") {
    // One timed engine run: its count and a hash of the triples in order.
    auto timed = [&](CaseBMode mode, EngineStats& es, std::uint64_t& count, std::uint64_t& hash) {
      return seconds([&] {
        const WrenchTable t(set);
        exact_fc_triples(t, [&](std::uint32_t i, std::uint32_t j, std::uint32_t k) {
          ++count;
          hash = hash * 1000003 + ((std::uint64_t{i} << 42) ^ (std::uint64_t{j} << 21) ^ k);
        }, &es, mode);
      });
    };
    std::uint64_t k_w = 0, hash_w = 0, k_r = 0, hash_r = 0;
    EngineStats sw, sr;
    const double tw = timed(CaseBMode::wholesale, sw, k_w, hash_w);
    case_b_line("wholesale", sw, tw);
    const double tr = timed(CaseBMode::rows, sr, k_r, hash_r);
    case_b_line("rows", sr, tr);
    std::printf("         (b) %s n=%zu K=%llu: wholesale/rows engine time %.3f, %s\n", family, set.size(),
                static_cast<unsigned long long>(k_r), tw / tr,
                k_w == k_r && hash_w == hash_r ? "same triples" : "DIFFERENT TRIPLES");
    std::fflush(stdout);
    return;
  }
  const CaseBMode mode = case_b == "wholesale" ? CaseBMode::wholesale : CaseBMode::rows;
  const double te = seconds([&] {
    const WrenchTable t(set);
    exact_fc_triples(t, [&](std::uint32_t i, std::uint32_t j, std::uint32_t k) {
      ++k_engine;
      hash_e = hash_e * 1000003 + ((std::uint64_t{i} << 42) ^ (std::uint64_t{j} << 21) ^ k);
    }, &st, mode);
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
  Q mu(1, 10), grid_mu(1, 2);
  std::string case_b = "rows";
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
    if ((!std::strcmp(argv[k], "--mu") || !std::strcmp(argv[k], "--grid-mu")) && k + 1 < argc) {
      Q& m = argv[k][2] == 'g' ? grid_mu : mu;
      if (m.set_str(argv[++k], 10) != 0 || (m.canonicalize(), sgn(m) < 0)) {
        std::fprintf(stderr, "bench_engine: %s: expected a nonnegative fraction P/Q, got '%s'\n", argv[k - 1], argv[k]);
        return 2;
      }
      continue;
    }
    if (!std::strcmp(argv[k], "--case-b") && k + 1 < argc) {
      case_b = argv[++k];
      if (case_b != "rows" && case_b != "wholesale" && case_b != "both") {
        std::fprintf(stderr, "bench_engine: --case-b: expected rows, wholesale or both, got '%s'\n", case_b.c_str());
        return 2;
      }
      continue;
    }
    ns.push_back(std::strtoul(argv[k], nullptr, 10));
  }
  if (ns.empty()) ns = {250, 500, 1000, 2000, 4000};
  for (auto n : ns) {
    fuzz::Rng rng(n);
    if (family != "grid") run("polygon", fuzz::random_polygon(rng, n, vertices, mu), brute_max, case_b);
    const int per_unit = static_cast<int>((n + 4) / 10);
    if (family != "polygon")
      run("grid", fuzz::grid_rectangle(3, 2, per_unit < 1 ? 1 : per_unit, grid_mu), brute_max, case_b);
  }
}
