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
#include "reader_detail.hpp"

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
using reader_detail::has_bom;
using reader_detail::is_continuation;
using reader_detail::is_digit;
using reader_detail::orient_edges;
using reader_detail::plural;
using reader_detail::PositionCounter;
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

}  // namespace exactgrasp
