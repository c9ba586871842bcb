// The grasp-list and tolerance options shared by verify, certify, margin, draw and fuzz --against
// (defined in cmd_verify.cpp): one indexing choice and one CSV description for input and output.
#pragma once
#include "cli.hpp"
#include "exactgrasp/exact/contact.hpp"
#include "exactgrasp/verify/report_reader.hpp"
#include "exactgrasp/verify/verify.hpp"

namespace exactgrasp::cli {

// --header, --one-based, --ids, --columns LIST.
void declare_grasp_format(Args& args);
// The format those options describe (UsageError on contradictions: --ids with --one-based).
ReportFormat grasp_format(const Args& args, const ContactSet& set, std::size_t arity);
// --tolerate-margin EPS (an exact rational >= 0) and --tolerate-zero.
MarginTolerance tolerance_options(const Args& args);

}  // namespace exactgrasp::cli
