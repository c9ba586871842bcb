// The readers' shared pieces (reader.cpp: numbers, files, plain text; reader_json.cpp: JSON).
#pragma once
#include <algorithm>
#include <cstddef>
#include <string>
#include <string_view>
#include <utility>

#include "exactgrasp/exact/contact.hpp"

namespace exactgrasp::reader_detail {


inline bool is_digit(char c) { return c >= '0' && c <= '9'; }
inline bool is_continuation(char c) { return (static_cast<unsigned char>(c) & 0xC0U) == 0x80U; }

inline bool has_bom(std::string_view s) {
  return s.size() >= 3 && static_cast<unsigned char>(s[0]) == 0xEF &&
         static_cast<unsigned char>(s[1]) == 0xBB && static_cast<unsigned char>(s[2]) == 0xBF;
}

// Line/column of byte offsets that only move forward: O(total distance) over all queries.
class PositionCounter {
 public:
  explicit PositionCounter(std::string_view text) : text_(text) {
    if (has_bom(text_)) pos_ = 3;
  }
  // Position of byte `offset` (offset may equal text.size(): the end of the input).
  std::pair<std::size_t, std::size_t> at(std::size_t offset) {
    if (offset < pos_) {  // not expected; recount from the start rather than be wrong
      pos_ = has_bom(text_) ? 3 : 0;
      line_ = 1;
      column_ = 1;
    }
    offset = std::min(offset, text_.size());
    for (; pos_ < offset; ++pos_) {
      const char c = text_[pos_];
      if (c == '\n') {
        ++line_;
        column_ = 1;
      } else if (!is_continuation(c)) {
        ++column_;
      }
    }
    return {line_, column_};
  }

 private:
  std::string_view text_;
  std::size_t pos_ = 0;
  std::size_t line_ = 1;
  std::size_t column_ = 1;
};

inline std::string plural(std::size_t n, const char* one, const char* many) {
  return std::to_string(n) + " " + (n == 1 ? one : many);
}

// The friction cone of two nonzero, non-opposite edges is the same set whichever is called left:
// if the cone from `right` counter-clockwise to `left` would span more than π, the labels are
// swapped (formats.md's own example lists them that way round). Opposite edges are left as they
// are, for edge_problem to reject.
inline void orient_edges(Vec2& left, Vec2& right) {
  if (sgn(cross(right, left)) < 0) std::swap(left, right);
}

}  // namespace exactgrasp::reader_detail
