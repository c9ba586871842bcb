// Tests of verify/grasp_list: reading, duplicates, canonical writing.
#include <doctest/doctest.h>

#include <chrono>
#include <cstdint>
#include <filesystem>
#include <functional>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "exactgrasp/verify/grasp_list.hpp"

using namespace exactgrasp;
using Indices = std::vector<std::uint32_t>;


namespace {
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

GraspList triples(const std::string& text, std::size_t n = 10) {
  return read_grasp_list(text, "g.txt", 3, n);
}
}  // namespace

#define CHECK_INPUT_ERROR(expr, ...) \
  check_input_error(__FILE__, __LINE__, #expr, [&] { (void)(expr); }, __VA_ARGS__)

TEST_CASE("grasp list: reading") {
  const GraspList list =
      triples("# FC triples\n0 1 2\n\n2,1,0\r\n  3 ,4, 5   # tail\n\t9\t7\t8\n", 10);
  CHECK(list.source == "g.txt");
  REQUIRE(list.size() == 4);
  CHECK(list.grasps[0].indices == Indices{0, 1, 2});
  CHECK(list.grasps[0].line == 2);
  CHECK(list.grasps[1].indices == Indices{0, 1, 2});  // sorted, and not merged with line 2
  CHECK(list.grasps[1].line == 4);
  CHECK(list.grasps[2].indices == Indices{3, 4, 5});
  CHECK(list.grasps[2].line == 5);
  CHECK(list.grasps[3].indices == Indices{7, 8, 9});
  CHECK(list.grasps[3].line == 6);
  // Pairs.
  const GraspList pairs = read_grasp_list("1 0\n3,2\n", "p.txt", 2, 4);
  REQUIRE(pairs.size() == 2);
  CHECK(pairs.grasps[0].indices == Indices{0, 1});
  CHECK(pairs.grasps[1].indices == Indices{2, 3});
  // Empty lists; leading zeros; a BOM.
  CHECK(triples("").size() == 0);
  CHECK(triples("\n# nothing\n\n").size() == 0);
  CHECK(triples("007 0010 0\n", 11).grasps[0].indices == Indices{0, 7, 10});
  CHECK(triples("\xEF\xBB\xBF" "2 1 0").grasps[0].indices == Indices{0, 1, 2});
  CHECK_THROWS_AS(read_grasp_list("0 1 2", "g.txt", 0, 5), std::invalid_argument);
}

TEST_CASE("grasp list: every rejection names line, column and field") {
  const std::string f = "g.txt";
  CHECK_INPUT_ERROR(triples("0 1 2\n0 1 0\n"), f, 2, 5, "index 3",
                    "contact 0 is repeated in this grasp (it is also index 1)");
  CHECK_INPUT_ERROR(triples("4 4 1\n"), f, 1, 3, "index 2", "contact 4 is repeated");
  CHECK_INPUT_ERROR(triples("0 1 10\n"), f, 1, 5, "index 3",
                    "contact index 10 is out of range: the contact set has 10 contacts "
                    "(indices 0 to 9)");
  CHECK_INPUT_ERROR(triples("0 1 1\n", 1), f, 1, 3, "index 2", "has 1 contact (index 0)");
  CHECK_INPUT_ERROR(triples("0 1 2\n", 0), f, 1, 1, "index 1", "the contact set is empty");
  CHECK_INPUT_ERROR(triples("1 2 99999999999999999999999999999999\n"), f, 1, 5, "index 3",
                    "out of range");
  CHECK_INPUT_ERROR(triples("0 1\n"), f, 1, 4, "index 3",
                    "missing index: a grasp line has 3 contact indices, this one has 2");
  CHECK_INPUT_ERROR(triples("\n\n   5 # one\n"), f, 3, 5, "index 2", "this one has 1");
  CHECK_INPUT_ERROR(triples("0 1 2 3\n"), f, 1, 7, "index 4",
                    "unexpected field: a grasp line has 3 contact indices, this one has 4");
  CHECK_INPUT_ERROR(read_grasp_list("0 1 2\n", "p.txt", 2, 5), "p.txt", 1, 5, "index 3",
                    "a grasp line has 2 contact indices, this one has 3");
  for (const char* bad : {"1.0", "-1", "+1", "1e2", "0x1", "a", "1/1", "１", "1;"}) {
    CAPTURE(bad);
    CHECK_INPUT_ERROR(triples(std::string("0 ") + bad + " 2\n"), f, 1, 3, "index 2",
                      std::string("expected a contact index (a non-negative integer such as 0 or "
                                  "17), got '") + bad + "'");
  }
  CHECK_INPUT_ERROR(triples("0,,1,2\n"), f, 1, 3, "index 2", "empty field");
  CHECK_INPUT_ERROR(triples("0 1 2,\n"), f, 1, 7, "index 4", "empty field");
  CHECK_INPUT_ERROR(triples(",0 1 2\n"), f, 1, 1, "index 1", "empty field");
  CHECK_INPUT_ERROR(triples(std::string("0 1 2\n0 \0 2\n", 12)), f, 2, 3, "", "NUL byte");
  // Errors are found left to right: a bad field before the surplus one wins.
  CHECK_INPUT_ERROR(triples("0 x 2 3\n"), f, 1, 3, "index 2", "got 'x'");
  try {
    triples("0 1 2\n3 3 4\n");
    FAIL("no error");
  } catch (const InputError& e) {
    CHECK(std::string(e.what()) ==
          "g.txt:2:3: index 2: contact 3 is repeated in this grasp (it is also index 1)");
  }
}

TEST_CASE("grasp list: 32-bit index limit") {
  const std::size_t huge = std::size_t{1} << 33;
  const GraspList list = read_grasp_list("4294967295 0 1\n", "g.txt", 3, huge);
  CHECK(list.grasps[0].indices == Indices{0, 1, 4294967295U});
  CHECK_INPUT_ERROR(read_grasp_list("4294967296 0 1\n", "g.txt", 3, huge), "g.txt", 1, 1,
                    "index 1", "out of range");
}

TEST_CASE("grasp list: duplicates are reported, not merged") {
  const GraspList list = triples("0 1 2\n3 4 5\n2 1 0\n5,4,3\n1 0 2\n6 7 8\n");
  CHECK(list.size() == 6);
  const auto dups = find_duplicates(list);
  REQUIRE(dups.size() == 3);
  CHECK(dups[0].indices == Indices{0, 1, 2});
  CHECK(dups[0].first_line == 1);
  CHECK(dups[0].line == 3);
  CHECK(dups[1].indices == Indices{3, 4, 5});
  CHECK(dups[1].first_line == 2);
  CHECK(dups[1].line == 4);
  CHECK(dups[2].indices == Indices{0, 1, 2});
  CHECK(dups[2].first_line == 1);
  CHECK(dups[2].line == 5);
  CHECK(find_duplicates(triples("0 1 2\n0 1 3\n")).empty());
  CHECK(find_duplicates(triples("")).empty());
}

TEST_CASE("grasp list: canonical writing") {
  const std::vector<Indices> grasps{{10, 11, 12}, {4, 3, 2}, {2, 3, 4}, {0, 5, 1}, {1, 10, 2}};
  const std::string text = format_grasps(grasps);
  CHECK(text == "0 1 5\n1 2 10\n2 3 4\n2 3 4\n10 11 12\n");  // numeric order; duplicates kept
  CHECK(format_grasps({}).empty());
  CHECK(format_grasp(Indices{7, 3}) == "3 7\n");
  std::ostringstream out;
  write_grasp(out, Indices{9, 0, 4});
  write_grasp(out, Indices{10, 2, 1});
  CHECK(out.str() == "0 4 9\n1 2 10\n");
  CHECK(grasp_less(Indices{2, 3, 4}, Indices{10, 11, 12}));
  CHECK_FALSE(grasp_less(Indices{10, 11, 12}, Indices{2, 3, 4}));
  CHECK_FALSE(grasp_less(Indices{1, 2, 3}, Indices{1, 2, 3}));
  // Round trip.
  const GraspList back = triples(text, 13);
  std::vector<Indices> again;
  for (const auto& g : back.grasps) again.push_back(g.indices);
  CHECK(format_grasps(again) == text);
  CHECK(find_duplicates(back).size() == 1);
}

TEST_CASE("grasp list: files and large inputs") {
  const auto missing = (std::filesystem::temp_directory_path() / "exactgrasp_no_such_grasps.txt")
                           .string();
  CHECK_INPUT_ERROR(read_grasp_file(missing, 3, 5), missing, 0, 0, "", "no such file");
  std::string big;
  for (std::uint32_t i = 0; i < 100000; ++i) {
    big += std::to_string(i) + " " + std::to_string(i + 1) + "," + std::to_string(i + 2) + "\n";
  }
  const auto t0 = std::chrono::steady_clock::now();
  const GraspList list = triples(big, 100002);
  CHECK(list.size() == 100000);
  CHECK(list.grasps.back().indices == Indices{99999, 100000, 100001});
  CHECK(find_duplicates(list).empty());
  CHECK_INPUT_ERROR(triples(std::string(1 << 20, '9')), "g.txt", 1, 1, "index 1", "out of range");
  CHECK(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count() < 20.0);
}
