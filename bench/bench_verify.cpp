// Benchmark: exactgrasp verify at scale (docs/benchmarks.md, "verify").
//   build/bench/bench_verify [n] [mu]        (default: 420 contacts, mu = 1)
// On a generic contact set (random polygon) it times: the exact truth (compute_truth, the
// brute-force oracle today), writing the truth as a grasp list with 1000 FC triples dropped, 1000
// non-FC triples added and 1000 lines repeated; the streaming parse alone; the parse + check pass
// (ReportReader + Verification::add: the cost verify adds to the enumeration), in triples per
// second; and the text report with 1000 explained differences. Peak memory (VmHWM) at the end.
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>
#include <unistd.h>

#include "exactgrasp/fuzz/generators.hpp"
#include "exactgrasp/verify/report_reader.hpp"
#include "exactgrasp/verify/report_writer.hpp"
#include "exactgrasp/verify/verify.hpp"

using namespace exactgrasp;

namespace {

double now() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

std::string peak_memory() {
  std::ifstream in("/proc/self/status");
  std::string line;
  while (std::getline(in, line))
    if (line.rfind("VmHWM:", 0) == 0) return line.substr(6);
  return "?";
}

}  // namespace

int main(int argc, char** argv) {
  const std::size_t n = argc > 1 ? std::strtoul(argv[1], nullptr, 10) : 420;
  const Q mu = argc > 2 ? Q(argv[2]) : Q(1);
  fuzz::Rng rng(12345);
  const ContactSet set = fuzz::random_polygon(rng, n, 9, mu);

  double t0 = now();
  const TruthSet truth = compute_truth(set, 3);
  const double t_truth = now() - t0;
  std::printf("contacts %zu, mu %s: %llu FC triples of %llu; exact truth %.2f s (%s, %.1f MiB)\n", n,
              mu.get_str().c_str(), static_cast<unsigned long long>(truth.size()),
              static_cast<unsigned long long>(n * (n - 1) * (n - 2) / 6), t_truth, truth.dense() ? "bitset" : "sorted keys",
              static_cast<double>(truth.memory_bytes()) / (1 << 20));

  // The reported list: the truth with every 1000th... dropped (up to 1000), 1000 non-FC added,
  // 1000 lines repeated; indices in file order (not sorted within the line).
  const std::string path = "/tmp/bench_verify_" + std::to_string(::getpid()) + ".txt";
  std::uint64_t lines = 0;
  {
    std::string buf;
    std::FILE* f = std::fopen(path.c_str(), "wb");
    if (!f) return 2;
    std::uint64_t k = 0, dropped = 0, repeated = 0;
    const std::uint64_t stride = std::max<std::uint64_t>(1, truth.size() / 1000);
    truth.for_each([&](const std::uint32_t* g, std::uint64_t) {
      ++k;
      if (k % stride == 0 && dropped < 1000) {
        ++dropped;
        return;
      }
      buf += std::to_string(g[2]) + ' ' + std::to_string(g[0]) + ' ' + std::to_string(g[1]) + '\n';
      ++lines;
      if (k % stride == 1 && repeated < 1000) {
        ++repeated;
        buf += std::to_string(g[0]) + ' ' + std::to_string(g[1]) + ' ' + std::to_string(g[2]) + '\n';
        ++lines;
      }
      if (buf.size() > (1u << 20)) {
        std::fwrite(buf.data(), 1, buf.size(), f);
        buf.clear();
      }
    });
    std::uint64_t added = 0;
    for (std::uint32_t i = 0; i < n && added < 1000; ++i)
      for (std::uint32_t j = i + 1; j < n && added < 1000; ++j)
        for (std::uint32_t c = j + 1; c < n && added < 1000; ++c) {
          const std::uint32_t g[3] = {i, j, c};
          if (truth.find(g) == TruthSet::npos) {
            buf += std::to_string(i) + ',' + std::to_string(j) + ',' + std::to_string(c) + '\n';
            ++lines, ++added;
          }
        }
    std::fwrite(buf.data(), 1, buf.size(), f);
    std::fclose(f);
  }
  std::printf("reported list: %llu lines\n", static_cast<unsigned long long>(lines));

  ReportFormat fmt;
  t0 = now();
  std::uint64_t parsed = 0, sum = 0;
  {
    ReportReader r(path, set, fmt);
    while (r.next()) ++parsed, sum += r.indices()[0];
  }
  const double t_parse = now() - t0;
  std::printf("parse only:      %.3f s  %.1f million triples/s  (checksum %llu)\n", t_parse,
              static_cast<double>(parsed) / t_parse / 1e6, static_cast<unsigned long long>(sum % 1000));

  // Parse + check, on a Verification built from the truth already computed (the enumeration
  // is timed above): this is the pass verify adds.
  t0 = now();
  Verification v(set, 3);
  const double t_truth2 = now() - t0;
  t0 = now();
  {
    ReportReader r(path, set, fmt);
    while (r.next()) v.add(r.indices(), r.line());
  }
  v.finish();
  const double t_check = now() - t0;
  std::printf("parse + check:   %.3f s  %.1f million triples/s  (missing %llu extra %llu agree %llu, %llu duplicate lines)\n",
              t_check, static_cast<double>(parsed) / t_check / 1e6, static_cast<unsigned long long>(v.counts().missing),
              static_cast<unsigned long long>(v.counts().extra), static_cast<unsigned long long>(v.counts().agree),
              static_cast<unsigned long long>(v.counts().duplicate_lines));
  t0 = now();
  {
    ReportReader r(path, set, fmt);
    while (r.next()) v.note_line(r.indices(), r.line());
  }
  const double t_second = now() - t0;
  std::ostringstream out;
  ReportOptions opt;
  t0 = now();
  write_text_report(out, v, opt);
  const double t_report = now() - t0;
  std::printf("duplicates' lines (second pass): %.3f s; report with %zu explained differences: %.3f s (%.2f ms each)\n",
              t_second, opt.max_explained, t_report, t_report * 1e3 / static_cast<double>(opt.max_explained));
  std::printf("whole verify: truth %.2f s + pass %.2f s + second pass %.2f s + report %.2f s; peak memory%s\n",
              t_truth2, t_check, t_second, t_report, peak_memory().c_str());
  std::remove(path.c_str());
  return 0;
}
