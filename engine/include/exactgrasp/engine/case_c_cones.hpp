// CaseCCones<K>, Case (c): a ∈ SPAN+(F_j ∪ F_k), found per later contact l as the arc of −F_l
// in the angular order around a, scanned or (exact kernels, long arcs) answered by halfplane
// range reporting in the two HalfplaneTrees of the anchor (docs/engine.md step 5 and "Cost"),
// proposed into the rows' (c) slots.
#pragma once
#include <algorithm>
#include <array>
#include <bit>
#include <cstddef>
#include <cstdint>
#include <utility>
#include <vector>

#include "exactgrasp/engine/anchor_view.hpp"
#include "exactgrasp/engine/candidates.hpp"
#include "exactgrasp/engine/decisions.hpp"
#include "exactgrasp/engine/engine_part.hpp"
#include "exactgrasp/engine/halfplane_tree.hpp"
#include "exactgrasp/engine/kernel_sort.hpp"
#include "exactgrasp/engine/pairs.hpp"
#include "exactgrasp/engine/sign_kernel.hpp"
#include "exactgrasp/engine/stats.hpp"

namespace exactgrasp {

// How the engine runs the (c) sweep (docs/engine.md step 5): `adaptive` scans short arcs and
// answers long ones by halfplane range reporting (exact kernels; the proved bound of "Cost");
// `scan` always scans (the former sweep); `tree` answers every arc through the structure, with
// no budget (a differential check for the tests and the benchmark). Kernels with a tolerance
// always scan.
enum class CSweepMode : std::uint8_t { adaptive, scan, tree };

template <EngineKernel K>
class CaseCCones : EnginePart {
  static constexpr bool kExactSigns = has_exact_signs<K>();
  using Pair = KernelPair<K>;
  using Ang = typename AnchorView<K>::Ang;

 public:
  explicit CaseCCones(const K& k) : k_(k) {}
  // The sweep's mode (before the anchors).
  void set_mode(CSweepMode m) { mode_ = m; }
  CSweepMode mode() const { return mode_; }

  // (c): for every later contact l not in span, the wrenches w of other later contacts inside
  // E_l = SPAN+{a, −w_ll, −w_lr}: their projections along a lie in the arc from −P(w_ll) to
  // −P(w_lr), and w lies on a's side of the plane of F_l. By a scan of each arc, or (exact kernels,
  // by halfplane range reporting (cones_tree).
  void run(const AnchorView<K>& v, const FcPairs<K>& fc, CandidateRows<K>& rows, EngineStats& stats);

 private:
  // (c)'s arc of one later contact l (not in span, not an FC partner of i): the positions of the
  // angular order whose projection lies in the closed arc from −P(w_s) to −P(w_e), and the open
  // arc between the end runs.
  struct ConeArc {
    std::uint32_t l;
    std::size_t ll, lr, s, e;
    bool ray, wraps;
    int sign_d;  // sign det[a, w_ll, w_lr]
    std::size_t lo, hi, lo_open, hi_open;
    Pair p_llr, p_lli, p_lri;
  };
  void cone_arc(const AnchorView<K>& v, const FcPairs<K>& fc, std::uint32_t l, ConeArc& c) const {
    const Anchor& A = v.A;
    c.l = l;
    c.ll = 2 * std::size_t{l}, c.lr = c.ll + 1;
    const std::size_t ll = c.ll, lr = c.lr;
    c.ray = fc.fan_is_ray(l);
    c.s = ll, c.e = lr;
    c.sign_d = 0;
    c.p_llr = k_.pair(ll, lr), c.p_lli = k_.pair(ll, A.il), c.p_lri = k_.pair(lr, A.il);
    if (!c.ray) {
      c.sign_d = -k_.orient(A.il, ll, lr);
      // arc from −P(w_s) counter-clockwise to −P(w_e): det[−w_s, −w_e, a] > 0.
      if (v.turn(ll, lr, false) < 0) std::swap(c.s, c.e);
    } else {
      c.e = ll;
    }
    const int hs = 1 - v.half_index[c.s], he = 1 - v.half_index[c.e];
    note_decision(k_, Decision::kConeArc);
    c.lo = v.bound(c.s, true, hs, false);
    c.hi = v.bound(c.e, true, he, true);
    // The arc is shorter than π, so the wrenches on the faces SPAN+{a, −w_s}, SPAN+{a, −w_e}
    // of E_l are the runs at its two ends projecting onto −P(w_s), −P(w_e): the open arc
    // is what lies between the runs.
    c.lo_open = c.lo, c.hi_open = c.hi;
    if (!c.ray) {
      const Pair p_s = c.s == ll ? c.p_lli : c.p_lri, p_e = c.e == ll ? c.p_lli : c.p_lri;
      while (c.lo_open < v.ang.size() && v.ang[c.lo_open].half == hs && k_.orient(p_s, c.s, A.il, v.ang_w[c.lo_open]) == 0)
        ++c.lo_open;
      while (c.hi_open > 0 && v.ang[c.hi_open - 1].half == he && k_.orient(p_e, c.e, A.il, v.ang_w[c.hi_open - 1]) == 0)
        --c.hi_open;
    }
    c.wraps = hs > he;
  }
  static std::size_t arc_length(const AnchorView<K>& v, const ConeArc& c) { return c.wraps ? v.ang.size() - c.lo + c.hi : c.hi - c.lo; }
  // w on a's side of the plane of F_l: sign det[w, w_ll, w_lr] · sign det[a, w_ll, w_lr] (≥ 0:
  // w in the closed half-space, > 0: strictly).
  int cone_alpha(const ConeArc& c, std::size_t w) const { return k_.orient(c.p_llr, c.ll, c.lr, w) * c.sign_d; }

  // (c) by the linear scan of the arc: every wrench of it looked at.
  void scan_arc(const AnchorView<K>& v, const FcPairs<K>& fc, CandidateRows<K>& rows, const ConeArc& c, std::uint64_t& proposed, std::uint64_t& scanned) {
    const Anchor& A = v.A;
    const std::uint32_t l = c.l;
    const std::size_t ll = c.ll, lr = c.lr;
    // p in the open arc: between the end runs, in circular order from lo.
    auto open = [&](std::size_t p) {
      if (!c.wraps) return p >= c.lo_open && p < c.hi_open;
      return p >= c.lo ? p >= c.lo_open : p < c.hi_open;
    };
    note_decision(k_, Decision::kConeInside);
    auto visit = [&](std::size_t p) {
      const std::size_t w = v.ang_w[p];
      const std::uint32_t m = contact(w);
      if (m == l || fc.is_pair(A.i, m) || fc.is_pair(l, m)) return;
      ++scanned;
      bool inside, strict = false;
      if (!c.ray) {
        const int alpha = cone_alpha(c, w);  // det[w, ll, lr] = det[ll, lr, w]
        inside = alpha >= 0;
        // Strictly inside E_l (off all three faces): a is then a strictly positive
        // combination of w, w_ll, w_lr, so a ∈ int(F_l + F_m) (Case (c)) and the triple is FC.
        strict = alpha > 0 && open(p);
        // A kernel with a tolerance may sort a wrench on a face away from the end runs: it
        // asks the two face orientations of the wrench itself, as the exact test would.
        if constexpr (!kExactSigns)
          strict = strict && k_.orient(c.p_lli, ll, A.il, w) != 0 && k_.orient(c.p_lri, lr, A.il, w) != 0;
      } else {
        // w = α a − β w_l with β > 0 (same direction as −P(w_l)); need α ≥ 0, where the
        // coefficient of w_il in the basis (w_l, w_il) is −α.
        inside = k_.coef_sign(w, ll, A.il) <= 0;
      }
      if (inside) rows.propose_cone(l, m, strict), ++proposed;
    };
    if (!c.wraps) {
      for (std::size_t p = c.lo; p < c.hi; ++p) visit(p);
    } else {
      for (std::size_t p = c.lo; p < v.ang.size(); ++p) visit(p);
      for (std::size_t p = 0; p < c.hi; ++p) visit(p);
    }
  }

  // ---- (c) by halfplane range reporting (docs/engine.md step 5 and "Cost") ----
  // Per anchor, after the arcs' binary searches: if the long arcs (over kShortArc · lg² N
  // positions) add up to at least kBuildFactor · N lg N positions, the wrenches (those of FC
  // partners of i left out) are laid out in angular order with every run of equal direction
  // sorted along a (so that any query's answer on a run is a prefix or a suffix of it), and the
  // two sides of Π_i get a HalfplaneTree each. A long arc's query then costs O(lg² N) per tree
  // piece plus O(lg² N) per wrench reported, and is abandoned for the scan once its work passes
  // kBudgetFactor times the arc's length: never much more than the scan, never more than the
  // bound. Rays and the runs at the arc's ends and on Π_i are binary searches on sorted runs.
  static constexpr std::uint64_t kShortArc = 1, kBuildFactor = 1, kBudgetFactor = 2;

  void cones_tree(const AnchorView<K>& v, const FcPairs<K>& fc, CandidateRows<K>& rows, EngineStats& stats) {
    const Anchor& A = v.A;
    const bool forced = mode_ == CSweepMode::tree;
    const std::size_t N = v.ang.size();
    const std::uint64_t lg = static_cast<std::uint64_t>(std::bit_width(N));
    const std::uint64_t shortest = forced ? 0 : kShortArc * lg * lg;
    arcs_.clear();
    std::uint64_t long_total = 0;
    for (std::uint32_t l = A.i + 1, n = fc.n(); l < n; ++l) {
      if (v.a_span[l] || fc.is_pair(A.i, l)) continue;
      arcs_.emplace_back();
      cone_arc(v, fc, l, arcs_.back());
      const ConeArc& c = arcs_.back();
      if (!c.ray && arc_length(v, c) > shortest) long_total += arc_length(v, c);
    }
    std::uint64_t proposed = 0, scanned = 0;
    if (forced || (long_total > 0 && long_total >= kBuildFactor * N * lg)) {
      build_cone_trees(v, fc, stats);
      ++stats.c_tree_anchors;
      for (const ConeArc& c : arcs_) {
        if (c.ray) {
          hits_.clear();
          run_search(cpos_[c.lo], cpos_[c.hi], false, [&](std::size_t w) { return k_.coef_sign(w, c.ll, A.il) <= 0 ? 0 : -1; });
          report_hits(v, fc, rows, c, proposed, scanned);
          continue;
        }
        const std::size_t len = arc_length(v, c);
        if (len <= shortest) {
          scan_arc(v, fc, rows, c, proposed, scanned);
          continue;
        }
        ++stats.c_tree_queries;
        if (tree_query(v, c, stats, forced ? ~std::uint64_t{0} : kBudgetFactor * len)) {
          report_hits(v, fc, rows, c, proposed, scanned);
        } else {
          ++stats.c_tree_abandoned;
          scan_arc(v, fc, rows, c, proposed, scanned);
        }
      }
    } else {
      for (const ConeArc& c : arcs_) scan_arc(v, fc, rows, c, proposed, scanned);
    }
    stats.proposed[EngineStats::kCone] += proposed;
    stats.wedge_scanned += scanned;
  }

  void report_hits(const AnchorView<K>& v, const FcPairs<K>& fc, CandidateRows<K>& rows, const ConeArc& c, std::uint64_t& proposed, std::uint64_t& scanned) {
    const Anchor& A = v.A;
    for (const auto& [w, strict] : hits_) {
      const std::uint32_t m = contact(w);
      if (m == c.l || fc.is_pair(A.i, m) || fc.is_pair(c.l, m)) continue;
      ++scanned;
      rows.propose_cone(c.l, m, strict != 0), ++proposed;
    }
  }

  // The compact angular order of the anchor (cw_), its runs sorted along a, and the two trees.
  void build_cone_trees(const AnchorView<K>& v, const FcPairs<K>& fc, EngineStats& stats) {
    const Anchor& A = v.A;
    const std::size_t N = v.ang.size();
    cw_.clear();
    cx_.clear();
    cpos_.resize(N + 1);
    std::size_t z0 = 0;  // a wrench off Π_i (sorts the runs on Π_i)
    bool have_z0 = false;
    for (std::size_t p = 0; p < N; ++p) {
      cpos_[p] = static_cast<std::uint32_t>(cw_.size());
      if (v.ang[p].x != 0 && !have_z0) z0 = v.ang_w[p], have_z0 = true;
      if (fc.is_pair(A.i, contact(v.ang_w[p]))) continue;  // (c) never proposes with an FC partner of i
      cw_.push_back(v.ang_w[p]);
      cx_.push_back(static_cast<std::uint32_t>(p));
    }
    cpos_[N] = static_cast<std::uint32_t>(cw_.size());
    // The parts of the angular order: Π_i at angle 0, the upper side, Π_i at π, the lower side.
    std::size_t u0 = 0;
    while (u0 < N && v.ang[u0].half == 0 && v.ang[u0].x == 0) ++u0;
    std::size_t u1 = u0;
    while (u1 < N && v.ang[u1].half == 0) ++u1;
    std::size_t l0 = u1;
    while (l0 < N && v.ang[l0].x == 0) ++l0;
    parts_ = {0, u0, u1, l0, N};
    // Runs of equal direction, each sorted by λ/μ for w = λ a + μ d (d its direction): off Π_i
    // by h · det[w1, w2, n1] > 0 (h = +1 above, −1 below: "up" in the chart of the side), on
    // Π_i by det[w1, w2, z0] > 0. Either way every query's answer on a run is a prefix or a suffix.
    // n1: the wrench the angular order starts from (w_ir, or for an anchor without a frame the
    // first later wrench off the line of a, whose run is at angle 0: v.ang[0]); "Π_i" is the plane
    // through a and n1 (the split of the angular order).
    const std::size_t n1 = A.frame ? A.ir : v.ang_w[0];
    const std::size_t M = cw_.size();
    run_last_.assign(M, 0);
    std::uint64_t work = 0;
    for (std::size_t t = 0; t < M;) {
      const Ang& e0 = v.ang[cx_[t]];
      std::size_t te = t + 1;
      while (te < M && v.ang[cx_[te]].half == e0.half && k_.orient(e0.pa, A.il, e0.w, cw_[te]) == 0) ++te;
      work += te - t;
      if (te - t > 1) {
        if (e0.x != 0) {
          const int h = e0.x > 0 ? 1 : -1;
          kernel_sort<K>(cw_.begin() + t, cw_.begin() + te,
                         [&](std::uint32_t w1, std::uint32_t w2) { return h * k_.orient(w1, w2, n1) > 0; });
        } else if (have_z0) {
          kernel_sort<K>(cw_.begin() + t, cw_.begin() + te,
                         [&](std::uint32_t w1, std::uint32_t w2) { return k_.orient(w1, w2, z0) > 0; });
        }
      }
      run_last_[te - 1] = 1;
      t = te;
    }
    upper_.build(k_, cw_.data() + cpos_[u0], run_last_.data() + cpos_[u0], cpos_[u1] - cpos_[u0], work);
    lower_.build(k_, cw_.data() + cpos_[l0], run_last_.data() + cpos_[l0], cpos_[N] - cpos_[l0], work);
    stats.c_tree_work += work;
  }

  // The compact indices [ta, tb) of one run (or part of one) whose f ≥ 0, into hits_ (strict:
  // open and f > 0). f is linear in λ/μ along the run (or monotone, for a ray's coefficient), so
  // they are a prefix or a suffix: the two ends and a binary search.
  template <class F>
  void run_search(std::size_t ta, std::size_t tb, bool open, F&& f) {
    if (ta >= tb) return;
    const int f0 = f(cw_[ta]), f1 = f(cw_[tb - 1]);
    std::size_t from = ta, to = tb;
    if (f0 < 0 && f1 < 0) return;
    if (f0 >= 0 && f1 < 0) {  // a prefix: the first index with f < 0
      std::size_t lo = ta + 1, hi = tb - 1;
      while (lo < hi) {
        const std::size_t mid = (lo + hi) / 2;
        if (f(cw_[mid]) >= 0) lo = mid + 1; else hi = mid;
      }
      to = lo;
    } else if (f0 < 0) {  // a suffix: the first index with f ≥ 0
      std::size_t lo = ta + 1, hi = tb - 1;
      while (lo < hi) {
        const std::size_t mid = (lo + hi) / 2;
        if (f(cw_[mid]) < 0) lo = mid + 1; else hi = mid;
      }
      from = lo;
    }
    for (std::size_t t = from; t < to; ++t) {
      const int v = t == ta ? f0 : t + 1 == tb ? f1 : f(cw_[t]);
      hits_.push_back({cw_[t], static_cast<std::uint8_t>(open && v > 0)});
    }
  }

  // One non-ray arc through the structure: into hits_; false if abandoned (work over budget).
  bool tree_query(const AnchorView<K>& v, const ConeArc& c, EngineStats& stats, std::uint64_t budget) {
    hits_.clear();
    std::uint64_t work = 0;
    auto alpha = [&](std::size_t w) { return cone_alpha(c, w); };
    // The open arc's positions [a, b) (no wrap), part by part.
    auto piece = [&](std::size_t a, std::size_t b) {
      for (int part = 0; part < 4; ++part) {
        const std::size_t x = std::max(a, parts_[part]), y = std::min(b, parts_[part + 1]);
        if (x >= y) continue;
        if (part == 0 || part == 2) {  // a run on Π_i
          run_search(cpos_[x], cpos_[y], true, alpha);
          continue;
        }
        // The side's chart: P = −w_s (left end) or −w_e (right end), whichever projects into it.
        const int side = part == 1 ? -1 : 1;  // raw side of w_s / w_e when −w_s / −w_e is on this side
        const HalfplaneTree<K>& tree = part == 1 ? upper_ : lower_;
        const std::uint32_t base = cpos_[parts_[part]], ql = cpos_[x] - base, qh = cpos_[y] - base;
        auto report = [&](std::uint32_t t, int al) {
          hits_.push_back({cw_[base + t], static_cast<std::uint8_t>(al > 0)});
        };
        bool ok;
        if (v.raw_side[c.s] == side)
          ok = tree.query(k_, ql, qh, c.s, true, true, alpha, report, work, budget);
        else if (v.raw_side[c.e] == side)
          ok = tree.query(k_, ql, qh, c.e, true, false, alpha, report, work, budget);
        else {  // not reached (an arc shorter than π has an end on each side it meets); scanned
          for (std::size_t t = cpos_[x]; t < cpos_[y]; ++t) {
            ++work;
            if (const int al = alpha(cw_[t]); al >= 0) hits_.push_back({cw_[t], static_cast<std::uint8_t>(al > 0)});
          }
          ok = work <= budget;
        }
        if (!ok) return false;
      }
      return true;
    };
    bool ok = c.wraps ? piece(c.lo_open, v.ang.size()) && piece(0, c.hi_open) : piece(c.lo_open, c.hi_open);
    stats.c_tree_work += work;
    if (!ok) return false;
    // The end runs, on the faces through a: inside at most weakly.
    run_search(cpos_[c.lo], cpos_[c.lo_open], false, alpha);
    run_search(cpos_[c.hi_open], cpos_[c.hi], false, alpha);
    return true;
  }

  const K& k_;
  CSweepMode mode_ = CSweepMode::adaptive;
  // (c) by halfplane range reporting (cones_tree)
  std::vector<ConeArc> arcs_;
  std::vector<std::pair<std::uint32_t, std::uint8_t>> hits_;  // (wrench, strictly inside)
  std::vector<std::uint32_t> cw_, cx_, cpos_;  // compact angular order, its v.ang positions, v.ang → compact
  std::vector<std::uint8_t> run_last_;
  std::array<std::size_t, 5> parts_{};  // Π_i at 0, upper side, Π_i at π, lower side
  HalfplaneTree<K> upper_, lower_;
};

template <EngineKernel K>
void CaseCCones<K>::run(const AnchorView<K>& v, const FcPairs<K>& fc, CandidateRows<K>& rows, EngineStats& stats) {
  const Anchor& A = v.A;
  if (v.ang.empty()) return;
  // Every later wrench on "Π_i" (the plane of a and n1, which holds the anchor's wrenches):
  // then all six wrenches of any {i, l, m} lie in one plane, no such triple is FC, and (c) has
  // nothing to propose. (Not a shortcut only: the structure sorts the runs on Π_i by a wrench
  // off it, and there is none.)
  if (std::none_of(v.ang.begin(), v.ang.end(), [](const Ang& e) { return e.x != 0; })) return;
  if constexpr (kExactSigns) {
    if (mode_ != CSweepMode::scan) return cones_tree(v, fc, rows, stats);
  }
  std::uint64_t proposed = 0, scanned = 0;
  for (std::uint32_t l = A.i + 1, n = fc.n(); l < n; ++l) {
    if (v.a_span[l] || fc.is_pair(A.i, l)) continue;  // (b) or an FC pair: every {i, l, m} is decided there
    note_condition(k_, Condition::kCaseC, 1, A.i, l, l, l);
    ConeArc c;
    cone_arc(v, fc, l, c);
    scan_arc(v, fc, rows, c, proposed, scanned);
  }
  note_condition_end(k_);
  stats.proposed[EngineStats::kCone] += proposed;
  stats.wedge_scanned += scanned;
}

}  // namespace exactgrasp
