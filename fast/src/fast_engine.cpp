#include "exactgrasp/fast/fast_engine.hpp"

#include "exactgrasp/fast/double_brute.hpp"

namespace exactgrasp::fast {

std::vector<std::array<std::uint32_t, 2>> fast_fc_pairs(const ContactSet& set, double tolerance, EngineStats* stats) {
  const DoubleSigns k(set, tolerance);
  Engine<DoubleSigns> e(k);
  auto pairs = e.fc_pairs();
  if (stats) *stats = e.stats;
  return pairs;
}

void fast_fc_triples(const ContactSet& set, double tolerance,
                     const std::function<void(std::uint32_t, std::uint32_t, std::uint32_t)>& out,
                     EngineStats* stats, CaseBMode case_b) {
  const DoubleSigns k(set, tolerance);
  Engine<DoubleSigns> e(k, case_b);
  e.fc_triples(out);
  if (stats) *stats = e.stats;
}

}  // namespace exactgrasp::fast
