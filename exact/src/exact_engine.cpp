#include "exactgrasp/exact/exact_engine.hpp"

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
