// Streaming reader of the grasp lists other tools write: the plain grasp list of docs/formats.md,
// and the CSV variants users have (a header line, 1-based indices, extra columns, contact ids).
//
// The reader holds one buffer (1 MiB, grown only for a longer line) and yields one grasp at a
// time: a list of 10^7 grasps is parsed without holding its lines. With no options it accepts
// exactly what read_grasp_list (grasp_list.hpp) accepts and reports the same errors with the same
// file, line, column, field and message (tests/test_verify_reader.cpp checks that). One
// difference: a NUL byte is reported at the line where it sits when that line is reached, not
// before any other error of the file.
//
// Options (ReportFormat):
//   header     the first line with fields is a header (column names); it is not a grasp.
//   columns    which fields hold the contact indices, each a 1-based field number ("2") or a
//              header name ("i", needs header); exactly `arity` entries. Other fields are
//              ignored, even empty ones. Without columns a line is exactly `arity` fields.
//   one_based  indices count from 1 (0 is an error).
//   ids        each field is the `id` of a contact of the set instead of an index.
//   value_column  (with columns) one more field holding an exact rational per line (verify
//              --quality-column: a planner's quality value), a field number or a header name.
// A field wrapped in double quotes ("i", "thumb") is read without them in header names and ids.
// Every error is an InputError naming file, line, column and field: "index K" (plain lists, the
// K-th field of the line) or "column C" / "column C (name)" (with columns).
#pragma once
#include <array>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <memory>
#include <string>
#include <string_view>
#include <unordered_map>
#include <vector>

#include "exactgrasp/exact/contact.hpp"
#include "exactgrasp/exact/error.hpp"

namespace exactgrasp {

struct ReportFormat {
  std::size_t arity = 3;
  bool header = false;
  bool one_based = false;
  bool ids = false;
  std::vector<std::string> columns;  // empty: the whole line is the grasp
  std::string value_column;          // empty: none
};

// "2,3,4" or "i,j,k" (or a mix) into ReportFormat::columns. InputError (file "--columns") if an
// entry is empty, or a number is 0.
std::vector<std::string> parse_column_list(std::string_view list);

// Checks a format against a contact set before reading (InputError / std::invalid_argument):
// arity 1..8, columns count = arity, names need header, --ids needs every used id to be unique.
class ReportReader {
 public:
  static constexpr std::size_t kMaxArity = 8;
  // From a file (streamed). InputError (line 0) if it cannot be opened.
  ReportReader(const std::string& path, const ContactSet& set, const ReportFormat& format);
  // From text in memory (not copied: `text` must outlive the reader); `name` for messages.
  ReportReader(std::string_view text, const std::string& name, const ContactSet& set,
               const ReportFormat& format);
  ~ReportReader();
  ReportReader(const ReportReader&) = delete;
  ReportReader& operator=(const ReportReader&) = delete;

  // The next grasp; false at the end. Throws InputError at the first bad line.
  bool next();
  // The current grasp's contact indices, ascending (arity of them), and its 1-based line.
  const std::uint32_t* indices() const { return idx_.data(); }
  std::size_t line() const { return line_no_; }
  std::size_t arity() const { return format_.arity; }
  // Lines that held a grasp so far.
  std::uint64_t count() const { return count_; }
  // The current line's value_column field, read as an exact rational.
  const Q& value() const { return value_; }

 private:
  void init(const ContactSet& set);
  bool fill();  // more bytes into the buffer; false at end of file
  bool parse_line(const char* b, const char* e);
  void header_line(const char* b, const char* e);
  std::uint32_t field_value(std::string_view text, const std::uint32_t* before,
                            std::size_t count) const;
  [[noreturn]] void fail(const char* line_begin, const char* at, std::string field,
                         const std::string& message) const;
  std::size_t column_of(const char* line_begin, const char* at) const;

  std::string name_;
  ReportFormat format_;
  std::size_t n_ = 0;
  std::unordered_map<std::string, std::uint32_t> by_id_;
  std::vector<std::size_t> column_pos_;     // 0-based field positions (columns mode)
  std::vector<std::string> column_label_;   // "column 3 (j)"
  std::size_t max_column_ = 0;
  bool header_pending_ = false;
  std::size_t value_pos_ = 0;               // 0-based field position of value_column
  std::string value_label_;                 // "column 4 (quality)"
  Q value_;

  std::FILE* file_ = nullptr;
  std::vector<char> buf_;
  std::string_view text_;   // the bytes not yet consumed: in buf_ or in the caller's text
  bool memory_ = false;
  bool eof_ = false;
  std::size_t bytes_read_ = 0;  // bounded by max_input_bytes()
  bool first_chunk_ = true;
  std::size_t line_no_ = 0;
  std::uint64_t count_ = 0;
  std::array<std::uint32_t, kMaxArity> idx_{};
  // Field boundaries of the current line (reused).
  std::vector<std::pair<const char*, const char*>> fields_;
};

}  // namespace exactgrasp
