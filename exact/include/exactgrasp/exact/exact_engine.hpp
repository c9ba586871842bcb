// The output-sensitive engine (engine.hpp) instantiated with the exact, filtered sign kernel.
#pragma once
#include <array>
#include <cstdint>
#include <functional>
#include <string_view>
#include <vector>

#include "exactgrasp/engine/engine.hpp"
#include "exactgrasp/exact/enumeration.hpp"
#include "exactgrasp/exact/wrench_table.hpp"

namespace exactgrasp {

// All FC pairs, lexicographic. `stats`, if given, receives the engine's counters.
std::vector<std::array<std::uint32_t, 2>> exact_fc_pairs(const WrenchTable& table, EngineStats* stats = nullptr);

// Every FC triple i < j < k once, in lexicographic order.
void exact_fc_triples(const WrenchTable& table,
                      const std::function<void(std::uint32_t, std::uint32_t, std::uint32_t)>& out,
                      EngineStats* stats = nullptr, CaseBMode case_b = CaseBMode::rows);

// The FC triples of opt.anchors on `threads` threads (copies of `table`, one per extra thread),
// encoded by `sink` and written through `write` in canonical order (enumeration.hpp). Returns the
// number of triples; `filter`, if given, receives the filter counters of every copy, summed.
std::uint64_t exact_enumerate(const WrenchTable& table, unsigned threads, BufferedSink& sink,
                              const std::function<void(std::string_view)>& write, const EnumerationOptions& opt,
                              EngineStats* stats = nullptr, FilterStats* filter = nullptr);

}  // namespace exactgrasp

// Engine<WrenchTable> is compiled once, in exact_engine.cpp.
EXACTGRASP_ENGINE_INSTANTIATIONS(extern, ::exactgrasp::WrenchTable);
