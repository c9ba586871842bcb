// Counters of the filtered exact predicates (anchor frame and case conditions).
//
// Every sign decision of anchor_frame.hpp / conditions.hpp is evaluated first in interval
// arithmetic; the exact GMP path runs only when the interval sign is uncertain. These counters
// say, per primitive, how often it was asked and how often the exact path ran, and per case
// condition how often it was evaluated and held. They are thread-local (each thread counts its
// own work); a caller that wants `--stats` prints `predicate_stats().to_text()`.
#pragma once
#include <array>
#include <cstdint>
#include <string>

namespace exactgrasp {

// The filtered primitives.
enum class Prim : std::uint8_t {
  det3,          // sign det[u, v, w]
  dot3,          // sign u·v (3-D)
  cross_zero,    // u × v = 0 ?
  orient_A,      // sign det[p, q, a] = sign cross(P_A p, P_A q) in the anchor frame
  orient_B,      // sign det[p, q, b]
  alpha_cmp,     // sign(α_p − α_q)
  alpha_sum,     // sign(α_p + α_q − π)
  beta_cmp,      // sign(β_p − β_q)
  beta_sum,      // sign(β_p + β_q − π)
  count_
};

// The case conditions (one slot per condition, both forms counted together).
enum class CaseKind : std::uint8_t {
  FanCrossing,  // (a)
  CaseB1i,      // A.1 (contact fan) + A.2
  CaseB1ii,     // A.1 (mixed fan) + A.2 for both pairing wrenches
  CaseB2ii,     // coincidence + A.3
  CaseB2iii,    // double coincidence + A.4
  CaseC,        // (c)
  count_
};

const char* name(Prim p);
const char* name(CaseKind k);
// Short label as in the docs: "(a)", "b1-i", "b1-ii", "b2-ii", "b2-iii", "(c)".
const char* label(CaseKind k);

struct PredicateStats {
  static constexpr std::size_t kPrims = static_cast<std::size_t>(Prim::count_);
  static constexpr std::size_t kCases = static_cast<std::size_t>(CaseKind::count_);
  std::array<std::uint64_t, kPrims> calls{};  // times the primitive was asked
  std::array<std::uint64_t, kPrims> exact{};  // times the interval filter failed and GMP ran
  std::array<std::uint64_t, kCases> evaluated{};  // condition evaluations (either form)
  std::array<std::uint64_t, kCases> held{};       // ... of which the condition held

  void reset() { *this = PredicateStats{}; }
  // One line per primitive and per condition: "alpha_cmp calls 1234 exact 5 (0.41%)".
  std::string to_text() const;
};

// This thread's counters.
PredicateStats& predicate_stats();

}  // namespace exactgrasp
