// The brute-force force-closure oracle (theory.md §2) and its certificates.
#pragma once
#include <cstdint>
#include <functional>
#include <optional>
#include <span>
#include <vector>

#include "exactgrasp/exact/certificate.hpp"
#include "exactgrasp/exact/contact.hpp"
#include "exactgrasp/exact/wrench_table.hpp"

namespace exactgrasp {

// Whether a finite set of wrenches positively spans R³ (plain exact arithmetic, any size).
bool positively_spans(std::span<const Wrench> w);

// Whether the grasp (any number of contacts) is force closure: its boundary wrenches
// positively span R³. Uses the filtered signs of the table.
bool is_force_closure(const WrenchTable& table, std::span<const std::uint32_t> contacts);

// All FC pairs {j,k}, j < k, in lexicographic order.
std::vector<std::array<std::uint32_t, 2>> fc_pairs(const WrenchTable& table);

// Calls `out(i, j, k)` for every FC triple i < j < k, in lexicographic order.
void for_each_fc_triple(const WrenchTable& table,
                        const std::function<void(std::uint32_t, std::uint32_t, std::uint32_t)>& out);

// The certificate of a grasp: GraspProver's (exact/grasp_prover.hpp), the one every command
// prints for it (exactgrasp certify, explain, verify's reports, the C++ API, Python).
Certificate certify(const ContactSet& set, const Grasp& grasp);
// The exact construction on a grasp's wrenches (in the order w_{g0,l}, w_{g0,r}, w_{g1,l}, …):
// −w_m as a nonnegative combination of a simplicial cone, summed over m; GraspProver's fallback
// and an independent one for tests.
Certificate certify_wrenches(std::span<const Wrench> w);

// Scales λ by a positive rational so that its entries are coprime integers (the same proof).
void normalise_lambda(std::vector<Q>& lambda);
// The primitive integer vector positively proportional to v ≠ 0 (the same separating plane).
Wrench primitive_direction(const Wrench& v);

// The wrenches of a grasp in certificate order.
std::vector<Wrench> grasp_wrenches(const ContactSet& set, const Grasp& grasp);

}  // namespace exactgrasp
