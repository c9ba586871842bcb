// The engines the fuzz library cannot link itself: the floating-point engines (fast/) and outside
// commands, whose output is parsed with verify/grasp_list.hpp. Header-only on purpose: include it
// where exactgrasp_fast and exactgrasp_verify are linked (the command, the tests, the libFuzzer
// harness).
#pragma once
#include <algorithm>
#include <string>

#include "exactgrasp/fast/double_brute.hpp"
#include "exactgrasp/fast/fast_engine.hpp"
#include "exactgrasp/fuzz/differential.hpp"
#include "exactgrasp/verify/grasp_list.hpp"

namespace exactgrasp::fuzz {

// The output-sensitive engine in doubles, |det| <= tolerance counted as 0.
inline EngineFn fast_engine(double tolerance) {
  return [tolerance](CaseContext& c) {
    Answer a;
    fast::fast_fc_triples(c.set(), tolerance, [&](std::uint32_t i, std::uint32_t j, std::uint32_t k) {
      a.triples.push_back({i, j, k});
    });
    a.pairs = fast::fast_fc_pairs(c.set(), tolerance);
    a.has_pairs = true;
    return a;
  };
}

// The brute force in doubles.
inline EngineFn double_brute_engine(double tolerance) {
  return [tolerance](CaseContext& c) {
    Answer a;
    a.triples = fast::double_fc_triples(c.set(), tolerance);
    a.pairs = fast::double_fc_pairs(c.set(), tolerance);
    a.has_pairs = true;
    return a;
  };
}

// An outside command (run_command): its stdout must be a grasp list of triples (spec/formats.md).
// A nonzero exit status, a timeout or output read_grasp_list rejects is an Answer that failed.
inline EngineFn command_engine(std::string command, double timeout_seconds) {
  return [command, timeout_seconds](CaseContext& c) {
    Answer a;
    const CommandResult r = run_command(command, c.set(), c.scratch_dir().empty() ? "/tmp" : c.scratch_dir(),
                                        timeout_seconds);
    auto err_tail = [&] {
      std::string e = r.err.substr(0, 300);
      std::replace(e.begin(), e.end(), '\n', ' ');
      return e.empty() ? std::string() : " (stderr: " + e + ")";
    };
    if (!r.started) {
      a.status = Answer::Status::failed;
      a.message = "could not start /bin/sh";
    } else if (r.timed_out) {
      a.status = Answer::Status::timeout;
      a.message = "no answer within " + std::to_string(timeout_seconds) + " s";
    } else if (r.exit_status != 0) {
      a.status = Answer::Status::failed;
      a.message = "exit status " + std::to_string(r.exit_status) + err_tail();
    } else {
      try {
        const GraspList list = read_grasp_list(r.out, "<stdout>", 3, c.set().size());
        for (const auto& g : list.grasps) a.triples.push_back({g.indices[0], g.indices[1], g.indices[2]});
        std::sort(a.triples.begin(), a.triples.end());
      } catch (const InputError& e) {
        a.status = Answer::Status::unparsable;
        a.message = "line " + std::to_string(e.where().line) + ": " + e.message();
      }
    }
    return a;
  };
}

// Engines with the floating-point ones registered as "fast" and "double-brute".
inline Engines all_engines(double tolerance = 0) {
  Engines e;
  e.add("fast", fast_engine(tolerance), false);
  e.add("double-brute", double_brute_engine(tolerance), false);
  return e;
}

}  // namespace exactgrasp::fuzz
