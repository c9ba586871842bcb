// Checking quality certificates (docs/formats.md "Quality certificates"): every line of a
// `certify --quality` file through the standalone checker's core (proofcheck/quality_core.c), with
// the parameters and the claim on eps² given by the user, never read from the file. Used by
// `exactgrasp check --quality` and the Python check_quality().
#pragma once
#include <cstddef>
#include <string>
#include <utility>
#include <vector>

#include "exactgrasp/exact/quality.hpp"

namespace exactgrasp {

// The claim on eps²: = Q, >= Q, <= Q.
enum class EpsClaim { Equal, AtLeast, AtMost };

struct QualityCertificateCheck {
  bool refused = false;        // the header is for other parameters (or the other arity): nothing checked
  std::string header;          // the file's header line
  std::string expected_header; // the header the user's parameters give
  std::size_t lines = 0, fails = 0;
  std::vector<std::pair<std::size_t, std::string>> failures;  // (line number, reason), the first 100
  std::string about;           // "L1 eps^2 >= 1/14 (center (0, 0), ...) of triples of N contacts, sha256 HEX"
  bool ok() const { return !refused && lines > 0 && fails == 0; }
};

// Checks `text` (the file `path`) for grasps of `arity` (2 or 3) contacts of `set`. InputError
// (naming path, line and field) on a malformed line, a line whose wrenches are irrational, or
// parameters the core cannot use (max-radius irrational: `contacts_path` is named).
QualityCertificateCheck check_quality_certificates(const ContactSet& set, std::size_t arity, const QualityParams& params,
                                                   EpsClaim claim, const Q& value, const std::string& text,
                                                   const std::string& path, const std::string& contacts_path);

}  // namespace exactgrasp
