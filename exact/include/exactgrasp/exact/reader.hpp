// Readers for the formats of docs/formats.md. Every error is an InputError naming file, line, column, field.
//
// Positions: lines and columns are 1-based. A column counts characters (UTF-8 code points; a tab
// is one column) from the start of the line, not counting a UTF-8 byte-order mark at the start of
// the file. The column of an error is the start of the offending token or field.
#pragma once
#include <cstddef>
#include <functional>
#include <string>
#include <string_view>
#include <vector>

#include "exactgrasp/exact/contact.hpp"
#include "exactgrasp/exact/error.hpp"
#include "exactgrasp/exact/rational.hpp"

namespace exactgrasp {

// An exact rational from text: integer, decimal with optional exponent, or fraction n/d.
// "0.1" is 1/10. The digits are turned into integers directly; nothing goes through double.
//
// Grammar (nothing else is accepted; no whitespace anywhere, not even around the text):
//   number   = [sign] digits "/" digits                   fraction: 7/3, -1/1000000007, +2/4
//            | [sign] mantissa [("e"|"E") [sign] digits]  integer or decimal: -3, 0.25, -2E+4
//   mantissa = digits ["." [digits]] | "." digits         so "5." and ".5" are accepted, "." is not
//   sign     = "+" | "-"                                  a leading "+" is accepted
//   digits   = one or more of 0-9                         leading zeros are accepted ("007" is 7)
// A denominator has no sign ("1/-2" is an error: write "-1/2") and must not be zero. A fraction's
// parts are integers ("1.5/2" and "1e3/2" are errors). The written exponent must lie within
// ±kMaxExponent whatever the mantissa ("0e999999" is an error too). Rejected with an InputError at
// `where`: nan, inf, hex (0x10), 1/0, empty text, "1e99999999999", text longer than kMaxNumberLength.
Q parse_rational(std::string_view text, const Where& where);

// The largest decimal exponent accepted (1e100000 is fine, 1e99999999999 is an error).
inline constexpr long kMaxExponent = 100000;
// The largest number of characters in one number (keeps GMP from being asked for absurd sizes).
inline constexpr std::size_t kMaxNumberLength = 100000;

// How numbers are taken. `as_double`: every number is rounded to the nearest binary64 (correctly,
// through MPFR, subnormals included) as it is read, before anything is computed from it — what a
// double-based tool sees; a number beyond the double range is an InputError. (--as-double)
// The most contacts any command accepts: grasp indices, the verifier's triple ranks and every
// format assume n < 2^21 (n(n-1)(n-2) fits in 63 bits).
inline constexpr std::size_t kMaxContacts = (std::size_t{1} << 21) - 1;

struct ReadOptions {
  ReadOptions() = default;
  explicit ReadOptions(bool as_double_numbers) : as_double(as_double_numbers) {}
  bool as_double = false;
  // A set with more contacts is an InputError at the first contact too many (its file and line),
  // raised as soon as that contact is read — not after the whole file has been parsed. A command
  // that needs a smaller bound (enumerate's bitmaps in --max-memory) lowers it and says why in
  // `max_contacts_reason` (appended to the message).
  std::size_t max_contacts = kMaxContacts;
  std::string max_contacts_reason;
};

// A contact set from a file: .json, or plain text (.txt, .csv, anything else) per formats.md.
ContactSet read_contact_file(const std::string& path, const ReadOptions& options = {});
// The same from text already in memory; `name` is used in messages and picks the format
// (a name ending in .json, in any letter case, is JSON; anything else is plain text).
//
// JSON: {"contacts": [ {"p": [x, y], "n": [nx, ny], "mu": m, "id": "..."}
//                    | {"p": [x, y], "edges": [[lx, ly], [rx, ry]], "id": "..."} ]}
//   Numbers are JSON numbers (read at their written decimal text, never as a double) or strings
//   holding a number of parse_rational's grammar. "mu" is required with "n" (use 0 for a
//   frictionless contact) and forbidden with "edges"; "id" is optional and must be a string.
//   Edges: see "Edge labels" below.
//   Unknown keys, duplicate keys, "n" together with "edges", wrong types and wrong array lengths
//   are errors; so is a missing "contacts" key. An empty "contacts" array is zero contacts.
//   Field paths in messages look like "contacts[2].mu" or "contacts[0].edges[1][0]"; errors
//   about a key point at the key, errors about a value at the value, a missing key at the
//   object's "{". Each Contact's `where` is the position of its "{" with field "contacts[i]".
//   Malformed JSON (including trailing garbage) is reported at the start of the offending token.
// Plain text: see read_contacts_text.
//
// Edge labels (both formats): explicit edges must be nonzero and not opposite. The cone they span
// is the same set whichever one is called left, so if the cone from the given right edge
// counter-clockwise to the given left edge would span more than π, the two are relabelled
// (formats.md's own example writes them that way round); the stored Contact always has the cone
// from `right` counter-clockwise to `left` spanning [0, π), i.e. edge_problem() holds for it.
ContactSet read_contacts(std::string_view text, const std::string& name, const ReadOptions& options = {});
ContactSet read_contacts_json(std::string_view text, const std::string& name,
                              const ReadOptions& options = {});
// Plain text: one contact per line, `x y nx ny mu` (5 fields) or `x y lx ly rx ry` (6 fields);
// fields as split by for_each_text_line. Field names in messages are "field 5 (mu)" etc. An
// empty file (or one with only comments) is zero contacts. Each Contact's `where` is the line
// and the column of its first field, with an empty field name.
ContactSet read_contacts_text(std::string_view text, const std::string& name,
                              const ReadOptions& options = {});

// Ids name contacts (verify --ids, draw labels): the first contact whose nonempty id an earlier
// contact already has is an InputError at that contact's `where`, field "id" (read_contacts, and
// the API's contact_set for sets built in code or from Python).
void check_unique_ids(const ContactSet& set);
// The same over any list of `count` contacts, given each one's id and `where` (the spatial reader).
void check_unique_ids(std::size_t count, const std::function<const std::string&(std::size_t)>& id,
                      const std::function<const Where&(std::size_t)>& where);

// Whether a name ends in .json, in any letter case (read_contacts' choice of format).
bool is_json_name(const std::string& name);
// A number as read: `q` itself, or its nearest double under options.as_double (an InputError at
// `where` beyond the double range). Every contact reader takes its numbers through this.
Q take_number(Q q, const ReadOptions& options, const Where& where);
// Called before contact number `count` (0-based) is added: the first contact beyond
// options.max_contacts is an InputError at `where`.
void check_contact_count(std::size_t count, const ReadOptions& options, const Where& where);

// Whole file into memory, byte for byte; InputError (line 0) if it is missing, a directory or
// cannot be read. Read in chunks: a NUL byte is an InputError as soon as its chunk arrives, and
// so is an input longer than max_input_bytes() (never read an endless stream such as /dev/zero
// or `yes |` to its end).
std::string read_file(const std::string& path);

// The largest input file read_file (and the streamed grasp-list reader) accepts, in bytes.
// Default kDefaultMaxInputBytes; the command line's --max-input BYTES sets it.
inline constexpr std::size_t kDefaultMaxInputBytes = std::size_t{1} << 30;
std::size_t max_input_bytes();
void set_max_input_bytes(std::size_t bytes);

// The most fields of a plain-text line that are split and kept (contacts have 5 or 6, grasps
// 2-4): for_each_text_line keeps kMaxFieldsPerLine + 1 of a longer line, sets TextLine::more and
// does not look at the rest, so a 200 MB line of fields costs no more than its bytes.
inline constexpr std::size_t kMaxFieldsPerLine = 4096;

// ---- Plain-text line splitting, shared by the contact and grasp-list readers ----
//
// Lines end at "\n"; "\r" counts as whitespace, so "\r\n" endings work. "#" starts a comment that
// runs to the end of the line. Fields are separated by whitespace, or by one comma with optional
// whitespace around it. Two commas in a row, or a comma at the start or end of a line, make an
// empty field (TextField::text empty); the callers report those as errors. Lines without fields
// (blank or comment-only) are skipped. A NUL byte anywhere is an InputError ("not a text file").
// A UTF-8 byte-order mark at the start of the text is skipped.
struct TextField {
  std::string_view text;
  std::size_t column = 0;  // 1-based column of the field's first character
};
struct TextLine {
  std::size_t line = 0;        // 1-based line number
  std::vector<TextField> fields;
  std::size_t end_column = 0;  // column just after the last field (for "missing field" errors)
  bool more = false;           // the line has more than kMaxFieldsPerLine fields (only that many + 1 kept)
};
void for_each_text_line(std::string_view text, const std::string& name,
                        const std::function<void(const TextLine&)>& visit);

// A copy of JSON text in which every complete number token (outside strings) reads "0" padded with
// spaces to the same length, so that a JSON parser never converts a number (no overflow on 1e400,
// offsets unchanged). If `originals` is given, it receives each number's written text in order:
// the k-th number event of a parse of the copy is the k-th entry.
std::string neutralize_json_numbers(std::string_view text, std::vector<std::string_view>* originals);

// Throws an InputError at the first NUL byte of `text` (if any), naming its line and column.
void reject_nul_bytes(std::string_view text, const std::string& name);

// `text` shortened to at most `max_bytes` (plus "...") with control bytes shown as \xNN, for quoting
// user input in messages.
std::string quote_excerpt(std::string_view text, std::size_t max_bytes = 40);

// `text` as well-formed UTF-8: each ill-formed sequence (a stray or truncated byte, an overlong
// form, a surrogate, beyond U+10FFFF) is replaced by one U+FFFD per maximal subpart (Unicode's
// recommended practice). For writing names — file names, ids — into JSON, SVG and HTML.
std::string valid_utf8(std::string_view text);

}  // namespace exactgrasp
