// JSON whose numbers keep their written text, so that 0.1 is read as 1/10 (docs/formats.md).
#pragma once
#include <string_view>

#include <nlohmann/json.hpp>

#include "exactgrasp/exact/error.hpp"
#include "exactgrasp/exact/rational.hpp"

namespace exactgrasp {

// Parses one JSON document. Every non-integer number (and every integer too large for 64 bits)
// becomes a JSON string holding its text exactly as written. Syntax errors and duplicate keys are
// InputErrors at the line and column of the fault (`where.line` is added to, for documents that
// are one line of a larger file).
nlohmann::json parse_json_exact(std::string_view text, const Where& where);

// A rational from a JSON value: a string in the number syntax, or an integer.
Q json_rational(const nlohmann::json& v, const Where& where);

// 1-based line and column of byte `offset` in `text`.
std::pair<std::size_t, std::size_t> line_column(std::string_view text, std::size_t offset);

}  // namespace exactgrasp
