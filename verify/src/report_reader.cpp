#include "exactgrasp/verify/report_reader.hpp"

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <filesystem>
#include <system_error>
#include <stdexcept>

#include "exactgrasp/exact/reader.hpp"

namespace exactgrasp {
namespace {

constexpr std::size_t kChunk = std::size_t{1} << 20;
constexpr std::uint32_t kAmbiguous = 0xFFFFFFFFu;

bool is_space(char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\v' || c == '\f'; }
bool is_continuation(char c) { return (static_cast<unsigned char>(c) & 0xC0U) == 0x80U; }
struct FieldProblem {
  std::string message;
};

bool all_digits(std::string_view s) {
  return !s.empty() && std::all_of(s.begin(), s.end(), [](char c) { return c >= '0' && c <= '9'; });
}
std::string_view unquote(std::string_view s) {
  if (s.size() >= 2 && s.front() == '"' && s.back() == '"') return s.substr(1, s.size() - 2);
  return s;
}

}  // namespace

std::vector<std::string> parse_column_list(std::string_view list) {
  std::vector<std::string> out;
  std::size_t start = 0;
  while (true) {
    const std::size_t comma = list.find(',', start);
    std::string_view item = list.substr(start, comma == std::string_view::npos ? std::string_view::npos
                                                                               : comma - start);
    while (!item.empty() && is_space(item.front())) item.remove_prefix(1);
    while (!item.empty() && is_space(item.back())) item.remove_suffix(1);
    const Where where{"--columns", 0, 0, "entry " + std::to_string(out.size() + 1)};
    if (item.empty()) throw InputError(where, "empty entry in the column list '" + quote_excerpt(list) + "'");
    if (all_digits(item) && item.find_first_not_of('0') == std::string_view::npos)
      throw InputError(where, "fields are numbered from 1; got 0");
    out.emplace_back(item);
    if (comma == std::string_view::npos) break;
    start = comma + 1;
  }
  return out;
}

ReportReader::ReportReader(const std::string& path, const ContactSet& set, const ReportFormat& format)
    : name_(path), format_(format) {
  init(set);
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec))
    throw InputError(Where{path, 0, 0, ""}, "cannot read: this is a directory, not a file");
  file_ = std::fopen(path.c_str(), "rb");
  if (!file_) {
    const int err = errno;
    throw InputError(Where{path, 0, 0, ""}, std::string("cannot open the grasp list: ") + std::strerror(err));
  }
  buf_.resize(kChunk);
}

ReportReader::ReportReader(std::string_view text, const std::string& name, const ContactSet& set,
                           const ReportFormat& format)
    : name_(name), format_(format), text_(text), memory_(true), eof_(true) {
  init(set);
}

ReportReader::~ReportReader() {
  if (file_) std::fclose(file_);
}

void ReportReader::init(const ContactSet& set) {
  if (format_.arity < 1 || format_.arity > kMaxArity)
    throw std::invalid_argument("ReportReader: arity must be 1.." + std::to_string(kMaxArity));
  n_ = set.size();
  if (format_.ids) {
    for (std::size_t c = 0; c < set.size(); ++c) {
      const std::string& id = set.contacts[c].id;
      if (id.empty()) continue;
      auto [it, fresh] = by_id_.emplace(id, static_cast<std::uint32_t>(c));
      if (!fresh) it->second = kAmbiguous;
    }
  }
  if (!format_.columns.empty()) {
    if (format_.columns.size() != format_.arity)
      throw InputError(Where{"--columns", 0, 0, ""},
                       "expected " + std::to_string(format_.arity) + " columns (one per contact of a grasp), got " +
                           std::to_string(format_.columns.size()));
    column_pos_.assign(format_.arity, 0);
    column_label_.assign(format_.arity, "");
    for (std::size_t a = 0; a < format_.arity; ++a) {
      const std::string& c = format_.columns[a];
      if (all_digits(c)) {
        if (c.size() > 9) throw InputError(Where{"--columns", 0, 0, "entry " + std::to_string(a + 1)}, "field number too large: " + quote_excerpt(c));
        column_pos_[a] = std::stoul(c) - 1;
        column_label_[a] = "column " + c;
      } else {
        format_.header = true;  // a name needs the header line
        column_label_[a] = "column ? (" + quote_excerpt(c) + ")";
      }
    }
    for (std::size_t a = 0; a < format_.arity; ++a)
      for (std::size_t b = 0; b < a; ++b)
        if (all_digits(format_.columns[a]) && format_.columns[a] == format_.columns[b])
          throw InputError(Where{"--columns", 0, 0, "entry " + std::to_string(a + 1)},
                           "field " + format_.columns[a] + " is listed twice");
    max_column_ = *std::max_element(column_pos_.begin(), column_pos_.end());
  }
  if (!format_.value_column.empty()) {
    const std::string& c = format_.value_column;
    if (format_.columns.empty())
      throw InputError(Where{"--quality-column", 0, 0, ""},
                       "a value column needs --columns (which fields hold the contact indices)");
    if (all_digits(c)) {
      if (c.size() > 9 || std::stoul(c) == 0)
        throw InputError(Where{"--quality-column", 0, 0, ""}, "expected a field number from 1, got " + quote_excerpt(c));
      value_pos_ = std::stoul(c) - 1;
      value_label_ = "column " + c;
      for (std::size_t a = 0; a < format_.arity; ++a)
        if (all_digits(format_.columns[a]) && column_pos_[a] == value_pos_)
          throw InputError(Where{"--quality-column", 0, 0, ""}, "field " + c + " is also a contact column (--columns)");
    } else {
      format_.header = true;
      value_label_ = "column ? (" + quote_excerpt(c) + ")";
    }
  }
  header_pending_ = format_.header;
}

bool ReportReader::fill() {
  if (eof_) return false;
  // Keep the unconsumed tail at the front; grow when a line does not fit.
  const std::size_t keep = text_.size();
  if (keep > 0 && text_.data() != buf_.data()) std::memmove(buf_.data(), text_.data(), keep);
  if (keep == buf_.size()) {
    // A line longer than the buffer: never read an endless stream (/dev/zero) to its end.
    if (std::memchr(buf_.data(), '\0', keep))
      throw InputError(Where{name_, 0, 0, ""}, "NUL byte in the input: this does not look like a text file");
    buf_.resize(buf_.size() * 2);
  }
  const std::size_t got = std::fread(buf_.data() + keep, 1, buf_.size() - keep, file_);
  bytes_read_ += got;
  if (bytes_read_ > max_input_bytes())
    throw InputError(Where{name_, 0, 0, ""}, "the input is larger than " + std::to_string(max_input_bytes()) +
                                                 " bytes (the limit; --max-input BYTES raises it)");
  if (got == 0) {
    if (std::ferror(file_))
      throw InputError(Where{name_, 0, 0, ""}, std::string("cannot read the grasp list: ") + std::strerror(errno));
    eof_ = true;
  }
  text_ = std::string_view(buf_.data(), keep + got);
  return got > 0;
}

std::size_t ReportReader::column_of(const char* line_begin, const char* at) const {
  std::size_t col = 1;
  for (const char* p = line_begin; p < at; ++p)
    if (!is_continuation(*p)) ++col;
  return col;
}

void ReportReader::fail(const char* line_begin, const char* at, std::string field,
                        const std::string& message) const {
  throw InputError(Where{name_, line_no_, column_of(line_begin, at), std::move(field)}, message);
}

bool ReportReader::next() {
  while (true) {
    // memchr on an empty view would pass a null pointer (undefined even with size 0).
    const void* nl = text_.empty() ? nullptr : std::memchr(text_.data(), '\n', text_.size());
    if (!nl) {
      if (!eof_) {
        fill();
        continue;
      }
      if (text_.empty()) return false;
      const char* b = text_.data();
      const char* e = b + text_.size();
      text_ = std::string_view();
      ++line_no_;
      if (parse_line(b, e)) return true;
      return false;
    }
    const char* b = text_.data();
    const char* e = static_cast<const char*>(nl);
    text_.remove_prefix(static_cast<std::size_t>(e - b) + 1);
    ++line_no_;
    if (parse_line(b, e)) return true;
  }
}

std::uint32_t ReportReader::field_value(std::string_view f, const std::uint32_t* before,
                                        std::size_t count) const {
  std::uint32_t index = 0;
  if (format_.ids) {
    const std::string_view id = unquote(f);
    const auto it = by_id_.find(std::string(id));
    if (it == by_id_.end())
      throw FieldProblem{"no contact has the id '" + quote_excerpt(id) + "' (--ids: fields are contact ids" +
                                  (all_digits(id) ? "; drop --ids to read contact indices)" : ")")};
    if (it->second == kAmbiguous)
      throw FieldProblem{"the id '" + quote_excerpt(id) + "' names more than one contact of the set"};
    index = it->second;
  } else {
    const std::uint64_t base = format_.one_based ? 1 : 0;
    const std::uint64_t limit = std::min<std::uint64_t>(n_ + base, std::uint64_t{1} << 32);
    std::uint64_t value = 0;
    bool big = false;
    for (char c : f) {
      if (c < '0' || c > '9') {
        std::string msg = format_.one_based
                              ? "expected a 1-based contact index (a positive integer such as 1 or 17), got '"
                              : "expected a contact index (a non-negative integer such as 0 or 17), got '";
        msg += quote_excerpt(f) + "'";
        if (!f.empty() && (f.front() == '[' || f.front() == '{'))
          msg += "; this looks like JSON, and a grasp list is text with one grasp per line (convert it, e.g. "
                 "jq -r '.[] | join(\" \")' list.json)";
        else if (count_ == 0 && !format_.header)
          msg += "; if this line is a header, use --header";
        throw FieldProblem{msg};
      }
      if (!big) {
        value = value * 10 + static_cast<std::uint64_t>(c - '0');
        big = value >= limit;
      }
    }
    if (format_.one_based && !big && value == 0)
      throw FieldProblem{"contact index 0 is out of range: indices are 1-based (--one-based)" +
                                  (n_ == 0 ? std::string(" and the contact set is empty")
                                           : ", from 1 to " + std::to_string(n_))};
    if (big) {
      std::string range;
      if (n_ == 0)
        range = "the contact set is empty";
      else if (format_.one_based)
        range = "the contact set has " + std::to_string(n_) +
                (n_ == 1 ? " contact (index 1, 1-based)" : " contacts (indices 1 to " + std::to_string(n_) + ", 1-based)");
      else
        range = "the contact set has " + std::to_string(n_) +
                (n_ == 1 ? " contact (index 0)" : " contacts (indices 0 to " + std::to_string(n_ - 1) + ")");
      std::string hint;
      if (!format_.one_based && n_ > 0 && f.find_first_not_of('0') != std::string_view::npos &&
          f.substr(f.find_first_not_of('0')) == std::to_string(n_))
        hint = "; if the list counts contacts from 1, use --one-based";
      throw FieldProblem{"contact index " + quote_excerpt(f) + " is out of range: " + range + hint};
    }
    index = static_cast<std::uint32_t>(value - base);
  }
  for (std::size_t k = 0; k < count; ++k)
    if (before[k] == index)
      throw FieldProblem{"contact " +
                         (format_.ids ? "'" + quote_excerpt(unquote(f)) + "'"
                                      : std::to_string(std::uint64_t{index} + (format_.one_based ? 1 : 0))) +
                         " is repeated in this grasp (it is also " +
                                  (format_.columns.empty() ? "index " + std::to_string(k + 1)
                                                           : column_label_[k]) +
                                  ")"};
  return index;
}

void ReportReader::header_line(const char* b, const char*) {
  header_pending_ = false;
  std::vector<std::string> names;
  for (const auto& [fb, fe] : fields_) names.emplace_back(unquote(std::string_view(fb, static_cast<std::size_t>(fe - fb))));
  for (std::size_t a = 0; a < format_.arity && !format_.columns.empty(); ++a) {
    const std::string& c = format_.columns[a];
    if (all_digits(c)) continue;
    std::size_t found = names.size(), hits = 0;
    for (std::size_t k = 0; k < names.size(); ++k)
      if (names[k] == c) {
        if (!hits) found = k;
        ++hits;
      }
    if (hits == 0) {
      // The first few names, each quoted: a header of thousands of columns is one short message.
      constexpr std::size_t kShown = 8;
      std::string list;
      for (std::size_t k = 0; k < names.size() && k < kShown; ++k) list += (k ? ", " : "") + quote_excerpt(names[k]);
      if (names.size() > kShown) list += ", ... (" + std::to_string(names.size()) + " columns)";
      fail(b, b, "header", "no column named '" + quote_excerpt(c) + "' in the header (its columns: " + list + ")");
    }
    if (hits > 1) fail(b, fields_[found].first, "header", "the header names more than one column '" + quote_excerpt(c) + "'");
    column_pos_[a] = found;
    column_label_[a] = "column " + std::to_string(found + 1) + " (" + quote_excerpt(c) + ")";
  }
  max_column_ = column_pos_.empty() ? 0 : *std::max_element(column_pos_.begin(), column_pos_.end());
  if (!format_.value_column.empty() && !all_digits(format_.value_column)) {
    const std::string& c = format_.value_column;
    std::size_t found = names.size(), hits = 0;
    for (std::size_t k = 0; k < names.size(); ++k)
      if (names[k] == c) {
        if (!hits) found = k;
        ++hits;
      }
    if (hits != 1)
      fail(b, b, "header", std::string(hits ? "the header names more than one column '" : "no column named '") +
                               quote_excerpt(c) + "' in the header (--quality-column)");
    value_pos_ = found;
    value_label_ = "column " + std::to_string(found + 1) + " (" + quote_excerpt(c) + ")";
    for (std::size_t a = 0; a < column_pos_.size(); ++a)
      if (column_pos_[a] == value_pos_)
        fail(b, fields_[found].first, "header", "the column '" + quote_excerpt(c) + "' is also a contact column (--columns)");
  }
  for (std::size_t a = 0; a < column_pos_.size(); ++a)
    for (std::size_t k = 0; k < a; ++k)
      if (column_pos_[a] == column_pos_[k])
        throw InputError(Where{"--columns", 0, 0, "entry " + std::to_string(a + 1)},
                         "entries " + std::to_string(k + 1) + " and " + std::to_string(a + 1) +
                             " name the same field (" + std::to_string(column_pos_[a] + 1) + ")");
}

bool ReportReader::parse_line(const char* b, const char* e) {
  if (line_no_ == 1 && e - b >= 3 && static_cast<unsigned char>(b[0]) == 0xEF &&
      static_cast<unsigned char>(b[1]) == 0xBB && static_cast<unsigned char>(b[2]) == 0xBF)
    b += 3;
  const std::size_t len = static_cast<std::size_t>(e - b);
  if (const void* nul = std::memchr(b, '\0', len))
    fail(b, static_cast<const char*>(nul), "", "NUL byte in the input: this does not look like a text file");
  const char* end = e;
  if (const void* hash = std::memchr(b, '#', len)) end = static_cast<const char*>(hash);
  // Split as for_each_text_line (exact/reader.hpp).
  fields_.clear();
  const char* p = b;
  while (p < end && is_space(*p)) ++p;
  if (p == end) return false;
  const char* line_end_field = p;
  bool more = false;
  while (true) {
    const char* q = p;
    while (q < end && !is_space(*q) && *q != ',') ++q;
    fields_.emplace_back(p, q);
    line_end_field = q;
    const char* k = q;
    while (k < end && is_space(*k)) ++k;
    if (k == end) break;
    if (*k == ',') {
      ++k;
      while (k < end && is_space(*k)) ++k;
    }
    if (fields_.size() > kMaxFieldsPerLine) {  // bounded as read, as for_each_text_line: the rest is not split
      more = true;
      break;
    }
    p = k;
  }
  // "K", or "more than 4096" for a line cut short.
  const auto count = [&](std::size_t k) { return more ? "more than " + std::to_string(kMaxFieldsPerLine) : std::to_string(k); };
  if (header_pending_) {
    header_line(b, end);
    return false;
  }
  const std::size_t arity = format_.arity;
  const std::size_t k = fields_.size();
  if (format_.columns.empty()) {
    const auto shape = [&] { return "a grasp line has " + std::to_string(arity) + " contact indices"; };
    for (std::size_t i = 0; i < k; ++i) {
      const auto [fb, fe] = fields_[i];
      if (fb == fe)
        fail(b, fb, "index " + std::to_string(i + 1),
             "empty field (two commas in a row, or a comma at the start or end of the line)");
      if (i >= arity)
        fail(b, fb, "index " + std::to_string(i + 1),
             "unexpected field: " + shape() + ", this one has " + count(k));
      try {
        idx_[i] = field_value(std::string_view(fb, static_cast<std::size_t>(fe - fb)), idx_.data(), i);
      } catch (const FieldProblem& err) {
        fail(b, fb, "index " + std::to_string(i + 1), err.message);
      }
    }
    if (k < arity)
      fail(b, line_end_field, "index " + std::to_string(k + 1),
           "missing index: " + shape() + ", this one has " + std::to_string(k));
  } else {
    for (std::size_t a = 0; a < arity; ++a) {
      const std::size_t pos = column_pos_[a];
      if (pos >= k)
        fail(b, line_end_field, column_label_[a],
             "missing field: the contact indices are read from field " + std::to_string(pos + 1) +
                 " (--columns), this line has " + count(k) + (k == 1 ? " field" : " fields"));
      const auto [fb, fe] = fields_[pos];
      if (fb == fe) fail(b, fb, column_label_[a], "empty field where a contact index was expected");
      try {
        idx_[a] = field_value(std::string_view(fb, static_cast<std::size_t>(fe - fb)), idx_.data(), a);
      } catch (const FieldProblem& err) {
        fail(b, fb, column_label_[a], err.message);
      }
    }
  }
  if (!format_.value_column.empty()) {
    if (value_pos_ >= k)
      fail(b, line_end_field, value_label_,
           "missing field: the quality value is read from field " + std::to_string(value_pos_ + 1) +
               " (--quality-column), this line has " + count(k) + (k == 1 ? " field" : " fields"));
    const auto [fb, fe] = fields_[value_pos_];
    try {
      value_ = parse_rational(std::string_view(fb, static_cast<std::size_t>(fe - fb)), Where{name_, line_no_, 0, value_label_});
    } catch (const InputError& err) {
      fail(b, fb, value_label_, err.message());
    }
  }
  // Ascending (insertion sort: arity is tiny).
  for (std::size_t i = 1; i < arity; ++i)
    for (std::size_t j = i; j > 0 && idx_[j - 1] > idx_[j]; --j) std::swap(idx_[j - 1], idx_[j]);
  ++count_;
  return true;
}

}  // namespace exactgrasp
