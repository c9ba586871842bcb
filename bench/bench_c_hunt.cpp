// Hunts for inputs on which the engine's (c) sweep works hardest per unit of its proved bound
// (docs/engine.md "Cost", docs/benchmarks.md "(c) by halfplane range reporting"):
//   build/bench/bench_c_hunt [--n N] [--steps S] [--restarts R] [--seed X]
// Hill climbing over the contacts' positions, normals and friction coefficients, from the
// 'below' family and from random sets: a step changes one contact; it is kept when the ratio
//   work / (n² lg² n + K)
// does not fall, where work = the orientations the (c) structure asked (build and queries) plus
// the wrenches the scans looked at, and K = the FC triples. Printed: the worst ratio found for
// the adaptive sweep (what `enumerate` runs) and for the structure forced on every arc, and the
// scan's ratio on the same sets (unbounded: it grows like n / lg² n on the 'below' family).
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <vector>

#include "exactgrasp/engine/engine.hpp"
#include "exactgrasp/exact/wrench_table.hpp"
#include "exactgrasp/fuzz/generators.hpp"

using namespace exactgrasp;

namespace {

struct Genome {
  std::vector<std::array<std::int64_t, 5>> c;  // x, y (/1000), normal x, normal y, μ index
};
const Q kMus[] = {Q(0), Q(1, 10), Q(1, 4), Q(1, 2), Q(1), Q(2), Q(5)};
constexpr int kMuCount = 7;

ContactSet contacts(const Genome& g) {
  ContactSet s;
  for (const auto& v : g.c)
    s.contacts.push_back(contact_from_normal(Vec2{Q(v[0], 1000), Q(v[1], 1000)}, Vec2{Q(v[2]), Q(v[3])}, kMus[v[4]]));
  return s;
}

void mutate_one(fuzz::Rng& rng, std::array<std::int64_t, 5>& v) {
  switch (rng.below(4)) {
    case 0: v[0] = rng.between(-1000000, 1000000), v[1] = rng.between(-1000000, 1000000); break;
    case 1: v[0] += rng.between(-5000, 5000), v[1] += rng.between(-5000, 5000); break;
    case 2:
      do v[2] = rng.between(-9, 9), v[3] = rng.between(-9, 9);
      while (v[2] == 0 && v[3] == 0);
      break;
    default: v[4] = static_cast<std::int64_t>(rng.below(kMuCount));
  }
}

struct Score {
  double adaptive, tree, scan;
};
Score score(const Genome& g) {
  const ContactSet s = contacts(g);
  const WrenchTable t(s);
  const double n = static_cast<double>(s.size()), lg = std::log2(n);
  Score r{};
  for (CSweepMode m : {CSweepMode::adaptive, CSweepMode::tree, CSweepMode::scan}) {
    Engine<WrenchTable> e(t);
    e.set_c_sweep(m);
    std::uint64_t K = 0;
    e.fc_triples([&](std::uint32_t, std::uint32_t, std::uint32_t) { ++K; });
    const double work = static_cast<double>(e.stats.c_tree_work + e.stats.wedge_scanned);
    const double ratio = work / (n * n * lg * lg + static_cast<double>(K));
    (m == CSweepMode::adaptive ? r.adaptive : m == CSweepMode::tree ? r.tree : r.scan) = ratio;
  }
  return r;
}

}  // namespace

int main(int argc, char** argv) {
  std::size_t n = 40, steps = 300, restarts = 4;
  std::uint64_t seed = 1;
  for (int k = 1; k + 1 < argc; k += 2) {
    if (!std::strcmp(argv[k], "--n")) n = std::strtoul(argv[k + 1], nullptr, 10);
    else if (!std::strcmp(argv[k], "--steps")) steps = std::strtoul(argv[k + 1], nullptr, 10);
    else if (!std::strcmp(argv[k], "--restarts")) restarts = std::strtoul(argv[k + 1], nullptr, 10);
    else if (!std::strcmp(argv[k], "--seed")) seed = std::strtoull(argv[k + 1], nullptr, 10);
    else return std::fprintf(stderr, "bench_c_hunt: unknown option %s\n", argv[k]), 2;
  }
  fuzz::Rng rng(seed);
  Score worst{};
  std::printf("%-8s %-8s %10s %10s %10s   (work / (n^2 lg^2 n + K), n = %zu)\n", "start", "target", "adaptive",
              "tree", "scan", n);
  for (std::size_t r = 0; r < restarts; ++r) {
    const bool from_below = r % 2 == 0;
    for (int target = 0; target < 2; ++target) {  // 0: climb the adaptive ratio, 1: the forced tree's
      Genome g;
      for (std::size_t c = 0; c < n; ++c) {
        if (from_below)
          g.c.push_back({rng.between(-1000000, 1000000), rng.between(-1000000, 1000000), rng.between(-1, 1),
                         rng.between(5, 9), 3});
        else {
          std::array<std::int64_t, 5> v{0, 0, 0, 1, 3};
          for (int k = 0; k < 4; ++k) mutate_one(rng, v);
          g.c.push_back(v);
        }
      }
      Score cur = score(g);
      auto value = [&](const Score& s) { return target == 0 ? s.adaptive : s.tree; };
      for (std::size_t st = 0; st < steps; ++st) {
        Genome h = g;
        const std::size_t changes = 1 + rng.below(3);
        for (std::size_t k = 0; k < changes; ++k) mutate_one(rng, h.c[rng.below(n)]);
        const Score sc = score(h);
        if (value(sc) >= value(cur)) g = std::move(h), cur = sc;
      }
      std::printf("%-8s %-8s %10.4f %10.4f %10.4f\n", from_below ? "below" : "random", target == 0 ? "adaptive" : "tree",
                  cur.adaptive, cur.tree, cur.scan);
      std::fflush(stdout);
      worst.adaptive = std::max(worst.adaptive, cur.adaptive);
      worst.tree = std::max(worst.tree, cur.tree);
      worst.scan = std::max(worst.scan, cur.scan);
    }
  }
  std::printf("worst    %-8s %10.4f %10.4f %10.4f\n", "", worst.adaptive, worst.tree, worst.scan);
  return 0;
}
