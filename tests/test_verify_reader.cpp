// Tests of verify/report_reader: the streaming reader of grasp lists and users' CSV variants.
#include <doctest/doctest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <optional>
#include <unistd.h>
#include <string>
#include <vector>

#include "exactgrasp/exact/reader.hpp"
#include "exactgrasp/verify/grasp_list.hpp"
#include "exactgrasp/verify/report_reader.hpp"

using namespace exactgrasp;
using Rows = std::vector<std::vector<std::uint32_t>>;

namespace {

ContactSet contacts(std::size_t n, bool with_ids = false) {
  ContactSet s;
  s.source = "c.txt";
  for (std::size_t k = 0; k < n; ++k) {
    Contact c = contact_from_normal({Q(static_cast<long>(k)), Q(0)}, {Q(0), Q(1)}, Q(1, 2));
    if (with_ids) c.id = "f" + std::to_string(k);
    s.contacts.push_back(c);
  }
  return s;
}

struct Read {
  Rows rows;
  std::vector<std::size_t> lines;
};
Read read_all(const std::string& text, const ContactSet& set, const ReportFormat& f) {
  ReportReader r(std::string_view(text), "g.csv", set, f);
  Read out;
  while (r.next()) {
    out.rows.emplace_back(r.indices(), r.indices() + r.arity());
    out.lines.push_back(r.line());
  }
  return out;
}

// The InputError of an expression, or a default one if none is thrown.
template <class F>
std::optional<InputError> error_of(F&& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e;
  }
  return std::nullopt;
}

}  // namespace

TEST_CASE("report reader: the plain format reads exactly as read_grasp_list, errors included") {
  const ContactSet set = contacts(10);
  const std::vector<std::string> inputs = {
      "", "0 1 2\n", "# c\n\n2,1,0\r\n  3 ,4, 5   # tail\n\t9\t7\t8\n", "007 0010 0\n",
      "\xEF\xBB\xBF" "2 1 0", "0 1 2\n0 1 0\n", "4 4 1\n", "0 1 10\n", "0 1\n", "0 1 2 3\n", "0,,1,2\n",
      "0 1 2,\n", ",0 1 2\n", "1 2 99999999999999999999999\n", "0 1 -2\n", "0 1 2.0\n", "5 6 7\n0 1 x\n",
      "0 1 2\n3 4 5", "1 2 3\n  \xC3\xA9 1 2\n", "1 2 3\n4 5 6\n7 8 9\n0 9 9\n"};
  for (const auto& text : inputs) {
    INFO("input: " << text);
    std::optional<GraspList> want;
    const auto want_err = error_of([&] { want = read_grasp_list(text, "g.csv", 3, 10); });
    std::optional<Read> got;
    const auto got_err = error_of([&] { got = read_all(text, set, ReportFormat{}); });
    REQUIRE(want_err.has_value() == got_err.has_value());
    if (want_err) {
      CHECK(got_err->where().line == want_err->where().line);
      CHECK(got_err->where().column == want_err->where().column);
      CHECK(got_err->where().field == want_err->where().field);
      // Same message; the streaming reader may append a hint ("use --header") on the first line.
      CHECK(std::string(got_err->what()).rfind(want_err->what(), 0) == 0);
    } else {
      REQUIRE(got->rows.size() == want->size());
      for (std::size_t k = 0; k < got->rows.size(); ++k) {
        CHECK(got->rows[k] == want->grasps[k].indices);
        CHECK(got->lines[k] == want->grasps[k].line);
      }
    }
  }
}

TEST_CASE("report reader: CSV with a header, selected columns, 1-based indices, ids") {
  const ContactSet set = contacts(6, true);
  ReportFormat f;
  f.header = true;
  f.columns = parse_column_list("2,3,4");
  f.one_based = true;
  Read r = read_all("rank,a,b,c,quality\n1,1,2,3,0.93\n2,6,5,4,\n\n3, 2 ,4,6,0.5e-3 # ok\n", set, f);
  CHECK(r.rows == Rows{{0, 1, 2}, {3, 4, 5}, {1, 3, 5}});
  CHECK(r.lines == std::vector<std::size_t>{2, 3, 5});
  // Header names (quoted too), in any order; names imply the header.
  ReportFormat g;
  g.columns = parse_column_list("k, i ,j");
  r = read_all("\"i\",\"j\",\"k\",\"score\"\n0,1,2,9\n5,3,4,1\n", set, g);
  CHECK(r.rows == Rows{{0, 1, 2}, {3, 4, 5}});
  // Ids.
  ReportFormat h;
  h.ids = true;
  r = read_all("f0 f1 f2\n\"f5\",f3,f4\n", set, h);
  CHECK(r.rows == Rows{{0, 1, 2}, {3, 4, 5}});
  // Pairs.
  ReportFormat p;
  p.arity = 2;
  p.columns = {"3", "1"};
  r = read_all("4 x 5\n", set, p);
  CHECK(r.rows == Rows{{4, 5}});
}

TEST_CASE("report reader: every problem names the line, the column and the field") {
  const ContactSet set = contacts(6, true);
  const auto err = [&](const std::string& text, const ReportFormat& f) {
    const auto e = error_of([&] { read_all(text, set, f); });
    REQUIRE(e.has_value());
    return *e;
  };
  ReportFormat one;
  one.one_based = true;
  InputError e = err("1 2 3\n0 1 2\n", one);
  CHECK(e.where().line == 2);
  CHECK(e.where().column == 1);
  CHECK(e.where().field == "index 1");
  CHECK(std::string(e.what()).find("1-based") != std::string::npos);
  e = err("1 2 7\n", one);
  CHECK(std::string(e.what()).find("indices 1 to 6, 1-based") != std::string::npos);
  e = err("1 2 2\n", one);
  CHECK(std::string(e.what()).find("contact 2 is repeated") != std::string::npos);
  ReportFormat cols;
  cols.columns = {"i", "j", "z"};
  e = err("i,j,k\n0,1,2\n", cols);
  CHECK(e.where().line == 1);
  CHECK(e.where().field == "header");
  CHECK(std::string(e.what()).find("no column named 'z' in the header (its columns: i, j, k)") != std::string::npos);
  ReportFormat num;
  num.columns = {"1", "2", "5"};
  e = err("0,1,2,3\n", num);
  CHECK(e.where().line == 1);
  CHECK(e.where().column == 8);
  CHECK(e.where().field == "column 5");
  CHECK(std::string(e.what()).find("this line has 4 fields") != std::string::npos);
  e = err("0,1,2,3,\n", num);
  CHECK(e.where().column == 9);
  CHECK(std::string(e.what()).find("empty field") != std::string::npos);
  ReportFormat ids;
  ids.ids = true;
  e = err("f0 f1 thumb\n", ids);
  CHECK(e.where().column == 7);
  CHECK(e.where().field == "index 3");
  CHECK(std::string(e.what()).find("no contact has the id 'thumb'") != std::string::npos);
  e = err("f0 f1 f0\n", ids);
  CHECK(std::string(e.what()).find("contact 'f0' is repeated") != std::string::npos);
  // A header line without --header gets a hint.
  e = err("i j k\n0 1 2\n", ReportFormat{});
  CHECK(std::string(e.what()).find("use --header") != std::string::npos);
  // Bad column lists and formats.
  CHECK_THROWS_AS(parse_column_list("1,,3"), InputError);
  CHECK_THROWS_AS(parse_column_list("0,1,2"), InputError);
  ReportFormat twice;
  twice.columns = {"1", "2", "1"};
  CHECK_THROWS_AS(read_all("0 1 2\n", set, twice), InputError);
  ReportFormat short_list;
  short_list.columns = {"1", "2"};
  CHECK_THROWS_AS(read_all("0 1 2\n", set, short_list), InputError);
  // A NUL byte.
  e = err(std::string("0 1 2\n0 1\0 2\n", 12), ReportFormat{});
  CHECK(e.where().line == 2);
  CHECK(e.where().column == 4);
  // A missing file.
  CHECK_THROWS_AS(ReportReader("/nonexistent/dir/g.txt", set, ReportFormat{}), InputError);
}

TEST_CASE("report reader: streams files larger than its buffer, lines across chunk boundaries") {
  const ContactSet set = contacts(100);
  const auto path = std::filesystem::temp_directory_path() / ("eg_reader_" + std::to_string(::getpid()) + ".txt");
  std::size_t lines = 0;
  {
    std::ofstream out(path, std::ios::binary);
    for (std::uint32_t a = 0; a < 100; ++a)
      for (std::uint32_t b = a + 1; b < 100; ++b)
        for (std::uint32_t c = b + 1; c < 100 && c < b + 30; ++c) {
          out << c << ' ' << a << ',' << b << (lines % 7 == 0 ? " # comment\r\n" : "\n");
          ++lines;
        }
    out << "# " << std::string(3u << 20, 'x') << "\n";  // a 3 MiB line: the buffer grows
    out << "97 98 99\n";
    out << "1 2 100\n";
  }
  ReportReader r(path.string(), set, ReportFormat{});
  std::size_t count = 0;
  std::uint64_t sum = 0;
  std::optional<InputError> failure;
  try {
    while (r.next()) {
      ++count;
      sum += r.indices()[0] + r.indices()[2];
      CHECK_MESSAGE(r.indices()[0] < r.indices()[1], r.line());
    }
  } catch (const InputError& e) {
    failure = e;
  }
  std::filesystem::remove(path);
  CHECK(count == lines + 1);
  REQUIRE(failure.has_value());
  CHECK(failure->where().line == lines + 3);
  CHECK(failure->where().column == 5);
  CHECK(sum > 0);
}
