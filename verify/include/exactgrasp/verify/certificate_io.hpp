// Certificates as JSON lines (docs/formats.md), written and read exactly.
#pragma once
#include <string>
#include <string_view>
#include <vector>

#include "exactgrasp/exact/certificate.hpp"
#include "exactgrasp/exact/error.hpp"

namespace exactgrasp {

// One line, without the trailing newline; rationals are written as strings.
std::string certificate_json_line(const Certificate& cert);

// Every certificate of a JSON-lines text (blank lines ignored). Each line is checked for its
// shape only (keys, types, numbers, index ranges against n_contacts); whether the proof holds is
// check_certificate's job. InputError names file, line, column and field.
std::vector<Certificate> read_certificates(std::string_view text, const std::string& name,
                                           std::size_t n_contacts);

}  // namespace exactgrasp
