// The output-sensitive engine (engine.hpp) instantiated with the exact, filtered sign kernel.
#pragma once
#include <array>
#include <cstdint>
#include <functional>
#include <vector>

#include "exactgrasp/exact/engine.hpp"
#include "exactgrasp/exact/wrench_table.hpp"

namespace exactgrasp {

// All FC pairs, lexicographic. `stats`, if given, receives the engine's counters.
std::vector<std::array<std::uint32_t, 2>> exact_fc_pairs(const WrenchTable& table, EngineStats* stats = nullptr);

// Every FC triple i < j < k once, in lexicographic order.
void exact_fc_triples(const WrenchTable& table,
                      const std::function<void(std::uint32_t, std::uint32_t, std::uint32_t)>& out,
                      EngineStats* stats = nullptr, CaseBMode case_b = CaseBMode::rows);

}  // namespace exactgrasp
