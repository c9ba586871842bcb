#include "exactgrasp/exact/exact_engine.hpp"

// The one compilation of Engine<WrenchTable> (exact_engine.hpp declares it extern).
EXACTGRASP_ENGINE_INSTANTIATIONS(, ::exactgrasp::WrenchTable);

namespace exactgrasp {

std::vector<std::array<std::uint32_t, 2>> exact_fc_pairs(const WrenchTable& table, EngineStats* stats) {
  Engine<WrenchTable> e(table);
  auto pairs = e.fc_pairs();
  if (stats) *stats = e.stats;
  return pairs;
}

void exact_fc_triples(const WrenchTable& table,
                      const std::function<void(std::uint32_t, std::uint32_t, std::uint32_t)>& out,
                      EngineStats* stats, CaseBMode case_b) {
  Engine<WrenchTable> e(table, case_b);
  e.fc_triples(out);
  if (stats) *stats = e.stats;
}

}  // namespace exactgrasp

namespace exactgrasp {

std::uint64_t exact_enumerate(const WrenchTable& table, unsigned threads, BufferedSink& sink,
                              const std::function<void(std::string_view)>& write, const EnumerationOptions& opt,
                              EngineStats* stats, FilterStats* filter) {
  std::vector<WrenchTable> copies(threads > 1 ? threads - 1 : 0, table);
  std::vector<const WrenchTable*> kernels{&table};
  for (auto& c : copies) {
    c.stats = {};
    kernels.push_back(&c);
  }
  const std::uint64_t k = enumerate_triples(kernels, sink, write, opt, stats);
  if (filter) {
    *filter = table.stats;
    for (const auto& c : copies) {
      filter->semi_static += c.stats.semi_static;
      filter->parallel_forces += c.stats.parallel_forces;
      filter->exact += c.stats.exact;
    }
  }
  return k;
}

}  // namespace exactgrasp
