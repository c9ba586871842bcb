// enumerate's output options through the command (docs/formats.md "enumerate output"): --count,
// --format bin|npy, --one-based, --threads, --shard, --progress; and their usage errors.
#include <doctest/doctest.h>

#include <cstdlib>

#include "cli_support.hpp"

using namespace cli_test;

namespace {

Result expect(const TempDir& dir, const std::vector<std::string>& args, int status) {
  Result r = run_in(dir, args, default_timeout() * 4);
  CLI_REQUIRE_CLEAN(r);
  REQUIRE_MESSAGE(r.status == status, r);
  return r;
}

std::uint32_t u32_at(const std::string& s, std::size_t at) {
  std::uint32_t v = 0;
  for (int b = 3; b >= 0; --b) v = v << 8 | static_cast<unsigned char>(s[at + static_cast<std::size_t>(b)]);
  return v;
}

// A grid-sampled rectangle with mu = 1 (many degeneracies, hundreds of FC triples).
std::string grid_contacts() {
  std::string s;
  for (int x = 0; x <= 6; ++x) s += std::to_string(x) + " 0 0 1 1\n" + std::to_string(x) + " 4 0 -1 1\n";
  for (int y = 1; y <= 3; ++y) s += "0 " + std::to_string(y) + " 1 0 1\n6 " + std::to_string(y) + " -1 0 1\n";
  return s;
}

// The text lines of a list of u32 records.
std::string lines_from_records(const std::string& body, std::size_t arity) {
  std::string out;
  for (std::size_t at = 0; at + 4 * arity <= body.size(); at += 4 * arity) {
    for (std::size_t c = 0; c < arity; ++c) out += (c ? " " : "") + std::to_string(u32_at(body, at + 4 * c));
    out += "\n";
  }
  return out;
}

}  // namespace

TEST_CASE("enumerate --count, --format bin and npy say exactly what the text says") {
  TempDir dir;
  dir.write("g.txt", grid_contacts());
  const std::string text = expect(dir, {"enumerate", "g.txt"}, 0).out;
  const auto lines = lines_of(text);
  REQUIRE(lines.size() > 500);
  for (const std::string engine : {"exact", "fast", "brute"}) {
    CAPTURE(engine);
    CHECK(expect(dir, {"enumerate", "--engine", engine, "--count", "g.txt"}, 0).out ==
          std::to_string(lines.size()) + "\n");
  }
  const std::string pairs = expect(dir, {"enumerate", "--pairs", "g.txt"}, 0).out;
  CHECK(expect(dir, {"enumerate", "--pairs", "--count", "g.txt"}, 0).out ==
        std::to_string(lines_of(pairs).size()) + "\n");

  const std::string bin = expect(dir, {"enumerate", "--format", "bin", "g.txt"}, 0).out;
  REQUIRE(bin.size() == 16 + 12 * lines.size());
  CHECK(bin.substr(0, 8) == "EXGRASP1");
  CHECK(u32_at(bin, 8) == 3);
  CHECK(u32_at(bin, 12) == 20);
  CHECK(lines_from_records(bin.substr(16), 3) == text);
  const std::string pbin = expect(dir, {"enumerate", "--pairs", "--format=bin", "g.txt"}, 0).out;
  CHECK(u32_at(pbin, 8) == 2);
  CHECK(lines_from_records(pbin.substr(16), 2) == pairs);

  // npy: to a file (count patched in place), to stdout through a pipe (counted first): the same.
  expect(dir, {"enumerate", "--format", "npy", "-o", "g.npy", "g.txt"}, 0);
  const std::string npy = slurp(dir.path() / "g.npy");
  const std::string piped = expect(dir, {"enumerate", "--format", "npy", "g.txt"}, 0).out;
  CHECK(npy == piped);
  REQUIRE(npy.size() == 128 + 12 * lines.size());
  CHECK(contains(npy.substr(0, 128), "'shape': (" + std::to_string(lines.size()) + ", 3)"));
  CHECK(lines_from_records(npy.substr(128), 3) == text);
  // numpy itself reads it, when Debian's python3-numpy is there.
  if (std::system("/usr/bin/python3 -c 'import numpy' >/dev/null 2>&1") == 0) {
    const std::string cmd = "cd '" + dir.path().string() +
                            "' && /usr/bin/python3 -c \"import numpy as np; a = np.load('g.npy'); "
                            "print(a.shape[0], a.shape[1], a.dtype, a[0][0], a[-1][2], int(a.sum()))\" > np.out";
    REQUIRE(std::system(cmd.c_str()) == 0);
    std::uint64_t sum = 0;
    std::istringstream in(text);
    for (std::uint64_t v; in >> v;) sum += v;
    const auto last = lines.back();
    CHECK(slurp(dir.path() / "np.out") == std::to_string(lines.size()) + " 3 uint32 " +
                                             lines.front().substr(0, lines.front().find(' ')) + " " +
                                             last.substr(last.rfind(' ') + 1) + " " + std::to_string(sum) + "\n");
  }
}

TEST_CASE("enumerate --one-based: every index plus one, in every format") {
  TempDir dir;
  dir.write("g.txt", grid_contacts());
  const std::string text = expect(dir, {"enumerate", "g.txt"}, 0).out;
  std::string shifted;
  for (const auto& l : lines_of(text)) {
    std::istringstream in(l);
    unsigned a, b, c;
    in >> a >> b >> c;
    shifted += std::to_string(a + 1) + " " + std::to_string(b + 1) + " " + std::to_string(c + 1) + "\n";
  }
  CHECK(expect(dir, {"enumerate", "--one-based", "g.txt"}, 0).out == shifted);
  const std::string bin = expect(dir, {"enumerate", "--one-based", "--format", "bin", "g.txt"}, 0).out;
  CHECK(lines_from_records(bin.substr(16), 3) == shifted);
}

TEST_CASE("enumerate --threads: byte-identical output for 1 to 8 threads") {
  TempDir dir;
  dir.write("g.txt", grid_contacts());
  const std::string one = expect(dir, {"enumerate", "--threads", "1", "g.txt"}, 0).out;
  for (const std::string t : {"2", "3", "8"})
    for (const std::string engine : {"exact", "fast"}) {
      CAPTURE(t);
      const std::string base = expect(dir, {"enumerate", "--engine", engine, "--threads", "1", "g.txt"}, 0).out;
      CHECK(expect(dir, {"enumerate", "--engine", engine, "--threads", t, "g.txt"}, 0).out == base);
    }
  CHECK(expect(dir, {"enumerate", "g.txt"}, 0).out == one);  // the default (all cores)
}

TEST_CASE("enumerate --shard K/N: shards concatenate to the whole run, counts add up") {
  TempDir dir;
  dir.write("g.txt", grid_contacts());
  for (const std::vector<std::string>& extra : {std::vector<std::string>{}, {"--pairs"}, {"--format", "bin"}}) {
    std::vector<std::string> args{"enumerate"};
    args.insert(args.end(), extra.begin(), extra.end());
    args.push_back("g.txt");
    const std::string whole = expect(dir, args, 0).out;
    auto count_args = args;
    count_args.insert(count_args.begin() + 1, "--count");
    if (extra.size() == 2) count_args = {"enumerate", "--count", "g.txt"};
    const std::uint64_t total = std::stoull(expect(dir, count_args, 0).out);
    // Under the sanitizers N = 3 and 40 (more shards than anchors) only, and the counts of N = 3.
    const std::vector<int> Ns = sanitized() ? std::vector<int>{3, 40} : std::vector<int>{1, 2, 3, 7, 40};
    for (int N : Ns) {
      const bool counts = !sanitized() || N == 3;
      std::string cat;
      std::uint64_t sum = 0;
      for (int k = 0; k < N; ++k) {
        auto a = args;
        a.insert(a.begin() + 1, "--shard=" + std::to_string(k) + "/" + std::to_string(N));
        cat += expect(dir, a, 0).out;
        if (!counts) continue;
        auto c = count_args;
        c.insert(c.begin() + 1, "--shard=" + std::to_string(k) + "/" + std::to_string(N));
        sum += std::stoull(expect(dir, c, 0).out);
      }
      CAPTURE(N);
      CHECK(cat == whole);
      if (counts) CHECK(sum == total);
    }
  }
}

TEST_CASE("enumerate --progress: on stderr only, stdout unchanged; nothing without it when piped") {
  TempDir dir;
  dir.write("g.txt", grid_contacts());
  const std::string want = expect(dir, {"enumerate", "g.txt"}, 0).out;
  CHECK(expect(dir, {"enumerate", "g.txt"}, 0).err.empty());
  ::setenv("EXACTGRASP_PROGRESS_AFTER", "0", 1);
  const Result r = expect(dir, {"enumerate", "--progress", "g.txt"}, 0);
  ::unsetenv("EXACTGRASP_PROGRESS_AFTER");
  CHECK(r.out == want);
  REQUIRE(!r.err.empty());
  const auto l = lines_of(r.err);
  CHECK(starts_with(l.front(), "enumerate: anchors "));
  CHECK(contains(l.back(), "anchors 20/20 (100% of the work), " + std::to_string(lines_of(want).size()) + " triples"));
  CHECK(expect(dir, {"enumerate", "--progress", "g.txt"}, 0).err.empty());  // a short run: nothing
}

TEST_CASE("enumerate output options: bad usage is exit 2 with the option named") {
  TempDir dir;
  dir.write("g.txt", grid_contacts());
  const std::vector<std::pair<std::vector<std::string>, std::string>> bad = {
      {{"--format", "xml"}, "--format"},      {{"--count", "--format", "bin"}, "--count"},
      {{"--threads", "0"}, "--threads"},      {{"--threads", "two"}, "--threads"},
      {{"--threads", "-1"}, "--threads"},     {{"--shard", "3"}, "--shard"},
      {{"--shard", "2/2"}, "--shard"},        {{"--shard", "0/0"}, "--shard"},
      {{"--shard", "a/b"}, "--shard"},        {{"--shard", "1/99999999999"}, "--shard"}};
  for (const auto& [opts, named] : bad) {
    std::vector<std::string> args{"enumerate"};
    args.insert(args.end(), opts.begin(), opts.end());
    args.push_back("g.txt");
    CAPTURE(opts.front());
    const Result r = expect(dir, args, 2);
    CHECK(r.out.empty());
    CHECK(contains(r.err, named));
  }
}

TEST_CASE("enumerate --max-memory: input whose bitmaps would not fit is refused at once, exit 2") {
  TempDir dir;
  std::string s;
  for (int k = 0; k < 100; ++k) s += std::to_string(k) + " 0 0 1 1/2\n";  // 100 contacts: 5n^2/4 = 12500 bytes
  dir.write("line.txt", s);
  Result r = expect(dir, {"enumerate", "--threads", "1", "--max-memory", "4K", "line.txt"}, 2);
  CHECK(r.out.empty());
  // 57^2·5/4 = 4061.25 <= 4096 < 58^2·5/4: the reader stops at contact 58 (line 58), naming the numbers.
  CHECK_MESSAGE(contains(r.err, "line.txt:58"), r.err);
  CHECK(contains(r.err, "more than 57 contacts"));
  CHECK(contains(r.err, "58 contacts would need about 4205 bytes"));
  CHECK(contains(r.err, "--max-memory"));
  // At once: the rest of the file is never parsed (a bad line after the cap is not the error).
  dir.write("line-bad-tail.txt", s + "this is not a contact\n");
  Result t = expect(dir, {"enumerate", "--threads", "1", "--max-memory", "4K", "line-bad-tail.txt"}, 2);
  CHECK_MESSAGE(contains(t.err, "more than 57 contacts"), t.err);
  CHECK(!contains(t.err, "this is not"));
  CHECK(expect(dir, {"enumerate", "--threads", "1", "--max-memory", "13K", "--count", "line.txt"}, 0).out == "0\n");
  // --pairs needs n^2/8 = 1250 bytes.
  // Two threads: n^2/8 + 2 · 5n^2/4 = 21n^2/8 (63^2 · 21/8 = 10418.6 > 10240 >= 62^2 · 21/8).
  CHECK(contains(expect(dir, {"enumerate", "--threads", "2", "--max-memory", "10K", "line.txt"}, 2).err,
                 "63 contacts would need about 10419 bytes"));
  expect(dir, {"enumerate", "--pairs", "--max-memory", "2K", "line.txt"}, 0);
  // The brute force keeps no bitmaps.
  expect(dir, {"enumerate", "--engine", "brute", "--max-memory", "1K", "--count", "line.txt"}, 0);
  for (const std::string bad : {"0", "-5", "12X", "G", "1T", "99999999999G"})
    CHECK(contains(expect(dir, {"enumerate", "--max-memory", bad, "line.txt"}, 2).err, "--max-memory"));
}
