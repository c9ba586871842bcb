// Engine<K>, the anchor's view: the incidences a ∈ span(F_l), the raw sides of Π_i, the wrenches
// on the line of a, the contacts inside the anchor's cone left out, and the angular order around
// a (projection along a) that (a), (b) and (c) read.
//
// A part of the class body of Engine<K>: engine.hpp includes it inside the class (one class
// spread over part files, each holding its phase's member functions and scratch).
#ifndef EXACTGRASP_ENGINE_PART
#error "a part of the class body of Engine<K>: include exactgrasp/engine/engine.hpp"
#endif


  // ---- The angular order around a (projection along a), shared by (a) and (c) ----
  using Pair = decltype(std::declval<const K&>().pair(0, 0));
  struct Ang {
    std::size_t w;   // wrench index
    int x;           // side: sign det[n1, w, a]
    int half;        // 0: angles [0, π) from P(n1), 1: [π, 2π)
    Pair pa;         // the kernel's precomputation for (w_il, w): det[il, w, ·] in one step
  };
  // sign det[x, y, a] for wrench x and (possibly negated) wrench y: the turn from P(x) to P(y).
  int turn(std::size_t x, std::size_t y, bool y_negated, std::size_t il) const {
    const int s = -k_.orient(x, y, il);
    return y_negated ? -s : s;
  }

  // A later contact m with F_m ⊆ F_i (both wrenches in the closed cone of the anchor's: a copy
  // of the anchor, say) adds nothing to F_i, so {i, l, m} is FC iff {i, l} is an FC pair, and
  // the FC pairs emit those triples. Its wrenches leave the anchor's angular order (and the line
  // of a), so that no source looks at them: a contact with t copies of it and t contacts whose
  // cones have an edge along −w_ir would otherwise put t² wrenches per anchor on the boundary of
  // (c)'s cones, each tested (docs/engine.md "Cost"). Exact kernels only (the test is two
  // coefficient signs, or a dot sign, per wrench on Π_i).
  void drop_inside_anchor(const Anchor& A) {
    inside_.assign(n_, 0);
    bool any = false;
    auto in_fi = [&](std::size_t w) {
      if (k_.parallel(w, A.il)) return k_.dot_sign(w, A.il) > 0;
      return raw_side_[w] == 0 && k_.coef_sign(w, A.il, A.ir) >= 0 && k_.coef_sign(w, A.ir, A.il) >= 0;
    };
    for (std::uint32_t m = A.i + 1; m < n_; ++m)
      if (raw_side_[2 * m] == 0 && raw_side_[2 * m + 1] == 0 && in_fi(2 * std::size_t{m}) && in_fi(2 * std::size_t{m} + 1))
        inside_[m] = 1, any = true;
    if (!any) return;
    std::erase_if(ang_, [&](const Ang& e) { return inside_[contact(e.w)] != 0; });
    std::erase_if(on_a_, [&](std::uint32_t w) { return inside_[contact(w)] != 0; });
    stats.inside_anchor += static_cast<std::uint64_t>(std::count(inside_.begin(), inside_.end(), 1));
  }

  // The view of anchor A (docs/engine.md steps 2–3): (b)'s incidences (wholesale: their rows
  // marked), the sides of Π_i, the wrenches on Π_i inside −F_i, and the angular order.
  void anchor_view(const Anchor& A) {
    const std::uint32_t i = A.i;
    note_decision(k_, Decision::kSpan);
    in_span_.assign(n_, 0);
    a_span_.assign(n_, 0);
    on_plane_.assign(n_, 0);
    span_bits_.assign(stride_, 0);
    plane_bits_.assign(stride_, 0);
    // Wholesale, or an anchor without a frame (no rows): every contact in span is a (b) row.
    const bool wholesale = mode_ == CaseBMode::wholesale || !A.frame;
    const auto tw = Clock::now();
    for (std::uint32_t l = i + 1; l < n_; ++l)
      if (a_in_span(i, l)) {
        a_span_[l] = 1;
        if (wholesale) mark_span(i, l);
      }
    stats.seconds_case_b += seconds_since(tw);  // both modes: the incidences a ∈ span(F_l)
    // The wrenches of the later contacts, off the line of a, in angular order around a.
    ang_.clear();
    note_decision(k_, Decision::kSide);
    std::size_t n1 = A.ir;
    bool have_n1 = A.frame;
    raw_side_.assign(2 * std::size_t{n_}, 0);
    on_a_.clear();
    for (std::size_t w = 2 * std::size_t{i} + 2; w < 2 * std::size_t{n_}; ++w) {
      if (k_.parallel(w, A.il)) {  // on the line of a: its contact is in span
        on_a_.push_back(static_cast<std::uint32_t>(w));
        continue;
      }
      if (!have_n1) n1 = w, have_n1 = true;
      const int x = -k_.orient(n1, w, A.il);
      raw_side_[w] = static_cast<std::int8_t>(x);
      int half = x > 0 ? 0 : 1;
      if (x == 0) half = k_.coef_sign(w, A.il, n1) > 0 ? 0 : 1;
      ang_.push_back({w, x, half, k_.pair(A.il, w)});
    }
    if constexpr (kExactSigns) {
      if (A.frame) drop_inside_anchor(A);
    }
    on_plane_w_.clear();
    if (A.frame) {
      // (b): a wrench on Π_i inside the open sector S.
      note_decision(k_, Decision::kOnPlane);
      for (const auto& e : ang_) {
        const std::uint32_t c = contact(e.w);
        if (e.x == 0 && in_open_sector(A, e.w)) {
          if (mode_ == CaseBMode::rows) {
            on_plane_w_.push_back(static_cast<std::uint32_t>(e.w));
          } else if (!on_plane_[c]) {
            const auto tp = Clock::now();
            on_plane_[c] = 1;
            plane_bits_[c / 64] |= std::uint64_t{1} << (c % 64);
            stats.proposed[EngineStats::kOnPlane] += pair_free_partners(i, c);
            stats.seconds_case_b += seconds_since(tp);
          }
        }
      }
    }
    // turn(p, q) = det[p, q, a] = −det[il, p, q]: q counter-clockwise from p.
    note_decision(k_, Decision::kAlphaOrder);
    kernel_sort<K>(ang_.begin(), ang_.end(), [&](const Ang& p, const Ang& q) {
      if (p.half != q.half) return p.half < q.half;
      return k_.orient(p.pa, A.il, p.w, q.w) < 0;
    });
    half_index_.assign(2 * std::size_t{n_}, -1);
    ang_w_.clear();
    pos_of_.assign(2 * std::size_t{n_}, ~std::uint32_t{0});
    for (const auto& e : ang_) {
      half_index_[e.w] = e.half;
      pos_of_[e.w] = static_cast<std::uint32_t>(ang_w_.size());
      ang_w_.push_back(static_cast<std::uint32_t>(e.w));
    }
  }

  // Contact l proposed with every partner (the wholesale (b) row of a contact in span).
  void mark_span(std::uint32_t i, std::uint32_t l) {
    in_span_[l] = 1;
    span_bits_[l / 64] |= std::uint64_t{1} << (l % 64);
    stats.proposed[EngineStats::kSpan] += pair_free_partners(i, l);
  }

  // The number of third contacts m > i, m ≠ l, for which {i, l, m} contains no FC pair.
  std::uint64_t pair_free_partners(std::uint32_t i, std::uint32_t l) const {
    if (is_pair(i, l)) return 0;
    std::uint64_t c = 0;
    for (std::uint32_t m = i + 1; m < n_; ++m) c += m != l && !is_pair(i, m) && !is_pair(l, m);
    return c;
  }

  // Position of the first angular entry not before direction ±w (lower) or after it (upper).
  std::size_t bound(std::size_t w, bool negated, int half, bool upper, std::size_t il) const {
    const Pair wp = k_.pair(w, il);  // det[e, w, il] = det[w, il, e]
    std::size_t lo = 0, hi = ang_.size();
    while (lo < hi) {
      const std::size_t mid = (lo + hi) / 2;
      const Ang& e = ang_[mid];
      bool go_right;
      if (e.half != half) {
        go_right = e.half < half;
      } else {
        const int d = -k_.orient(wp, w, il, e.w);  // turn(e, w) = det[e, w, a] = −det[e, w, il]
        const int t = negated ? -d : d;            // > 0: e before the key direction
        go_right = upper ? t >= 0 : t > 0;
      }
      if (go_right) lo = mid + 1; else hi = mid;
    }
    return lo;
  }

  std::vector<char> in_span_, on_plane_;         // (b) contacts proposed with every other (tested)
  std::vector<char> a_span_;                     // a ∈ span(F_l)
  std::vector<std::int8_t> raw_side_;            // sign det[w_ir, w_il, w] per wrench (0: on Π_i)
  std::vector<std::uint32_t> on_a_, on_plane_w_;  // wrenches ∥ a; wrenches on Π_i inside −F_i
  std::vector<std::int8_t> inside_;  // per contact: F_m ⊆ F_i (drop_inside_anchor)
  std::vector<std::uint32_t> pos_of_;  // per wrench: its position in the angular order (~0: none)
  std::vector<std::uint64_t> span_bits_, plane_bits_;  // the same as one bitmap row
  std::vector<Ang> ang_;
  std::vector<std::uint32_t> ang_w_;  // ang_[p].w, compact for the (c) sweeps
  std::vector<int> half_index_;
