// Benchmark: certificates and complete proofs (docs/benchmarks.md, "Certificates and proofs").
//   build/bench/bench_proof [max_n]        (default 300; families at n = 100, 200, ... max_n)
// 1. certify on 60 contacts on a circle (6-digit decimal coordinates, mu = 1/3): the oracle's
//    general certify (every grasp of the first 3000) against the prover (all 34 220), side by
//    side, as JSON lines, in certificates per second of CPU time.
// 2. Complete proofs on polygon, grid, circle and circle-arc sets: lines written (FC lines, cover
//    lines) against the triples and the not-FC triples, and the time to write them.
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <string>

#include "exactgrasp/exact/oracle.hpp"
#include "exactgrasp/fuzz/generators.hpp"
#include "exactgrasp/verify/certificate_io.hpp"
#include "exactgrasp/verify/prover.hpp"

using namespace exactgrasp;

namespace {

double cpu() { return static_cast<double>(std::clock()) / CLOCKS_PER_SEC; }

// n contacts on the arc [0, span) of the unit circle, coordinates rounded to 6 decimals, inward
// normals, mu. (Doubles only choose the coordinates; the set is exact from then on.)
ContactSet circle(std::size_t n, double span, const Q& mu) {
  ContactSet s;
  for (std::size_t k = 0; k < n; ++k) {
    const double a = span * static_cast<double>(k) / static_cast<double>(n);
    const Vec2 p{Q(std::lround(std::cos(a) * 1e6), 1000000), Q(std::lround(std::sin(a) * 1e6), 1000000)};
    s.contacts.push_back(contact_from_normal(p, {-p.x, -p.y}, mu));
  }
  s.source = "circle";
  return s;
}

}  // namespace

int main(int argc, char** argv) {
  const std::size_t max_n = argc > 1 ? std::strtoul(argv[1], nullptr, 10) : 300;
  const Q mu(1, 3);
  {
    const ContactSet s = circle(60, 2 * M_PI, mu);
    std::size_t bytes = 0, count = 0;
    double t = cpu();
    for (std::uint32_t i = 0; i < 60 && count < 3000; ++i)
      for (std::uint32_t j = i + 1; j < 60 && count < 3000; ++j)
        for (std::uint32_t k = j + 1; k < 60 && count < 3000; ++k, ++count)
          bytes += certificate_json_line(certify(s, {i, j, k})).size();
    const double old_rate = static_cast<double>(count) / (cpu() - t);
    t = cpu();
    Prover p(s);
    p.prove_all(3, [&](const ProofLine& l) { bytes += p.json_line(l).size(); });
    const double new_rate = static_cast<double>(p.stats.grasps) / (cpu() - t);
    std::printf("certify circle n=60 mu=1/3: oracle certify %.0f/s, prover %.0f/s (%.0fx), slow path %llu of %llu (%zu bytes)\n",
                old_rate, new_rate, new_rate / old_rate, static_cast<unsigned long long>(p.stats.slow),
                static_cast<unsigned long long>(p.stats.grasps), bytes);
  }
  std::printf("%-8s %5s %10s %10s %10s %9s %7s %11s %8s\n", "family", "n", "triples", "not-fc", "fc lines",
              "covers", "slow", "notfc/cover", "cpu s");
  for (std::size_t n = 100; n <= max_n; n += 100) {
    fuzz::Rng rng(2026 + n);
    const int per_unit = static_cast<int>((n + 4) / 4);  // 2 p (1 + 1) - 4 = n contacts
    const ContactSet sets[] = {fuzz::random_polygon(rng, n, 7, mu), fuzz::grid_rectangle(1, 1, per_unit, mu),
                               circle(n, 2 * M_PI, mu), circle(n, 10 * M_PI / 9, mu)};
    const char* names[] = {"polygon", "grid", "circle", "arc200"};
    for (int f = 0; f < 4; ++f) {
      const double t = cpu();
      Prover p(sets[f]);
      std::size_t covers = 0, fc = 0;
      p.prove_complete(3, [&](const ProofLine& l) { ++(l.kind == ProofLine::fc ? fc : covers); });
      std::printf("%-8s %5zu %10llu %10llu %10zu %9zu %7llu %11.0f %8.2f\n", names[f], sets[f].size(),
                  static_cast<unsigned long long>(p.stats.grasps), static_cast<unsigned long long>(p.stats.not_fc), fc,
                  covers, static_cast<unsigned long long>(p.stats.slow),
                  covers ? static_cast<double>(p.stats.not_fc) / static_cast<double>(covers) : 0.0, cpu() - t);
      std::fflush(stdout);
    }
  }
  return 0;
}
