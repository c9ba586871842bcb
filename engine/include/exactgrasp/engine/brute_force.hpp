// The brute-force force-closure test (theory.md §2), written once over a SignKernel
// (sign_kernel.hpp). WrenchTable (exact, filtered) is the kernel the oracle uses; fast/
// instantiates the same code with plain doubles and a tolerance, as the baseline and as a peer.
#pragma once
#include <array>
#include <cstdint>
#include <vector>

#include "exactgrasp/engine/sign_kernel.hpp"

namespace exactgrasp {

// W = {w_idx[0..m)} positively spans R³ iff some pair is independent and no pair u, v with
// u × v ≠ 0 has every det[u, v, w] of one sign (all on one closed side of the plane of u, v).
template <SignKernel K>
bool spans(const K& k, const std::uint32_t* idx, std::size_t m) {
  bool independent_pair = false;
  for (std::size_t a = 0; a < m; ++a)
    for (std::size_t b = a + 1; b < m; ++b) {
      const auto ab = k.pair(idx[a], idx[b]);
      bool pos = false, neg = false;
      for (std::size_t c = 0; c < m && !(pos && neg); ++c) {
        if (c == a || c == b) continue;
        const int s = k.orient(ab, idx[a], idx[b], idx[c]);
        pos |= s > 0;
        neg |= s < 0;
      }
      if (pos && neg) {
        independent_pair = true;
        continue;
      }
      // Some det ≠ 0 (so u × v ≠ 0) and all on one side: the plane of u, v supports W.
      if (pos || neg) return false;
      // Every w on the plane of u, v: W has rank ≤ 2 unless u ∥ v.
      if (!k.parallel(idx[a], idx[b])) return false;
    }
  return independent_pair;
}

// Whether contacts j, k form an FC pair.
template <SignKernel K>
bool pair_spans(const K& k, std::uint32_t i, std::uint32_t j) {
  const std::uint32_t idx[4] = {2 * i, 2 * i + 1, 2 * j, 2 * j + 1};
  return spans(k, idx, 4);
}

// All FC pairs {j, k}, j < k, in lexicographic order.
template <SignKernel K>
std::vector<std::array<std::uint32_t, 2>> brute_fc_pairs(const K& k) {
  std::vector<std::array<std::uint32_t, 2>> out;
  const auto n = static_cast<std::uint32_t>(k.contacts());
  for (std::uint32_t a = 0; a < n; ++a)
    for (std::uint32_t b = a + 1; b < n; ++b)
      if (pair_spans(k, a, b)) out.push_back({a, b});
  return out;
}

// Calls out(i, j, k) for every FC triple i < j < k, in lexicographic order. A triple that
// contains an FC pair is FC (adding wrenches keeps a positive span) and is not tested again.
template <SignKernel K, class Out>
void brute_fc_triples(const K& kern, Out&& out) {
  const auto n = static_cast<std::uint32_t>(kern.contacts());
  std::vector<char> pair_fc(static_cast<std::size_t>(n) * n, 0);
  for (const auto& [a, b] : brute_fc_pairs(kern)) {
    pair_fc[static_cast<std::size_t>(a) * n + b] = 1;
    pair_fc[static_cast<std::size_t>(b) * n + a] = 1;
  }
  for (std::uint32_t i = 0; i < n; ++i)
    for (std::uint32_t j = i + 1; j < n; ++j) {
      const bool ij = pair_fc[static_cast<std::size_t>(i) * n + j];
      for (std::uint32_t k = j + 1; k < n; ++k) {
        if (ij || pair_fc[static_cast<std::size_t>(i) * n + k] ||
            pair_fc[static_cast<std::size_t>(j) * n + k]) {
          out(i, j, k);
          continue;
        }
        const std::uint32_t idx[6] = {2 * i, 2 * i + 1, 2 * j, 2 * j + 1, 2 * k, 2 * k + 1};
        if (spans(kern, idx, 6)) out(i, j, k);
      }
    }
}

}  // namespace exactgrasp
