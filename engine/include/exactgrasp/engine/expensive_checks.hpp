// EXACTGRASP_EXPENSIVE_CHECKS: postconditions too costly for a release build (CMake
// -DEXACTGRASP_EXPENSIVE_CHECKS=ON; on in the sanitizer preset), each a message on stderr and
// abort() when it fails; without the option they compile to nothing:
//   - exact kernels, n ≤ 40: every anchor's triples are exactly the brute force's {i, j, k}
//     (emit_checked, which Engine<K> emits through);
//   - exact kernels: the seed's A.2 row never refuses a wrench the b1-i arc proposed
//     (b_arc_row_mismatch stays 0, docs/engine.md);
//   - in_open_sector's coefficient signs are asked of wrenches on the anchor plane only (pairs.hpp).
#pragma once
#include <array>
#include <cstdint>
#include <vector>
#ifdef EXACTGRASP_EXPENSIVE_CHECKS
#include <cstdio>
#include <cstdlib>
#endif

#include "exactgrasp/engine/brute_force.hpp"
#include "exactgrasp/engine/sign_kernel.hpp"
#include "exactgrasp/engine/stats.hpp"

// A postcondition: evaluated, and abort() with the message when false, only in a build with
// EXACTGRASP_EXPENSIVE_CHECKS; nothing at all otherwise.
#ifdef EXACTGRASP_EXPENSIVE_CHECKS
#define EXACTGRASP_EXPENSIVE_CHECK(ok, what) ::exactgrasp::expensive_check((ok), (what))
#else
#define EXACTGRASP_EXPENSIVE_CHECK(ok, what) ((void)0)
#endif

namespace exactgrasp {

#ifdef EXACTGRASP_EXPENSIVE_CHECKS
// Aborts, naming the postcondition, when `ok` is false (through EXACTGRASP_EXPENSIVE_CHECK).
inline void expensive_check(bool ok, const char* what) {
  if (!ok) {
    std::fprintf(stderr, "exactgrasp: EXACTGRASP_EXPENSIVE_CHECKS failed: %s\n", what);
    std::abort();
  }
}

// The triples handed to it, in order.
struct TripleRecorder {
  std::vector<std::array<std::uint32_t, 3>> triples;
  void operator()(std::uint32_t a, std::uint32_t b, std::uint32_t c) { triples.push_back({a, b, c}); }
};

// The FC triples {i, j, k}, i < j < k < n, by the brute-force test, in order.
template <SignKernel K>
std::vector<std::array<std::uint32_t, 3>> brute_anchor_triples(const K& k, std::uint32_t n, std::uint32_t i) {
  std::vector<std::array<std::uint32_t, 3>> want;
  for (std::uint32_t j = i + 1; j < n; ++j)
    for (std::uint32_t c = j + 1; c < n; ++c) {
      const std::uint32_t idx[6] = {2 * i, 2 * i + 1, 2 * j, 2 * j + 1, 2 * c, 2 * c + 1};
      if (spans(k, idx, 6)) want.push_back({i, j, c});
    }
  return want;
}
#endif

// The rows of anchor i emitted to `out` by emit(i, sink) (CandidateRows::emit); under
// EXACTGRASP_EXPENSIVE_CHECKS first recorded and checked against the brute force (the runs and
// words then reach `out` as single triples: the same triples in order), and b_arc_row_mismatch
// checked.
template <SignKernel K, class Emit, class Out>
void emit_checked([[maybe_unused]] const K& k, [[maybe_unused]] std::uint32_t n, std::uint32_t i,
                  [[maybe_unused]] const EngineStats& stats, Emit&& emit, Out& out) {
#ifdef EXACTGRASP_EXPENSIVE_CHECKS
  if (has_exact_signs<K>() && n <= 40) {
    TripleRecorder rec;
    emit(i, rec);
    EXACTGRASP_EXPENSIVE_CHECK(rec.triples == brute_anchor_triples(k, n, i),
                               "the engine's triples of an anchor differ from the brute force's (n <= 40)");
    for (const auto& t : rec.triples) out(t[0], t[1], t[2]);
  } else {
    emit(i, out);
  }
  EXACTGRASP_EXPENSIVE_CHECK(!has_exact_signs<K>() || stats.b_arc_row_mismatch == 0,
                             "b_arc_row_mismatch > 0 with exact signs");
#else
  emit(i, out);
#endif
}

}  // namespace exactgrasp
