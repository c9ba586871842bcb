// Shrinking a failing case to a minimal one that still fails.
#pragma once
#include <cstddef>
#include <functional>
#include <vector>

#include "exactgrasp/exact/contact.hpp"

namespace exactgrasp::fuzz {

struct ShrinkStats {
  std::size_t runs = 0;      // predicate evaluations
  std::size_t accepted = 0;  // steps that kept the failure
  bool budget_exhausted = false;
};

// Reduces `set` while `fails` stays true (fails(set) must hold on entry): drops contacts (halves,
// quarters, … single contacts, until none can go), rewrites each edge as a primitive integer
// vector (the same cone), then moves every number toward small integers and short fractions
// (0, ±1, the integer toward zero, floor/ceil, then the continued-fraction convergents, shortest
// first), repeating until nothing changes or `budget` evaluations were spent. Every candidate is
// a valid contact set (edge_problem holds for every contact).
ContactSet shrink(const ContactSet& set, const std::function<bool(const ContactSet&)>& fails,
                  std::size_t budget = 2000, ShrinkStats* stats = nullptr);

// Candidates for one number, simplest first, all different from q (used by shrink).
std::vector<Q> simpler_numbers(const Q& q);

}  // namespace exactgrasp::fuzz
