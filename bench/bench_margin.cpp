// The exact margin of the first LIMIT triples of CONTACTS, filtered (interval pass, then exact
// for the survivors: what verify, draw, margin and --tolerate-margin use) against the exhaustive
// exact evaluation of every LP candidate, side by side (docs/benchmarks.md "Margins").
//   bench_margin CONTACTS [LIMIT]
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <string>

#include "exactgrasp/exact/reader.hpp"
#include "exactgrasp/verify/verify.hpp"

using namespace exactgrasp;

int main(int argc, char** argv) {
  if (argc < 2) {
    std::fprintf(stderr, "usage: bench_margin CONTACTS [LIMIT]\n");
    return 2;
  }
  const ContactSet s = read_contact_file(argv[1]);
  std::vector<Grasp> gs;
  const auto n = static_cast<std::uint32_t>(s.size());
  for (std::uint32_t i = 0; i < n; ++i)
    for (std::uint32_t j = i + 1; j < n; ++j)
      for (std::uint32_t k = j + 1; k < n; ++k) gs.push_back({i, j, k});
  if (argc > 2) gs.resize(std::min<std::size_t>(gs.size(), std::stoul(argv[2])));
  Q check[2];
  for (int exhaustive = 0; exhaustive < 2; ++exhaustive) {
    const auto t0 = std::chrono::steady_clock::now();
    std::size_t candidates = 0, exact = 0;
    Q sum;
    for (const auto& g : gs) {
      MarginStats st;
      Wrench v;
      sum += grasp_margin_stats(s, g, &v, &st, exhaustive == 1);
      candidates += st.candidates;
      exact += st.exact;
    }
    check[exhaustive] = sum;
    std::printf("%-10s %zu triples  %.3f s  %zu of %zu candidates exact\n", exhaustive ? "exhaustive" : "filtered",
                gs.size(), std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count(), exact,
                candidates);
  }
  if (check[0] != check[1]) {
    std::fprintf(stderr, "bench_margin: the filtered margins differ from the exhaustive ones\n");
    return 1;
  }
  return 0;
}
