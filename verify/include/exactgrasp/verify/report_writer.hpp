// The outputs of `exactgrasp verify`: the text report (grammar in docs/formats.md), the JSON
// report, and certificates for every grasp of truth ∪ reported. All streamed: nothing but the
// current difference is held.
#pragma once
#include <cstddef>
#include <functional>
#include <iosfwd>
#include <map>
#include <string>
#include <vector>

#include "exactgrasp/verify/verify.hpp"

namespace exactgrasp {

// A grasp as listed (for --margins: the list in its own order).
struct ListedGrasp {
  Grasp grasp;             // ascending 0-based indices
  std::uint64_t line = 0;
};

struct ReportOptions {
  std::size_t max_explained = 1000;  // differences explained; the rest are listed and counted
  std::string contacts_name, grasps_name;  // for the JSON report
  unsigned index_base = 0;           // how contacts are numbered in every output (--one-based: 1)
  bool conditions = false;           // text: the thesis case-condition lines (--conditions)
  const std::vector<ListedGrasp>* margins = nullptr;  // --margins: these, in list order
  const std::string* quality = nullptr;  // --quality-column: the JSON report's "quality" object (quality_check_json)
};

// Tally of explained differences by reason key, for the summary.
struct ReasonSummary {
  struct Entry {
    std::string reason;
    std::uint64_t count = 0;
  };
  std::map<std::string, Entry> missing, extra;
  std::map<std::string, Entry> tolerated_missing, tolerated_extra;  // within the tolerance band
  std::uint64_t unexplained = 0;
  void add(const GraspExplanation& e, bool missing, bool tolerated = false);
};

// Called once per explained difference (real ones first, then tolerated ones, each in grasp
// order), e.g. to draw it; Verification::tolerated(e.grasp.data()) tells the tolerated ones.
using ExplainedHook = std::function<void(const GraspExplanation&, bool missing)>;

// The differences in report order: f(grasp, missing, line, tolerated) for the real ones in grasp
// order, then the tolerated ones in grasp order.
void for_each_reported_difference(const Verification& v,
                                  const std::function<void(const std::uint32_t*, bool, std::uint64_t, bool)>& f);

// Text report (docs/formats.md "verify" plus docs/formats.md): the counts line, each difference
// with its indented explanation, the duplicates, the summary. Returns the summary.
ReasonSummary write_text_report(std::ostream& os, const Verification& v, const ReportOptions& opt,
                                const ExplainedHook& hook = {});
// The same content as one JSON document (docs/formats.md "verify --json").
ReasonSummary write_json_report(std::ostream& os, const Verification& v, const ReportOptions& opt,
                                const ExplainedHook& hook = {});
// The "ranking" sentence of --margins: whether the listed margins never increase down the list.
std::string ranking_text(const std::vector<Q>& margins, const std::vector<ListedGrasp>& listed);
// One certificate line (docs/formats.md) per grasp of truth ∪ reported, in grasp order.
std::uint64_t write_certificates(std::ostream& os, const Verification& v);

}  // namespace exactgrasp
