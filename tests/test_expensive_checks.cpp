// EXACTGRASP_EXPENSIVE_CHECKS (engine/expensive_checks.hpp): with the option, an engine whose
// kernel lies is stopped by its own postconditions (abort with the message), and the honest exact
// kernel passes them on every fuzz family. This file turns the option on for itself (the
// sanitizer preset turns it on for the whole build).
#ifndef EXACTGRASP_EXPENSIVE_CHECKS
#define EXACTGRASP_EXPENSIVE_CHECKS
#endif
#include <doctest/doctest.h>

#include <sys/wait.h>
#include <unistd.h>

#include <csignal>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <string>

#include "exactgrasp/engine/engine.hpp"
#include "exactgrasp/exact/wrench_table.hpp"
#include "exactgrasp/fuzz/generators.hpp"

using namespace exactgrasp;

namespace {

// The exact kernel, except that (when `lie`) every coefficient sign says "inside the sector": the
// (b) source "a wrench on the anchor plane inside −F_i" then proposes triples that are not FC as
// certain. It claims exact signs, so the engine's checks apply to it.
class LyingSector {
 public:
  static constexpr bool exact_signs = true;
  LyingSector(const WrenchTable& t, bool lie) : t_(t), lie_(lie) {}
  using Pair = WrenchTable::PairApprox;
  std::size_t contacts() const { return t_.contacts(); }
  Pair pair(std::size_t a, std::size_t b) const { return t_.pair(a, b); }
  int orient(const Pair& p, std::size_t a, std::size_t b, std::size_t c) const { return t_.orient(p, a, b, c); }
  int orient(std::size_t a, std::size_t b, std::size_t c) const { return t_.orient(a, b, c); }
  bool parallel(std::size_t a, std::size_t b) const { return t_.parallel(a, b); }
  int coef_sign(std::size_t r, std::size_t p, std::size_t q) const { return lie_ ? -1 : t_.coef_sign(r, p, q); }
  int dot_sign(std::size_t a, std::size_t b) const { return t_.dot_sign(a, b); }
  using FrameRow = WrenchTable::FrameRow;
  FrameRow frame_row(std::size_t il, std::size_t ir) const { return t_.frame_row(il, ir); }
  int frame_sign(const FrameRow& r, std::size_t w) const { return t_.frame_sign(r, w); }

 private:
  const WrenchTable& t_;
  bool lie_;
};
static_assert(EngineKernel<LyingSector>);

struct Outcome {
  bool aborted = false;
  std::string err;
  std::size_t triples = 0;
};

// The engine over LyingSector(set, lie) in a child process: aborted (SIGABRT) or not, its stderr.
Outcome run_child(const ContactSet& set, bool lie) {
  char path[] = "/tmp/exactgrasp-expensive-XXXXXX";
  const int fd = ::mkstemp(path);
  REQUIRE(fd >= 0);
  std::fflush(nullptr);
  const pid_t pid = ::fork();
  REQUIRE(pid >= 0);
  if (pid == 0) {
    ::dup2(fd, 2);
    std::signal(SIGABRT, SIG_DFL);  // not doctest's crash report: the parent reads the signal
    const WrenchTable t(set);
    const LyingSector k(t, lie);
    Engine<LyingSector> e(k);
    std::size_t n = 0;
    e.fc_triples([&](std::uint32_t, std::uint32_t, std::uint32_t) { ++n; });
    ::_exit(n > 255 ? 255 : static_cast<int>(n));
  }
  int st = 0;
  ::waitpid(pid, &st, 0);
  ::close(fd);
  Outcome o;
  o.aborted = WIFSIGNALED(st) && WTERMSIG(st) == SIGABRT;
  if (WIFEXITED(st)) o.triples = static_cast<std::size_t>(WEXITSTATUS(st));
  std::ifstream in(path);
  std::stringstream ss;
  ss << in.rdbuf();
  o.err = ss.str();
  ::unlink(path);
  return o;
}

}  // namespace

TEST_CASE("EXACTGRASP_EXPENSIVE_CHECKS: a lying exact kernel is stopped; the honest one passes every family") {
  std::size_t stopped = 0, honest = 0;
  for (const auto& fam : fuzz::families()) {
    if (fam.name != "anchor-plane" && fam.name != "on-plane" && fam.name != "small-int" && fam.name != "rectangle")
      continue;
    CAPTURE(fam.name);
    for (std::uint64_t s = 0; s < 4; ++s) {
      fuzz::Rng rng(300 + s);
      const fuzz::Generated g = fuzz::generate(fam, rng, fuzz::GenOptions{});
      const Outcome lying = run_child(g.set, true);
      if (lying.aborted) {
        CHECK(lying.err.find("exactgrasp: EXACTGRASP_EXPENSIVE_CHECKS failed: ") == 0);
        ++stopped;
      }
      const Outcome ok = run_child(g.set, false);
      CHECK_MESSAGE(!ok.aborted, ok.err);
      CHECK(ok.err.empty());
      ++honest;
    }
  }
  CHECK(honest >= 12);
  CHECK(stopped > 0);  // the lie reaches an output somewhere, and the checks catch it there
}

TEST_CASE("EXACTGRASP_EXPENSIVE_CHECKS: every fuzz family, the honest exact kernel, n <= 40 (checked in-process)") {
  // In this process: an abort here fails the whole test executable, which is the point.
  std::size_t sets = 0;
  for (const auto& fam : fuzz::families()) {
    fuzz::Rng rng(11);
    fuzz::GenOptions o;
    o.max_n = 12;
    const fuzz::Generated g = fuzz::generate(fam, rng, o);
    const WrenchTable t(g.set);
    const LyingSector k(t, false);
    Engine<LyingSector> e(k);
    std::size_t n = 0;
    e.fc_triples([&](std::uint32_t, std::uint32_t, std::uint32_t) { ++n; });
    std::size_t want = 0;
    brute_fc_triples(t, [&](std::uint32_t, std::uint32_t, std::uint32_t) { ++want; });
    CHECK(n == want);
    ++sets;
  }
  CHECK(sets >= 40);
}
