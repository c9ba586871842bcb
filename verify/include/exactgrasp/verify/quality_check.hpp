// verify --quality-column: a planner's reported quality values against the exact Ferrari–Canny
// epsilon (docs/quality.md): the grasps off by more than a tolerance, and the ranking's inversions
// against the exact order (Kendall distance, exact ties apart).
#pragma once
#include <cstdint>
#include <string>
#include <vector>

#include "exactgrasp/exact/quality.hpp"

namespace exactgrasp {

// One listed grasp with the value the planner reported for it.
struct ReportedQuality {
  Grasp grasp;
  std::size_t line = 0;
  Q reported;
};

struct QualityCheckRow {
  ReportedQuality listed;
  Quality exact;
  bool off = false;  // |reported − eps| > tolerance, decided exactly
  std::size_t rank = 0;  // how many distinct exact eps of the list are below this one (ties share it)
};

struct QualityCheck {
  std::vector<QualityCheckRow> rows;  // in list order
  std::uint64_t off = 0;
  // Pairs of listed grasps (distinct lines): with eps_a < eps_b exactly but reported_a > reported_b
  // (inversions: the Kendall distance); with eps_a = eps_b exactly (exact ties, never inversions);
  // with reported_a = reported_b but eps_a ≠ eps_b (reported ties, not inversions either).
  std::uint64_t pairs = 0, inversions = 0, exact_ties = 0, reported_ties = 0;
};

// |r − eps| > tolerance, exactly (tolerance >= 0).
bool quality_off(const ExactEps& eps, const Q& reported, const Q& tolerance);

// The exact eps of every listed grasp, the ones off by more than `tolerance`, and the Kendall
// counts (O(P log P) exact comparisons: sorted by exact eps, inversions counted by merge sort).
QualityCheck check_quality(const ContactSet& set, std::vector<ReportedQuality> listed, const QualityParams& params,
                           const Q& tolerance);

// The text section of verify's report (docs/formats.md "verify --quality-column").
std::string quality_check_text(const QualityCheck& c, const QualityParams& params, const Q& tolerance,
                               unsigned index_base);

// The text report's "exact" field of a row: eps when it is rational, else "in [LOWER, UPPER]".
std::string quality_exact_text(const Quality& q, const QualityParams& params);

// The same section as the "quality" object of the JSON report (docs/formats.md "verify
// --quality-column"): the metric and its parameters, the counts, and one entry per listed grasp.
std::string quality_check_json(const QualityCheck& c, const QualityParams& params, const Q& tolerance,
                               unsigned index_base, const std::string& column);

}  // namespace exactgrasp
