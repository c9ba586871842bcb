// Enumeration output and threads, side by side in one run (docs/benchmarks.md, "Output and
// threads"):
//   build/bench/bench_enumerate [--family arc|polygon|grid|below|colocated] [--mu P/Q] [--threads T] [--sweeps]
//                               [--shards N] [n ...]
// For each n: the triples K, and seconds (and ns per triple) of
//   before   the engine's per-triple callback through std::function into to_chars lines (what
//            `enumerate` did before the sinks)
//   text     the text sink, one thread          count  the counting sink, one thread
//   bin      the binary sink, one thread        textT  the text sink on T threads (default 2)
// The output bytes are handed to a writer that only adds up their size (no I/O), and every
// variant's byte count (or K) is checked against the text one's.
// With --sweeps, instead: the (c) sweep's modes side by side (docs/benchmarks.md, "(c) by halfplane
// range reporting"), the counting sink on one thread: scan (the former sweep), adaptive (the
// default), tree (the structure on every arc), their K checked equal; CPU seconds of the process
// (std::clock: on a loaded machine less noisy than wall time) and the (c) work: the orientations
// the structure asked plus the wrenches the scans looked at.
// With --shards N, instead: the balance of `enumerate --shard K/N` (docs/cluster.md, "Shard
// balance"): each shard K's anchors (shard_anchors, the cost model every machine cuts alike) run
// alone on one thread, the counting sink; its CPU seconds and triples, then max/mean of the CPU
// seconds (1 is perfect balance), the shards' triples checked to add up to the whole run's, and on
// a second line each shard's CPU seconds in order.
#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <ctime>
#include <string>
#include <vector>

#include "bench_util.hpp"
#include "exactgrasp/exact/exact_engine.hpp"
#include "exactgrasp/fuzz/generators.hpp"
#include "exactgrasp/verify/grasp_writer.hpp"

using namespace exactgrasp;

namespace {

// n contacts on a circular arc of 0.9π (6-digit decimal positions), inward normals, friction mu.
ContactSet arc(std::size_t n, const Q& mu) {
  ContactSet s;
  for (std::size_t i = 0; i < n; ++i) {
    const double t = 3.14159265358979 * 0.9 * static_cast<double>(i) / static_cast<double>(n - 1) + 0.05;
    const Q x(static_cast<long>(std::lround(std::cos(t) * 1e6)), 1000000);
    const Q y(static_cast<long>(std::lround(std::sin(t) * 1e6)), 1000000);
    s.contacts.push_back(contact_from_normal(Vec2{x, y}, Vec2{Q(-x), Q(-y)}, mu));
  }
  return s;
}

// Contacts that all push from below: random rational positions, normals (−1…1, 5…9): no FC triple.
ContactSet below(fuzz::Rng& rng, std::size_t n, const Q& mu) {
  ContactSet s;
  for (std::size_t i = 0; i < n; ++i) {
    const Vec2 p{Q(rng.between(-1000000, 1000000), 1000), Q(rng.between(-1000000, 1000000), 1000)};
    const Vec2 nrm{Q(rng.between(-1, 1)), Q(rng.between(5, 9))};
    s.contacts.push_back(contact_from_normal(p, nrm, mu));
  }
  return s;
}

}  // namespace

int main(int argc, char** argv) {
  std::string family = "arc";
  Q mu(5);
  unsigned threads = 2;
  bool sweeps = false;
  unsigned shards = 0;
  std::vector<std::size_t> ns;
  for (int k = 1; k < argc; ++k) {
    if (!std::strcmp(argv[k], "--family") && k + 1 < argc) family = argv[++k];
    else if (!std::strcmp(argv[k], "--mu") && k + 1 < argc) {
      if (mu.set_str(argv[++k], 10) != 0) return std::fprintf(stderr, "bench_enumerate: bad --mu\n"), 2;
      mu.canonicalize();
    } else if (!std::strcmp(argv[k], "--sweeps"))
      sweeps = true;
    else if (!std::strcmp(argv[k], "--shards") && k + 1 < argc)
      shards = static_cast<unsigned>(std::strtoul(argv[++k], nullptr, 10));
    else if (!std::strcmp(argv[k], "--threads") && k + 1 < argc)
      threads = static_cast<unsigned>(std::strtoul(argv[++k], nullptr, 10));
    else
      ns.push_back(std::strtoul(argv[k], nullptr, 10));
  }
  if (ns.empty()) ns = {500, 1000};
  if (shards)
    std::printf("%-8s %6s %12s %6s %9s %9s %9s %9s  (CPU seconds per shard)\n", "family", "n", "K", "shards", "min",
                "mean", "max", "max/mean");
  else if (sweeps)
    std::printf("%-8s %6s %12s %9s %9s %9s %11s %13s %13s %13s\n", "family", "n", "K", "scan cpu", "adapt cpu",
                "tree cpu", "scan/adapt", "scan work", "adapt work", "tree work");
  else
    std::printf("%-8s %6s %12s %9s %9s %9s %9s %9s   ns/triple: %6s %6s %6s %6s %6s  text/textT\n", "family", "n", "K",
                "before", "text", "count", "bin", "textT", "before", "text", "count", "bin", "textT");
  fuzz::Rng rng(5);
  for (std::size_t n : ns) {
    ContactSet set;
    if (family == "arc") set = arc(n, mu);
    else if (family == "polygon") set = fuzz::random_polygon(rng, n, 16, mu);
    else if (family == "grid") set = fuzz::grid_rectangle(3, 2, std::max<int>(1, static_cast<int>(n / 10)), mu);
    else if (family == "below") set = below(rng, n, mu);
    else if (family == "colocated") set = fuzz::colocated_edge_lines(std::max<std::size_t>(1, n / 3));  // n = 3t
    else return std::fprintf(stderr, "bench_enumerate: unknown family '%s'\n", family.c_str()), 2;
    const WrenchTable table(set);
    const auto nc = static_cast<std::uint32_t>(set.size());
    if (shards) {
      std::vector<double> cpu;
      std::uint64_t sum = 0;
      for (unsigned sh = 0; sh < shards; ++sh) {
        auto sink = make_triple_sink(GraspFormat::kCount, nc, 0);
        EnumerationOptions opt;
        opt.anchors = shard_anchors(nc, sh, shards);
        const std::clock_t c0 = std::clock();
        sum += exact_enumerate(table, 1, *sink, [](std::string_view) {}, opt);
        cpu.push_back(static_cast<double>(std::clock() - c0) / CLOCKS_PER_SEC);
      }
      auto sink = make_triple_sink(GraspFormat::kCount, nc, 0);
      const std::uint64_t whole = exact_enumerate(table, 1, *sink, [](std::string_view) {}, EnumerationOptions{});
      if (sum != whole) return std::fprintf(stderr, "bench_enumerate: the shards' triples do not add up\n"), 1;
      double lo = cpu[0], hi = cpu[0], mean = 0;
      for (double c : cpu) lo = std::min(lo, c), hi = std::max(hi, c), mean += c / shards;
      std::printf("%-8s %6zu %12llu %6u %9.3f %9.3f %9.3f %9.2f\n", family.c_str(), set.size(),
                  static_cast<unsigned long long>(whole), shards, lo, mean, hi, mean > 0 ? hi / mean : 0.0);
      std::printf("  each:");
      for (double c : cpu) std::printf(" %.3f", c);
      std::printf("\n");
      std::fflush(stdout);
      continue;
    }
    if (sweeps) {
      double t[3];
      std::uint64_t kk[3], work[3];
      const CSweepMode modes[3] = {CSweepMode::scan, CSweepMode::adaptive, CSweepMode::tree};
      for (int m = 0; m < 3; ++m) {
        auto sink = make_triple_sink(GraspFormat::kCount, nc, 0);
        EnumerationOptions opt;
        opt.c_sweep = modes[m];
        EngineStats st;
        const std::clock_t c0 = std::clock();
        kk[m] = exact_enumerate(table, 1, *sink, [](std::string_view) {}, opt, &st);
        t[m] = static_cast<double>(std::clock() - c0) / CLOCKS_PER_SEC;
        work[m] = st.c_tree_work + st.wedge_scanned;
      }
      if (kk[1] != kk[0] || kk[2] != kk[0]) return std::fprintf(stderr, "bench_enumerate: the sweeps differ\n"), 1;
      std::printf("%-8s %6zu %12llu %9.3f %9.3f %9.3f %11.2f %13llu %13llu %13llu\n", family.c_str(), set.size(),
                  static_cast<unsigned long long>(kk[0]), t[0], t[1], t[2], t[0] / t[1],
                  static_cast<unsigned long long>(work[0]), static_cast<unsigned long long>(work[1]),
                  static_cast<unsigned long long>(work[2]));
      std::fflush(stdout);
      continue;
    }

    std::uint64_t bytes_before = 0, k = 0;
    const double before = bench::seconds([&] {
      std::string buf;
      exact_fc_triples(table, [&](std::uint32_t i, std::uint32_t j, std::uint32_t l) {
        for (std::uint32_t c : {i, j, l}) {
          char tmp[16];
          auto r = std::to_chars(tmp, tmp + sizeof tmp, c);
          buf.append(tmp, r.ptr);
          buf.push_back(c == l ? '\n' : ' ');
        }
        if (buf.size() > (1u << 16)) bytes_before += buf.size(), buf.clear();
      });
      bytes_before += buf.size();
    });
    auto timed = [&](GraspFormat f, unsigned t, std::uint64_t& bytes) {
      auto sink = make_triple_sink(f, nc, 0);
      return bench::seconds([&] {
        k = exact_enumerate(table, t, *sink, [&](std::string_view b) { bytes += b.size(); }, EnumerationOptions{});
      });
    };
    std::uint64_t bt = 0, bc = 0, bb = 0, btt = 0;
    const double text = timed(GraspFormat::kText, 1, bt);
    const double count = timed(GraspFormat::kCount, 1, bc);
    const std::uint64_t kk = k;
    const double bin = timed(GraspFormat::kBin, 1, bb);
    const double textT = timed(GraspFormat::kText, threads, btt);
    if (bt != bytes_before || btt != bt || bb != 12 * kk || bc != 0) {
      std::fprintf(stderr, "bench_enumerate: outputs differ (bytes %llu %llu %llu %llu)\n",
                   static_cast<unsigned long long>(bytes_before), static_cast<unsigned long long>(bt),
                   static_cast<unsigned long long>(btt), static_cast<unsigned long long>(bb));
      return 1;
    }
    const double per = kk ? 1e9 / static_cast<double>(kk) : 0;
    std::printf("%-8s %6zu %12llu %9.3f %9.3f %9.3f %9.3f %9.3f   %17.2f %6.2f %6.2f %6.2f %6.2f  %9.2f\n", family.c_str(),
                set.size(), static_cast<unsigned long long>(kk), before, text, count, bin, textT, before * per, text * per,
                count * per, bin * per, textT * per, text / textT);
    std::fflush(stdout);
  }
  return 0;
}
