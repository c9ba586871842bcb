// Spatial force-closure tests per second (docs/benchmarks.md "Spatial"): every triple of n 4-edge
// contacts of one spatial family, decided by the filtered test and by the exact LP alone.
//   bench_spatial [N] [FAMILY]   (default 24 random-ish contacts on a sphere; FAMILY as in
//   fuzz/spatial_families.hpp, e.g. box-grid)
#include <chrono>
#include <ctime>
#include <cstdio>
#include <cstdlib>
#include <string>

#include "exactgrasp/fuzz/spatial_families.hpp"
#include "exactgrasp/spatial/enumerate.hpp"

using namespace exactgrasp;

int main(int argc, char** argv) {
  const std::size_t n = argc > 1 ? std::strtoul(argv[1], nullptr, 10) : 24;
  const std::string family = argc > 2 ? argv[2] : "sphere";
  const fuzz::SpatialFamily* f = nullptr;
  for (const auto& x : fuzz::spatial_families())
    if (x.name == family) f = &x;
  if (!f) {
    std::fprintf(stderr, "unknown family %s\n", family.c_str());
    return 2;
  }
  fuzz::Rng rng(1);
  auto set = fuzz::generate_spatial(*f, rng, n);
  for (auto& c : set.contacts)  // 4-edge pyramids (the sphere family mixes 3 and 4), mu = 1/2
    c.edges = spatial::pyramid_edges(c.normal, Q(1, 2), 4), c.gamma = 0;
  const auto prepared = spatial::prepare(set);
  for (auto method : {spatial::Method::filtered, spatial::Method::exact_lp}) {
    std::uint64_t tests = 0, fc = 0, filtered = 0;
    const auto t0 = std::chrono::steady_clock::now();
    const std::clock_t c0 = std::clock();
    spatial::for_each_grasp(
        prepared, 3,
        [&](std::span<const std::uint32_t>, const spatial::Decision<6>& d) {
          ++tests;
          fc += d.fc;
          filtered += d.by_filter;
        },
        1, method);
    const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    const double cpu = static_cast<double>(std::clock() - c0) / CLOCKS_PER_SEC;
    std::printf("%s n=%zu family=%s triples=%llu fc=%llu by-filter=%llu wall=%.3fs cpu=%.3fs tests/cpu-s=%.0f\n",
                method == spatial::Method::filtered ? "filtered" : "exact-lp", n, family.c_str(),
                static_cast<unsigned long long>(tests), static_cast<unsigned long long>(fc),
                static_cast<unsigned long long>(filtered), s, cpu, static_cast<double>(tests) / cpu);
  }
  return 0;
}
