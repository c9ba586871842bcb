// Readers for contact sets (docs/formats.md "Numbers", "Contact set").
//
// JSON is parsed by nlohmann's SAX parser, which validates the syntax (strings, escapes, UTF-8,
// structure, trailing garbage). Two things are done around it:
//  * Numbers: before the parser sees the text, every complete JSON number token is replaced by
//    "0" padded with spaces to the same length. The parser therefore never converts a number to
//    double (no overflow on 1e400, no cost on a 100000-digit literal), all byte offsets stay the
//    same, and the written text of each number is taken from the original input.
//  * Positions: the SAX interface reports no positions, so a cursor walks the original text in
//    step with the SAX events (each event corresponds to exactly one token, in order) and records
//    each token's line and column. nlohmann's own syntax errors carry a byte offset, which is
//    mapped back to the start of the token containing it.
#include "exactgrasp/exact/reader.hpp"
#include "exactgrasp/exact/json_tree.hpp"

#include <algorithm>
#include <atomic>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <system_error>
#include <unordered_map>
#include <utility>

#include <nlohmann/json.hpp>

namespace exactgrasp {

// ---------------------------------------------------------------------------------------------
// Small helpers
// ---------------------------------------------------------------------------------------------
namespace {

bool is_digit(char c) { return c >= '0' && c <= '9'; }
bool is_continuation(char c) { return (static_cast<unsigned char>(c) & 0xC0U) == 0x80U; }

bool has_bom(std::string_view s) {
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

std::string plural(std::size_t n, const char* one, const char* many) {
  return std::to_string(n) + " " + (n == 1 ? one : many);
}

}  // namespace

std::string quote_excerpt(std::string_view text, std::size_t max_bytes) {
  std::size_t n = std::min(text.size(), max_bytes);
  if (n < text.size()) {
    while (n > 0 && is_continuation(text[n])) --n;  // do not cut a UTF-8 sequence
  }
  std::string out;
  out.reserve(n + 8);
  for (std::size_t i = 0; i < n; ++i) {
    const auto c = static_cast<unsigned char>(text[i]);
    if (c < 0x20U || c == 0x7FU) {
      char buf[8];
      std::snprintf(buf, sizeof buf, "\\x%02X", static_cast<unsigned>(c));
      out += buf;
    } else {
      out += static_cast<char>(c);
    }
  }
  if (n < text.size()) out += "...";
  return out;
}

std::string valid_utf8(std::string_view text) {
  std::string out;
  out.reserve(text.size());
  std::size_t i = 0;
  while (i < text.size()) {
    const auto b = static_cast<unsigned char>(text[i]);
    if (b < 0x80U) {
      out += static_cast<char>(b);
      ++i;
      continue;
    }
    // The well-formed sequences (Unicode Table 3-7): the length, and the range of the second
    // byte (which excludes overlong forms, surrogates and code points above U+10FFFF).
    std::size_t len = 0;
    unsigned lo = 0x80U, hi = 0xBFU;
    if (b >= 0xC2U && b <= 0xDFU) {
      len = 2;
    } else if (b >= 0xE0U && b <= 0xEFU) {
      len = 3;
      lo = b == 0xE0U ? 0xA0U : 0x80U;
      hi = b == 0xEDU ? 0x9FU : 0xBFU;
    } else if (b >= 0xF0U && b <= 0xF4U) {
      len = 4;
      lo = b == 0xF0U ? 0x90U : 0x80U;
      hi = b == 0xF4U ? 0x8FU : 0xBFU;
    }
    // The longest prefix of a well-formed sequence (at least the lead byte) is one U+FFFD.
    std::size_t k = 1;
    while (len && k < len && i + k < text.size()) {
      const auto c = static_cast<unsigned char>(text[i + k]);
      if (k == 1 ? c < lo || c > hi : c < 0x80U || c > 0xBFU) break;
      ++k;
    }
    if (len && k == len) out.append(text.substr(i, len));
    else out += "\xEF\xBF\xBD";
    i += k;
  }
  return out;
}

void reject_nul_bytes(std::string_view text, const std::string& name) {
  const std::size_t at = text.find('\0');
  if (at == std::string_view::npos) return;
  PositionCounter pc(text);
  const auto [line, column] = pc.at(at);
  throw InputError(Where{name, line, column, ""},
                   "NUL byte in the input: this does not look like a text file");
}

// ---------------------------------------------------------------------------------------------
// Numbers
// ---------------------------------------------------------------------------------------------
namespace {

constexpr const char* kExpected = "expected a number: integer, decimal or fraction n/d";

mpz_class digits_to_mpz(std::string_view digits) {
  std::size_t first = 0;
  while (first < digits.size() && digits[first] == '0') ++first;
  if (first == digits.size()) return mpz_class(0);
  return mpz_class(std::string(digits.substr(first)), 10);  // only 0-9 reach here
}

mpz_class pow10(unsigned long e) {
  mpz_class r;
  mpz_ui_pow_ui(r.get_mpz_t(), 10UL, e);
  return r;
}

}  // namespace

Q parse_rational(std::string_view t, const Where& where) {
  if (t.size() > kMaxNumberLength) {
    throw InputError(where, std::string(kExpected) + ", got a text of " + std::to_string(t.size()) +
                                " characters (the limit is " + std::to_string(kMaxNumberLength) +
                                ")");
  }
  if (t.empty()) throw InputError(where, std::string(kExpected) + ", got nothing (empty text)");
  const auto bad = [&](const std::string& hint = "") -> void {
    throw InputError(where, std::string(kExpected) + ", got '" + quote_excerpt(t) + "'" + hint);
  };

  const std::size_t n = t.size();
  std::size_t i = 0;
  bool negative = false;
  if (t[0] == '+' || t[0] == '-') {
    negative = t[0] == '-';
    i = 1;
  }
  const std::size_t int_begin = i;
  while (i < n && is_digit(t[i])) ++i;
  const std::string_view int_digits = t.substr(int_begin, i - int_begin);

  // Fraction n/d.
  if (i < n && t[i] == '/') {
    const std::string_view den = t.substr(i + 1);
    if (int_digits.empty()) bad();
    if (den.empty() || !std::all_of(den.begin(), den.end(), is_digit)) {
      if (!den.empty() && (den[0] == '-' || den[0] == '+')) {
        bad(" (a denominator has no sign: write -1/2, not 1/-2)");
      }
      bad(" (the numerator and denominator of a fraction are integers)");
    }
    const mpz_class d = digits_to_mpz(den);
    if (sgn(d) == 0) {
      throw InputError(where, std::string(kExpected) + ", got '" + quote_excerpt(t) +
                                  "' whose denominator is zero");
    }
    mpz_class num = digits_to_mpz(int_digits);
    if (negative) num = -num;
    Q q(num, d);
    q.canonicalize();
    return q;
  }

  // Integer or decimal, optional exponent.
  std::string_view frac_digits;
  if (i < n && t[i] == '.') {
    ++i;
    const std::size_t frac_begin = i;
    while (i < n && is_digit(t[i])) ++i;
    frac_digits = t.substr(frac_begin, i - frac_begin);
  }
  if (int_digits.empty() && frac_digits.empty()) bad();
  long exponent = 0;
  if (i < n && (t[i] == 'e' || t[i] == 'E')) {
    ++i;
    bool exp_negative = false;
    if (i < n && (t[i] == '+' || t[i] == '-')) {
      exp_negative = t[i] == '-';
      ++i;
    }
    const std::size_t exp_begin = i;
    bool too_big = false;
    for (; i < n && is_digit(t[i]); ++i) {
      if (!too_big) {  // exponent <= kMaxExponent here, so this cannot overflow
        exponent = exponent * 10 + (t[i] - '0');
        too_big = exponent > kMaxExponent;
      }
    }
    if (i == exp_begin || i != n) bad();
    if (too_big) {
      throw InputError(where, std::string(kExpected) + ", got '" + quote_excerpt(t) +
                                  "' whose exponent is beyond +-" + std::to_string(kMaxExponent));
    }
    if (exp_negative) exponent = -exponent;
  }
  if (i != n) {
    if (t.find('/') != std::string_view::npos) {
      bad(" (the numerator and denominator of a fraction are integers)");
    }
    bad();
  }

  std::string digits;
  digits.reserve(int_digits.size() + frac_digits.size());
  digits.append(int_digits);
  digits.append(frac_digits);
  const mpz_class mantissa = digits_to_mpz(digits);
  if (sgn(mantissa) == 0) return Q(0);
  // |scale| <= kMaxExponent + kMaxNumberLength: no overflow.
  const long scale = exponent - static_cast<long>(frac_digits.size());
  Q q;
  if (scale >= 0) {
    q = Q(mantissa * pow10(static_cast<unsigned long>(scale)));
  } else {
    q = Q(mantissa, pow10(static_cast<unsigned long>(-scale)));
    q.canonicalize();
  }
  if (negative) q = -q;
  return q;
}

// ---------------------------------------------------------------------------------------------
// Files
// ---------------------------------------------------------------------------------------------
std::string read_file(const std::string& path) {
  const Where where{path, 0, 0, ""};
  std::error_code ec;
  const auto st = std::filesystem::status(path, ec);
  if (st.type() == std::filesystem::file_type::not_found) {
    throw InputError(where, "cannot read: no such file");
  }
  if (ec) throw InputError(where, "cannot read: " + ec.message());
  if (std::filesystem::is_directory(st)) {
    throw InputError(where, "cannot read: this is a directory, not a file");
  }
  errno = 0;
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    const int err = errno;
    throw InputError(where, std::string("cannot open: ") +
                                (err != 0 ? std::strerror(err) : "unknown error"));
  }
  const std::size_t limit = max_input_bytes();
  std::string data;
  char buf[1 << 16];
  while (in) {
    in.read(buf, sizeof buf);
    const auto got = static_cast<std::size_t>(in.gcount());
    if (std::memchr(buf, '\0', got) != nullptr) {
      data.append(buf, got);  // (to name the NUL's line and column)
      reject_nul_bytes(data, path);
    }
    if (data.size() + got > limit) {
      throw InputError(where, "the input is larger than " + std::to_string(limit) +
                                  " bytes (the limit; --max-input BYTES raises it)");
    }
    data.append(buf, got);
  }
  if (in.bad()) throw InputError(where, "read error");
  return data;
}

namespace {
std::atomic<std::size_t> g_max_input{kDefaultMaxInputBytes};
}  // namespace
std::size_t max_input_bytes() { return g_max_input.load(); }
void set_max_input_bytes(std::size_t bytes) { g_max_input.store(bytes); }

ContactSet read_contact_file(const std::string& path, const ReadOptions& options) {
  return read_contacts(read_file(path), path, options);
}

// The number as read, or its nearest double under --as-double.
Q take_number(Q q, const ReadOptions& options, const Where& where) {
  if (!options.as_double) return q;
  bool overflow = false;
  Q d = nearest_double(q, &overflow);
  if (overflow) throw InputError(where, "beyond the range of a double (--as-double)");
  return d;
}

// Called before contact number `count` (0-based) is added: refuse the first contact too many.
void check_contact_count(std::size_t count, const ReadOptions& options, const Where& where) {
  if (count < options.max_contacts) return;
  std::string msg = "more than " + std::to_string(options.max_contacts) + " contacts";
  if (options.max_contacts_reason.empty())
    msg += ": contact sets of 2^21 (2097152) contacts or more are not supported";
  else
    msg += ": " + options.max_contacts_reason;
  throw InputError(where, msg);
}

bool is_json_name(const std::string& name) {
  const std::string_view ext = ".json";
  bool json = name.size() >= ext.size();
  for (std::size_t k = 0; json && k < ext.size(); ++k) {
    char c = name[name.size() - ext.size() + k];
    if (c >= 'A' && c <= 'Z') c = static_cast<char>(c - 'A' + 'a');
    json = c == ext[k];
  }
  return json;
}

ContactSet read_contacts(std::string_view text, const std::string& name, const ReadOptions& options) {
  ContactSet set = is_json_name(name) ? read_contacts_json(text, name, options) : read_contacts_text(text, name, options);
  check_unique_ids(set);
  return set;
}

void check_unique_ids(std::size_t count, const std::function<const std::string&(std::size_t)>& id,
                      const std::function<const Where&(std::size_t)>& where) {
  std::unordered_map<std::string_view, std::size_t> ids;
  for (std::size_t k = 0; k < count; ++k) {
    const std::string& name = id(k);
    if (name.empty()) continue;
    const auto [it, fresh] = ids.emplace(name, k);
    if (!fresh) {
      Where w = where(k);
      w.field = w.field.empty() ? "id" : w.field + ".id";
      throw InputError(w, "the id '" + quote_excerpt(name) + "' is already the id of contact " +
                              std::to_string(it->second) + ": ids name contacts and must be unique");
    }
  }
}

void check_unique_ids(const ContactSet& set) {
  check_unique_ids(
      set.size(), [&](std::size_t k) -> const std::string& { return set.contacts[k].id; },
      [&](std::size_t k) -> const Where& { return set.contacts[k].where; });
}

// ---------------------------------------------------------------------------------------------
// Plain text
// ---------------------------------------------------------------------------------------------
namespace {
// The friction cone of two nonzero, non-opposite edges is the same set whichever is called left:
// if the cone from `right` counter-clockwise to `left` would span more than π, the labels are
// swapped (formats.md's own example lists them that way round). Opposite edges are left as they
// are, for edge_problem to reject.
void orient_edges(Vec2& left, Vec2& right) {
  if (sgn(cross(right, left)) < 0) std::swap(left, right);
}

bool is_text_space(char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\v' || c == '\f'; }
}  // namespace

void for_each_text_line(std::string_view text, const std::string& name,
                        const std::function<void(const TextLine&)>& visit) {
  reject_nul_bytes(text, name);
  std::size_t pos = has_bom(text) ? 3 : 0;
  TextLine tl;
  while (true) {
    std::size_t eol = text.find('\n', pos);
    const bool last = eol == std::string_view::npos;
    if (last) eol = text.size();
    ++tl.line;
    std::string_view line = text.substr(pos, eol - pos);
    if (const std::size_t hash = line.find('#'); hash != std::string_view::npos) {
      line = line.substr(0, hash);
    }
    tl.fields.clear();
    tl.more = false;
    // Columns of increasing offsets within the line, counted incrementally.
    std::size_t cpos = 0, ccol = 1;
    const auto column = [&](std::size_t p) {
      for (; cpos < p; ++cpos) {
        if (!is_continuation(line[cpos])) ++ccol;
      }
      return ccol;
    };
    const auto skip_space = [&](std::size_t p) {
      while (p < line.size() && is_text_space(line[p])) ++p;
      return p;
    };
    std::size_t i = skip_space(0);
    if (i < line.size()) {
      while (true) {
        std::size_t j = i;
        while (j < line.size() && !is_text_space(line[j]) && line[j] != ',') ++j;
        tl.fields.push_back(TextField{line.substr(i, j - i), column(i)});
        tl.end_column = column(j);
        std::size_t k = skip_space(j);
        if (k == line.size()) break;
        if (line[k] == ',') k = skip_space(k + 1);  // after a comma a field must follow
        if (tl.fields.size() > kMaxFieldsPerLine) {  // bounded as read: the rest is not split
          tl.more = true;
          break;
        }
        i = k;
      }
      visit(tl);
    }
    if (last) break;
    pos = eol + 1;
  }
}

ContactSet read_contacts_text(std::string_view text, const std::string& name, const ReadOptions& options) {
  static constexpr const char* kNames5[5] = {"x", "y", "nx", "ny", "mu"};
  static constexpr const char* kNames6[6] = {"x", "y", "lx", "ly", "rx", "ry"};
  static constexpr const char* kShapes =
      "a contact line has 5 fields (x y nx ny mu) or 6 fields (x y lx ly rx ry)";
  ContactSet set;
  set.source = name;
  // An optional header line (its first field is a column name, e.g. "x") names the columns:
  // x, y and either nx, ny, mu or lx, ly, rx, ry, optionally id, in any order. Each line is then
  // read by column name; `order[i]` is the position of the i-th canonical field, `id_at` of id.
  std::vector<std::size_t> order;
  std::vector<std::string> header;
  std::size_t id_at = SIZE_MAX;
  bool first = true;
  const auto unquote = [](std::string_view f) {
    return f.size() >= 2 && f.front() == '"' && f.back() == '"' ? f.substr(1, f.size() - 2) : f;
  };
  const auto header_line = [&](const TextLine& tl) {
    for (const auto& f : tl.fields) header.emplace_back(unquote(f.text));
    const auto find = [&](std::string_view n) {
      std::size_t at = SIZE_MAX;
      for (std::size_t i = 0; i < header.size(); ++i)
        if (header[i] == n) {
          if (at != SIZE_MAX)
            throw InputError(Where{name, tl.line, tl.fields[i].column, "header"},
                             "the column '" + std::string(n) + "' is named twice");
          at = i;
        }
      return at;
    };
    const bool normals = find("nx") != SIZE_MAX || find("mu") != SIZE_MAX;
    const char* const* names = normals ? kNames5 : kNames6;
    const std::size_t count = normals ? 5 : 6;
    for (std::size_t i = 0; i < count; ++i) {
      const std::size_t at = find(names[i]);
      if (at == SIZE_MAX)
        throw InputError(Where{name, tl.line, tl.fields[0].column, "header"},
                         std::string("no column named '") + names[i] +
                             "': a header names the columns x, y and either nx, ny, mu or lx, ly, rx, ry (and "
                             "optionally id), in any order");
      order.push_back(at);
    }
    id_at = find("id");
    for (std::size_t i = 0; i < header.size(); ++i)
      if (std::find(order.begin(), order.end(), i) == order.end() && i != id_at)
        throw InputError(Where{name, tl.line, tl.fields[i].column, "header"},
                         "unknown column '" + quote_excerpt(header[i]) + "' (the columns are x, y, " +
                             (normals ? "nx, ny, mu" : "lx, ly, rx, ry") + " and optionally id)");
  };
  for_each_text_line(text, name, [&](const TextLine& line) {
    if (first) {
      first = false;
      const std::string_view f0 = line.fields.empty() ? std::string_view() : unquote(line.fields[0].text);
      bool named = f0 == "id";
      for (std::size_t i = 0; i < 6; ++i) named = named || f0 == kNames6[i] || (i < 5 && f0 == kNames5[i]);
      if (named) {
        header_line(line);
        return;
      }
    }
    // With a header: the fields in the canonical order, each still at its own column.
    TextLine reordered;
    if (!header.empty()) {
      if (line.fields.size() != header.size())
        throw InputError(Where{name, line.line, line.fields.size() < header.size() ? line.end_column
                                                                                   : line.fields[header.size()].column,
                               "field " + std::to_string(std::min(line.fields.size(), header.size()) + 1)},
                         "the header names " + std::to_string(header.size()) + " columns, this line has " +
                             plural(line.fields.size(), "field", "fields"));
      reordered.line = line.line;
      reordered.end_column = line.end_column;
      for (std::size_t i : order) reordered.fields.push_back(line.fields[i]);
    }
    const TextLine& tl = header.empty() ? line : reordered;
    const std::size_t k = tl.fields.size();
    const auto label = [&](std::size_t i) {  // i is 0-based
      if (!header.empty() && i < order.size())
        return "field " + std::to_string(order[i] + 1) + " (" + header[order[i]] + ")";
      std::string s = "field " + std::to_string(i + 1);
      if (k == 5 && i < 5) s += std::string(" (") + kNames5[i] + ")";
      if (k == 6 && i < 6) s += std::string(" (") + kNames6[i] + ")";
      return s;
    };
    const auto at = [&](std::size_t i) {
      return Where{name, tl.line, tl.fields[i].column, label(i)};
    };
    for (std::size_t i = 0; i < k; ++i) {
      if (tl.fields[i].text.empty()) {
        throw InputError(at(i),
                         "empty field (two commas in a row, or a comma at the start or end of the "
                         "line); " + std::string(kShapes));
      }
    }
    if (k > 6) {
      throw InputError(at(6), "unexpected field: " + std::string(kShapes) + ", this one has " +
                                  (tl.more ? "more than " + std::to_string(kMaxFieldsPerLine) : std::to_string(k)));
    }
    if (k < 5) {
      throw InputError(Where{name, tl.line, tl.end_column, "field " + std::to_string(k + 1)},
                       "missing field: " + std::string(kShapes) + ", this one has " +
                           plural(k, "field", "fields"));
    }
    Q v[6];
    for (std::size_t i = 0; i < k; ++i) v[i] = take_number(parse_rational(tl.fields[i].text, at(i)), options, at(i));
    const Vec2 p{v[0], v[1]};
    Contact c;
    if (k == 5) {
      const Vec2 normal{v[2], v[3]};
      if (is_zero(normal)) throw InputError(at(2), "the normal (nx, ny) is the zero vector");
      if (sgn(v[4]) < 0) {
        throw InputError(at(4), "the friction coefficient mu must be >= 0, got " + to_text(v[4]));
      }
      c = contact_from_normal(p, normal, v[4]);
    } else {
      c.p = p;
      c.left = {v[2], v[3]};
      c.right = {v[4], v[5]};
      if (is_zero(c.left)) throw InputError(at(2), "the left edge (lx, ly) is the zero vector");
      if (is_zero(c.right)) throw InputError(at(4), "the right edge (rx, ry) is the zero vector");
      orient_edges(c.left, c.right);
      if (const auto problem = edge_problem(c.left, c.right)) {
        throw InputError(Where{name, tl.line, tl.fields[2].column, "fields 3-6 (lx ly rx ry)"},
                         *problem);
      }
    }
    c.where = Where{name, tl.line, tl.fields[0].column, ""};
    check_contact_count(set.contacts.size(), options, c.where);
    if (id_at != SIZE_MAX) c.id = std::string(unquote(line.fields[id_at].text));
    set.contacts.push_back(std::move(c));
  });
  return set;
}

// ---------------------------------------------------------------------------------------------
// JSON
// ---------------------------------------------------------------------------------------------
namespace {
std::size_t json_number_end(std::string_view s, std::size_t i);
std::size_t json_string_end(std::string_view s, std::size_t i);
}  // namespace

// A copy of `s` in which every complete number token outside strings reads "0" + spaces. Scanning
// stops at the first token the lexer will reject (nothing after it is parsed anyway).
std::string neutralize_json_numbers(std::string_view s, std::vector<std::string_view>* originals) {
  std::string out(s);
  std::size_t i = 0;
  while (i < s.size()) {
    const char c = s[i];
    if (c == '"') {
      i = json_string_end(s, i);
    } else if (c == '-' || (c >= '0' && c <= '9')) {
      const std::size_t e = json_number_end(s, i);
      if (e == std::string_view::npos) break;
      if (originals) originals->push_back(s.substr(i, e - i));
      out[i] = '0';
      std::fill(out.begin() + static_cast<std::ptrdiff_t>(i + 1),
                out.begin() + static_cast<std::ptrdiff_t>(e), ' ');
      i = e;
    } else {
      ++i;
    }
  }
  return out;
}

namespace {

bool is_json_space(char c) { return c == ' ' || c == '\t' || c == '\n' || c == '\r'; }
bool is_json_structural(char c) {
  return c == '{' || c == '}' || c == '[' || c == ']' || c == ',' || c == ':' || c == '"';
}

constexpr std::size_t npos = std::string_view::npos;

// End of the JSON number (RFC 8259 grammar, maximal munch as nlohmann's lexer) starting at s[i],
// or npos if the token is incomplete (the lexer will reject it).
std::size_t json_number_end(std::string_view s, std::size_t i) {
  const std::size_t n = s.size();
  if (i < n && s[i] == '-') ++i;
  if (i >= n || !is_digit(s[i])) return npos;
  if (s[i] == '0') {
    ++i;
  } else {
    while (i < n && is_digit(s[i])) ++i;
  }
  if (i < n && s[i] == '.') {
    ++i;
    if (i >= n || !is_digit(s[i])) return npos;
    while (i < n && is_digit(s[i])) ++i;
  }
  if (i < n && (s[i] == 'e' || s[i] == 'E')) {
    ++i;
    if (i < n && (s[i] == '+' || s[i] == '-')) ++i;
    if (i >= n || !is_digit(s[i])) return npos;
    while (i < n && is_digit(s[i])) ++i;
  }
  return i;
}

// End of the string token whose opening quote is s[i]: one past the closing quote, or s.size()+1
// if it is not terminated.
std::size_t json_string_end(std::string_view s, std::size_t i) {
  for (++i; i < s.size(); ++i) {
    if (s[i] == '\\') {
      ++i;
    } else if (s[i] == '"') {
      return i + 1;
    }
  }
  return s.size() + 1;
}

std::string neutralize_numbers(std::string_view s) { return neutralize_json_numbers(s, nullptr); }

// Containers opened while this many are open are kept without their contents (the schema's
// deepest container, an edge [x, y], is the fifth).
constexpr std::size_t kKeptDepth = 5;

std::string key_path(const std::string& parent, const std::string& key) {
  const bool plain = !key.empty() && key.size() <= 64 && std::all_of(key.begin(), key.end(), [](char c) {
    return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || is_digit(c) || c == '_';
  });
  if (plain) return parent.empty() ? key : parent + "." + key;
  std::string q = "[\"";
  for (char c : quote_excerpt(key, 64)) {
    if (c == '"' || c == '\\') q += '\\';
    q += c;
  }
  return parent + q + "\"]";
}

std::string index_path(const std::string& parent, std::size_t i) {
  return parent + "[" + std::to_string(i) + "]";
}

// Builds a JNode tree from SAX events, with the position of every token.
class Builder final : public nlohmann::json_sax<nlohmann::json> {
  static constexpr char kNumberStart = '\0';  // token(): a number starts with '-' or a digit

 public:
  Builder(std::string_view original, const std::string& name)
      : s_(original), name_(name), positions_(original), pos_(has_bom(original) ? 3 : 0) {}

  bool null() override { return scalar(JNode::Kind::Null, 'n'); }
  bool boolean(bool v) override {
    return v ? scalar(JNode::Kind::True, 't') : scalar(JNode::Kind::False, 'f');
  }
  bool number_integer(number_integer_t) override { return number(); }
  bool number_unsigned(number_unsigned_t) override { return number(); }
  bool number_float(number_float_t, const string_t&) override { return number(); }
  bool string(string_t& v) override {
    JNode node = token('"', JNode::Kind::String);
    node.text = std::move(v);
    add(std::move(node));
    return true;
  }
  bool binary(binary_t&) override { return true; }  // not produced by the JSON parser
  bool start_object(std::size_t) override { return open('{', JNode::Kind::Object); }
  bool end_object() override { return close('}'); }
  bool start_array(std::size_t) override { return open('[', JNode::Kind::Array); }
  bool end_array() override { return close(']'); }
  bool key(string_t& v) override {
    const JNode node = token('"', JNode::Kind::String);
    if (skip_ == 0) stack_.back().keys.push_back(JKey{std::move(v), node.line, node.column});
    return true;
  }

  bool parse_error(std::size_t position, const std::string&,
                   const nlohmann::detail::exception& ex) override {
    // `position` counts the bytes the lexer consumed, the offending one included.
    const std::size_t offset = std::min(position > 0 ? position - 1 : 0, s_.size());
    const auto [line, column] = positions_.at(offending_token_start(offset));
    std::string what = ex.what();
    // "[json.exception.parse_error.101] parse error at line 1, column 4: syntax error ..."
    if (const std::size_t colon = what.find(": "); colon != std::string::npos) {
      what = what.substr(colon + 2);
    }
    if (what.size() > 200) what = quote_excerpt(what, 200);
    throw InputError(Where{name_, line, column, current_path()}, "invalid JSON: " + what);
  }

  JNode take_root() { return std::move(root_); }

 private:
  JNode token(char first, JNode::Kind kind) {
    while (pos_ < s_.size() && (is_json_space(s_[pos_]) || s_[pos_] == ',' || s_[pos_] == ':')) {
      ++pos_;
    }
    const bool ok = pos_ < s_.size() && (first == kNumberStart
                                             ? s_[pos_] == '-' || is_digit(s_[pos_])
                                             : s_[pos_] == first);
    if (!ok) {
      throw std::logic_error("JSON reader: position tracking lost step with the parser");
    }
    JNode node;
    node.kind = kind;
    std::tie(node.line, node.column) = positions_.at(pos_);
    const std::size_t start = pos_;
    switch (kind) {
      case JNode::Kind::String:
        pos_ = std::min(json_string_end(s_, pos_), s_.size());
        break;
      case JNode::Kind::Number:
        pos_ = json_number_end(s_, pos_);
        if (pos_ == npos) throw std::logic_error("JSON reader: number token out of step");
        node.raw = s_.substr(start, pos_ - start);
        break;
      case JNode::Kind::True:
      case JNode::Kind::Null:
        pos_ += 4;
        break;
      case JNode::Kind::False:
        pos_ += 5;
        break;
      case JNode::Kind::Object:
      case JNode::Kind::Array:
        pos_ += 1;
        break;
    }
    return node;
  }

  bool scalar(JNode::Kind kind, char first) {
    add(token(first, kind));
    return true;
  }

  bool number() {
    add(token(kNumberStart, JNode::Kind::Number));
    return true;
  }

  bool open(char first, JNode::Kind kind) {
    JNode node = token(first, kind);
    if (skip_ > 0) {
      ++skip_;
    } else if (stack_.size() >= kKeptDepth) {
      node.truncated = true;
      add(std::move(node));
      skip_ = 1;
    } else {
      stack_.push_back(std::move(node));
    }
    return true;
  }

  bool close(char last) {
    (void)token(last, JNode::Kind::Object);
    if (skip_ > 0) {
      --skip_;
      return true;
    }
    JNode node = std::move(stack_.back());
    stack_.pop_back();
    add(std::move(node));
    return true;
  }

  void add(JNode node) {
    if (skip_ > 0) return;
    if (stack_.empty()) {
      root_ = std::move(node);
    } else {
      stack_.back().items.push_back(std::move(node));
    }
  }

  // The path of the value being parsed, from the open containers.
  std::string current_path() const {
    std::string path;
    for (std::size_t d = 0; d < stack_.size(); ++d) {
      const JNode& c = stack_[d];
      const bool innermost = d + 1 == stack_.size();
      if (c.kind == JNode::Kind::Object) {
        if (c.keys.empty()) break;
        path = key_path(path, c.keys.back().name);
      } else if (innermost && skip_ > 0) {  // inside a container deeper than the schema
        path = index_path(path, c.items.size() - 1) + "...";
      } else {
        path = index_path(path, c.items.size());
      }
    }
    return path;
  }

  // The start of the token containing byte `offset`, re-lexing from the cursor (the end of the
  // last token the parser accepted). A lexer error may be detected one byte after a bad word
  // ("tru}"): then the word is the offending token.
  std::size_t offending_token_start(std::size_t offset) const {
    std::size_t i = pos_;
    std::size_t prev_word_start = npos, prev_word_end = npos;
    while (i < s_.size()) {
      const char c = s_[i];
      if (is_json_space(c)) {
        ++i;
        continue;
      }
      std::size_t end;
      bool word = false;
      if (c == '"') {
        end = json_string_end(s_, i);
      } else if (is_json_structural(c)) {
        end = i + 1;
      } else {
        end = i;
        while (end < s_.size() && !is_json_space(s_[end]) && !is_json_structural(s_[end])) ++end;
        word = true;
      }
      if (offset < i) break;
      if (offset < end) {
        if (offset == i && prev_word_end == i) return prev_word_start;
        return i;
      }
      if (word) {
        prev_word_start = i;
        prev_word_end = end;
      } else {
        prev_word_end = npos;
      }
      i = end;
    }
    if (prev_word_end == offset) return prev_word_start;
    return std::max(offset, std::min(pos_, s_.size()));
  }

  std::string_view s_;
  const std::string& name_;
  PositionCounter positions_;
  std::size_t pos_;
  std::vector<JNode> stack_;
  std::size_t skip_ = 0;
  JNode root_;
};

// Checks the tree against the schema and builds the contacts.
class Validator {
 public:
  Validator(const std::string& name, const ReadOptions& options) : name_(name), options_(options) {}

  ContactSet run(const JNode& root) {
    ContactSet set;
    set.source = name_;
    if (root.kind != JNode::Kind::Object) {
      throw InputError(at(root, ""), "expected a JSON object {\"contacts\": [...]}, got " +
                                         describe(root));
    }
    bool seen = false;
    for (std::size_t m = 0; m < root.keys.size(); ++m) {
      const JKey& key = root.keys[m];
      const JNode& value = root.items[m];
      if (key.name != "contacts") {
        throw InputError(at(key, key_path("", key.name)),
                         "unknown key: the top-level object has only \"contacts\"");
      }
      if (seen) throw InputError(at(key, "contacts"), "duplicate key");
      seen = true;
      if (value.kind != JNode::Kind::Array) {
        throw InputError(at(value, "contacts"),
                         "expected an array of contacts, got " + describe(value));
      }
      if (value.items.size() > options_.max_contacts)
        check_contact_count(value.items.size(), options_, at(value.items[options_.max_contacts], index_path("contacts", options_.max_contacts)));
      set.contacts.reserve(value.items.size());
      for (std::size_t i = 0; i < value.items.size(); ++i) {
        set.contacts.push_back(contact(value.items[i], index_path("contacts", i)));
      }
    }
    if (!seen) {
      throw InputError(at(root, "contacts"),
                       "missing: the top-level object needs a \"contacts\" array");
    }
    return set;
  }

 private:
  enum Key : unsigned { kP = 1, kN = 2, kMu = 4, kEdges = 8, kId = 16 };

  Contact contact(const JNode& obj, const std::string& path) {
    if (obj.kind != JNode::Kind::Object) {
      throw InputError(at(obj, path), "expected a contact object {\"p\": ..., ...}, got " +
                                          describe(obj));
    }
    unsigned seen = 0;
    const JKey* mu_key = nullptr;
    Vec2 p, normal, left, right;
    Q mu;
    std::string id;
    for (std::size_t m = 0; m < obj.keys.size(); ++m) {
      const JKey& key = obj.keys[m];
      const JNode& value = obj.items[m];
      const std::string kpath = key_path(path, key.name);
      unsigned k = 0;
      if (key.name == "p") k = kP;
      else if (key.name == "n") k = kN;
      else if (key.name == "mu") k = kMu;
      else if (key.name == "edges") k = kEdges;
      else if (key.name == "id") k = kId;
      if (k == 0) {
        throw InputError(at(key, kpath),
                         "unknown key: a contact has \"p\" and either \"n\" with \"mu\" or "
                         "\"edges\", and optionally \"id\"");
      }
      if (seen & k) throw InputError(at(key, kpath), "duplicate key");
      if ((k == kEdges && (seen & (kN | kMu))) || ((k & (kN | kMu)) && (seen & kEdges))) {
        throw InputError(at(key, kpath),
                         "a contact has either \"n\" with \"mu\" or \"edges\", not both");
      }
      seen |= k;
      switch (k) {
        case kP:
          p = vec2(value, kpath, "a position [x, y]");
          break;
        case kN:
          normal = vec2(value, kpath, "a normal [nx, ny]");
          if (is_zero(normal)) throw InputError(at(value, kpath), "the normal is the zero vector");
          break;
        case kMu:
          mu_key = &key;
          mu = number(value, kpath);
          if (sgn(mu) < 0) {
            throw InputError(at(value, kpath),
                             "the friction coefficient mu must be >= 0, got " + to_text(mu));
          }
          break;
        case kEdges: {
          if (value.kind != JNode::Kind::Array || value.items.size() != 2) {
            throw InputError(at(value, kpath),
                             "expected the edges [[lx, ly], [rx, ry]]: an array of 2 directions, "
                             "got " + describe(value));
          }
          left = vec2(value.items[0], index_path(kpath, 0), "the left edge [lx, ly]");
          right = vec2(value.items[1], index_path(kpath, 1), "the right edge [rx, ry]");
          if (is_zero(left)) {
            throw InputError(at(value.items[0], index_path(kpath, 0)),
                             "the left edge is the zero vector");
          }
          if (is_zero(right)) {
            throw InputError(at(value.items[1], index_path(kpath, 1)),
                             "the right edge is the zero vector");
          }
          orient_edges(left, right);
          if (const auto problem = edge_problem(left, right)) {
            throw InputError(at(value, kpath), *problem);
          }
          break;
        }
        case kId:
          if (value.kind != JNode::Kind::String) {
            throw InputError(at(value, kpath), "expected a string, got " + describe(value));
          }
          id = value.text;
          break;
        default:
          break;
      }
    }
    if (!(seen & kP)) throw InputError(at(obj, key_path(path, "p")), "missing: a contact needs \"p\"");
    if ((seen & kMu) && !(seen & kN)) {
      throw InputError(at(*mu_key, key_path(path, "mu")),
                       "\"mu\" goes with a normal \"n\", which is missing");
    }
    if ((seen & kN) && !(seen & kMu)) {
      throw InputError(at(obj, key_path(path, "mu")),
                       "missing: a contact with a normal \"n\" needs \"mu\" (0 for no friction)");
    }
    if (!(seen & (kN | kEdges))) {
      throw InputError(at(obj, path),
                       "missing: a contact needs either \"n\" with \"mu\" or \"edges\"");
    }
    Contact c;
    if (seen & kN) {
      c = contact_from_normal(p, normal, mu);
    } else {
      c.p = p;
      c.left = left;
      c.right = right;
    }
    c.id = std::move(id);
    c.where = at(obj, path);
    return c;
  }

  Vec2 vec2(const JNode& node, const std::string& path, const char* what) {
    if (node.kind != JNode::Kind::Array || node.items.size() != 2) {
      throw InputError(at(node, path), std::string("expected ") + what +
                                           ": an array of 2 numbers, got " + describe(node));
    }
    return Vec2{number(node.items[0], index_path(path, 0)),
                number(node.items[1], index_path(path, 1))};
  }

  Q number(const JNode& node, const std::string& path) {
    if (node.kind == JNode::Kind::Number) return take_number(parse_rational(node.raw, at(node, path)), options_, at(node, path));
    if (node.kind == JNode::Kind::String) return take_number(parse_rational(node.text, at(node, path)), options_, at(node, path));
    throw InputError(at(node, path),
                     "expected a number: integer, decimal or fraction n/d (a JSON number or a "
                     "string), got " + describe(node));
  }

  static std::string describe(const JNode& node) { return describe_json(node); }

  Where at(const JNode& node, std::string field) const {
    return Where{name_, node.line, node.column, std::move(field)};
  }
  Where at(const JKey& key, std::string field) const {
    return Where{name_, key.line, key.column, std::move(field)};
  }

  const std::string& name_;
  const ReadOptions& options_;
};

}  // namespace

JNode parse_json_tree(std::string_view text, const std::string& name) {
  reject_nul_bytes(text, name);
  const std::string neutral = neutralize_numbers(text);
  Builder builder(text, name);
  nlohmann::json::sax_parse(neutral.data(), neutral.data() + neutral.size(), &builder,
                            nlohmann::json::input_format_t::json, /*strict=*/true,
                            /*ignore_comments=*/false);
  return builder.take_root();
}

std::string json_key_path(const std::string& parent, const std::string& key) { return key_path(parent, key); }
std::string json_index_path(const std::string& parent, std::size_t i) { return index_path(parent, i); }

std::string describe_json(const JNode& node) {
  switch (node.kind) {
    case JNode::Kind::Object:
      return "an object";
    case JNode::Kind::Array:
      if (node.truncated) return "an array";
      return "an array of " + plural(node.items.size(), "element", "elements");
    case JNode::Kind::String:
      return "the string \"" + quote_excerpt(node.text) + "\"";
    case JNode::Kind::Number:
      return "the number " + quote_excerpt(node.raw);
    case JNode::Kind::True:
      return "true";
    case JNode::Kind::False:
      return "false";
    case JNode::Kind::Null:
      return "null";
  }
  return "a value";
}


ContactSet read_contacts_json(std::string_view text, const std::string& name, const ReadOptions& options) {
  return Validator(name, options).run(parse_json_tree(text, name));
}

}  // namespace exactgrasp
