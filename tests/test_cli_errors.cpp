// Bad input to the exactgrasp command (docs/formats.md): every case exits with status exactly 2,
// prints one message on stderr naming the file and the place (line, column, field where the
// formats ask for them), prints nothing on stdout, and leaves no output file (nor FILE.tmp-*)
// behind when -o FILE was given. Every run is in a fresh directory, with a timeout: a hang or a
// crash fails.
#include <doctest/doctest.h>

#include "cli_support.hpp"

using namespace cli_test;

namespace {

enum class Kind {
  Contacts,     // a contact set: enumerate, certify, verify and check all read it first
  Triples,      // a grasp list of triples, against box5 (5 contacts)
  Pairs,        // a grasp list of pairs, against box5
  Certificates  // a certificate file, against box5
};

// "line:column" of the `nth` occurrence of `needle` in `text`: lines 1-based; columns count
// code points from 1, a tab is one column, a UTF-8 byte-order mark at the start does not count
// (exact/reader.hpp "Positions").
std::string place(const std::string& text, const std::string& needle, std::size_t nth = 0) {
  std::size_t at = text.find(needle);
  for (std::size_t k = 0; k < nth && at != std::string::npos; ++k) at = text.find(needle, at + 1);
  REQUIRE_MESSAGE(at != std::string::npos, "needle not in the case's text: " << needle);
  std::size_t line = 1, col = 1;
  const std::size_t start = starts_with(text, "\xEF\xBB\xBF") ? 3 : 0;
  for (std::size_t i = start; i < at; ++i) {
    const auto c = static_cast<unsigned char>(text[i]);
    if (c == '\n') {
      ++line;
      col = 1;
    } else if ((c & 0xC0) != 0x80) {
      ++col;
    }
  }
  return std::to_string(line) + ":" + std::to_string(col);
}

struct Case {
  std::string label;
  std::string file;     // its name: the extension picks the format
  std::string text;
  Kind kind;
  std::string where;    // expected in the message, e.g. "bad.txt:2:3: field 2 (y): "
  std::string message;  // and this too
};

std::string box5() { return slurp(data("cli/box5.txt")); }
const std::string kCert012 =
    R"({"basis":[0,1,2],"fc":true,"grasp":[0,1,2],"lambda":["1","1","1","1","2","2"]})" "\n";

// Whether the build has a command (the top-level help lists it): commands added after these
// tests were written (draw) join in without breaking the tests where they do not exist.
bool has_command(const std::string& name) {
  static const std::string help = [] {
    TempDir dir;
    return run_in(dir, {"--help"}).out;
  }();
  return contains(help, "\n  " + name + " ");
}

// The runs of a case: {command line, the output file it would write or ""}. Every command that
// reads the file's kind gets its turn; to keep the suite fast, contact sets go through enumerate
// and certify (both with -o) and one more reader, chosen by the case's position (in a sanitizer
// build: enumerate and one more, certify among them).
std::vector<std::pair<std::vector<std::string>, std::string>> runs_for(const Case& c, std::size_t k) {
  switch (c.kind) {
    case Kind::Contacts: {
      std::vector<std::pair<std::vector<std::string>, std::string>> extra = {
          {{"enumerate", "--pairs", c.file}, ""},
          {{"verify", c.file, "good.grasps"}, ""},
          {{"check", c.file, "good.jsonl"}, ""}};
      if (has_command("draw")) extra.push_back({{"draw", c.file, "-o", "out.svg"}, "out.svg"});
      const std::pair<std::vector<std::string>, std::string> certify{
          {"certify", c.file, "-o", "certs.jsonl"}, "certs.jsonl"};
      // A sanitizer build runs the binary some 5x slower: there certify takes its turn too.
      if (sanitized()) extra.push_back(certify);
      std::vector<std::pair<std::vector<std::string>, std::string>> runs = {
          {{"enumerate", c.file, "-o", "out.txt"}, "out.txt"}, extra[k % extra.size()]};
      if (!sanitized()) runs.push_back(certify);
      return runs;
    }
    case Kind::Triples:
      return {{{"verify", "box5.txt", c.file}, ""},
              {{"certify", "box5.txt", c.file, "-o", "certs.jsonl"}, "certs.jsonl"}};
    case Kind::Pairs:
      return {{{"verify", "--pairs", "box5.txt", c.file}, ""},
              {{"certify", "--pairs", "-o", "certs.jsonl", "box5.txt", c.file}, "certs.jsonl"}};
    case Kind::Certificates:
      return {{{"check", "box5.txt", c.file}, ""}};
  }
  return {};
}

// Runs every command of the case in a fresh directory holding the case's file and good
// companions, and checks the bad-input contract on each.
void check_bad_input(const Case& c, std::size_t k) {
  CAPTURE(c.label);
  for (const auto& [args, output] : runs_for(c, k)) {
    TempDir dir;
    dir.write("box5.txt", box5());
    dir.write("good.grasps", "0 1 2\n");
    dir.write("good.jsonl", kCert012);
    dir.write(c.file, c.text);
    const auto before = dir.entries();
    const Result r = run_in(dir, args);
    CLI_REQUIRE_CLEAN(r);
    CHECK_MESSAGE(r.status == 2, r);
    CHECK_MESSAGE(r.out.empty(), r);
    // One message line, prefixed by the command, naming the file and the place.
    CHECK_MESSAGE(starts_with(r.err, "exactgrasp " + args[0] + ": " + c.where), r);
    CHECK_MESSAGE(contains(r.err, c.message), r);
    CHECK_MESSAGE(r.err.size() < 4096, r);  // a message, not the input echoed back
    CHECK_MESSAGE(std::count(r.err.begin(), r.err.end(), '\n') == 1, r);
    // Nothing written: not the output, not a temporary beside it.
    CHECK_MESSAGE(dir.entries() == before, r);
    if (!output.empty()) CHECK_FALSE(dir.exists(output));
  }
}

std::string repeat(const std::string& s, std::size_t n) {
  std::string out;
  out.reserve(s.size() * n);
  for (std::size_t k = 0; k < n; ++k) out += s;
  return out;
}

}  // namespace

TEST_CASE("missing files and directories: exit 2, the path named, no output file") {
  struct Where {
    std::vector<std::string> args;
    std::string path;
  };
  const std::vector<Where> cases = {
      {{"enumerate", "nope.txt", "-o", "out.txt"}, "nope.txt"},
      {{"enumerate", "nope.json"}, "nope.json"},
      {{"enumerate", "adir", "-o", "out.txt"}, "adir"},
      {{"certify", "adir", "-o", "out.txt"}, "adir"},
      {{"verify", "nope.txt", "box5.grasps"}, "nope.txt"},
      {{"verify", "box5.txt", "nope.grasps"}, "nope.grasps"},
      {{"certify", "box5.txt", "nope.grasps", "-o", "out.txt"}, "nope.grasps"},
      {{"check", "box5.txt", "nope.jsonl"}, "nope.jsonl"},
      {{"check", "box5.txt", "adir"}, "adir"},
      {{"check", "adir", "good.jsonl"}, "adir"},
      {{"enumerate", "adir/nope.txt"}, "adir/nope.txt"},
  };
  for (const auto& c : cases) {
    TempDir dir;
    dir.write("box5.txt", box5());
    dir.write("box5.grasps", "0 1 2\n");
    dir.write("good.jsonl", kCert012);
    fs::create_directory(dir.path() / "adir");
    const auto before = dir.entries();
    const Result r = run_in(dir, c.args);
    CLI_REQUIRE_CLEAN(r);
    CHECK_MESSAGE(r.status == 2, r);
    CHECK_MESSAGE(r.out.empty(), r);
    CHECK_MESSAGE(starts_with(r.err, "exactgrasp " + c.args[0] + ": " + c.path + ": "), r);
    // Why, in words (the contact and certificate readers say "cannot read: ...").
    std::string lower = r.err;
    for (auto& ch : lower) ch = static_cast<char>(std::tolower(static_cast<unsigned char>(ch)));
    CHECK_MESSAGE((contains(lower, "no such file") || contains(lower, "directory")), r);
    CHECK_MESSAGE(std::count(r.err.begin(), r.err.end(), '\n') == 1, r);
    CHECK(dir.entries() == before);
    CHECK(fs::is_empty(dir.path() / "adir"));
  }
}

TEST_CASE("bad contact sets, plain text") {
  const std::string ok = "0 0 0 1 1/2\n";  // a good first line, so errors are not all on line 1
  const std::string nan_t = ok + "0 nan 0 1 1/2\n";
  const std::string inf_t = ok + "0 0 0 1 inf\n";
  const std::string div0 = ok + "0 0 0 1/0 1\n";
  const std::string hex = "0 0x10 0 1 1\n";
  const std::string bigexp = ok + ok + "0 0 0 1 1e99999999999\n";
  const std::string negmu = ok + "0 0 0 1 -1/2\n";
  const std::string zeron = ok + "1 1 0 0 1/2\n";
  const std::string five = ok + "1 2 3 4 abc\n";
  const std::string four = ok + "1 2 3 4\n";
  // 8 fields: since issue 25 a first line of 7 fields is a spatial contact (docs/formats.md).
  const std::string seven = "0 0 0 1 1/2 7 8 9\n";
  const std::string opposite = ok + "0 0 1 0 -1 0\n";
  const std::string opposite2 = ok + "0 0 -2 3 4 -6\n";
  const std::string zeroedge = ok + "0 0 1 0 0 0\n";
  const std::string empty_field = ok + "0,,0,1,1\n";
  const std::string trailing_comma = ok + "0,0,0,1,1,\n";
  const std::string nul = ok + "0 1" + std::string(1, '\0') + " 0 1 1\n";
  const std::string digits(1000000, '7');
  const std::string mb_field = ok + "1 " + digits + " 0 1 1\n";
  const std::string mb_line = ok + digits + "\n";
  const std::string mb_fields = repeat("1 ", 500000) + "\n";
  const std::string mb_commas = std::string(1000000, ',') + "\n";
  const std::string mb_comment = "#" + digits + "\n0 0 0 1 x\n";
  const std::string bom_tabs = "\xEF\xBB\xBF" "0\t0\t0\t1\tx\n";
  const std::string utf8 = ok + "0 \xC3\xA9 0 1 1\n";
  const std::string binary = ok + "\xFF\xFE\x01\x02 0 0 1 1\n";
  const std::string huge_frac = ok + "0 1/" + std::string(100001, '3') + " 0 1 1\n";
  const std::string slash = ok + "0 1/-2 0 1 1\n";
  const std::string dec_frac = ok + "0 1.5/2 0 1 1\n";

  const std::vector<Case> cases = {
      {"nan", "nan.txt", nan_t, Kind::Contacts, "nan.txt:" + place(nan_t, "nan") + ": field 2 (y): ", "'nan'"},
      {"inf", "inf.txt", inf_t, Kind::Contacts, "inf.txt:" + place(inf_t, "inf") + ": field 5 (mu): ", "'inf'"},
      {"1/0", "div0.txt", div0, Kind::Contacts, "div0.txt:" + place(div0, "1/0") + ": field 4 (ny): ", "'1/0'"},
      {"0x10", "hex.txt", hex, Kind::Contacts, "hex.txt:1:3: field 2 (y): ", "'0x10'"},
      {"1e99999999999", "exp.txt", bigexp, Kind::Contacts,
       "exp.txt:" + place(bigexp, "1e9") + ": field 5 (mu): ", "1e99999999999"},
      {"negative mu", "negmu.txt", negmu, Kind::Contacts,
       "negmu.txt:" + place(negmu, "-1/2") + ": field 5 (mu): ", ">= 0"},
      {"zero normal", "zeron.txt", zeron, Kind::Contacts, "zeron.txt:2:5: field 3 (nx): ", "zero vector"},
      {"a 5-field line with a bad field", "abc.txt", five, Kind::Contacts, "abc.txt:2:9: field 5 (mu): ", "'abc'"},
      {"a 4-field line", "four.txt", four, Kind::Contacts, "four.txt:2:8: field 5: ", "missing field"},
      {"an 8-field line", "seven.txt", seven, Kind::Contacts, "seven.txt:1:15: field 7: ", "unexpected field"},
      {"edges spanning exactly pi", "opp.txt", opposite, Kind::Contacts,
       "opp.txt:2:5: fields 3-6 (lx ly rx ry): ", "opposite"},
      {"edges spanning pi, scaled", "opp2.txt", opposite2, Kind::Contacts,
       "opp2.txt:2:5: fields 3-6 (lx ly rx ry): ", "opposite"},
      {"a zero edge", "zedge.txt", zeroedge, Kind::Contacts, "zedge.txt:2:9: field 5 (rx): ", "zero vector"},
      {"two commas", "ef.csv", empty_field, Kind::Contacts, "ef.csv:2:3: field 2 (y): ", "empty field"},
      {"a trailing comma", "tc.csv", trailing_comma, Kind::Contacts, "tc.csv:2:11: field 6 (ry): ", "empty field"},
      {"a NUL byte", "nul.txt", nul, Kind::Contacts, "nul.txt:" + place(nul, std::string(1, '\0')) + ": ", "NUL"},
      {"a 1 MB number", "mb.txt", mb_field, Kind::Contacts, "mb.txt:2:3: field 2 (y): ", "1000000 characters"},
      {"a 1 MB line of digits", "mbl.txt", mb_line, Kind::Contacts, "mbl.txt:2:1000001: field 2: ", "missing field"},
      {"a 1 MB line of fields", "mbf.txt", mb_fields, Kind::Contacts, "mbf.txt:1:13: field 7: ", "unexpected field"},
      {"a 1 MB line of commas", "mbc.csv", mb_commas, Kind::Contacts, "mbc.csv:1:1: field 1: ", "empty field"},
      {"a 1 MB comment, then a bad line", "mbh.txt", mb_comment, Kind::Contacts, "mbh.txt:2:9: field 5 (mu): ", "'x'"},
      {"byte-order mark and tabs: columns as documented", "bom.txt", bom_tabs, Kind::Contacts,
       "bom.txt:1:9: field 5 (mu): ", "'x'"},
      {"non-ASCII text", "utf8.txt", utf8, Kind::Contacts, "utf8.txt:2:3: field 2 (y): ", "expected a number"},
      {"binary bytes", "bin.txt", binary, Kind::Contacts, "bin.txt:2:1: field 1 (x): ", "\\x"},
      {"a number longer than the documented limit", "frac.txt", huge_frac, Kind::Contacts,
       "frac.txt:2:3: field 2 (y): ", "the limit is 100000"},
      {"a signed denominator", "sd.txt", slash, Kind::Contacts, "sd.txt:2:3: field 2 (y): ", "'1/-2'"},
      {"a decimal numerator", "df.txt", dec_frac, Kind::Contacts, "df.txt:2:3: field 2 (y): ", "'1.5/2'"},
  };
  for (std::size_t k = 0; k < cases.size(); ++k) check_bad_input(cases[k], k);
}

TEST_CASE("bad contact sets, JSON") {
  const std::string c0 = R"({"p": [0, 0], "n": [0, 1], "mu": "1/2"})";
  auto set = [](const std::string& contacts) { return "{\"contacts\": [" + contacts + "]}\n"; };
  const std::string trunc = R"({"contacts": [ {"p": [0,0], "n": [0,1], "mu": "1/2"}, )";
  const std::string unknown = set(c0 + R"(, {"p": [0,0], "n": [0,1], "mu": "1/2", "nu": 1})");
  const std::string unknown_top = R"({"contacts": [], "version": 2})";
  const std::string negmu = set(c0 + R"(, {"p": [0,0], "n": [0,1], "mu": "-1/2"})");
  const std::string negmu_num = set(R"({"p": [0,0], "n": [0,1], "mu": -0.5})");
  const std::string zeron = set(c0 + R"(, {"p": [0,0], "n": [0, 0.0], "mu": "1/2"})");
  const std::string nan_lit = set(R"({"p": [0,0], "n": [0,1], "mu": NaN})");
  const std::string nan_str = set(R"({"p": [0,"nan"], "n": [0,1], "mu": 1})");
  const std::string inf_str = set(R"({"p": ["inf",0], "n": [0,1], "mu": 1})");
  const std::string div0 = set(R"({"p": [0,0], "n": ["1/0",1], "mu": 1})");
  const std::string hex = set(R"({"p": [0,0], "n": [0,1], "mu": "0x10"})");
  const std::string bigexp = set(R"({"p": [0,0], "n": [0,1], "mu": 1e99999999999})");
  const std::string bigexp_s = set(R"({"p": [0,0], "n": [0,1], "mu": "1e99999999999"})");
  const std::string empty_s = set(R"({"p": [0,""], "n": [0,1], "mu": 1})");
  const std::string opposite = set(c0 + R"(, {"p": [0,0], "edges": [[1,0],[-1,0]]})");
  const std::string both = set(R"({"p": [0,0], "n": [0,1], "mu": 1, "edges": [[0,1],[0,1]]})");
  const std::string no_mu = set(R"({"p": [0,0], "n": [0,1]})");
  const std::string mu_edges = set(R"({"p": [0,0], "edges": [[0,1],[1,1]], "mu": 1})");
  const std::string no_p = set(R"({"n": [0,1], "mu": 1})");
  const std::string p3 = set(R"({"p": [0,0,0], "n": [0,1], "mu": 1})");
  const std::string p_str = set(R"({"p": "0 0", "n": [0,1], "mu": 1})");
  const std::string mu_bool = set(R"({"p": [0,0], "n": [0,1], "mu": true})");
  const std::string id_num = set(R"({"p": [0,0], "n": [0,1], "mu": 1, "id": 7})");
  const std::string dup = set(R"({"p": [0,0], "n": [0,1], "mu": 1, "mu": 2})");
  const std::string trailing = set(c0) + "garbage\n";
  const std::string not_obj = "[" + c0 + "]\n";
  const std::string no_contacts = "{}\n";
  const std::string contacts_obj = R"({"contacts": {"p": [0,0]}})";
  const std::string nul = set(c0) + std::string(1, '\0');
  const std::string mb_num = set("{\"p\": [" + std::string(1000000, '7') + ", 0], \"n\": [0,1], \"mu\": 1}");
  const std::string deep = "{\"contacts\": [" + std::string(100000, '[') + std::string(100000, ']') + "]}";
  const std::string utf8 = set(R"({"id": "ééé", "p": [0, 0], "n": [0, 0], "mu": 1})");
  const std::string multiline = "{\n  \"contacts\": [\n    " + c0 + ",\n    {\"p\": [0, 0], \"n\": [0, 1], \"mu\": \"x\"}\n  ]\n}\n";

  const std::vector<Case> cases = {
      {"an empty file", "empty.json", "", Kind::Contacts, "empty.json:1:1: ", "invalid JSON"},
      {"only spaces", "blank.json", "  \n\n", Kind::Contacts, "blank.json:", "invalid JSON"},
      {"malformed: truncated", "trunc.json", trunc, Kind::Contacts, "trunc.json:1:", "invalid JSON"},
      {"malformed: trailing garbage", "trail.json", trailing, Kind::Contacts,
       "trail.json:" + place(trailing, "garbage") + ": ", "invalid JSON"},
      {"an unknown key", "unk.json", unknown, Kind::Contacts,
       "unk.json:" + place(unknown, "\"nu\"") + ": contacts[1].nu: ", "unknown key"},
      {"an unknown top-level key", "unk2.json", unknown_top, Kind::Contacts,
       "unk2.json:" + place(unknown_top, "\"version\"") + ": version: ", "unknown key"},
      {"negative mu", "negmu.json", negmu, Kind::Contacts,
       "negmu.json:" + place(negmu, "\"-1/2\"") + ": contacts[1].mu: ", ">= 0"},
      {"negative mu, a JSON number", "negmu2.json", negmu_num, Kind::Contacts,
       "negmu2.json:" + place(negmu_num, "-0.5") + ": contacts[0].mu: ", ">= 0"},
      {"zero normal", "zeron.json", zeron, Kind::Contacts,
       "zeron.json:" + place(zeron, "[0, 0.0]") + ": contacts[1].n: ", "zero vector"},
      {"NaN literal", "nan.json", nan_lit, Kind::Contacts, "nan.json:1:", "invalid JSON"},
      {"\"nan\"", "nan2.json", nan_str, Kind::Contacts,
       "nan2.json:" + place(nan_str, "\"nan\"") + ": contacts[0].p[1]: ", "'nan'"},
      {"\"inf\"", "inf.json", inf_str, Kind::Contacts,
       "inf.json:" + place(inf_str, "\"inf\"") + ": contacts[0].p[0]: ", "'inf'"},
      {"\"1/0\"", "div0.json", div0, Kind::Contacts,
       "div0.json:" + place(div0, "\"1/0\"") + ": contacts[0].n[0]: ", "'1/0'"},
      {"\"0x10\"", "hex.json", hex, Kind::Contacts,
       "hex.json:" + place(hex, "\"0x10\"") + ": contacts[0].mu: ", "'0x10'"},
      {"1e99999999999, a JSON number", "exp.json", bigexp, Kind::Contacts,
       "exp.json:" + place(bigexp, "1e9") + ": contacts[0].mu: ", "1e99999999999"},
      {"1e99999999999, a string", "exp2.json", bigexp_s, Kind::Contacts,
       "exp2.json:" + place(bigexp_s, "\"1e9") + ": contacts[0].mu: ", "1e99999999999"},
      {"an empty string", "es.json", empty_s, Kind::Contacts,
       "es.json:" + place(empty_s, "\"\"") + ": contacts[0].p[1]: ", "empty"},
      {"edges spanning exactly pi", "opp.json", opposite, Kind::Contacts,
       "opp.json:" + place(opposite, "[[1,0]") + ": contacts[1].edges: ", "opposite"},
      {"n and edges", "both.json", both, Kind::Contacts, "both.json:1:", "contacts[0]"},
      {"n without mu", "nomu.json", no_mu, Kind::Contacts, "nomu.json:" + place(no_mu, "{\"p\"") + ": contacts[0].mu: ", "mu"},
      {"mu with edges", "muedges.json", mu_edges, Kind::Contacts,
       "muedges.json:" + place(mu_edges, "\"mu\"") + ": contacts[0].mu: ", "edges"},
      {"no position", "nop.json", no_p, Kind::Contacts, "nop.json:" + place(no_p, "{\"n\"") + ": contacts[0].p: ", "\"p\""},
      // Since issue 25 a 3-d position makes the set spatial (docs/formats.md "Which files are
      // spatial"): the 2-d normal is then the error, saying why.
      {"a 3-d position", "p3.json", p3, Kind::Contacts, "p3.json:" + place(p3, "[0,1]") + ": contacts[0].n: ", "the set is spatial"},
      {"a position as one string", "pstr.json", p_str, Kind::Contacts,
       "pstr.json:" + place(p_str, "\"0 0\"") + ": contacts[0].p: ", "string"},
      {"mu true", "mub.json", mu_bool, Kind::Contacts, "mub.json:" + place(mu_bool, "true") + ": contacts[0].mu: ", "expected"},
      {"a numeric id", "id.json", id_num, Kind::Contacts, "id.json:" + place(id_num, "7}") + ": contacts[0].id: ", "string"},
      {"a duplicate key", "dup.json", dup, Kind::Contacts,
       "dup.json:" + place(dup, "\"mu\"", 1) + ": contacts[0].mu: ", "duplicate"},
      {"an array at the top", "arr.json", not_obj, Kind::Contacts, "arr.json:1:1: ", "expected a JSON object"},
      {"no contacts key", "noc.json", no_contacts, Kind::Contacts, "noc.json:1:1: contacts: ", "missing"},
      {"contacts not an array", "cobj.json", contacts_obj, Kind::Contacts,
       "cobj.json:" + place(contacts_obj, "{\"p\"") + ": contacts: ", "array"},
      {"a NUL byte", "nul.json", nul, Kind::Contacts, "nul.json:" + place(nul, std::string(1, '\0')) + ": ", "NUL"},
      {"a 1 MB number", "mb.json", mb_num, Kind::Contacts, "mb.json:1:22: contacts[0].p[0]: ", "1000000 characters"},
      {"nesting 100000 deep", "deep.json", deep, Kind::Contacts, "deep.json:1:15: contacts[0]: ", "expected a contact object"},
      {"columns count characters, not bytes", "utf8.json", utf8, Kind::Contacts,
       "utf8.json:" + place(utf8, "[0, 0], \"mu\"") + ": contacts[0].n: ", "zero vector"},
      {"an error on a later line", "ml.json", multiline, Kind::Contacts,
       "ml.json:" + place(multiline, "\"x\"") + ": contacts[1].mu: ", "'x'"},
  };
  for (std::size_t k = 0; k < cases.size(); ++k) check_bad_input(cases[k], k);
}

TEST_CASE("bad grasp lists") {
  const std::string ok = "0 1 2\n";
  const std::string range = ok + "0 1 5\n";
  const std::string range_big = "0 1 99999999999999999999999999\n";
  const std::string repeated = ok + "# a comment\n2 0 2\n";
  const std::string two = ok + "0 1\n";
  const std::string four = ok + "0 1 2 3\n";
  const std::string word = ok + "0 1 x\n";
  const std::string neg = ok + "0 -1 2\n";
  const std::string plus = ok + "0 +1 2\n";
  const std::string dec = ok + "0 1.0 2\n";
  const std::string expo = ok + "0 1e0 2\n";
  const std::string hex = ok + "0 0x1 2\n";
  const std::string commas = ok + "0,,1,2\n";
  const std::string nul = ok + "0 1" + std::string(1, '\0') + " 2\n";
  const std::string mb = "0 1 " + std::string(1000000, '7') + "\n";
  const std::string mb_fields = "0 1 2 " + repeat("3 ", 500000) + "\n";
  const std::string pair_three = "3 4\n0 1 2\n";
  const std::string pair_one = "3 4\n3\n";
  const std::string pair_rep = "3 3\n";
  const std::vector<Case> cases = {
      {"an index out of range", "range.txt", range, Kind::Triples, "range.txt:2:5: index 3: ", "out of range"},
      {"an index far out of range", "big.txt", range_big, Kind::Triples, "big.txt:1:5: index 3: ", "out of range"},
      {"a repeated index", "rep.txt", repeated, Kind::Triples, "rep.txt:3:5: index 3: ", "repeated"},
      {"two indices for a triple", "two.txt", two, Kind::Triples, "two.txt:2:4: index 3: ", "missing"},
      {"four indices for a triple", "four.txt", four, Kind::Triples, "four.txt:2:7: index 4: ", "unexpected field"},
      {"a word", "word.txt", word, Kind::Triples, "word.txt:2:5: index 3: ", "'x'"},
      {"a negative index", "neg.txt", neg, Kind::Triples, "neg.txt:2:3: index 2: ", "'-1'"},
      {"a signed index", "plus.txt", plus, Kind::Triples, "plus.txt:2:3: index 2: ", "'+1'"},
      {"a decimal index", "dec.txt", dec, Kind::Triples, "dec.txt:2:3: index 2: ", "'1.0'"},
      {"an exponent", "expo.txt", expo, Kind::Triples, "expo.txt:2:3: index 2: ", "'1e0'"},
      {"a hex index", "hex.txt", hex, Kind::Triples, "hex.txt:2:3: index 2: ", "'0x1'"},
      {"two commas", "commas.txt", commas, Kind::Triples, "commas.txt:2:3: index 2: ", "empty field"},
      {"a NUL byte", "nul.txt", nul, Kind::Triples, "nul.txt:2:4: ", "NUL"},
      {"a 1 MB index", "mb.txt", mb, Kind::Triples, "mb.txt:1:5: index 3: ", "out of range"},
      {"a 1 MB line of indices", "mbf.txt", mb_fields, Kind::Triples, "mbf.txt:1:7: index 4: ", "unexpected field"},
      {"a triple in a pair list", "p3.txt", pair_three, Kind::Pairs, "p3.txt:2:5: index 3: ", "unexpected field"},
      {"one index in a pair list", "p1.txt", pair_one, Kind::Pairs, "p1.txt:2:2: index 2: ", "missing"},
      {"a repeated index in a pair list", "prep.txt", pair_rep, Kind::Pairs, "prep.txt:1:3: index 2: ", "repeated"},
  };
  for (std::size_t k = 0; k < cases.size(); ++k) check_bad_input(cases[k], k);
}

TEST_CASE("malformed certificate files") {
  const std::string ok = kCert012;
  auto cert = [](const std::string& body) { return "{" + body + "}\n"; };
  const std::string short_normal = ok + cert(R"("fc":false,"grasp":[0,1,3],"normal":["2","1"])");
  const std::string unclosed = ok + R"({"fc":false,"grasp":[0,1,3],"normal":["2","1","0"])" "\n";
  const std::string range = ok + cert(R"("fc":false,"grasp":[0,1,7],"normal":["2","1","0"])");
  const std::string unknown = ok + cert(R"("fc":false,"grasp":[0,1,3],"normal":["2","1","0"],"why":1)");
  const std::string fc_str = ok + cert(R"("fc":"no","grasp":[0,1,3],"normal":["2","1","0"])");
  const std::string basis = cert(R"("basis":[0,1,9],"fc":true,"grasp":[0,1,2],"lambda":["1","1","1","1","2","2"])");
  const std::string lambdas = cert(R"("basis":[0,1,2],"fc":true,"grasp":[0,1,2],"lambda":["1","1","1","1","2"])");
  const std::string nan = cert(R"("basis":[0,1,2],"fc":true,"grasp":[0,1,2],"lambda":["1","1","1","1","2","nan"])");
  const std::string div0 = cert(R"("fc":false,"grasp":[0,1,3],"normal":["2","1/0","0"])");
  const std::string repeated = cert(R"("basis":[0,1,2],"fc":true,"grasp":[0,1,1],"lambda":["1","1","1","1","2","2"])");
  const std::string no_normal = cert(R"("fc":false,"grasp":[0,1,3])");
  const std::string both = cert(R"("fc":false,"grasp":[0,1,3],"normal":["2","1","0"],"lambda":["1"])");
  const std::string neg = cert(R"("fc":false,"grasp":[0,1,-3],"normal":["2","1","0"])");
  const std::string dup = cert(R"("fc":false,"grasp":[0,1,3],"normal":["2","1","0"],"fc":true)");
  const std::string nul = ok + std::string(1, '\0') + "\n";
  const std::string mb = cert("\"fc\":false,\"grasp\":[0,1,3],\"normal\":[\"" + std::string(1000000, '7') + "\",\"1\",\"0\"]");
  const std::string mb_trail = "1 " + std::string(1000000, '7') + "\n";
  const std::string deep = "{\"grasp\": " + std::string(100000, '[') + std::string(100000, ']') + "}\n";
  const std::vector<Case> cases = {
      {"not JSON", "word.jsonl", ok + "hello\n", Kind::Certificates, "word.jsonl:2:1: ", "invalid JSON"},
      {"an array, not an object", "arr.jsonl", "[1,2,3]\n", Kind::Certificates, "arr.jsonl:1:1: ", "object"},
      {"two normals", "short.jsonl", short_normal, Kind::Certificates,
       "short.jsonl:2:" + place(short_normal, "\"normal\"").substr(2) + ": normal: ", "three"},
      {"unclosed", "open.jsonl", unclosed, Kind::Certificates, "open.jsonl:2:", "invalid JSON"},
      {"an index out of range", "range.jsonl", range, Kind::Certificates, "range.jsonl:2:13: grasp: ", "out of range"},
      {"an unknown key", "unk.jsonl", unknown, Kind::Certificates, "unk.jsonl:2:52: why: ", "unknown key"},
      {"fc not a boolean", "fc.jsonl", fc_str, Kind::Certificates, "fc.jsonl:2:2: fc: ", "true or false"},
      {"a basis position out of range", "basis.jsonl", basis, Kind::Certificates, "basis.jsonl:1:2: basis: ", "out of range"},
      {"five lambdas for six wrenches", "l5.jsonl", lambdas, Kind::Certificates, "l5.jsonl:1:44: lambda: ", "6"},
      {"lambda nan", "nan.jsonl", nan, Kind::Certificates, "nan.jsonl:1:44: lambda[5]: ", "'nan'"},
      {"normal 1/0", "div0.jsonl", div0, Kind::Certificates, "div0.jsonl:1:29: normal[1]: ", "'1/0'"},
      {"a repeated contact", "rep.jsonl", repeated, Kind::Certificates, "rep.jsonl:1:28: grasp: ", "repeated"},
      {"fc false without a normal", "non.jsonl", no_normal, Kind::Certificates, "non.jsonl:1:1: normal: ", "three"},
      {"fc false with lambdas", "both.jsonl", both, Kind::Certificates, "both.jsonl:1:52: lambda: ", "no lambda"},
      {"a negative index", "neg.jsonl", neg, Kind::Certificates, "neg.jsonl:1:13: grasp: ", "nonnegative"},
      {"a duplicate key", "dup.jsonl", dup, Kind::Certificates, "dup.jsonl:1:" + place(dup, "\"fc\"", 1).substr(2) + ": ", "duplicate"},
      {"a NUL byte", "nul.jsonl", nul, Kind::Certificates, "nul.jsonl:2:", "NUL byte"},
      {"a 1 MB number", "mb.jsonl", mb, Kind::Certificates, "mb.jsonl:1:29: normal[0]: ", "1000000 characters"},
      {"a 1 MB line of digits after a number", "mbt.jsonl", mb_trail, Kind::Certificates, "mbt.jsonl:1:", "invalid JSON"},
      {"nesting 100000 deep", "deep.jsonl", deep, Kind::Certificates, "deep.jsonl:1:2: grasp: ", "index"},
  };
  for (std::size_t k = 0; k < cases.size(); ++k) check_bad_input(cases[k], k);
}

TEST_CASE("a failed run leaves an existing output file as it was") {
  // -o writes atomically: a run that fails on its input never touches FILE.
  TempDir dir;
  dir.write("bad.txt", "0 0 0 1 1/2\n0 nan 0 1 1/2\n");
  dir.write("box5.txt", box5());
  dir.write("bad.grasps", "0 1 7\n");
  const std::string old = "the previous, complete output\n";
  for (const std::vector<std::string>& args :
       {std::vector<std::string>{"enumerate", "bad.txt", "-o", "out.txt"},
        {"certify", "bad.txt", "-o", "out.txt"},
        {"certify", "box5.txt", "bad.grasps", "-o", "out.txt"},
        {"enumerate", "--engine", "nope", "box5.txt", "-o", "out.txt"}}) {
    dir.write("out.txt", old);
    const Result r = run_in(dir, args);
    CLI_REQUIRE_CLEAN(r);
    CHECK_MESSAGE(r.status == 2, r);
    CHECK(dir.read("out.txt") == old);
    CHECK(dir.entries() == std::vector<std::string>{"bad.grasps", "bad.txt", "box5.txt", "out.txt"});
  }
}

TEST_CASE("documented edge cases that are not errors") {
  TempDir dir;
  dir.write("box5.txt", box5());
  {  // an empty or comment-only text contact set is zero contacts (exact/reader.hpp)
    for (const std::string text : {"", "# nothing here\n\n   \n"}) {
      dir.write("none.txt", text);
      Result r = run_in(dir, {"enumerate", "none.txt"});
      CLI_CHECK_STATUS(r, 0);
      CHECK(r.out.empty());
      r = run_in(dir, {"certify", "none.txt"});
      CLI_CHECK_STATUS(r, 0);
      CHECK(r.out.empty());
      dir.write("none.grasps", "");
      r = run_in(dir, {"verify", "none.txt", "none.grasps"});
      CLI_CHECK_STATUS(r, 0);
      CHECK(r.out == "missing 0 extra 0 agree 0\n");
      // ... but then any grasp index is out of range.
      dir.write("one.grasps", "0 1 2\n");
      r = run_in(dir, {"verify", "none.txt", "one.grasps"});
      CLI_CHECK_STATUS(r, 2);
      CHECK(contains(r.err, "one.grasps:1:1: index 1: "));
      CHECK(contains(r.err, "the contact set is empty"));
    }
  }
  {  // an empty JSON contacts array is zero contacts
    dir.write("none.json", "{\"contacts\": []}");
    const Result r = run_in(dir, {"enumerate", "--pairs", "none.json"});
    CLI_CHECK_STATUS(r, 0);
    CHECK(r.out.empty());
  }
  {  // leading zeros in indices, comments, blank lines
    dir.write("z.grasps", "# c\n\n004 003 002 # the same as 2 3 4\n");
    const Result r = run_in(dir, {"verify", "box5.txt", "z.grasps"});
    CLI_CHECK_STATUS(r, 1);
    CHECK(first_line(r.out) == "missing 3 extra 0 agree 1");
  }
  {  // the largest exponent and a number of exactly the largest length are accepted
    const std::string frac = "1/" + std::string(99998, '3');  // 100000 characters
    dir.write("lim.txt", box5() + "1e100000 " + frac + " -1 0 1e-100000\n");
    const Result r = run_in(dir, {"enumerate", "lim.txt"});
    CLI_CHECK_STATUS(r, 0);
    CHECK(is_canonical_list(r.out, 3, 6));
  }
}

// ---- once known bugs, now fixed: kept as regression tests ------------------------------------

TEST_CASE("verify names a directory given as the grasp list as one") {
  // Was a bug: `verify box5.txt adir` said "adir: error reading the grasp list"
  // (verify/src/report_reader.cpp: fopen succeeds on a directory, fread fails); every other reader
  // says "adir: cannot read: this is a directory, not a file". Status 2 is right.
  TempDir dir;
  dir.write("box5.txt", box5());
  fs::create_directory(dir.path() / "adir");
  const Result r = run_in(dir, {"verify", "box5.txt", "adir"});
  CLI_REQUIRE_CLEAN(r);
  CHECK(r.status == 2);
  CHECK(contains(r.err, "adir: "));
  CHECK_MESSAGE(contains(r.err, "directory"), r);
}

TEST_CASE("a certificate may hold JSON numbers beyond double range") {
  // Was a bug (fixed: numbers are neutralised before nlohmann sees them): json_exact.hpp promises "every integer too large for 64 bits becomes a
  // JSON string holding its text", and formats.md that a JSON number is read at its written
  // value; but a normal of 1e400 or of a 400-digit integer is refused as
  // "invalid JSON: [json.exception.out_of_range.406] number overflow parsing '...'" (exit 2),
  // and with a 1 MB number the whole number is echoed to stderr.
  TempDir dir;
  dir.write("box5.txt", box5());
  // 013's normal (2,1,0) scaled by 10^400, written as JSON numbers: it still holds.
  const std::string big = "2" + std::string(400, '0'), one = "1" + std::string(400, '0');
  dir.write("c.jsonl", "{\"fc\":false,\"grasp\":[0,1,3],\"normal\":[" + big + "," + one + ",0]}\n"
                       "{\"fc\":false,\"grasp\":[0,1,3],\"normal\":[2e400,1e400,0]}\n");
  const Result r = run_in(dir, {"check", "box5.txt", "c.jsonl"});
  CLI_REQUIRE_CLEAN(r);
  CHECK_MESSAGE(r.status == 0, r);
  CHECK(no_about(r.out) == "certificates 2 hold 2 fail 0\nrepeated 0 1 3: lines 1, 2\n");
}

TEST_CASE("an error message does not echo a 1 MB certificate number") {
  // Was a bug: see above; the message was > 1 MB.
  TempDir dir;
  dir.write("box5.txt", box5());
  dir.write("c.jsonl", "{\"fc\":false,\"grasp\":[0,1,3],\"normal\":[" + std::string(1000000, '7') + ",1,0]}\n");
  const Result r = run_in(dir, {"check", "box5.txt", "c.jsonl"});
  CLI_REQUIRE_CLEAN(r);
  CHECK(r.err.size() < 4096);
}
