// The diff of a reported grasp set against the exact truth, with an explanation per difference.
//
// Scale: the truth is held as a sorted array of packed grasps (8 bytes each) or, when that is
// smaller, a bitset over all C(n, arity) grasps; the reported grasps are streamed through
// Verification::add (one lookup each) and never stored, except the extras (reported but not FC)
// with their lines. Explanations are computed only for differences, on demand.
#pragma once
#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <unordered_map>
#include <vector>

#include "exactgrasp/exact/certificate.hpp"
#include "exactgrasp/exact/contact.hpp"

namespace exactgrasp {

// ---- The truth ----------------------------------------------------------------------------

// The exact set of FC grasps of one arity (3: triples, 2: pairs) of a contact set.
class TruthSet {
 public:
  static constexpr std::uint64_t npos = ~std::uint64_t{0};
  TruthSet(std::size_t contacts, std::size_t arity);

  std::size_t arity() const { return arity_; }
  std::size_t contacts() const { return n_; }
  std::uint64_t size() const { return size_; }
  bool dense() const { return dense_; }
  // Slots number the members 0 .. slots()-1 (dense: by rank among all grasps; sparse: by position).
  std::uint64_t slots() const { return dense_ ? universe_ : keys_.size(); }
  // The slot of a grasp (ascending indices, each < contacts()), or npos if it is not FC.
  std::uint64_t find(const std::uint32_t* g) const;
  // Members in lexicographic order: f(grasp, slot).
  template <class F>
  void for_each(F&& f) const;
  // The grasp in slot s (which must be a member).
  void grasp_at(std::uint64_t slot, std::uint32_t* out) const;
  std::size_t memory_bytes() const { return keys_.capacity() * 8 + bits_.capacity() * 8; }

  // Building: members in increasing lexicographic order.
  void push(const std::uint32_t* g);
  void finish();

  std::uint64_t rank(const std::uint32_t* g) const;  // lexicographic rank among all grasps
  void unrank(std::uint64_t r, std::uint32_t* out) const;
  std::uint64_t key(const std::uint32_t* g) const;  // packed, 21 bits per index
  void unkey(std::uint64_t k, std::uint32_t* out) const;

 private:
  void go_dense();
  std::size_t n_, arity_;
  std::uint64_t universe_ = 0, size_ = 0;
  bool dense_ = false;
  std::vector<std::uint64_t> keys_;     // sparse: sorted packed members
  std::vector<std::uint64_t> offsets_;  // sparse: first slot of each first index (n+1)
  std::vector<std::uint64_t> bits_;     // dense: membership by rank
  std::vector<std::uint64_t> base1_, pbase_;  // rank tables
};

// THE truth computation: every FC grasp of `arity` contacts (3 or 2). Today the filtered
// brute-force oracle (for_each_fc_triple / fc_pairs); the output-sensitive exact engine replaces
// it here, behind the same call. Contact sets of 2^21 contacts or more are rejected
// (std::length_error).
TruthSet compute_truth(const ContactSet& set, std::size_t arity);

// ---- Explanations -------------------------------------------------------------------------

// Why the exact truth says what it says about one grasp, in terms a user can act on.
struct GraspExplanation {
  Grasp grasp;
  bool fc = false;
  // Signed margin d = min over directions v (max-norm 1) of max over the grasp's boundary
  // wrenches w of -v.w/|w|_1 (|w|_1 = |f_x|+|f_y|+|tau|): d > 0 iff FC (every direction is
  // opposed by some wrench by at least d); d = 0 on the force-closure boundary; d < 0: some
  // direction v has v.w/|w|_1 >= -d for every wrench (strictly separated). Exact.
  Q margin;
  Wrench direction;   // a v attaining d (FC: the weakest direction; not FC: a best separating normal)
  std::string key;    // summary key: rank-deficient, on-boundary, near-boundary, not-fc, fc-zero, ...
  std::string reason; // one short sentence for the key
  std::vector<std::string> details;  // further lines (exact zeros, the plane and its wrenches, ...)
  // The thesis-algorithm case conditions sitting exactly on their boundary, or holding only
  // through an exact equality (exact/explain.hpp boundary_notes; triples only; at most 4 + "...").
  std::vector<std::string> conditions;
  // Witness, for pictures: wrench positions 0..2|grasp|-1 (2k: left edge of grasp[k], 2k+1 right).
  std::optional<Wrench> plane;                 // not FC: the separating plane's normal (certificate)
  std::vector<std::size_t> on_plane;           // wrenches with plane.w = 0
  std::vector<std::array<std::size_t, 3>> zero_dets;   // det[w_a, w_b, w_c] = 0 exactly
  std::vector<std::array<std::size_t, 2>> parallel;    // w_a x w_b = 0 exactly
};

// Below this |margin| a difference is "near the boundary" (what rounding and tolerances miss).
inline const Q& near_boundary_margin() {
  static const Q q(1, 1000000000);  // 1e-9
  return q;
}

// `index_base` (0 or 1) is how contacts are numbered in the texts (reason, details, conditions:
// "w_3l", "contact 3"); the grasp and the witness positions stay 0-based indices.
GraspExplanation explain_grasp(const ContactSet& set, const Grasp& grasp, unsigned index_base = 0);
Q grasp_margin(const ContactSet& set, const Grasp& grasp, Wrench* direction = nullptr);

// How the margin LP was solved: its vertex candidates (about 500 for a triple), and how many of
// them the exact pass evaluated (those the interval pass could not rule out as the minimum).
struct MarginStats {
  std::size_t candidates = 0, exact = 0;
};
// grasp_margin with its statistics; `exhaustive`: evaluate every candidate exactly (no interval
// pass), the reference the filtered answer must equal (tests).
Q grasp_margin_stats(const ContactSet& set, const Grasp& grasp, Wrench* direction, MarginStats* stats,
                     bool exhaustive = false);

// Wrench names in the theory's notation: position 2k is w_{g_k l}, 2k+1 is w_{g_k r} (contact
// numbers shifted by index_base).
std::string wrench_name(const Grasp& grasp, std::size_t position, unsigned index_base = 0);
// Contact numbers in a text written with 0-based indices ("w_3l", "anchor 3", "contact 3",
// "contacts 3 and 4"), shifted by index_base: for the thesis-condition notes of exact/explain.hpp.
std::string shift_contact_numbers(const std::string& text, unsigned index_base);

// ---- Tolerance band ------------------------------------------------------------------------

// Which differences a floating-point implementation is allowed (verify --tolerate-margin EPS,
// --tolerate-zero): a difference whose exact margin m has 0 < |m| <= band is tolerated; m = 0
// exactly only if `zero`. Exact comparison (band is a rational).
struct MarginTolerance {
  std::optional<Q> band;
  bool zero = false;
  bool active() const { return band.has_value() || zero; }
  bool tolerates(const Q& margin) const;
  // "|margin| <= 1/1000000000 (--tolerate-margin), 0 excluded" etc., for reports.
  std::string describe() const;
};

// Kept for callers of the first version: the explanation lines of a grasp that is not / is FC.
std::vector<std::string> explain_not_fc(const ContactSet& set, const Grasp& grasp);
std::vector<std::string> explain_fc(const ContactSet& set, const Grasp& grasp);
// The explanation as indented lines (without the indent): "reason KEY: TEXT", "margin ...", the
// details, then (if `conditions`) "condition ..." lines.
std::vector<std::string> explanation_lines(const GraspExplanation& e, bool conditions = true);

// ---- Streaming verification ---------------------------------------------------------------

struct VerifyCounts {
  // missing and extra exclude tolerated differences; with subset mode missing is 0 and the FC
  // grasps not listed are `unlisted`.
  std::uint64_t missing = 0, extra = 0, agree = 0;
  std::uint64_t tolerated_missing = 0, tolerated_extra = 0;
  std::uint64_t unlisted = 0;
  std::uint64_t reported = 0;          // grasp lines read
  std::uint64_t duplicate_lines = 0;   // lines repeating a grasp listed before
  std::uint64_t duplicate_grasps = 0;  // distinct grasps listed more than once
};

class Verification {
 public:
  // Computes the truth (compute_truth). `max_detailed_duplicates` bounds the duplicates whose
  // lines are kept.
  Verification(const ContactSet& set, std::size_t arity, std::size_t max_detailed_duplicates = 1000);

  const ContactSet& set() const { return *set_; }
  std::size_t arity() const { return arity_; }
  const TruthSet& truth() const { return truth_; }

  // Before the first add(): soundness only (a top-k list): FC grasps not listed are counted as
  // `unlisted`, not as differences.
  void set_subset(bool subset) { subset_ = subset; }
  bool subset() const { return subset_; }
  // Before the first add(): keep the line of every first listing of an FC grasp while reading
  // (16 bytes per such line), so the lines of duplicates are known after one pass (a stream that
  // cannot be read twice). Without it, duplicates need the second pass below.
  void set_one_pass(bool one_pass) { one_pass_ = one_pass; }

  // One reported grasp: `arity` ascending indices < set().size(), and its line.
  void add(const std::uint32_t* g, std::uint64_t line);
  // After the last add(): sorts the extras and counts.
  void finish();
  const VerifyCounts& counts() const { return counts_; }

  // After finish(): the exact margin of every difference is compared with the band; tolerated
  // ones leave counts().missing/extra for tolerated_missing/extra. Exact (grasp_margin).
  void apply_tolerance(const MarginTolerance& tolerance);
  const MarginTolerance& tolerance() const { return tolerance_; }
  // Whether a difference (ascending indices) was tolerated.
  bool tolerated(const std::uint32_t* g) const;

  // Duplicates of FC grasps are found when repeated, but their first line is not kept: a second
  // pass calling note_line() for every grasp fills it in (needed only if this returns true; never
  // in one-pass mode).
  bool wants_second_pass() const { return !one_pass_ && !dup_lines_.empty(); }
  void note_line(const std::uint32_t* g, std::uint64_t line);

  struct Duplicate {
    Grasp grasp;
    std::uint64_t times = 0;            // how often listed
    std::vector<std::uint64_t> lines;   // the first kDuplicateLines lines, ascending
  };
  static constexpr std::size_t kDuplicateLines = 20;
  // Duplicates in grasp order (at most max_detailed_duplicates() FC grasps and as many others;
  // counts() has them all: reports say how many were left out).
  std::vector<Duplicate> duplicates() const;
  std::size_t max_detailed_duplicates() const { return max_dups_; }

  // Every difference in grasp order: f(grasp, missing, line) (line: where an extra was first
  // listed; 0 for a missing grasp). Subset mode: extras only. Tolerated ones included (ask
  // tolerated()).
  template <class F>
  void for_each_difference(F&& f) const;
  // Every grasp of truth ∪ reported in grasp order: f(grasp) (for certificates).
  template <class F>
  void for_each_grasp(F&& f) const;

 private:
  const ContactSet* set_;
  std::size_t arity_;
  TruthSet truth_;
  std::vector<std::uint64_t> seen_;      // bitset over truth slots: reported at least once
  std::vector<std::uint64_t> dup_bits_;  // bitset over truth slots: reported twice (lazy)
  struct Extra {
    std::uint64_t key, line;
  };
  std::vector<Extra> extras_;        // sorted by (key, line) after finish(); repeats kept
  std::size_t max_dups_;
  std::unordered_map<std::uint64_t, std::vector<std::uint64_t>> dup_lines_;  // FC duplicates
  std::unordered_map<std::uint64_t, std::uint64_t> dup_times_;
  VerifyCounts counts_;
  bool finished_ = false;
  bool subset_ = false, one_pass_ = false;
  std::vector<std::pair<std::uint64_t, std::uint64_t>> first_lines_;  // one-pass: (slot, line)
  MarginTolerance tolerance_;
  std::vector<std::uint64_t> tolerated_;  // keys of tolerated differences, ascending
};

// ---- The first version's in-memory API (used by the demo and small callers) -----------------

struct ReportedGrasp {
  Grasp grasp;           // contact indices (any order)
  std::size_t line = 0;  // where the report listed it
};

struct Difference {
  Grasp grasp;
  bool missing = false;              // FC but not reported (else: reported but not FC)
  std::vector<std::string> reasons;  // explanation_lines (the first max_explained only)
};

struct VerifyReport {
  std::size_t missing = 0, extra = 0, agree = 0;
  std::vector<Difference> differences;  // sorted by grasp
  struct Duplicate {
    Grasp grasp;
    std::vector<std::size_t> lines;
  };
  std::vector<Duplicate> duplicates;
};

// Compares `reported` (grasps of `arity` contacts: 3, or 2 for pairs) with the exact FC set.
VerifyReport verify_grasps(const ContactSet& set, const std::vector<ReportedGrasp>& reported,
                           std::size_t arity, std::size_t max_explained = 1000);

// ---- Templates ------------------------------------------------------------------------------

template <class F>
void TruthSet::for_each(F&& f) const {
  std::uint32_t g[3];
  if (dense_) {
    for (std::size_t w = 0; w < bits_.size(); ++w) {
      std::uint64_t word = bits_[w];
      while (word) {
        const std::uint64_t r = w * 64 + static_cast<std::uint64_t>(__builtin_ctzll(word));
        word &= word - 1;
        unrank(r, g);
        f(static_cast<const std::uint32_t*>(g), r);
      }
    }
  } else {
    for (std::uint64_t s = 0; s < keys_.size(); ++s) {
      unkey(keys_[s], g);
      f(static_cast<const std::uint32_t*>(g), s);
    }
  }
}

template <class F>
void Verification::for_each_difference(F&& f) const {
  std::size_t e = 0;
  std::uint32_t x[3];
  const auto flush_extras_below = [&](std::uint64_t key) {
    while (e < extras_.size() && extras_[e].key < key) {
      truth_.unkey(extras_[e].key, x);
      f(static_cast<const std::uint32_t*>(x), false, extras_[e].line);
      const std::uint64_t k = extras_[e].key;
      while (e < extras_.size() && extras_[e].key == k) ++e;
    }
  };
  if (!subset_)
    truth_.for_each([&](const std::uint32_t* g, std::uint64_t slot) {
      if (seen_[slot / 64] >> (slot % 64) & 1) return;
      flush_extras_below(truth_.key(g));
      f(g, true, std::uint64_t{0});
    });
  flush_extras_below(~std::uint64_t{0});
}

template <class F>
void Verification::for_each_grasp(F&& f) const {
  std::size_t e = 0;
  std::uint32_t x[3];
  const auto flush_extras_below = [&](std::uint64_t key) {
    while (e < extras_.size() && extras_[e].key < key) {
      truth_.unkey(extras_[e].key, x);
      f(static_cast<const std::uint32_t*>(x));
      const std::uint64_t k = extras_[e].key;
      while (e < extras_.size() && extras_[e].key == k) ++e;
    }
  };
  truth_.for_each([&](const std::uint32_t* g, std::uint64_t) {
    flush_extras_below(truth_.key(g));
    f(g);
  });
  flush_extras_below(~std::uint64_t{0});
}

}  // namespace exactgrasp
