#include "exactgrasp/exact/conditions_stats.hpp"

#include <cstdio>

namespace exactgrasp {

const char* name(Prim p) {
  switch (p) {
    case Prim::det3: return "det3";
    case Prim::dot3: return "dot3";
    case Prim::cross_zero: return "cross_zero";
    case Prim::orient_A: return "orient_A";
    case Prim::orient_B: return "orient_B";
    case Prim::alpha_cmp: return "alpha_cmp";
    case Prim::alpha_sum: return "alpha_sum_pi";
    case Prim::beta_cmp: return "beta_cmp";
    case Prim::beta_sum: return "beta_sum_pi";
    case Prim::count_: break;
  }
  return "?";
}

const char* name(CaseKind k) {
  switch (k) {
    case CaseKind::FanCrossing: return "FanCrossing";
    case CaseKind::CaseB1i: return "CaseB1i";
    case CaseKind::CaseB1ii: return "CaseB1ii";
    case CaseKind::CaseB2ii: return "CaseB2ii";
    case CaseKind::CaseB2iii: return "CaseB2iii";
    case CaseKind::CaseC: return "CaseC";
    case CaseKind::count_: break;
  }
  return "?";
}

const char* label(CaseKind k) {
  switch (k) {
    case CaseKind::FanCrossing: return "(a)";
    case CaseKind::CaseB1i: return "b1-i";
    case CaseKind::CaseB1ii: return "b1-ii";
    case CaseKind::CaseB2ii: return "b2-ii";
    case CaseKind::CaseB2iii: return "b2-iii";
    case CaseKind::CaseC: return "(c)";
    case CaseKind::count_: break;
  }
  return "?";
}

std::string PredicateStats::to_text() const {
  std::string out;
  char line[160];
  for (std::size_t k = 0; k < kPrims; ++k) {
    if (calls[k] == 0) continue;
    std::snprintf(line, sizeof line, "predicate %-12s calls %12llu exact %10llu (%.3f%%)\n",
                  name(static_cast<Prim>(k)), static_cast<unsigned long long>(calls[k]),
                  static_cast<unsigned long long>(exact[k]),
                  100.0 * static_cast<double>(exact[k]) / static_cast<double>(calls[k]));
    out += line;
  }
  for (std::size_t k = 0; k < kCases; ++k) {
    if (evaluated[k] == 0) continue;
    std::snprintf(line, sizeof line, "condition %-11s evaluated %10llu held %10llu\n",
                  name(static_cast<CaseKind>(k)), static_cast<unsigned long long>(evaluated[k]),
                  static_cast<unsigned long long>(held[k]));
    out += line;
  }
  return out;
}

PredicateStats& predicate_stats() {
  thread_local PredicateStats stats;
  return stats;
}

}  // namespace exactgrasp
