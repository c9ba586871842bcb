// The quality options shared by quality, enumerate --top/--min-quality (defined in cmd_quality.cpp):
// the metric and its parameters of docs/quality.md.
#pragma once
#include <string>

#include "cli.hpp"
#include "exactgrasp/exact/quality.hpp"

namespace exactgrasp::cli {

// --metric L1|Linf (named `metric_option`: enumerate's is --quality), --center X Y,
// --torque-scale R|max-radius, --torque-scaling S, --normalise normal|edge|none, --digits D.
void declare_quality_options(Args& args, const std::string& metric_option = "--metric");
// The parameters those options give (UsageError on a bad value or a contradiction).
QualityParams quality_options(const Args& args, const std::string& metric_option = "--metric");
// Whether any of those options is given.
bool has_quality_options(const Args& args, const std::string& metric_option = "--metric");

}  // namespace exactgrasp::cli
