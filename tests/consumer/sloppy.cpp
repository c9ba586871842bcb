// Consumer code exactgrasp's own flags would reject (-Wconversion, -Wshadow, -Wunused-parameter
// with -Werror), including exactgrasp's C++20 headers from a C++17-default project.
#include <exactgrasp/exact/exact_engine.hpp>
#include <exactgrasp/exact/reader.hpp>
#include <exactgrasp/fast/fast_engine.hpp>
#include <exactgrasp/fuzz/generators.hpp>
#include <exactgrasp/verify/verify.hpp>
#include <iostream>

static int count = 0;

static int scaled(double x, int unused) {
  int n = x * 3;  // float-conversion: an error under -Werror=conversion
  int count = n;  // shadows the global: an error under -Werror=shadow
  return count;
}

int main() {
  using namespace exactgrasp;
  const ContactSet set = read_contacts("0 0 1 0 1\n1 0 -1 0 1\n", "<sloppy>");
  const WrenchTable table(set);
  const auto pairs = exact_fc_pairs(table);
  std::size_t fast_triples = 0;
  fast::fast_fc_triples(set, 1e-12, [&](std::uint32_t, std::uint32_t, std::uint32_t) { ++fast_triples; });
  fuzz::Rng rng(1);
  std::cout << "sloppy: " << pairs.size() << " FC pair, " << fast_triples << " fast triples, "
            << compute_truth(set, 2).size() << " true pair, scaled " << scaled(2.5, 0) << ", rng "
            << (rng.below(10) < 10) << "\n";
  return count;
}
