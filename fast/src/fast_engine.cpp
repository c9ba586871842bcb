#include "exactgrasp/fast/fast_engine.hpp"

#include "exactgrasp/fast/double_brute.hpp"

// The one compilation of Engine<DoubleSigns> (double_brute.hpp declares it extern).
EXACTGRASP_ENGINE_INSTANTIATIONS(, ::exactgrasp::fast::DoubleSigns);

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

std::uint64_t fast_enumerate(const ContactSet& set, double tolerance, unsigned threads, BufferedSink& sink,
                             const std::function<void(std::string_view)>& write, const EnumerationOptions& opt,
                             EngineStats* stats) {
  std::vector<DoubleSigns> kernels_store;
  kernels_store.reserve(threads ? threads : 1);
  for (unsigned t = 0; t < (threads ? threads : 1); ++t) kernels_store.emplace_back(set, tolerance);
  std::vector<const DoubleSigns*> kernels;
  for (const auto& k : kernels_store) kernels.push_back(&k);
  return enumerate_triples(kernels, sink, write, opt, stats);
}

}  // namespace exactgrasp::fast
