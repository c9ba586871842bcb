// libFuzzer harness for the engines: the fuzz bytes decoded (structured) into a small contact set
// — up to 8 contacts with small rational positions and small integer edges, so equal positions,
// parallel edges, edges through other contacts and μ = 0 are common — optionally moved by 2^-40;
// the exact engine must agree with the brute-force oracle on every FC triple and pair.
#include <cstdint>
#include <cstdio>
#include <cstdlib>

#include "decode_contacts.hpp"
#include "exactgrasp/fuzz/corpus.hpp"
#include "exactgrasp/fuzz/differential.hpp"

using namespace exactgrasp;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const ContactSet s = libfuzzer::decode_contacts(data, size);
  fuzz::Engines engines;
  fuzz::CaseContext ctx(s);
  const fuzz::Difference d = fuzz::compare(fuzz::PairSpec{engine_entry(EngineKind::exact).name, engine_entry(EngineKind::brute).name, true}, engines, ctx);
  if (d.any()) {
    std::fprintf(stderr, "exact and brute differ (missing %zu, extra %zu, pairs missing %zu, extra %zu) on:\n%s",
                 d.missing.size(), d.extra.size(), d.missing_pairs.size(), d.extra_pairs.size(),
                 fuzz::canonical_json(s).c_str());
    std::abort();
  }
  return 0;
}
