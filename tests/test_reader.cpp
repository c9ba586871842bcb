// Tests of exact/reader: numbers, contact sets (JSON and plain text), files.
#include <doctest/doctest.h>

#include <chrono>
#include <functional>
#include <filesystem>
#include <fstream>
#include <string>
#include <utility>

#include "exactgrasp/exact/reader.hpp"

using namespace exactgrasp;

namespace {

// 1-based line and column of the `nth` occurrence of `needle` in ASCII `text`.
std::pair<std::size_t, std::size_t> pos_of(const std::string& text, const std::string& needle,
                                           std::size_t nth = 0) {
  std::size_t at = text.find(needle);
  for (std::size_t k = 0; k < nth && at != std::string::npos; ++k) at = text.find(needle, at + 1);
  REQUIRE_MESSAGE(at != std::string::npos, "needle not found: " << needle);
  std::size_t line = 1, col = 1;
  for (std::size_t i = 0; i < at; ++i) {
    if (text[i] == '\n') {
      ++line;
      col = 1;
    } else {
      ++col;
    }
  }
  return {line, col};
}

Q q(const char* s) {  // GMP's own parser, for integers and n/d only
  Q r(s);
  r.canonicalize();
  return r;
}

mpz_class pow10(unsigned long e) {
  mpz_class r;
  mpz_ui_pow_ui(r.get_mpz_t(), 10UL, e);
  return r;
}

Q num(std::string_view s) { return parse_rational(s, Where{"<test>", 1, 1, "x"}); }

// Checks that `f` throws an InputError at file:line:column with the given field and a message
// containing `text`. A function, not a macro, to keep the tests quick to compile; the call site
// is logged with every failure.
void check_input_error(const char* site_file, int site_line, const char* expr,
                       const std::function<void()>& f, const std::string& file, std::size_t line,
                       std::size_t column, const std::string& field, const std::string& text) {
  INFO("called at " << site_file << ":" << site_line << ": " << expr);
  try {
    f();
  } catch (const InputError& e) {
    INFO("what(): " << std::string(e.what()));
    CHECK(e.where().file == file);
    CHECK(e.where().line == line);
    CHECK(e.where().column == column);
    CHECK(e.where().field == field);
    CHECK_MESSAGE(std::string(e.what()).find(text) != std::string::npos, "message lacks: " << text);
    return;
  }
  FAIL_CHECK("no InputError");
}

void check_json_error(const char* site_file, int site_line, const std::string& text,
                      const std::string& needle, std::size_t nth, const std::string& field,
                      const std::string& message) {
  const auto [line, column] = pos_of(text, needle, nth);
  check_input_error(site_file, site_line, "read_contacts_json", [&] { read_contacts_json(text, "c.json"); },
                    "c.json", line, column, field, message);
}

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

}  // namespace

#define CHECK_INPUT_ERROR(expr, ...) \
  check_input_error(__FILE__, __LINE__, #expr, [&] { (void)(expr); }, __VA_ARGS__)
#define CHECK_JSON_ERROR(...) check_json_error(__FILE__, __LINE__, __VA_ARGS__)


// ---------------------------------------------------------------------------------------------
TEST_CASE("parse_rational: exact values") {
  CHECK(num("0.1") == Q(1, 10));
  CHECK(num("0.1") != Q(0.1));  // not the binary64 value nearest to 0.1
  CHECK(num("1.5e-3") == Q(3, 2000));
  CHECK(num("-2E+4") == Q(-20000));
  CHECK(num("2e4") == Q(20000));
  CHECK(num("7/3") == Q(7, 3));
  CHECK(num("-1/1000000007") == Q(-1, 1000000007));
  CHECK(num("-3") == Q(-3));
  CHECK(num("0.25") == Q(1, 4));
  CHECK(num("12.5e-1") == Q(5, 4));
  CHECK(num("0.000001e6") == Q(1));
  CHECK(num("1E0") == Q(1));
  CHECK(num("-0") == Q(0));
  CHECK(num("-0.0e-5") == Q(0));
  CHECK(num("0e100000") == Q(0));
  CHECK(num("007") == Q(7));                 // leading zeros are accepted
  CHECK(num("1e-0007") == Q(1, 10000000));   // and in exponents
  // Decision: a leading '+' is accepted (on integers, decimals and a fraction's numerator).
  CHECK(num("+3") == Q(3));
  CHECK(num("+0.5") == Q(1, 2));
  CHECK(num("+1/2") == Q(1, 2));
  // Decision: ".5" and "5." are accepted.
  CHECK(num(".5") == Q(1, 2));
  CHECK(num("-.5") == Q(-1, 2));
  CHECK(num("5.") == Q(5));
  CHECK(num("5.e1") == Q(50));
  CHECK(num(".5e-1") == Q(1, 20));
  // Fractions are canonical.
  const Q half = num("2/4");
  CHECK(half == Q(1, 2));
  CHECK(half.get_den() == 2);
  CHECK(num("-6/4").get_num() == -3);
  CHECK(num("0/5") == Q(0));
  CHECK(num("0/5").get_den() == 1);
  // Big numbers, exactly.
  CHECK(num("123456789012345678901234567890") == q("123456789012345678901234567890"));
  CHECK(num("-123456789012345678901234567890/7") == q("-123456789012345678901234567890/7"));
  CHECK(num("1e100000") == Q(pow10(100000)));
  CHECK(num("-1e-100000") == Q(mpz_class(-1), pow10(100000)));
  CHECK(num("2.5e100000") == Q(mpz_class(25) * pow10(99999)));
  CHECK(num("1e+100000") == Q(pow10(100000)));
  const std::string longest(kMaxNumberLength, '9');
  CHECK(num(longest) == Q(pow10(kMaxNumberLength) - 1));
  const std::string tiny = "0." + std::string(kMaxNumberLength - 3, '0') + "1";
  CHECK(tiny.size() == kMaxNumberLength);
  CHECK(num(tiny) == Q(mpz_class(1), pow10(kMaxNumberLength - 2)));
}

TEST_CASE("parse_rational: rejections say what was expected, at the given place") {
  const Where w{"f.txt", 3, 7, "field 2 (y)"};
  const char* expected = "expected a number: integer, decimal or fraction n/d, got ";
  CHECK_INPUT_ERROR(parse_rational("nan", w), "f.txt", 3, 7, "field 2 (y)",
                    "expected a number: integer, decimal or fraction n/d, got 'nan'");
  CHECK_INPUT_ERROR(parse_rational("nan", w), "f.txt", 3, 7, "field 2 (y)",
                    "f.txt:3:7: field 2 (y): expected a number");
  for (const char* bad :
       {"NaN", "inf", "-inf", "+inf", "Infinity", "0x10", "0X1", "0b1", " 1", "1 ", "1 2", "1\t",
        "1e", "1e+", "1E-", "e5", ".", "-", "+", "--1", "+-1", "-+1", ".e1", "1..2", "1.2.3",
        "1e5.5", "1e5e5", "1_000", "1,5", "1/", "/2", "1//2", "1/2/3", "1.5/2", "1/2.0", "1e3/2",
        "1/2e3", "1/+2", "1/-2", "-1/-2", "\xEF\xBC\x91", "1\xC2\xA0", "1/", "0x", "\x01"}) {
    CAPTURE(bad);
    CHECK_INPUT_ERROR(parse_rational(bad, w), "f.txt", 3, 7, "field 2 (y)", expected);
  }
  CHECK_INPUT_ERROR(parse_rational("1/-2", w), "f.txt", 3, 7, "field 2 (y)",
                    "write -1/2, not 1/-2");
  CHECK_INPUT_ERROR(parse_rational("1.5/2", w), "f.txt", 3, 7, "field 2 (y)",
                    "fraction are integers");
  CHECK_INPUT_ERROR(parse_rational("", w), "f.txt", 3, 7, "field 2 (y)",
                    "expected a number: integer, decimal or fraction n/d, got nothing");
  CHECK_INPUT_ERROR(parse_rational("1/0", w), "f.txt", 3, 7, "field 2 (y)",
                    "got '1/0' whose denominator is zero");
  CHECK_INPUT_ERROR(parse_rational("0/0", w), "f.txt", 3, 7, "field 2 (y)", "denominator is zero");
  CHECK_INPUT_ERROR(parse_rational("-5/000", w), "f.txt", 3, 7, "field 2 (y)",
                    "denominator is zero");
  CHECK_INPUT_ERROR(parse_rational("1e99999999999", w), "f.txt", 3, 7, "field 2 (y)",
                    "got '1e99999999999' whose exponent is beyond +-100000");
  CHECK_INPUT_ERROR(parse_rational("1e100001", w), "f.txt", 3, 7, "field 2 (y)", "exponent");
  CHECK_INPUT_ERROR(parse_rational("1e-100001", w), "f.txt", 3, 7, "field 2 (y)", "exponent");
  CHECK_INPUT_ERROR(parse_rational("0e100001", w), "f.txt", 3, 7, "field 2 (y)", "exponent");
  // An exponent with a billion digits must not overflow (and is cut by the length limit).
  CHECK_INPUT_ERROR(parse_rational("1e" + std::string(99990, '9'), w), "f.txt", 3, 7,
                    "field 2 (y)", "exponent");
  CHECK_INPUT_ERROR(parse_rational(std::string(kMaxNumberLength + 1, '1'), w), "f.txt", 3, 7,
                    "field 2 (y)", "the limit is 100000");
  // Long or binary text is quoted shortened and escaped.
  try {
    parse_rational(std::string(500, 'x'), w);
    FAIL("no error");
  } catch (const InputError& e) {
    CHECK(std::string(e.what()).size() < 200);
    CHECK(std::string(e.what()).find("...") != std::string::npos);
  }
  try {
    parse_rational(std::string("1\x01", 2), w);
    FAIL("no error");
  } catch (const InputError& e) {
    CHECK(std::string(e.what()).find("'1\\x01'") != std::string::npos);
  }
}

TEST_CASE("parse_rational: a megabyte of digits is rejected quickly") {
  const auto t0 = std::chrono::steady_clock::now();
  const std::string digits(1 << 20, '7');
  CHECK_THROWS_AS(num(digits), InputError);
  CHECK(seconds_since(t0) < 5.0);
}

// ---------------------------------------------------------------------------------------------
TEST_CASE("text: contacts from normals get the edges of theory section 1") {
  const std::string text =
      "# x y nx ny mu\n"
      "\n"
      "0 1/2 1 0 1/2\n"
      "  1.5e-3, -2E+4 ,0,-2,\t3   # comment\n"
      "1 1 3 4 0\n";
  const ContactSet set = read_contacts_text(text, "c.txt");
  REQUIRE(set.size() == 3);
  CHECK(set.source == "c.txt");
  // n = (1, 0), mu = 1/2: n_perp = (0, 1), e_l = (1, 1/2), e_r = (1, -1/2).
  const Contact& c0 = set.contacts[0];
  CHECK(c0.p == Vec2{Q(0), Q(1, 2)});
  CHECK(c0.left == Vec2{Q(1), Q(1, 2)});
  CHECK(c0.right == Vec2{Q(1), Q(-1, 2)});
  CHECK(c0.where.file == "c.txt");
  CHECK(c0.where.line == 3);
  CHECK(c0.where.column == 1);
  CHECK(c0.id.empty());
  // n = (0, -2), mu = 3: n_perp = (2, 0), e_l = (6, -2), e_r = (-6, -2).
  const Contact& c1 = set.contacts[1];
  CHECK(c1.p == Vec2{Q(3, 2000), Q(-20000)});
  CHECK(c1.left == Vec2{Q(6), Q(-2)});
  CHECK(c1.right == Vec2{Q(-6), Q(-2)});
  CHECK(c1.where.line == 4);
  CHECK(c1.where.column == 3);
  // mu = 0: a frictionless contact, both edges equal the normal.
  const Contact& c2 = set.contacts[2];
  CHECK(c2.left == Vec2{Q(3), Q(4)});
  CHECK(c2.right == Vec2{Q(3), Q(4)});
  CHECK_FALSE(edge_problem(c0.left, c0.right).has_value());
  CHECK_FALSE(edge_problem(c1.left, c1.right).has_value());
}

TEST_CASE("text: explicit edges, CRLF, BOM, tabs, commas") {
  const std::string text = "\xEF\xBB\xBF" "0,0,-1,-1,-1,1\r\n\r\n 1/3\t2/3 0 1 0 1 # frictionless\r\n";
  const ContactSet set = read_contacts_text(text, "e.csv");
  REQUIRE(set.size() == 2);
  CHECK(set.contacts[0].p == Vec2{Q(0), Q(0)});
  CHECK(set.contacts[0].left == Vec2{Q(-1), Q(-1)});
  CHECK(set.contacts[0].right == Vec2{Q(-1), Q(1)});
  CHECK(set.contacts[0].where.line == 1);
  CHECK(set.contacts[0].where.column == 1);  // the BOM is not a column
  CHECK(set.contacts[1].p == Vec2{Q(1, 3), Q(2, 3)});
  CHECK(set.contacts[1].left == Vec2{Q(0), Q(1)});
  CHECK(set.contacts[1].where.line == 3);
  CHECK(set.contacts[1].where.column == 2);
  // CRLF: an error on line 2 still has the right line and column, and "\r" is not in the field.
  CHECK_INPUT_ERROR(read_contacts_text("0 0 1 0 1\r\n0 0 1 0 x\r\n", "w.txt"), "w.txt", 2, 9,
                    "field 5 (mu)", "got 'x'");
}

TEST_CASE("edges given right-before-left are relabelled, not rejected") {
  // Decision: the cone of two nonzero, non-opposite directions is one set whichever is called
  // left; formats.md's own example lists [left, right] the other way round (its cone from the
  // second edge counter-clockwise to the first would span 3π/2). The reader relabels so that
  // the cone from right counter-clockwise to left spans less than π.
  const ContactSet t = read_contacts_text("0 0 1 -1 1 1\n0 0 1 1 1 -1\n", "s.txt");
  REQUIRE(t.size() == 2);
  for (const Contact& c : t.contacts) {
    CHECK(c.left == Vec2{Q(1), Q(1)});
    CHECK(c.right == Vec2{Q(1), Q(-1)});
    CHECK_FALSE(edge_problem(c.left, c.right).has_value());
  }
  const ContactSet j = read_contacts_json(
      R"({"contacts": [{"p": [0, 0], "edges": [[-1, 1], [-1, -1]]}]})", "s.json");
  CHECK(j.contacts[0].left == Vec2{Q(-1), Q(-1)});
  CHECK(j.contacts[0].right == Vec2{Q(-1), Q(1)});
  CHECK(cross(j.contacts[0].right, j.contacts[0].left) > 0);
}

TEST_CASE("text: empty and comment-only files have zero contacts") {
  CHECK(read_contacts_text("", "e.txt").size() == 0);
  CHECK(read_contacts_text("\n\n   \n# nothing\n  # here\n", "e.txt").size() == 0);
  CHECK(read_contacts_text("0 0 1 0 1", "e.txt").size() == 1);  // no final newline
}

TEST_CASE("text: every rejection names line, column and field") {
  const std::string f = "t.txt";
  // Wrong field counts.
  CHECK_INPUT_ERROR(read_contacts_text("0 0 1 0 1\n0 0 1 0\n", f), f, 2, 8, "field 5",
                    "missing field: a contact line has 5 fields (x y nx ny mu) or 6 fields");
  CHECK_INPUT_ERROR(read_contacts_text("0 0 1 0\n", f), f, 1, 8, "field 5", "this one has 4 fields");
  CHECK_INPUT_ERROR(read_contacts_text("7\n", f), f, 1, 2, "field 2", "this one has 1 field");
  CHECK_INPUT_ERROR(read_contacts_text("0 0 1 0 1 1 9\n", f), f, 1, 13, "field 7",
                    "unexpected field");
  CHECK_INPUT_ERROR(read_contacts_text("0 0 1 0 1 1 9 9 # c\n", f), f, 1, 13, "field 7",
                    "this one has 8");
  // Decision: an empty field (two commas, or a leading/trailing comma) is an error.
  CHECK_INPUT_ERROR(read_contacts_text("0,,1,0,1\n", f), f, 1, 3, "field 2 (y)", "empty field");
  CHECK_INPUT_ERROR(read_contacts_text("0, ,1,0,1\n", f), f, 1, 4, "field 2 (y)", "empty field");
  CHECK_INPUT_ERROR(read_contacts_text("0 0 1 0 1,\n", f), f, 1, 11, "field 6 (ry)",
                    "empty field");
  CHECK_INPUT_ERROR(read_contacts_text(",0 0 1 0 1\n", f), f, 1, 1, "field 1 (x)", "empty field");
  // Bad numbers, each at its field.
  CHECK_INPUT_ERROR(read_contacts_text("\n# c\nnan 0 1 0 1\n", f), f, 3, 1, "field 1 (x)",
                    "expected a number: integer, decimal or fraction n/d, got 'nan'");
  CHECK_INPUT_ERROR(read_contacts_text("0 0x10 1 0 1\n", f), f, 1, 3, "field 2 (y)", "'0x10'");
  CHECK_INPUT_ERROR(read_contacts_text("0 0 1/0 0 1\n", f), f, 1, 5, "field 3 (nx)",
                    "denominator is zero");
  CHECK_INPUT_ERROR(read_contacts_text("0 0 1 inf 1\n", f), f, 1, 7, "field 4 (ny)", "'inf'");
  CHECK_INPUT_ERROR(read_contacts_text("0 0 1 0 1e99999999999\n", f), f, 1, 9, "field 5 (mu)",
                    "exponent");
  CHECK_INPUT_ERROR(read_contacts_text("0 0 1 0 1 ;\n", f), f, 1, 11, "field 6 (ry)", "';'");
  CHECK_INPUT_ERROR(read_contacts_text("0;0 1 0 1 1\n", f), f, 1, 1, "field 1 (x)", "'0;0'");
  // Contact contract.
  CHECK_INPUT_ERROR(read_contacts_text("0 0 0 0 1\n", f), f, 1, 5, "field 3 (nx)",
                    "the normal (nx, ny) is the zero vector");
  CHECK_INPUT_ERROR(read_contacts_text("0 0 0 1 -1/2\n", f), f, 1, 9, "field 5 (mu)",
                    "mu must be >= 0, got -1/2");
  CHECK_INPUT_ERROR(read_contacts_text("0 0 0 0 1 0\n", f), f, 1, 5, "field 3 (lx)",
                    "left edge (lx, ly) is the zero vector");
  CHECK_INPUT_ERROR(read_contacts_text("0 0 1 0 0 0\n", f), f, 1, 9, "field 5 (rx)",
                    "right edge (rx, ry) is the zero vector");
  CHECK_INPUT_ERROR(read_contacts_text("0 0 1 0 -1 0\n", f), f, 1, 5, "fields 3-6 (lx ly rx ry)",
                    "opposite");
  // NUL bytes.
  CHECK_INPUT_ERROR(read_contacts_text(std::string("0 0 1 0 1\n0 0\0 1 0 1\n", 21), f), f, 2, 4,
                    "", "NUL byte");
  CHECK_INPUT_ERROR(read_contacts_text(std::string("# \0\n", 4), f), f, 1, 3, "", "NUL byte");
  // Messages have the documented shape.
  try {
    read_contacts_text("0 0 1 0 1\n0 0 1 0 -1\n", f);
    FAIL("no error");
  } catch (const InputError& e) {
    CHECK(std::string(e.what()) == "t.txt:2:9: field 5 (mu): the friction coefficient mu must be "
                                   ">= 0, got -1");
  }
}

TEST_CASE("text: columns count characters, not bytes") {
  // The comment holds multibyte characters only on other lines; within a line, columns of
  // later fields must not count the continuation bytes of earlier ones.
  CHECK_INPUT_ERROR(read_contacts_text("0 0 1 0 1 2 \xC3\xA9\n", "u.txt"), "u.txt", 1, 13,
                    "field 7", "unexpected field");
  CHECK_INPUT_ERROR(read_contacts_text("\xC3\xA9\xC3\xA9 0 1 0 1 2 3\n", "u.txt"), "u.txt", 1, 14,
                    "field 7", "unexpected field");
}

TEST_CASE("text: large inputs are linear") {
  std::string many;
  for (int i = 0; i < 100000; ++i) many += "0 1/2 1 0 1/3\n";
  auto t0 = std::chrono::steady_clock::now();
  CHECK(read_contacts_text(many, "big.txt").size() == 100000);
  CHECK(seconds_since(t0) < 20.0);
  // One megabyte line of digits, and of one-character fields.
  t0 = std::chrono::steady_clock::now();
  CHECK_INPUT_ERROR(read_contacts_text(std::string(1 << 20, '3') + " 0 1 0 1\n", "big.txt"),
                    "big.txt", 1, 1, "field 1 (x)", "the limit is 100000");
  std::string fields;
  for (int i = 0; i < 500000; ++i) fields += "1 ";
  // Bounded as read (issue 16): the split stops at field kMaxFieldsPerLine + 1.
  CHECK_INPUT_ERROR(read_contacts_text(fields, "big.txt"), "big.txt", 1, 13, "field 7",
                    "this one has more than 4096");
  CHECK(seconds_since(t0) < 5.0);
}

// ---------------------------------------------------------------------------------------------
TEST_CASE("json: the example of formats.md") {
  const std::string text = R"({
  "contacts": [
    { "p": ["0", "1/2"], "n": ["1", "0"], "mu": "1/2" },
    { "p": ["1", "0"], "edges": [["-1", "1"], ["-1", "-1"]], "id": "thumb" }
  ]
})";
  const ContactSet set = read_contacts_json(text, "ex.json");
  REQUIRE(set.size() == 2);
  CHECK(set.source == "ex.json");
  CHECK(set.contacts[0].p == Vec2{Q(0), Q(1, 2)});
  CHECK(set.contacts[0].left == Vec2{Q(1), Q(1, 2)});   // n + mu n_perp
  CHECK(set.contacts[0].right == Vec2{Q(1), Q(-1, 2)});  // n - mu n_perp
  CHECK(set.contacts[0].id.empty());
  CHECK(set.contacts[0].where.file == "ex.json");
  CHECK(set.contacts[0].where.line == 3);
  CHECK(set.contacts[0].where.column == 5);
  CHECK(set.contacts[0].where.field == "contacts[0]");
  CHECK(set.contacts[1].p == Vec2{Q(1), Q(0)});
  // Written [[-1, 1], [-1, -1]]: relabelled so that right -> left counter-clockwise is < π.
  CHECK(set.contacts[1].left == Vec2{Q(-1), Q(-1)});
  CHECK(set.contacts[1].right == Vec2{Q(-1), Q(1)});
  CHECK(set.contacts[1].id == "thumb");
  CHECK(set.contacts[1].where.line == 4);
  CHECK(set.contacts[1].where.field == "contacts[1]");
  // read_contacts picks JSON by the name, in any letter case.
  CHECK(read_contacts(text, "EX.JSON").size() == 2);
  CHECK(read_contacts(text, "ex.Json").size() == 2);
  CHECK_THROWS_AS(read_contacts(text, "ex.json.txt"), InputError);  // read as plain text
  CHECK_THROWS_AS(read_contacts(text, "json"), InputError);
}

TEST_CASE("json: numbers are read at their written decimal text") {
  const std::string text =
      R"({"contacts": [{"p": [0.1, 123456789012345678901234567890], "n": [1e400, -2E+4],)"
      R"( "mu": 1.5e-3},)"
      R"( {"p": [-0.0, 18446744073709551616], "n": [-9223372036854775809, 18446744073709551615],)"
      R"( "mu": 0}, {"p": ["7/3", "-1/1000000007"], "n": [" 1"], "mu": 0}]})";
  // The third contact is wrong on purpose (checked below); the first two are read exactly.
  CHECK_THROWS_AS(read_contacts_json(text, "n.json"), InputError);
  const std::string good = text.substr(0, text.find(", {\"p\": [\"7/3\"")) + "]}";
  const ContactSet set = read_contacts_json(good, "n.json");
  REQUIRE(set.size() == 2);
  CHECK(set.contacts[0].p.x == Q(1, 10));
  CHECK(set.contacts[0].p.x != Q(0.1));
  CHECK(set.contacts[0].p.y == q("123456789012345678901234567890"));
  const Q mu(3, 2000);
  const Vec2 n{Q(pow10(400)), Q(-20000)};
  const Contact expect = contact_from_normal(set.contacts[0].p, n, mu);
  CHECK(set.contacts[0].left == expect.left);
  CHECK(set.contacts[0].right == expect.right);
  CHECK(set.contacts[0].left == Vec2{n.x - mu * n.y, n.y + mu * n.x});
  CHECK(set.contacts[1].p == Vec2{Q(0), q("18446744073709551616")});
  CHECK(set.contacts[1].left == Vec2{q("-9223372036854775809"), q("18446744073709551615")});
  // Numbers as strings.
  const ContactSet s2 = read_contacts_json(
      R"({"contacts": [{"p": ["7/3", "-1/1000000007"], "n": ["0.1", "+1"], "mu": ".5"}]})",
      "s.json");
  CHECK(s2.contacts[0].p == Vec2{Q(7, 3), Q(-1, 1000000007)});
  CHECK(s2.contacts[0].left == Vec2{Q(1, 10) - Q(1, 2), Q(1) + Q(1, 20)});
  // String numbers may use forms JSON numbers cannot.
  const std::string big = "1e" + std::to_string(kMaxExponent);
  const ContactSet s3 = read_contacts_json(
      R"({"contacts": [{"p": [")" + big + R"(", 1E100000], "n": [1, 0], "mu": 0}]})", "b.json");
  CHECK(s3.contacts[0].p == Vec2{Q(pow10(100000)), Q(pow10(100000))});
}

TEST_CASE("json: accepted variations") {
  // Empty contacts array: zero contacts (decision).
  CHECK(read_contacts_json(R"({"contacts": []})", "e.json").size() == 0);
  // BOM, whitespace everywhere, key order free, duplicate ids are not an error.
  const ContactSet set = read_contacts_json(
      "\xEF\xBB\xBF\r\n{ \"contacts\" :\t[ {\"id\":\"a\",\"mu\":0,\"n\":[0,1],\"p\":[0,0]},\n"
      "{\"edges\":[[1,1],[1,1]],\"p\":[0,0],\"id\":\"a\"} ] }\n\n",
      "v.json");
  REQUIRE(set.size() == 2);
  CHECK(set.contacts[0].left == Vec2{Q(0), Q(1)});
  CHECK(set.contacts[0].where.line == 2);
  CHECK(set.contacts[0].where.column == 18);
  CHECK(set.contacts[1].left == set.contacts[1].right);
  CHECK(set.contacts[1].where.line == 3);
  CHECK(set.contacts[1].where.column == 1);
  CHECK(set.contacts[1].id == "a");
  // Escapes in ids are decoded.
  CHECK(read_contacts_json(R"({"contacts": [{"p":[0,0],"n":[1,0],"mu":0,"id":"t\u00e9\n"}]})",
                           "i.json")
            .contacts[0]
            .id == "t\xC3\xA9\n");
}

TEST_CASE("json: schema errors name line, column and field path") {
  const std::string head = R"({"contacts": [)";
  const std::string ok = R"({"p": [0, 0], "n": [1, 0], "mu": 1})";
  const auto doc = [&](const std::string& contact) { return head + ok + ",\n  " + contact + "]}"; };

  CHECK_JSON_ERROR("[]", "[", 0, "", "expected a JSON object {\"contacts\": [...]}, got an array");
  CHECK_JSON_ERROR("  3", "3", 0, "", "got the number 3");
  CHECK_JSON_ERROR("{}", "{", 0, "contacts", "missing: the top-level object needs a \"contacts\"");
  CHECK_JSON_ERROR(R"({"contacts": [], "extra": 1})", "\"extra\"", 0, "extra", "unknown key");
  CHECK_JSON_ERROR(R"({"Contacts": []})", "\"Contacts\"", 0, "Contacts", "unknown key");
  CHECK_JSON_ERROR(R"({"contacts": [], "contacts": []})", "\"contacts\"", 1, "contacts",
                   "duplicate key");
  CHECK_JSON_ERROR(R"({"contacts": {}})", "{}", 0, "contacts",
                   "expected an array of contacts, got an object");
  CHECK_JSON_ERROR(R"({"contacts": null})", "null", 0, "contacts", "got null");
  CHECK_JSON_ERROR(doc("1"), "1]", 0, "contacts[1]", "expected a contact object");
  CHECK_JSON_ERROR(doc("[]"), "[]", 0, "contacts[1]", "got an array of 0 elements");
  CHECK_JSON_ERROR(doc(R"({"p": [0, 0], "q": 1})"), "\"q\"", 0, "contacts[1].q",
                   "unknown key: a contact has \"p\" and either \"n\" with \"mu\" or \"edges\"");
  CHECK_JSON_ERROR(doc(R"({"p": [0, 0], "a b": 1})"), "\"a b\"", 0, "contacts[1][\"a b\"]",
                   "unknown key");
  CHECK_JSON_ERROR(doc(R"({"p": [0, 0], "n": [1, 0], "mu": 1, "p": [1, 1]})"), "\"p\"", 2,
                   "contacts[1].p", "duplicate key");
  CHECK_JSON_ERROR(doc(R"({"p": [0, 0], "n": [1, 0], "mu": 1, "mu": 2})"), "\"mu\"", 2,
                   "contacts[1].mu", "duplicate key");
  CHECK_JSON_ERROR(doc(R"({"n": [1, 0], "mu": 1})"), "{\"n\"", 0, "contacts[1].p",
                   "missing: a contact needs \"p\"");
  CHECK_JSON_ERROR(doc(R"({"p": [0, 0], "n": [1, 0]})"), "{\"p\"", 1, "contacts[1].mu",
                   "needs \"mu\"");
  CHECK_JSON_ERROR(doc(R"({"p": [0, 0], "mu": 1})"), "\"mu\"", 1, "contacts[1].mu",
                   "\"mu\" goes with a normal \"n\", which is missing");
  CHECK_JSON_ERROR(doc(R"({"p": [0, 0]})"), "{\"p\"", 1, "contacts[1]",
                   "needs either \"n\" with \"mu\" or \"edges\"");
  CHECK_JSON_ERROR(doc(R"({"p": [0, 0], "n": [1, 0], "edges": [[1, 1], [1, -1]]})"),
                   "\"edges\"", 0, "contacts[1].edges", "not both");
  CHECK_JSON_ERROR(doc(R"({"p": [0, 0], "edges": [[1, 1], [1, -1]], "n": [1, 0]})"), "\"n\"", 1,
                   "contacts[1].n", "not both");
  CHECK_JSON_ERROR(doc(R"({"p": [0, 0], "edges": [[1, 1], [1, -1]], "mu": 0})"), "\"mu\"", 1,
                   "contacts[1].mu", "not both");
  CHECK_JSON_ERROR(doc(R"({"p": [0, 0], "mu": 0, "edges": [[1, 1], [1, -1]]})"), "\"edges\"", 0,
                   "contacts[1].edges", "not both");
  // Shapes and types.
  CHECK_JSON_ERROR(doc(R"({"p": [0, 0, 0], "n": [1, 0], "mu": 1})"), "[0, 0, 0]", 0,
                   "contacts[1].p", "expected a position [x, y]: an array of 2 numbers, got an "
                                    "array of 3 elements");
  CHECK_JSON_ERROR(doc(R"({"p": [0], "n": [1, 0], "mu": 1})"), "[0]", 0, "contacts[1].p",
                   "got an array of 1 element");
  CHECK_JSON_ERROR(doc(R"({"p": "0 0", "n": [1, 0], "mu": 1})"), "\"0 0\"", 0, "contacts[1].p",
                   "got the string \"0 0\"");
  CHECK_JSON_ERROR(doc(R"({"p": [0, null], "n": [1, 0], "mu": 1})"), "null", 0,
                   "contacts[1].p[1]", "got null");
  CHECK_JSON_ERROR(doc(R"({"p": [true, 0], "n": [1, 0], "mu": 1})"), "true", 0,
                   "contacts[1].p[0]", "got true");
  CHECK_JSON_ERROR(doc(R"({"p": [0, 0], "n": [{}, 0], "mu": 1})"), "{}", 0, "contacts[1].n[0]",
                   "got an object");
  CHECK_JSON_ERROR(doc(R"({"p": [0, 0], "n": [1, 0], "mu": [1]})"), "[1]", 0, "contacts[1].mu",
                   "expected a number");
  CHECK_JSON_ERROR(doc(R"({"p": [0, 0], "n": [1, 0], "mu": 1, "id": 7})"), "7", 0,
                   "contacts[1].id", "expected a string, got the number 7");
  // Numbers.
  CHECK_JSON_ERROR(doc(R"({"p": [0, "nan"], "n": [1, 0], "mu": 1})"), "\"nan\"", 0,
                   "contacts[1].p[1]",
                   "expected a number: integer, decimal or fraction n/d, got 'nan'");
  CHECK_JSON_ERROR(doc(R"({"p": [0, " 1"], "n": [1, 0], "mu": 1})"), "\" 1\"", 0,
                   "contacts[1].p[1]", "got ' 1'");
  CHECK_JSON_ERROR(doc(R"({"p": [0, ""], "n": [1, 0], "mu": 1})"), "\"\"", 0, "contacts[1].p[1]",
                   "got nothing");
  CHECK_JSON_ERROR(doc(R"({"p": [0, 0], "n": ["1/0", 0], "mu": 1})"), "\"1/0\"", 0,
                   "contacts[1].n[0]", "denominator is zero");
  CHECK_JSON_ERROR(doc(R"({"p": [0, 0], "n": [1, 0], "mu": 1e99999999999})"), "1e99999999999",
                   0, "contacts[1].mu", "exponent is beyond");
  CHECK_JSON_ERROR(doc(R"({"p": [0, 0], "n": [1, 0], "mu": "0x10"})"), "\"0x10\"", 0,
                   "contacts[1].mu", "'0x10'");
  // Contact contract.
  CHECK_JSON_ERROR(doc(R"({"p": [0, 0], "n": [0, "0/3"], "mu": 1})"), "[0, \"0/3\"]", 0,
                   "contacts[1].n", "the normal is the zero vector");
  CHECK_JSON_ERROR(doc(R"({"p": [0, 0], "n": [1, 0], "mu": -1})"), "-1", 0, "contacts[1].mu",
                   "mu must be >= 0, got -1");
  CHECK_JSON_ERROR(doc(R"({"p": [0, 0], "n": [1, 0], "mu": "-1/3"})"), "\"-1/3\"", 0,
                   "contacts[1].mu", "got -1/3");
  CHECK_JSON_ERROR(doc(R"({"p": [0, 0], "edges": [[1, 0]]})"), "[[1, 0]]", 0,
                   "contacts[1].edges", "an array of 2 directions, got an array of 1 element");
  CHECK_JSON_ERROR(doc(R"({"p": [0, 0], "edges": [[1, 0], [1]]})"), "[1]]", 0,
                   "contacts[1].edges[1]", "the right edge [rx, ry]: an array of 2 numbers");
  CHECK_JSON_ERROR(doc(R"({"p": [0, 0], "edges": [[1, 0], [1, "x"]]})"), "\"x\"", 0,
                   "contacts[1].edges[1][1]", "got 'x'");
  CHECK_JSON_ERROR(doc(R"({"p": [0, 0], "edges": [["y", 0], [1, 0]]})"), "\"y\"", 0,
                   "contacts[1].edges[0][0]", "got 'y'");
  CHECK_JSON_ERROR(doc(R"({"p": [0, 0], "edges": [[1, 0], [1, [[0]]]]})"), "[[0]]", 0,
                   "contacts[1].edges[1][1]", "got an array");
  CHECK_JSON_ERROR(doc(R"({"p": [0, 0], "edges": [[0, 0], [1, 0]]})"), "[0, 0]", 2,
                   "contacts[1].edges[0]", "the left edge is the zero vector");
  CHECK_JSON_ERROR(doc(R"({"p": [0, 0], "edges": [[1, 0], [0, 0]]})"), "[0, 0]", 2,
                   "contacts[1].edges[1]", "the right edge is the zero vector");
  CHECK_JSON_ERROR(doc(R"({"p": [0, 0], "edges": [[1, 0], [-2, 0]]})"), "[[1, 0]", 0,
                   "contacts[1].edges", "opposite");
  // Columns count characters: three 2-byte characters before the key count as three columns.
  CHECK_INPUT_ERROR(
      read_contacts_json("{\"contacts\": [{\"id\": \"\xC3\xA9\xC3\xA9\xC3\xA9\", \"bogus\": 1}]}",
                         "u.json"),
      "u.json", 1, 29, "contacts[0].bogus", "unknown key");
}

TEST_CASE("json: syntax errors point at the offending token") {
  CHECK_JSON_ERROR(R"({"contacts": []} x)", "x", 0, "", "invalid JSON");
  CHECK_JSON_ERROR(R"({"contacts": []}})", "}", 1, "", "expected end of input");
  CHECK_JSON_ERROR(R"({"contacts": []} {"contacts": []})", "{", 1, "", "expected end of input");
  CHECK_JSON_ERROR(R"({"contacts": [tru]})", "tru", 0, "contacts[0]", "invalid literal");
  // "true" is a complete token: the error is at what follows it.
  CHECK_JSON_ERROR(R"({"contacts": [truex]})", "x", 0, "contacts[1]", "invalid literal");
  CHECK_JSON_ERROR(R"({"contacts": [{"p": [1x]}]})", "x", 0, "contacts[0].p[1]",
                   "invalid literal");
  CHECK_JSON_ERROR(R"({"contacts": [NaN]})", "NaN", 0, "contacts[0]", "invalid literal");
  CHECK_JSON_ERROR(R"({"contacts": [1,,2]})", ",", 1, "contacts[1]", "unexpected ','");
  CHECK_JSON_ERROR(R"({"contacts": [1,]})", "]", 0, "contacts[1]", "unexpected ']'");
  CHECK_JSON_ERROR("{\"contacts\": [{\"p\": [1 2]}]}", "2", 0, "contacts[0].p[1]",
                   "unexpected number literal; expected ']'");
  CHECK_JSON_ERROR("{\"contacts\": [{\"p\": [1.]}]}", "1.", 0, "contacts[0].p[0]",
                   "invalid number");
  CHECK_JSON_ERROR("{\"contacts\": [{\"p\": [-]}]}", "-", 0, "contacts[0].p[0]", "invalid number");
  CHECK_JSON_ERROR("{\"contacts\": [{\"p\": [+1]}]}", "+1", 0, "contacts[0].p[0]",
                   "invalid literal");
  CHECK_JSON_ERROR("{\"contacts\": [{\"p\": [.5]}]}", ".5", 0, "contacts[0].p[0]",
                   "invalid literal");
  CHECK_JSON_ERROR("{\"contacts\": [{\"p\": [--5]}]}", "--5", 0, "contacts[0].p[0]",
                   "invalid number");
  CHECK_JSON_ERROR("{\"contacts\": [{\"p\": [1e]}]}", "1e", 0, "contacts[0].p[0]",
                   "invalid number");
  CHECK_JSON_ERROR("{\"contacts\": [{\"p\": [0x10]}]}", "x10", 0, "contacts[0].p[1]",
                   "invalid literal");
  CHECK_JSON_ERROR("{\"contacts\": [{\"p\" [1, 2]}]}", "[1", 0, "contacts[0].p",
                   "expected ':'");
  CHECK_JSON_ERROR("{\"contacts\": [{p: 1}]}", "p:", 0, "contacts[0]", "invalid literal");
  CHECK_JSON_ERROR("{\"contacts\": [{'p': 1}]}", "'p'", 0, "contacts[0]", "invalid literal");
  CHECK_JSON_ERROR("{\"contacts\": [{\"id\": \"a\tb\"}]}", "\"a", 0, "contacts[0].id",
                   "control character");
  CHECK_JSON_ERROR("{\"contacts\": [{\"id\": \"a\\qb\"}]}", "\"a", 0, "contacts[0].id",
                   "forbidden character after backslash");
  CHECK_JSON_ERROR("{\"contacts\": [{\"id\": \"\xFF\"}]}", "\"\xFF", 0, "contacts[0].id",
                   "UTF-8");
  CHECK_JSON_ERROR("{\"contacts\": [] // comment\n}", "/", 0, "contacts", "invalid literal");
  // Multi-line input: line and column.
  CHECK_JSON_ERROR("{\n  \"contacts\": [\n    {\"p\": [0, 0], \"n\": [1, 0], \"mu\": 1}\n"
                   "    {\"p\": [0, 0]}\n  ]\n}\n",
                   "{\"p\": [0, 0]}", 0, "contacts[1]", "expected ']'");
  // End of input: the position just after the last character.
  CHECK_INPUT_ERROR(read_contacts_json("{\"contacts\": [", "c.json"), "c.json", 1, 15,
                    "contacts[0]", "unexpected end of input");
  CHECK_INPUT_ERROR(read_contacts_json("{\"contacts\": [\n  \n", "c.json"), "c.json", 3, 1,
                    "contacts[0]", "unexpected end of input");
  CHECK_INPUT_ERROR(read_contacts_json("{\"contacts\": [tr", "c.json"), "c.json", 1, 15,
                    "contacts[0]", "invalid literal");
  CHECK_INPUT_ERROR(read_contacts_json("{\"contacts\": [\"abc", "c.json"), "c.json", 1, 15,
                    "contacts[0]", "invalid string");
  CHECK_INPUT_ERROR(read_contacts_json("", "c.json"), "c.json", 1, 1, "",
                    "unexpected end of input");
  CHECK_INPUT_ERROR(read_contacts_json("\n\n", "c.json"), "c.json", 3, 1, "",
                    "unexpected end of input");
  CHECK_INPUT_ERROR(read_contacts_json(std::string("{\"contacts\":\n [\0]}", 17), "c.json"),
                    "c.json", 2, 3, "", "NUL byte");
}

TEST_CASE("json: deep nesting and large inputs do not hang or crash") {
  auto t0 = std::chrono::steady_clock::now();
  const std::size_t depth = 200000;
  const std::string deep =
      "{\"contacts\": [" + std::string(depth, '[') + std::string(depth, ']') + "]}";
  CHECK_INPUT_ERROR(read_contacts_json(deep, "d.json"), "d.json", 1, 15, "contacts[0]",
                    "expected a contact object");
  const std::string unclosed = "{\"contacts\": [" + std::string(depth, '[');
  CHECK_INPUT_ERROR(read_contacts_json(unclosed, "d.json"), "d.json", 1, 15 + depth,
                    "contacts[0][0][0][0]...",
                    "unexpected end of input");
  // A megabyte of digits in one JSON number, and in a string.
  const std::string digits(1 << 20, '1');
  CHECK_JSON_ERROR("{\"contacts\": [{\"p\": [" + digits + ", 0]}]}", "1", 0, "contacts[0].p[0]",
                   "the limit is 100000");
  CHECK_JSON_ERROR("{\"contacts\": [{\"p\": [\"" + digits + "\", 0]}]}", "\"1", 0,
                   "contacts[0].p[0]", "the limit is 100000");
  // A long array where a pair is expected.
  std::string ones;
  for (int i = 0; i < 300000; ++i) ones += "1,";
  ones += "1";
  CHECK_JSON_ERROR("{\"contacts\": [{\"p\": [" + ones + "]}]}", "[1", 0, "contacts[0].p",
                   "got an array of 300001 elements");
  // Many contacts.
  std::string many = "{\"contacts\": [";
  for (int i = 0; i < 20000; ++i) {
    if (i) many += ",\n";
    many += R"({"p": [0.125, "1/3"], "n": [1, 0], "mu": 0.5, "id": "c"})";
  }
  many += "]}";
  const ContactSet set = read_contacts_json(many, "m.json");
  REQUIRE(set.size() == 20000);
  CHECK(set.contacts[19999].p == Vec2{Q(1, 8), Q(1, 3)});
  CHECK(set.contacts[19999].where.line == 20000);
  CHECK(set.contacts[19999].where.column == 1);
  CHECK(seconds_since(t0) < 20.0);
}

// ---------------------------------------------------------------------------------------------
namespace {
struct TempDir {
  std::filesystem::path path;
  TempDir() {
    path = std::filesystem::temp_directory_path() /
           ("exactgrasp_test_reader_" +
            std::to_string(std::chrono::steady_clock::now().time_since_epoch().count()));
    std::filesystem::create_directories(path);
  }
  ~TempDir() {
    std::error_code ec;
    std::filesystem::remove_all(path, ec);
  }
  std::string write(const std::string& name, const std::string& bytes) const {
    const auto p = path / name;
    std::ofstream(p, std::ios::binary) << bytes;
    return p.string();
  }
};
}  // namespace

TEST_CASE("files: read_file keeps bytes, rejects NUL while reading, reports unreadable paths") {
  const TempDir dir;
  const std::string bytes("a\r\n\xFF\x01", 5);
  CHECK(read_file(dir.write("bin.dat", bytes)) == bytes);
  // A NUL is an error at its line and column as soon as its chunk is read (issue 16).
  const std::string nul = dir.write("nul.dat", std::string("a\nb\0c", 5));
  CHECK_INPUT_ERROR(read_file(nul), nul, 2, 2, "", "NUL byte");
  CHECK(read_file(dir.write("empty.txt", "")).empty());
  const std::string big(3 << 16, 'z');  // larger than one read buffer
  CHECK(read_file(dir.write("big.txt", big)) == big);

  const std::string missing = (dir.path / "missing.txt").string();
  CHECK_INPUT_ERROR(read_file(missing), missing, 0, 0, "", "cannot read: no such file");
  CHECK_INPUT_ERROR(read_file(dir.path.string()), dir.path.string(), 0, 0, "",
                    "is a directory");
  CHECK_INPUT_ERROR(read_contact_file(missing), missing, 0, 0, "", "no such file");
  try {
    read_file(missing);
  } catch (const InputError& e) {
    CHECK(std::string(e.what()) == missing + ": cannot read: no such file");
  }
}

TEST_CASE("files: read_contact_file picks the format by name") {
  const TempDir dir;
  const std::string json =
      dir.write("c.JSON", R"({"contacts": [{"p": [0, 0], "n": [0, 1], "mu": "1"}]})");
  const ContactSet a = read_contact_file(json);
  REQUIRE(a.size() == 1);
  CHECK(a.source == json);
  CHECK(a.contacts[0].left == Vec2{Q(-1), Q(1)});
  CHECK(a.contacts[0].right == Vec2{Q(1), Q(1)});
  const std::string txt = dir.write("c.txt", "0 0 0 1 1\n1 1 0 1 0\n");
  const ContactSet b = read_contact_file(txt);
  REQUIRE(b.size() == 2);
  CHECK(b.contacts[0].left == a.contacts[0].left);
  CHECK(b.contacts[1].where.file == txt);
  CHECK(b.contacts[1].where.line == 2);
  const std::string bad = dir.write("bad.csv", std::string("0 0 1 0 1\n\0", 11));
  CHECK_INPUT_ERROR(read_contact_file(bad), bad, 2, 1, "", "NUL byte");
}

TEST_CASE("max_contacts: the first contact too many is an error at its line, text and JSON") {
  ReadOptions o;
  o.max_contacts = 3;
  const std::string text = "# four\n0 0 1 0 1\n1 0 1 0 1\n2 0 1 0 1\n  3 0 1 0 1\n";
  // Exactly at the bound is fine; one more is refused at that contact.
  CHECK(read_contacts_text("0 0 1 0 1\n1 0 1 0 1\n2 0 1 0 1\n", "t.txt", o).size() == 3);
  CHECK_INPUT_ERROR(read_contacts_text(text, "t.txt", o), "t.txt", 5, 3, "",
                    "more than 3 contacts: contact sets of 2^21 (2097152) contacts or more are not supported");
  o.max_contacts_reason = "the bitmaps would not fit";
  CHECK_INPUT_ERROR(read_contacts_text(text, "t.txt", o), "t.txt", 5, 3, "", "more than 3 contacts: the bitmaps would not fit");
  const std::string c = R"({"p": [0, 0], "n": [1, 0], "mu": 1})";
  const std::string three = "{\"contacts\": [" + c + ", " + c + ", " + c + "]}";
  const std::string four = "{\"contacts\": [" + c + ", " + c + ", " + c + ",\n " + c + "]}";
  CHECK(read_contacts_json(three, "c.json", o).size() == 3);
  CHECK_INPUT_ERROR(read_contacts_json(four, "c.json", o), "c.json", 2, 2, "contacts[3]", "more than 3 contacts");
  // The default bound is 2^21 - 1, every command's limit.
  CHECK(ReadOptions{}.max_contacts == kMaxContacts);
  CHECK(kMaxContacts == 2097151);
}
