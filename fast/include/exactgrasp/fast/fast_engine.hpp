// The output-sensitive engine (exact/engine.hpp) instantiated with the double sign kernel:
// the same algorithm as --engine exact, every orientation decided by a double determinant
// against ±tolerance. Fast and usually right; where it is wrong, `verify` explains why.
#pragma once
#include <array>
#include <cstdint>
#include <functional>
#include <vector>

#include "exactgrasp/exact/contact.hpp"
#include "exactgrasp/engine/engine.hpp"
#include "exactgrasp/exact/enumeration.hpp"

namespace exactgrasp::fast {

std::vector<std::array<std::uint32_t, 2>> fast_fc_pairs(const ContactSet& set, double tolerance,
                                                        EngineStats* stats = nullptr);
void fast_fc_triples(const ContactSet& set, double tolerance,
                     const std::function<void(std::uint32_t, std::uint32_t, std::uint32_t)>& out,
                     EngineStats* stats = nullptr, CaseBMode case_b = CaseBMode::rows);
// The FC triples of opt.anchors on `threads` threads, as exact_enumerate (exact_engine.hpp).
std::uint64_t fast_enumerate(const ContactSet& set, double tolerance, unsigned threads, BufferedSink& sink,
                             const std::function<void(std::string_view)>& write, const EnumerationOptions& opt,
                             EngineStats* stats = nullptr);

}  // namespace exactgrasp::fast
