// The outputs of `exactgrasp verify`: the text report (grammar in docs/formats.md), the JSON
// report, and certificates for every grasp of truth ∪ reported. All streamed: nothing but the
// current difference is held.
#pragma once
#include <cstddef>
#include <functional>
#include <iosfwd>
#include <map>
#include <string>

#include "exactgrasp/verify/verify.hpp"

namespace exactgrasp {

struct ReportOptions {
  std::size_t max_explained = 1000;  // differences explained; the rest are listed and counted
  std::string contacts_name, grasps_name;  // for the JSON report
};

// Tally of explained differences by reason key, for the summary.
struct ReasonSummary {
  struct Entry {
    std::string reason;
    std::uint64_t count = 0;
  };
  std::map<std::string, Entry> missing, extra;
  std::uint64_t unexplained = 0;
  void add(const GraspExplanation& e, bool missing);
};

// Called once per explained difference (in grasp order), e.g. to draw it.
using ExplainedHook = std::function<void(const GraspExplanation&, bool missing)>;

// Text report (spec/formats.md "verify" plus docs/formats.md): the counts line, each difference
// with its indented explanation, the duplicates, the summary. Returns the summary.
ReasonSummary write_text_report(std::ostream& os, const Verification& v, const ReportOptions& opt,
                                const ExplainedHook& hook = {});
// The same content as one JSON document (docs/formats.md "verify --json").
ReasonSummary write_json_report(std::ostream& os, const Verification& v, const ReportOptions& opt,
                                const ExplainedHook& hook = {});
// One certificate line (spec/formats.md) per grasp of truth ∪ reported, in grasp order.
std::uint64_t write_certificates(std::ostream& os, const Verification& v);

}  // namespace exactgrasp
