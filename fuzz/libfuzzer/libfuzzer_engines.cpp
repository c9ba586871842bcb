// libFuzzer harness for the engines: the fuzz bytes decoded (structured) into a small contact set
// — up to 8 contacts with small rational positions and small integer edges, so equal positions,
// parallel edges, edges through other contacts and μ = 0 are common — optionally moved by 2^-40;
// the exact engine must agree with the brute-force oracle on every FC triple and pair.
#include <cstdint>
#include <cstdio>
#include <cstdlib>

#include "exactgrasp/fuzz/corpus.hpp"
#include "exactgrasp/fuzz/differential.hpp"

using namespace exactgrasp;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  constexpr std::size_t kBytes = 7;  // per contact
  ContactSet s;
  for (std::size_t c = 0; c + kBytes <= size && s.size() < 8; c += kBytes) {
    const std::uint8_t* b = data + c;
    Q den(1 + (b[2] & 3));
    Contact k;
    k.p = {Q(b[0] % 9 - 4) / den, Q(b[1] % 9 - 4) / den};
    if (b[2] & 4) k.p.x += Q(mpz_class(1), mpz_class(1) << 40);  // near-degenerate
    k.left = {Q(b[3] % 7 - 3), Q(b[4] % 7 - 3)};
    k.right = {Q(b[5] % 7 - 3), Q(b[6] % 7 - 3)};
    if (b[2] & 8) k.right = k.left;  // frictionless
    if (edge_problem(k.left, k.right)) std::swap(k.left, k.right);
    if (edge_problem(k.left, k.right)) continue;
    s.contacts.push_back(k);
  }
  fuzz::Engines engines;
  fuzz::CaseContext ctx(s);
  const fuzz::Difference d = fuzz::compare(fuzz::PairSpec{"exact", "brute", true}, engines, ctx);
  if (d.any()) {
    std::fprintf(stderr, "exact and brute differ (missing %zu, extra %zu, pairs missing %zu, extra %zu) on:\n%s",
                 d.missing.size(), d.extra.size(), d.missing_pairs.size(), d.extra_pairs.size(),
                 fuzz::canonical_json(s).c_str());
    std::abort();
  }
  return 0;
}
