// Grasp lists (docs/formats.md "Grasp list"): reading, duplicate detection, canonical writing.
#pragma once
#include <cstddef>
#include <cstdint>
#include <iosfwd>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "exactgrasp/exact/error.hpp"

namespace exactgrasp {

// One grasp as read: its contact indices in ascending order, and the 1-based line it came from.
struct GraspLine {
  std::vector<std::uint32_t> indices;
  std::size_t line = 0;
};

struct GraspList {
  std::vector<GraspLine> grasps;  // in file order; the same grasp listed twice appears twice
  std::string source;             // file name or label, for messages
  std::size_t size() const { return grasps.size(); }
};

// Reads a grasp list: one grasp per line, exactly `arity` 0-based contact indices (3 for triples,
// 2 for pairs) each < `contact_count`, in any order, separated by whitespace or one comma
// (blank lines, "#" comments, "\r\n" endings as for_each_text_line in exact/reader.hpp).
// An index is a plain decimal integer: digits only, leading zeros allowed ("007" is 7); "-1",
// "+1", "1.0", "1e2", "0x1" are errors, and so are empty fields (",,"). Errors are InputErrors
// with the file, the line, the column of the offending field and the field "index K" (K is the
// 1-based position of the field in the line): a non-integer, an index out of range, an index
// repeated within the line (reported at its second occurrence), too many fields (at field
// arity+1), too few (at the end of the line). An empty list is valid (zero grasps).
// Precondition: arity >= 1 (std::invalid_argument otherwise).
GraspList read_grasp_list(std::string_view text, const std::string& name, std::size_t arity,
                          std::size_t contact_count);
GraspList read_grasp_file(const std::string& path, std::size_t arity, std::size_t contact_count);

// A grasp listed more than once: `line` repeats the grasp first listed at `first_line`.
struct DuplicateGrasp {
  std::vector<std::uint32_t> indices;
  std::size_t first_line = 0;
  std::size_t line = 0;
};
// Every repeat (a grasp listed k times gives k-1 entries, each paired with the first occurrence),
// ordered by `line`.
std::vector<DuplicateGrasp> find_duplicates(const GraspList& list);

// Canonical text of one grasp: its indices ascending, separated by single spaces, then "\n".
// The indices need not be sorted on input.
void write_grasp(std::ostream& out, std::span<const std::uint32_t> grasp);
std::string format_grasp(std::span<const std::uint32_t> grasp);
// Canonical text of a whole list: each grasp as format_grasp, lines sorted lexicographically by
// their indices (numerically: "2 3 4" before "10 11 12"). Duplicates are kept, not merged.
// A streaming writer produces the same bytes by calling write_grasp in grasp_less order.
std::string format_grasps(const std::vector<std::vector<std::uint32_t>>& grasps);
// The canonical order on grasps whose indices are already ascending.
bool grasp_less(std::span<const std::uint32_t> a, std::span<const std::uint32_t> b);

}  // namespace exactgrasp
