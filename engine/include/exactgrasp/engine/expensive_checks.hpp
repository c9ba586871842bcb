// Engine<K>, EXACTGRASP_EXPENSIVE_CHECKS: postconditions too costly for a release build (CMake
// -DEXACTGRASP_EXPENSIVE_CHECKS=ON; on in the sanitizer preset), each a message on stderr and
// abort() when it fails; without the option they compile to nothing:
//   - exact kernels, n ≤ 40: every anchor's triples are exactly the brute force's {i, j, k};
//   - exact kernels: the seed's A.2 row never refuses a wrench the b1-i arc proposed
//     (b_arc_row_mismatch stays 0, docs/engine.md);
//   - in_open_sector's coefficient signs are asked of wrenches on the anchor plane only.
//
// A part of the class body of Engine<K>: engine.hpp includes it inside the class.
#ifndef EXACTGRASP_ENGINE_PART
#error "a part of the class body of Engine<K>: include exactgrasp/engine/engine.hpp"
#endif

#ifdef EXACTGRASP_EXPENSIVE_CHECKS
  // Aborts, naming the postcondition, when `ok` is false (through EXACTGRASP_EXPENSIVE_CHECK).
  static void expensive_check(bool ok, const char* what) {
    if (!ok) {
      std::fprintf(stderr, "exactgrasp: EXACTGRASP_EXPENSIVE_CHECKS failed: %s\n", what);
      std::abort();
    }
  }
#endif

  // The rows of anchor i emitted to `out`; under EXACTGRASP_EXPENSIVE_CHECKS first recorded and
  // checked (the runs and words then reach `out` as single triples: the same triples in order).
  template <class Out>
  void emit_anchor(std::uint32_t i, Out& out) {
#ifdef EXACTGRASP_EXPENSIVE_CHECKS
    if (has_exact_signs<K>() && n_ <= 40) {
      Recorder rec;
      emit_rows(i, rec);
      EXACTGRASP_EXPENSIVE_CHECK(rec.triples == brute_anchor_triples(i),
                                 "the engine's triples of an anchor differ from the brute force's (n <= 40)");
      for (const auto& t : rec.triples) out(t[0], t[1], t[2]);
    } else {
      emit_rows(i, out);
    }
    EXACTGRASP_EXPENSIVE_CHECK(!has_exact_signs<K>() || stats.b_arc_row_mismatch == 0,
                               "b_arc_row_mismatch > 0 with exact signs");
#else
    emit_rows(i, out);
#endif
  }

#ifdef EXACTGRASP_EXPENSIVE_CHECKS
  struct Recorder {
    std::vector<std::array<std::uint32_t, 3>> triples;
    void operator()(std::uint32_t a, std::uint32_t b, std::uint32_t c) { triples.push_back({a, b, c}); }
  };
  // The FC triples {i, j, k}, j < k, by the brute-force test, in order.
  std::vector<std::array<std::uint32_t, 3>> brute_anchor_triples(std::uint32_t i) const {
    std::vector<std::array<std::uint32_t, 3>> want;
    for (std::uint32_t j = i + 1; j < n_; ++j)
      for (std::uint32_t k = j + 1; k < n_; ++k) {
        const std::uint32_t idx[6] = {2 * i, 2 * i + 1, 2 * j, 2 * j + 1, 2 * k, 2 * k + 1};
        if (spans(k_, idx, 6)) want.push_back({i, j, k});
      }
    return want;
  }
#endif
