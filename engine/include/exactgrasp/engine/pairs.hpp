// Engine<K>, the FC pairs: every pair {j, k} of contacts whose four wrenches positively span R³
// (candidates from the anchor's plane, the exact test), kept as an n × n bitmap the rows read.
//
// A part of the class body of Engine<K>: engine.hpp includes it inside the class (one class
// spread over part files, each holding its phase's member functions and scratch).
#ifndef EXACTGRASP_ENGINE_PART
#error "a part of the class body of Engine<K>: include exactgrasp/engine/engine.hpp"
#endif

  void compute_pairs() {
    const auto t0 = Clock::now();
    pairs_.clear();
    std::vector<std::uint32_t> cand;
    note_decision(k_, Decision::kPairs);
    for (std::uint32_t i = 0; i + 1 < n_; ++i) {
      const Anchor A{i, !fan_is_ray(i), 2 * std::size_t{i}, 2 * std::size_t{i} + 1};
      cand.clear();
      for (std::uint32_t k = i + 1; k < n_; ++k) {
        bool c = a_in_span(i, k);
        if (!c && A.frame) {
          const std::size_t w0 = 2 * std::size_t{k}, w1 = w0 + 1;
          const int s0 = side(A, w0), s1 = side(A, w1);
          if (s0 == 0 && in_open_sector(A, w0)) c = true;
          if (s1 == 0 && in_open_sector(A, w1)) c = true;
          if (s0 > 0 && s1 < 0 && crosses(A, w0, w1)) c = true;
          if (s1 > 0 && s0 < 0 && crosses(A, w1, w0)) c = true;
        }
        if (c) cand.push_back(k);
      }
      stats.pair_candidates += cand.size();
      for (auto k : cand)
        if (pair_spans(k_, i, k)) pairs_.push_back({i, k});
    }
    stats.pairs = pairs_.size();
    pair_bits_.assign(static_cast<std::size_t>(n_) * stride_, 0);
    pair_hi_.assign(n_, 0);
    for (const auto& [j, k] : pairs_) {
      set_pair_bit(j, k);
      set_pair_bit(k, j);
      pair_hi_[j] = std::max(pair_hi_[j], k / 64 + 1);  // k > j: the partners above j
      pair_hi_[k] = std::max(pair_hi_[k], j / 64 + 1);
    }
    pairs_done_ = true;
    stats.seconds_pairs += seconds_since(t0);
  }

  // FC pairs as an n × n bitmap, row j = the FC partners of j, rows of `stride_` words (n²/8
  // bytes: 2 MB at n = 4000), read a word at a time when rows are emitted.
  void set_pair_bit(std::uint32_t j, std::uint32_t k) {
    pair_bits_[j * stride_ + k / 64] |= std::uint64_t{1} << (k % 64);
  }
  bool is_pair(std::uint32_t j, std::uint32_t k) const {
    return (pair_bits_[j * stride_ + k / 64] >> (k % 64)) & 1;
  }

  std::vector<std::array<std::uint32_t, 2>> pairs_;
  std::vector<std::uint64_t> pair_bits_;
  std::vector<std::uint32_t> pair_hi_;  // per contact: one past the word of its highest FC partner (0: none)
