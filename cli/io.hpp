// Output and input helpers shared by the subcommands.
#pragma once
#include <charconv>
#include <cstdint>
#include <initializer_list>
#include <optional>
#include <utility>
#include <iostream>
#include <string>
#include <vector>

#include "cli.hpp"
#include "exactgrasp/verify/verify.hpp"

namespace exactgrasp::cli {

// Writes canonical grasp lines ("i j k\n") through a buffer.
class GraspOut {
 public:
  explicit GraspOut(std::ostream& os) : os_(os) {}
  ~GraspOut() { write_buffer(); }  // never throws: the caller's commit() or main reports
  void put(std::initializer_list<std::uint32_t> g) {
    if (buf_.size() > (1u << 16)) flush();
    bool first = true;
    for (auto c : g) {
      if (!first) buf_.push_back(' ');
      first = false;
      char tmp[16];
      auto r = std::to_chars(tmp, tmp + sizeof tmp, c);
      buf_.append(tmp, r.ptr);
    }
    buf_.push_back('\n');
  }
  // Writes out the buffer; OutputError at the first failed write (no silent truncation).
  void flush() {
    write_buffer();
    check_stream(os_);
  }

 private:
  void write_buffer() {
    if (os_) os_.write(buf_.data(), static_cast<std::streamsize>(buf_.size()));
    buf_.clear();
  }
  std::ostream& os_;
  std::string buf_;
};

// Runs `body` on stdout, or on an atomically written file if -o was given.
template <class F>
void with_output(const Args& args, F&& body) {
  if (auto path = args.value("-o")) {
    AtomicFile f(*path);
    body(f.stream());
    f.commit();
  } else {
    body(std::cout);
    std::cout.flush();
    check_stream(std::cout);
  }
}

// An integer option's value in [lo, hi], else UsageError naming the option.
unsigned parse_count(const std::string& text, const char* option, unsigned lo, unsigned hi);

// --shard K/N (0 <= K < N <= 2^20) as (K, N), if given; UsageError if malformed.
std::optional<std::pair<unsigned, unsigned>> shard_option(const Args& args);

// A grasp-list file (docs/formats.md) as the verifier's input.
std::vector<ReportedGrasp> load_grasps(const std::string& path, std::size_t arity, std::size_t n);

}  // namespace exactgrasp::cli
